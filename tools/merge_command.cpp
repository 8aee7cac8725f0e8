// `crowd merge DIR [--video FILE] [--pending N]`: assembles the shards of a farmed render
// (`crowd render --shard I/N -o DIR`, docs/farm.md) into DIR as one run would have written it: the
// frames, one stats.json with its summary recomputed over every frame, the pose dump, and the
// video if the job asked for one.
//
// Every shard is checked before anything is written: each of the N is present, finished (has its
// manifest), part of the same job as the others, covers its part, and its files are whole (sizes
// and CRC-32 as the manifest lists them). A missing, partial or mismatched shard is refused with a
// message naming it, and DIR is left as it was. `--pending N` prints the shards of N that a
// re-submission must run again (missing or incomplete), for tools/slurm_render.sh's resume.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/atomic_file.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/text_file.h"
#include "tools/cli_values.h"
#include "tools/commands.h"
#include "tools/exit_codes.h"
#include "tools/file_checksum.h"
#include "tools/frame_files.h"
#include "tools/interruption.h"
#include "tools/output_folder.h"
#include "tools/progress.h"
#include "tools/render_stats.h"
#include "tools/shard.h"
#include "tools/shard_manifest.h"
#include "tools/video_encoder.h"

namespace crowd::tools {

namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::string folder;
  std::string video;  // empty: the job's, if it asked for one
  std::optional<int> pending;  // list the pending shards of this many and stop
};

struct LoadedShard {
  fs::path folder;
  ShardManifest manifest;
};

std::string shard_name(const LoadedShard& shard) { return shard.folder.string(); }

// The shard count of the shard folders in `folder` (shard-I-of-N); refuses folders of two splits.
int shard_count(const fs::path& folder) {
  static const std::regex pattern("shard-([0-9]+)-of-([0-9]+)");
  std::set<int> counts;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    // Only real folders: a link named like a shard would let a shard's files live outside DIR.
    std::error_code status_error;
    if (!fs::is_directory(entry.symlink_status(status_error)) || !std::regex_match(name, match, pattern)) continue;
    const auto count = parse_integer(match[2].str());
    if (count && *count >= 1 && *count <= kMaxShards) counts.insert(*count);
  }
  if (error) throw retarget::InputError(folder.string() + ": cannot list the folder: " + error.message());
  if (counts.empty())
    throw retarget::InputError(folder.string() + ": no shards to merge (expected folders shard-I-of-N written by "
                               "crowd render --shard I/N -o " + folder.string() + ")");
  if (counts.size() > 1) {
    std::string list;
    for (const int n : counts) list += (list.empty() ? "" : ", ") + std::string("of-") + std::to_string(n);
    throw retarget::InputError(folder.string() + ": holds shards of " + std::to_string(counts.size()) +
                               " different splits (" + list + "); remove the folders of the split not wanted; nothing was merged");
  }
  return *counts.begin();
}

// Why shard `index` of `count` in `folder` is not ready to merge, or nothing.
std::optional<std::string> shard_problem(const fs::path& folder, int index, int count,
                                         std::optional<ShardManifest>& manifest) {
  const fs::path path = folder / shard_folder_name(index, count);
  std::error_code error;
  const fs::file_status status = fs::symlink_status(path, error);
  if (fs::is_symlink(status))
    return path.string() + ": is a symbolic link; a shard's folder must be a folder inside " + folder.string();
  if (!fs::is_directory(status)) return path.string() + ": missing (the shard has not run)";
  manifest = read_shard_manifest(path);
  if (!manifest) return path.string() + ": incomplete (no " + kManifestName + ": the shard did not finish)";
  if (manifest->shard.index != index || manifest->shard.count != count)
    return path.string() + ": its manifest says shard " + std::to_string(manifest->shard.index) + " of " +
           std::to_string(manifest->shard.count);
  const std::string files = check_shard_files(path, *manifest);
  if (!files.empty()) return path.string() + ": incomplete: " + files;
  return std::nullopt;
}

// The first field in which two jobs differ, for the message.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b.at(key) != value)
      return key + " " + value.dump() + " against " + (b.contains(key) ? b.at(key).dump() : std::string("nothing"));
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return key + " " + value.dump() + " against nothing";
  return "?";
}

