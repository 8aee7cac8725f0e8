#include "tools/shard_manifest.h"

#include <system_error>

#include "engine/atomic_file.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/text_file.h"
#include "tools/file_checksum.h"

namespace crowd::tools {

namespace {

constexpr const char* kFormat = "vectorcrowd-shard-manifest";
constexpr int kVersion = 1;

template <typename T>
T field(const nlohmann::json& object, const char* name, const std::string& where) {
  if (!object.is_object() || !object.contains(name))
    throw retarget::InputError(where + ": missing field \"" + name + "\"");
  try {
    return object.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw retarget::InputError(where + ": field \"" + std::string(name) + "\" has the wrong type");
  }
}

}  // namespace

void write_shard_manifest(const std::filesystem::path& folder, ShardManifest manifest,
                          const std::vector<std::string>& names) {
  manifest.files.clear();
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& name : names) {
    const FileChecksum sum = checksum_file(folder / name);
    files.push_back({{"name", name}, {"bytes", sum.bytes}, {"crc32", checksum_text(sum.crc32)}});
  }
  const nlohmann::json document = {
      {"format", kFormat},
      {"version", kVersion},
      {"job", manifest.job},
      {"shard",
       {{"index", manifest.shard.index},
        {"count", manifest.shard.count},
        {"by", to_string(manifest.shard.by)},
        {"frames", {manifest.first_frame, manifest.last_frame}},
        {"characters", {manifest.first_character, manifest.characters}}}},
      {"files", files}};
  engine::write_file_atomically(folder / kManifestName, document.dump(2) + "\n");
}

std::optional<ShardManifest> read_shard_manifest(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / kManifestName;
  std::error_code error;
  const auto status = std::filesystem::symlink_status(path, error);
  if (!std::filesystem::exists(status)) return std::nullopt;
  const std::string where = path.string();
  // Never read through a link or from a pipe or device (opening a FIFO waits for a writer).
  if (!std::filesystem::is_regular_file(status))
    throw retarget::InputError(where + ": not a shard manifest (expected a regular file)");
  const nlohmann::json document =
      nlohmann::json::parse(retarget::read_text_file(path, "the shard's manifest"), nullptr, false);
  if (document.is_discarded() || !document.is_object())
    throw retarget::InputError(where + ": not a shard manifest (malformed JSON)");
  if (!document.contains("format") || !document.at("format").is_string() || document.at("format").get<std::string>() != kFormat)
    throw retarget::InputError(where + ": not a shard manifest (format is not \"" + std::string(kFormat) + "\")");
  if (field<int>(document, "version", where) != kVersion)
    throw retarget::InputError(where + ": manifest version " + document.at("version").dump() + ", expected " +
                               std::to_string(kVersion) + " (written by another version of crowd)");
  ShardManifest manifest;
  manifest.job = field<nlohmann::json>(document, "job", where);
  const auto shard = field<nlohmann::json>(document, "shard", where);
  const std::string shard_where = where + ": shard";
  manifest.shard.index = field<int>(shard, "index", shard_where);
  manifest.shard.count = field<int>(shard, "count", shard_where);
  const std::string by = field<std::string>(shard, "by", shard_where);
  if (by != "frames" && by != "characters") throw retarget::InputError(shard_where + ".by: " + by + " is not frames or characters");
  manifest.shard.by = by == "frames" ? ShardBy::Frames : ShardBy::Characters;
  if (manifest.shard.count < 1 || manifest.shard.index < 0 || manifest.shard.index >= manifest.shard.count)
    throw retarget::InputError(shard_where + ": index " + std::to_string(manifest.shard.index) + " of " +
                               std::to_string(manifest.shard.count) + " shards");
  const auto frames = field<std::vector<int>>(shard, "frames", shard_where);
  const auto characters = field<std::vector<int>>(shard, "characters", shard_where);
  if (frames.size() != 2 || characters.size() != 2 || frames[0] > frames[1] || characters[1] < 1)
    throw retarget::InputError(shard_where + ": frames or characters is not a range");
  manifest.first_frame = frames[0];
  manifest.last_frame = frames[1];
  manifest.first_character = characters[0];
  manifest.characters = characters[1];
  const auto files = field<nlohmann::json>(document, "files", where);
  if (!files.is_array()) throw retarget::InputError(where + ": files is not a list");
  for (const auto& entry : files) {
    ShardFile file;
    file.name = field<std::string>(entry, "name", where + ": files");
    // A name that leaves the shard's folder is not one a shard writes.
    const std::filesystem::path name = file.name;
    if (file.name.empty() || name.is_absolute() || name.has_parent_path() || file.name == "." || file.name == "..")
      throw retarget::InputError(where + ": files: " + file.name + " is not a file name inside the shard's folder");
    file.bytes = field<std::uint64_t>(entry, "bytes", where + ": files");
    const std::string crc = field<std::string>(entry, "crc32", where + ": files");
    std::size_t used = 0;
    unsigned long value = 0;
    try {
      value = std::stoul(crc, &used, 16);
    } catch (const std::exception&) {
      used = 0;
    }
    if (crc.size() != 8 || used != crc.size())
      throw retarget::InputError(where + ": files: " + file.name + ": crc32 " + crc + " is not eight hex digits");
    file.crc32 = static_cast<std::uint32_t>(value);
    manifest.files.push_back(std::move(file));
  }
  return manifest;
}

std::string check_shard_files(const std::filesystem::path& folder, const ShardManifest& manifest) {
  for (const ShardFile& file : manifest.files) {
    const std::filesystem::path path = folder / file.name;
    std::error_code error;
    if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, error)))
      return path.string() + ": missing (the manifest lists it)";
    FileChecksum sum;
    try {
      sum = checksum_file(path);
    } catch (const retarget::InputError& e) {
      return e.what();
    }
    if (sum.bytes != file.bytes)
      return path.string() + ": " + std::to_string(sum.bytes) + " bytes, the manifest says " + std::to_string(file.bytes) +
             " (cut short or changed since the shard wrote it)";
    if (sum.crc32 != file.crc32)
      return path.string() + ": checksum " + checksum_text(sum.crc32) + ", the manifest says " + checksum_text(file.crc32) +
             " (changed since the shard wrote it)";
  }
  return {};
}

}  // namespace crowd::tools
