// The names `crowd render` gives the frames it writes into its output folder (and owns there:
// OutputFolder::commit removes other frames of that pattern), shared with `crowd merge`.
#pragma once
#include <cstdio>
#include <string>
#include <string_view>

#include "tools/video_encoder.h"

namespace crowd::tools {

inline std::string frame_file_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), kFrameFilePattern, frame);
  return name;
}

// frame_ followed by digits and .png.
inline bool is_frame_file_name(const std::string& name) {
  constexpr std::string_view prefix = "frame_", suffix = ".png";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) return false;
  const std::string_view digits = std::string_view(name).substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return digits.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace crowd::tools