bool bare_file_name(const std::string& name) {
  const fs::path path = name;
  return !name.empty() && name != "." && name != ".." && !path.has_parent_path() && !path.is_absolute();
}

// The job's fields merge relies on, checked once (a manifest is a file anyone can edit): names
// merge writes must be bare file names inside the output folder.
void check_job(const nlohmann::json& job, const std::string& where) {
  const auto fail = [&](const std::string& why) {
    return retarget::InputError(where + ": job: " + why + "; nothing was merged");
  };
  if (!job.is_object()) throw fail("not an object");
  const auto& frames = job.value("frames", nlohmann::json());
  if (!frames.is_array() || frames.size() != 2 || !frames[0].is_number_integer() || !frames[1].is_number_integer() ||
      frames[0].get<int>() < 0 || frames[1].get<int>() < frames[0].get<int>())
    throw fail("frames is not a range FIRST, LAST");
  if (!job.value("characters", nlohmann::json()).is_number_integer() || job.at("characters").get<int>() < 1)
    throw fail("characters is not a positive count");
  if (!job.value("fps", nlohmann::json()).is_number() || !(job.at("fps").get<double>() > 0.0))
    throw fail("fps is not a positive number");
  for (const char* name : {"dump_poses", "video"}) {
    const auto& value = job.value(name, nlohmann::json());
    if (!value.is_null() && !(value.is_string() && bare_file_name(value.get<std::string>())))
      throw fail(std::string(name) + " is not a bare file name or null");
  }
}

// Every file merge reads from a shard is one its manifest lists (and so was checked).
void check_listed(const LoadedShard& shard, const std::string& name) {
  for (const ShardFile& file : shard.manifest.files)
    if (file.name == name) return;
  throw retarget::InputError(shard_name(shard) + ": its manifest does not list " + name + "; nothing was merged");
}

std::vector<LoadedShard> load_shards(const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) throw retarget::InputError(folder.string() + ": not a folder");
  const int count = shard_count(folder);
  std::vector<LoadedShard> shards;
  for (int i = 0; i < count; ++i) {
    std::optional<ShardManifest> manifest;
    std::optional<std::string> problem;
    try {
      problem = shard_problem(folder, i, count, manifest);
    } catch (const retarget::InputError& e) {
      problem = e.what();  // a manifest that is not one
    }
    if (problem) throw retarget::InputError(*problem + "; nothing was merged");
    shards.push_back({folder / shard_folder_name(i, count), std::move(*manifest)});
  }
  const nlohmann::json& job = shards.front().manifest.job;
  check_job(job, (shards.front().folder / kManifestName).string());
  for (const LoadedShard& shard : shards)
    if (shard.manifest.job != job)
      throw retarget::InputError(shard_name(shard) + ": part of another job than " + shard_name(shards.front()) + " (" +
                                 first_difference(shard.manifest.job, job) + "); nothing was merged");
  // The parts follow one another and cover the job.
  const bool by_frames = shards.front().manifest.shard.by == ShardBy::Frames;
  int next_frame = job.at("frames").at(0).get<int>();
  int next_character = 0;
  for (const LoadedShard& shard : shards) {
    const ShardManifest& m = shard.manifest;
    const bool follows = by_frames ? m.first_frame == next_frame : m.first_character == next_character;
    if (!follows)
      throw retarget::InputError(shard_name(shard) + ": covers " +
                                 (by_frames ? "frames " + std::to_string(m.first_frame) + "-" + std::to_string(m.last_frame)
                                            : "characters from " + std::to_string(m.first_character)) +
                                 ", not the part that follows the shard before it; nothing was merged");
    next_frame = m.last_frame + 1;
    next_character = m.first_character + m.characters;
    check_listed(shard, "stats.json");
    if (job.value("dump_poses", nlohmann::json()).is_string()) check_listed(shard, job.value("dump_poses", nlohmann::json()).get<std::string>());
    if (by_frames)
      for (int frame = m.first_frame; frame <= m.last_frame; ++frame) check_listed(shard, frame_file_name(frame));
  }
  if (by_frames ? next_frame != job.at("frames").at(1).get<int>() + 1 : next_character != job.at("characters").get<int>())
    throw retarget::InputError(shard_name(shards.back()) + ": the shards do not cover the whole job; nothing was merged");
  return shards;
}

