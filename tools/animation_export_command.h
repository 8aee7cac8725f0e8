// `crowd render --export-bvh DIR [--export-characters A-B] --export-gltf FILE.glb`: the rendered
// frames' motion, from the CPU reference (assets/animation_export.h), as DIR/character_NNNNN.bvh
// per character and one .glb of the crowd. --export-characters picks characters FIRST-LAST (or
// one) for both; default: every character.
//
// Order, as for the rest of `crowd render`: the constructor checks every option and path (DIR not
// a file and creatable, FILE a .glb name that is not a folder in a writable folder), then samples
// the motion and writes every file staged (DIR's staging folder, a temporary name beside FILE),
// all before the first frame renders; commit() moves them into place after the render succeeds.
// Destroyed without commit(), it leaves nothing behind. DIR may be the render's output folder.
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "tools/output_folder.h"

namespace crowd::tools {

struct AnimationExportOptions {
  std::string bvh_folder;  // empty: no BVH
  std::string gltf_file;   // empty: no glTF
  std::string characters;  // "FIRST-LAST" or "INDEX"; empty: all

  bool any() const { return !bvh_folder.empty() || !gltf_file.empty(); }
};

void add_animation_export_options(CLI::App& command, AnimationExportOptions& options);

class AnimationExport {
 public:
  // Throws retarget::InputError (engine::OutputError where a file cannot be written) naming the
  // option. `render_output` is the render's folder, which DIR may be.
  AnimationExport(const AnimationExportOptions& options, const retarget::Scene& scene,
                  std::span<const retarget::Character> crowd, const OutputFolder& render_output);
  AnimationExport(const AnimationExport&) = delete;
  AnimationExport& operator=(const AnimationExport&) = delete;

  void commit();  // after the render's own output is committed
  // What was written, one line each for the summary ("bvh:        3 files in DIR/").
  std::string summary() const;

 private:
  // Removed when destroyed unless its path was cleared: the .glb until it is renamed into place,
  // also when the constructor throws after creating it.
  struct TemporaryFile {
    std::filesystem::path path;
    TemporaryFile() = default;
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile();
  };

  [[noreturn]] void fail_gltf_write();  // removes the temporary .glb, throws engine::OutputError

  std::optional<OutputFolder> bvh_;  // none: no BVH, or DIR is the render's folder
  std::filesystem::path bvh_path_;
  std::filesystem::path gltf_path_;
  TemporaryFile gltf_temporary_;
  std::size_t bvh_files_ = 0;
};

}  // namespace crowd::tools
