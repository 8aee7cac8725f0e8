#include "tools/animation_export_command.h"

#include <charconv>
#include <fstream>
#include <numeric>
#include <string_view>
#include <system_error>
#include <vector>

#include "assets/animation_export.h"
#include "engine/atomic_file.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"
#include "tools/output_paths.h"
#include "tools/cli_values.h"

namespace crowd::tools {
namespace {

namespace fs = std::filesystem;

struct IndexRange {
  int first = 0, last = 0;  // inclusive
};

IndexRange parse_characters(const std::string& text, int count) {
  const auto fail = [&](const std::string& why) {
    std::string message = "--export-characters ";
    message += text;
    message += ": expected INDEX or FIRST-LAST within 0-";
    message += std::to_string(count - 1);
    message += " (the scene has ";
    message += std::to_string(count);
    message += count == 1 ? " character), " : " characters), ";
    message += why;
    return retarget::InputError(message);
  };
  const std::size_t dash = text.find('-', 1);
  const auto first = parse_integer(std::string_view(text).substr(0, dash));
  const auto last = dash == std::string::npos ? first : parse_integer(std::string_view(text).substr(dash + 1));
  if (!first || !last) throw fail("got no such range");
  if (*first < 0 || *last >= count) throw fail("got indices outside the crowd");
  if (*last < *first) throw fail("got the last before the first");
  return {*first, *last};
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::weakly_canonical(fs::absolute(a), error) == fs::weakly_canonical(fs::absolute(b), error);
}

// The .glb's name, checked before anything is worked out: a file name ending in .glb, not a
// folder, in a folder that exists.
void check_gltf_path(const fs::path& path) {
  const std::string where = "--export-gltf " + path.string();
  if (path.extension() != ".glb") throw retarget::InputError(where + ": expected a .glb file name (binary glTF)");
  std::error_code error;
  if (fs::is_directory(path, error)) throw retarget::InputError(where + ": expected a file name, got a folder");
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(folder, error))
    throw retarget::InputError(where + ": expected an existing folder to write into, got no folder " + folder.string());
  check_replaceable_output(path.string(), "--export-gltf");
  check_not_an_input(path.string(), "--export-gltf");
}

}  // namespace

void add_animation_export_options(CLI::App& command, AnimationExportOptions& options) {
  command.add_option("--export-bvh", options.bvh_folder,
                     "Write each character's motion over the rendered frames as DIR/character_NNNNN.bvh (metres, "
                     "ZXY Euler angles; from the CPU reference)");
  command.add_option("--export-gltf", options.gltf_file,
                     "Write the crowd over the rendered frames as one binary glTF (FILE.glb: per character a skin, "
                     "its kind's mesh and an animation)");
  command.add_option("--export-characters", options.characters,
                     "Export only characters INDEX or FIRST-LAST (with --export-bvh or --export-gltf)");
}

AnimationExport::AnimationExport(const AnimationExportOptions& options, const retarget::Scene& scene,
                                 std::span<const retarget::Character> crowd, const OutputFolder& render_output) {
  if (!options.any())
    throw retarget::InputError("--export-characters " + options.characters +
                               ": expected --export-bvh or --export-gltf with it, got neither");
  const int count = static_cast<int>(crowd.size());
  const IndexRange range = options.characters.empty() ? IndexRange{0, count - 1}
                                                      : parse_characters(options.characters, count);
  if (!options.gltf_file.empty()) check_gltf_path(options.gltf_file);
  if (!options.bvh_folder.empty()) {
    bvh_path_ = options.bvh_folder;
    std::error_code error;
    if (fs::exists(bvh_path_, error) && !fs::is_directory(bvh_path_, error))
      throw retarget::InputError("--export-bvh " + options.bvh_folder + ": expected a folder, got a file");
    if (!same_folder(bvh_path_, render_output.path())) {
      try {
        bvh_.emplace(bvh_path_);
      } catch (const retarget::InputError& failure) {
        throw retarget::InputError(std::string("--export-bvh ") + failure.what());
      }
    }
  }

  // The .glb's temporary file is opened before any work, proving its folder writable.
  std::ofstream gltf_out;
  if (!options.gltf_file.empty()) {
    gltf_path_ = options.gltf_file;
    gltf_temporary_.path = engine::temporary_name(gltf_path_);
    gltf_out.open(gltf_temporary_.path, std::ios::binary | std::ios::trunc);
    if (!gltf_out) fail_gltf_write();
  }

  std::vector<int> characters(static_cast<std::size_t>(range.last - range.first + 1));
  std::iota(characters.begin(), characters.end(), range.first);
  std::vector<int> frames(static_cast<std::size_t>(scene.render.last_frame - scene.render.first_frame + 1));
  std::iota(frames.begin(), frames.end(), scene.render.first_frame);
  const retarget::CrowdMotion motion(scene);
  const assets::CrowdClip clip = assets::sample_crowd_clip(motion, crowd, characters, frames);

  for (const assets::CharacterTrack& track : clip.tracks) {
    if (options.bvh_folder.empty()) break;
    const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(track.kind)].skeleton;
    const std::string name = track.name + ".bvh";
    // Before any frame renders, not at the final move: a link or device there is refused now.
    check_replaceable_output(((bvh_ ? bvh_path_ : render_output.path()) / name).string(), "--export-bvh");
    const std::string text = assets::write_bvh(assets::character_bvh(skeleton, track, clip));
    engine::write_file_atomically(bvh_ ? bvh_->staged(name) : render_output.staged(name), text);
    ++bvh_files_;
  }
  if (!options.gltf_file.empty()) {
    const std::vector<unsigned char> bytes = assets::crowd_glb(scene, clip);
    gltf_out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    gltf_out.close();
    if (!gltf_out) fail_gltf_write();
  }
}

void AnimationExport::fail_gltf_write() {
  throw engine::OutputError("--export-gltf " + gltf_path_.string() +
                            ": expected a folder this program may write to, got one where the file cannot be written "
                            "(permissions, or a full disk)");
}

AnimationExport::TemporaryFile::~TemporaryFile() {
  std::error_code ignored;
  if (!path.empty()) fs::remove(path, ignored);
}

void AnimationExport::commit() {
  if (bvh_) bvh_->commit();
  if (!gltf_temporary_.path.empty()) {
    std::error_code error;
    engine::check_replaceable(gltf_path_);
    fs::rename(gltf_temporary_.path, gltf_path_, error);
    if (error) throw engine::OutputError("--export-gltf " + gltf_path_.string() + ": " + error.message());
    gltf_temporary_.path.clear();
  }
}

std::string AnimationExport::summary() const {
  std::string lines;
  if (!bvh_path_.empty()) {
    lines += "bvh:        ";
    lines += std::to_string(bvh_files_);
    lines += bvh_files_ == 1 ? " file in " : " files in ";
    lines += bvh_path_.string();
    lines += "/\n";
  }
  if (!gltf_path_.empty()) {
    lines += "gltf:       ";
    lines += gltf_path_.string();
    lines += '\n';
  }
  return lines;
}

}  // namespace crowd::tools