nlohmann::json read_json_file(const fs::path& path) {
  nlohmann::json document = nlohmann::json::parse(retarget::read_text_file(path, "stats.json"), nullptr, false);
  if (document.is_discarded() || !document.is_object())
    throw retarget::InputError(path.string() + ": not a stats.json written by crowd render");
  return document;
}

// The reach tallies of the parts, added up: per kind, targets and counts add and the mean error is
// weighted by targets; per character and drive, counts add (frame shards see the same characters,
// character shards different ones), and `frames_each`, when given, is every drive's frame count.
nlohmann::json merge_reach(const std::vector<nlohmann::json>& parts, std::optional<std::uint64_t> frames_each) {
  nlohmann::json kinds = parts.front().at("kinds");
  for (auto& kind : kinds) kind["mean_effector_error_m"] = kind.at("mean_effector_error_m").get<double>() * kind.at("targets").get<double>();
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const auto& other = parts[p].at("kinds");
    for (std::size_t k = 0; k < kinds.size() && k < other.size(); ++k) {
      auto& kind = kinds[k];
      for (const char* count : {"targets", "clamped", "dropped", "missed"})
        kind[count] = kind.at(count).get<std::uint64_t>() + other[k].at(count).get<std::uint64_t>();
      kind["mean_effector_error_m"] = kind.at("mean_effector_error_m").get<double>() +
                                      other[k].at("mean_effector_error_m").get<double>() * other[k].at("targets").get<double>();
      kind["max_effector_error_m"] =
          std::max(kind.at("max_effector_error_m").get<double>(), other[k].at("max_effector_error_m").get<double>());
    }
  }
  for (auto& kind : kinds) {
    const double targets = kind.at("targets").get<double>();
    kind["mean_effector_error_m"] = targets > 0.0 ? kind.at("mean_effector_error_m").get<double>() / targets : 0.0;
  }
  std::map<std::pair<std::uint64_t, std::uint64_t>, nlohmann::json> affected;
  for (const auto& part : parts)
    for (const auto& entry : part.at("characters")) {
      const auto key = std::make_pair(entry.at("character").get<std::uint64_t>(), entry.at("drive").get<std::uint64_t>());
      const auto found = affected.find(key);
      if (found == affected.end()) {
        affected.emplace(key, entry);
        continue;
      }
      for (const char* count : {"frames", "clamped", "dropped", "missed"})
        found->second[count] = found->second.at(count).get<std::uint64_t>() + entry.at(count).get<std::uint64_t>();
    }
  nlohmann::json characters = nlohmann::json::array();
  for (auto& [key, entry] : affected) {
    // A frame shard lists a character only if the reach touched it in that shard's frames, but
    // tallies every character every frame: the job's frame count, not the listed shards' sum.
    if (frames_each) entry["frames"] = *frames_each;
    characters.push_back(std::move(entry));
  }
  return {{"kinds", kinds}, {"characters_affected", characters.size()}, {"characters", characters}};
}

