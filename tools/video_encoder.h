// `crowd render --video FILE`: the rendered PNG frames encoded with ffmpeg (H.264 in whatever
// container FILE's extension names), when ffmpeg is installed. It is optional: without it
// `--video` is refused up front with a clear message, before anything is rendered.
#pragma once
#include <filesystem>
#include <optional>

namespace crowd::tools {

// How `crowd render` names its frames (printf style), which ffmpeg reads back as a sequence.
inline constexpr const char* kFrameFilePattern = "frame_%05d.png";

// The ffmpeg on PATH, or nothing.
std::optional<std::filesystem::path> find_ffmpeg();

// Encodes `frames_folder/` kFrameFilePattern from `first_frame` at `fps` into `output` (through a
// temporary name, renamed when ffmpeg succeeds). Throws engine::OutputError with ffmpeg's
// exit status otherwise.
void encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_folder, int first_frame,
                  float fps, const std::filesystem::path& output);

}  // namespace crowd::tools
