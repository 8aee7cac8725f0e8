// `crowd render --video FILE`: the rendered PNG frames encoded with ffmpeg (H.264 in whatever
// container FILE's extension names), when ffmpeg is installed. It is optional: without it
// `--video` is refused up front with a clear message, before anything is rendered.
#pragma once
#include <filesystem>
#include <optional>

namespace crowd::tools {

// The ffmpeg on PATH, or nothing.
std::optional<std::filesystem::path> find_ffmpeg();

// Encodes `frames_folder/frame_%05d.png` from `first_frame` at `fps` into `output` (through a
// temporary name, renamed when ffmpeg succeeds). Throws engine::OutputError with ffmpeg's
// exit status otherwise.
void encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_folder, int first_frame,
                  float fps, const std::filesystem::path& output);

}  // namespace crowd::tools