std::string merged_stats(const std::vector<LoadedShard>& shards, const nlohmann::json& merged_outputs) {
  std::vector<nlohmann::json> stats;
  for (const LoadedShard& shard : shards) stats.push_back(read_json_file(shard.folder / "stats.json"));
  const bool by_frames = shards.front().manifest.shard.by == ShardBy::Frames;
  std::vector<FrameStats> frames;
  double capture_seconds = 0.0, total_seconds = 0.0;
  std::uint64_t capsules_max = 0;
  bool validation = true;
  nlohmann::json parts = nlohmann::json::array();
  std::vector<nlohmann::json> reach;
  std::vector<std::vector<FrameStats>> per_shard;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const nlohmann::json& doc = stats[s];
    const std::string where = (shards[s].folder / "stats.json").string();
    std::vector<FrameStats> own;
    try {
      for (const auto& frame : doc.at("frames")) own.push_back(frame_stats_from_json(frame, where + ": frames"));
      capture_seconds += doc.at("summary").at("capture_seconds").get<double>();
      total_seconds += doc.at("summary").at("total_seconds").get<double>();
      capsules_max += doc.at("capsules_max").get<std::uint64_t>();
      validation = validation && doc.at("validation").get<bool>();
      reach.push_back(doc.at("reach"));
      parts.push_back({{"shard", shards[s].folder.filename().string()},
                       {"device", doc.at("device")},
                       {"driver", doc.at("driver")},
                       {"frames", {shards[s].manifest.first_frame, shards[s].manifest.last_frame}},
                       {"characters", {shards[s].manifest.first_character, shards[s].manifest.characters}},
                       {"total_seconds", doc.at("summary").at("total_seconds")}});
    } catch (const nlohmann::json::exception& e) {
      throw retarget::InputError(where + ": not a stats.json written by crowd render (" + e.what() + ")");
    }
    per_shard.push_back(std::move(own));
  }
  if (by_frames) {
    for (auto& own : per_shard) frames.insert(frames.end(), own.begin(), own.end());
  } else {
    for (std::size_t f = 0; f < per_shard.front().size(); ++f) {
      std::vector<FrameStats> same_frame;
      for (const auto& own : per_shard) {
        if (f >= own.size() || own[f].frame != per_shard.front()[f].frame)
          throw retarget::InputError(shards.front().folder.string() + ": the shards' stats.json list different frames");
        same_frame.push_back(own[f]);
      }
      frames.push_back(combine_frame_parts(same_frame));
    }
  }
  nlohmann::json merged = stats.front();
  merged["characters"] = shards.front().manifest.job.at("characters");
  if (!by_frames) merged["capsules_max"] = capsules_max;  // frame shards each hold the whole crowd
  merged["validation"] = validation;
  // Each shard's first frame compiled its shaders: left out of the medians like a run's first.
  std::vector<bool> warmup(frames.size(), false);
  if (by_frames) {
    std::size_t at = 0;
    for (const auto& own : per_shard) {
      if (own.size() > 1) warmup[at] = true;
      at += own.size();
    }
  } else if (frames.size() > 1) {
    warmup[0] = true;
  }
  merged["summary"] = summary_json(summarize(frames, warmup), frames.size(), capture_seconds, total_seconds,
                                   "medians and p95 leave out each shard's first frame (shader compilation)");
  merged["summary"]["times_note"] = by_frames ? "capture_seconds and total_seconds add up the shards' own"
                                              : "character shards: a frame's times add up the shards' parts of it; "
                                                "capture_seconds and total_seconds add up the shards' own";
  merged["reach"] = merge_reach(reach, by_frames ? std::optional<std::uint64_t>(frames.size()) : std::nullopt);
  nlohmann::json frame_list = nlohmann::json::array();
  for (const FrameStats& f : frames) frame_list.push_back(to_json(f));
  merged["frames"] = frame_list;
  merged["shards"] = parts;
  merged["merged_outputs"] = merged_outputs;  // what a later merge into the folder replaces
  return merged.dump(2) + "\n";
}

// The frame a pose-dump line belongs to: CSV lines start with it, JSON lines with {"frame":.
std::optional<int> line_frame(const std::string& line) {
  std::size_t at = line.starts_with("{\"frame\":") ? 9 : 0;
  int frame = 0;
  const std::size_t begin = at;
  while (at < line.size() && line[at] >= '0' && line[at] <= '9') frame = frame * 10 + (line[at++] - '0');
  if (at == begin) return std::nullopt;
  return frame;
}

// The shards' dumps as one: frame by frame, each shard's lines of that frame in shard order, which
// is the order one run writes them (frame shards hold different frames, character shards
// consecutive characters of every frame). CSV's header once.
void merge_pose_dumps(const std::vector<LoadedShard>& shards, const std::string& name, const fs::path& output) {
  struct Reader {
    std::ifstream in;
    std::string line;
    bool has_line = false;
    fs::path path;
    void next() { has_line = static_cast<bool>(std::getline(in, line)); }
  };
  std::vector<std::unique_ptr<Reader>> readers;
  const bool csv = fs::path(name).extension() == ".csv";
  std::ofstream out(output, std::ios::binary | std::ios::trunc);
  if (!out) engine::throw_write_failure(output.string() + ": cannot create the file", errno);
  for (const LoadedShard& shard : shards) {
    auto reader = std::make_unique<Reader>();
    reader->path = shard.folder / name;
    reader->in.open(reader->path, std::ios::binary);
    if (!reader->in) throw retarget::InputError(reader->path.string() + ": cannot read the shard's pose dump");
    reader->next();
    if (csv) {
      if (readers.empty() && reader->has_line) out << reader->line << '\n';
      reader->next();
    }
    readers.push_back(std::move(reader));
  }
  const nlohmann::json& frames = shards.front().manifest.job.at("frames");
  for (int frame = frames.at(0).get<int>(); frame <= frames.at(1).get<int>(); ++frame) {
    throw_if_interrupted();
    for (auto& reader : readers)
      while (reader->has_line && line_frame(reader->line) == frame) {
        out << reader->line << '\n';
        reader->next();
      }
  }
  for (auto& reader : readers)
    if (reader->has_line)
      throw retarget::InputError(reader->path.string() + ": a line that belongs to no frame of the job, or out of order: " +
                                 reader->line.substr(0, 60));
  out.close();
  if (!out) engine::throw_write_failure(output.string() + ": writing failed", errno);
}

