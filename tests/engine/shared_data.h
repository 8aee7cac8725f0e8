// Scenes that read third-party files ("gltf:" and "bvh:" kinds, from the data folder beside the
// source tree or CROWD_DATA_DIR) run only where that data is: elsewhere their tests skip.
#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "retarget/scene/kind_asset.h"

namespace crowd::test {

// Whether the scene file names a skeleton from another tool's file.
inline bool scene_uses_assets(const std::filesystem::path& scene) {
  std::ifstream in(scene);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  return s.find("\"gltf:") != std::string::npos || s.find("\"bvh:") != std::string::npos;
}

inline bool shared_data_present() { return retarget::asset_data_folder().has_value(); }

}  // namespace crowd::test
