// What a finished render shard says about itself (DIR/shard-I-of-N/manifest.json): the job it is
// part of, which part it is, and every file it wrote with its size and CRC-32. The manifest is
// written last, after the shard's files are in place, so its presence means the shard finished;
// the checksums tell `crowd merge` that no file was cut short or changed since.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/shard.h"

namespace crowd::tools {

inline constexpr const char* kManifestName = "manifest.json";

struct ShardFile {
  std::string name;  // relative to the shard's folder
  std::uint64_t bytes = 0;
  std::uint32_t crc32 = 0;
};

struct ShardManifest {
  // What every shard of one job shares, compared whole by merge: the scene and the options that
  // change the output, the shard count and how the job is split.
  nlohmann::json job;
  Shard shard;
  int first_frame = 0, last_frame = 0;      // this shard's frames (all of them for character shards)
  int first_character = 0, characters = 0;  // this shard's characters (all of them for frame shards)
  std::vector<ShardFile> files;
};

// Checksums `names` in `folder` and writes folder/manifest.json atomically.
void write_shard_manifest(const std::filesystem::path& folder, ShardManifest manifest,
                          const std::vector<std::string>& names);

// Reads folder/manifest.json. nullopt when there is none (the shard never finished); throws
// retarget::InputError naming the file and field when it is not a shard manifest.
std::optional<ShardManifest> read_shard_manifest(const std::filesystem::path& folder);

// The first problem with the files the manifest lists (missing, another size, another checksum),
// naming the file; empty when every file is as the shard wrote it.
std::string check_shard_files(const std::filesystem::path& folder, const ShardManifest& manifest);

}  // namespace crowd::tools