// Shards that are missing or incomplete run again. Complete shards of different jobs cannot be
// resolved by running anything again, so they are refused, naming the two.
// Copies a shard's file into the staging folder, checking on the bytes it copies that they are
// still the ones the manifest lists (the file could change between the check and the copy).
void copy_checked(const LoadedShard& shard, const std::string& name, const fs::path& to) {
  const auto listed = std::find_if(shard.manifest.files.begin(), shard.manifest.files.end(),
                                   [&](const ShardFile& file) { return file.name == name; });
  const fs::path from = shard.folder / name;
  std::ifstream in(from, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw retarget::InputError(from.string() + ": cannot read");
  if (listed == shard.manifest.files.end() || bytes.size() != listed->bytes || crc32_update(0, bytes) != listed->crc32)
    throw retarget::InputError(from.string() + ": changed while the merge read it; nothing was merged");
  engine::write_file_atomically(to, bytes);
}

// The dump and video an earlier merge into `folder` wrote (its stats.json says), which this merge
// replaces or removes like the frames, so that the folder never mixes two merges' files.
std::set<std::string> earlier_merge_outputs(const fs::path& folder) {
  std::set<std::string> names;
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(folder / "stats.json", error))) return names;
  nlohmann::json stats;
  try {
    stats = nlohmann::json::parse(retarget::read_text_file(folder / "stats.json", "stats.json"), nullptr, false);
  } catch (const retarget::InputError&) {
    return names;  // unreadable: nothing of an earlier merge to replace
  }
  if (!stats.is_object() || !stats.contains("merged_outputs") || !stats.at("merged_outputs").is_array()) return names;
  for (const auto& name : stats.at("merged_outputs"))
    if (name.is_string() && bare_file_name(name.get<std::string>()) && name.get<std::string>() != "stats.json")
      names.insert(name.get<std::string>());
  return names;
}

int list_pending(const MergeOptions& options) {
  const int count = *options.pending;
  std::string list;
  std::optional<ShardManifest> first_complete;
  int first_index = -1;
  for (int i = 0; i < count; ++i) {
    std::optional<ShardManifest> manifest;
    bool pending = true;
    try {
      pending = shard_problem(options.folder, i, count, manifest).has_value();
    } catch (const retarget::InputError&) {
      pending = true;  // an unreadable manifest: the shard runs again
    }
    if (pending) {
      list += (list.empty() ? "" : ",") + std::to_string(i);
    } else if (!first_complete) {
      first_complete = std::move(manifest);
      first_index = i;
    } else if (manifest->job != first_complete->job) {
      const fs::path folder = options.folder;
      throw retarget::InputError((folder / shard_folder_name(i, count)).string() + ": part of another job than " +
                                 (folder / shard_folder_name(first_index, count)).string() + " (" +
                                 first_difference(manifest->job, first_complete->job) +
                                 "); remove the shard folders of the job not wanted");
    }
  }
  std::printf("%s\n", list.c_str());
  return kExitSuccess;
}

int run_merge(const MergeOptions& options) {
  if (options.pending && (*options.pending < 1 || *options.pending > kMaxShards))
    throw retarget::InputError("--pending " + std::to_string(*options.pending) + ": expected a shard count from 1 to " +
                               std::to_string(kMaxShards));
  if (options.pending) return list_pending(options);
  const auto started = std::chrono::steady_clock::now();
  const std::vector<LoadedShard> shards = load_shards(options.folder);
  const nlohmann::json& job = shards.front().manifest.job;
  const bool by_frames = shards.front().manifest.shard.by == ShardBy::Frames;
  std::string video = options.video.empty() && job.value("video", nlohmann::json()).is_string() ? job.value("video", nlohmann::json()).get<std::string>() : options.video;
  std::optional<fs::path> ffmpeg;
  if (!video.empty()) {
    if (!by_frames) throw retarget::InputError("--video " + video + ": character shards render no frames");
    if (!bare_file_name(video)) throw retarget::InputError("--video " + video + ": give a bare file name (it goes into " + options.folder + ")");
    if (is_frame_file_name(video) || video == "stats.json" || video == job.value("dump_poses", nlohmann::json("")))
      throw retarget::InputError("--video " + video + ": is a file the merge writes");
    ffmpeg = find_ffmpeg();
    if (!ffmpeg) throw retarget::InputError("--video " + video + ": ffmpeg is not installed (Debian: sudo apt-get install ffmpeg)");
  }

  OutputFolder output(options.folder);
  int frames = 0;
  if (by_frames) {
    for (const LoadedShard& shard : shards) frames += shard.manifest.last_frame - shard.manifest.first_frame + 1;
    Progress progress("merging", frames);
    int copied = 0;
    for (const LoadedShard& shard : shards)
      for (int frame = shard.manifest.first_frame; frame <= shard.manifest.last_frame; ++frame) {
        throw_if_interrupted();
        const std::string name = frame_file_name(frame);
        output.write_staged([&] { copy_checked(shard, name, output.staged(name)); });
        progress.advance(++copied);
      }
    progress.finish();
  }
  const bool poses = job.value("dump_poses", nlohmann::json()).is_string();
  nlohmann::json merged_outputs = nlohmann::json::array();
  if (poses) merged_outputs.push_back(job.at("dump_poses"));
  if (ffmpeg) merged_outputs.push_back(video);
  const std::set<std::string> earlier = earlier_merge_outputs(options.folder);
  const std::string stats = merged_stats(shards, merged_outputs);
  output.write_staged([&] { engine::write_file_atomically(output.staged("stats.json"), stats); });
  if (poses) {
    const std::string name = job.value("dump_poses", nlohmann::json()).get<std::string>();
    output.write_staged([&] { merge_pose_dumps(shards, name, output.staged(name)); });
  }
  if (ffmpeg) {
    std::fprintf(stderr, "encoding %s with ffmpeg\n", video.c_str());
    encode_video(*ffmpeg, output.staged(""), job.at("frames").at(0).get<int>(), frames, job.at("fps").get<float>(),
                 output.staged(video), "--video " + video);
  }
  throw_if_interrupted();
  output.commit([&](const std::string& name) { return is_frame_file_name(name) || earlier.count(name) > 0; });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("merged:     %zu shards by %s -> %s/\n", shards.size(), to_string(shards.front().manifest.shard.by).c_str(),
              options.folder.c_str());
  if (by_frames) std::printf("frames:     %d\n", frames);
  std::printf("stats:      %s/stats.json\n", options.folder.c_str());
  if (poses) std::printf("poses:      %s/%s\n", options.folder.c_str(), job.value("dump_poses", nlohmann::json()).get<std::string>().c_str());
  if (ffmpeg) std::printf("video:      %s/%s\n", options.folder.c_str(), video.c_str());
  std::printf("total:      %.2f s\n", seconds);
  return kExitSuccess;
}

}  // namespace

Command add_merge_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "merge", "Check and assemble the shards of a farmed render (crowd render --shard) into one output folder");
  auto options = std::make_shared<MergeOptions>();
  command->add_option("folder", options->folder, "The output folder the shards were rendered into (holds shard-I-of-N/)")
      ->required();
  command->add_option("--video", options->video,
                      "Also encode the merged frames into this video with ffmpeg (a bare name, written into the folder; "
                      "default: the job's --video)");
  command->add_option("--pending", options->pending,
                      "Print which of N shards are missing or incomplete (comma-separated, empty when none) and merge "
                      "nothing");
  return {command, [options] { return run_merge(*options); }};
}

}  // namespace crowd::tools
