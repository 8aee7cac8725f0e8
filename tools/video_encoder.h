// `crowd render --video FILE`: the rendered PNG frames encoded with ffmpeg (H.264 in whatever
// container FILE's extension names), when ffmpeg is installed. It is optional: without it
// `--video` is refused up front with a clear message, before anything is rendered.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

namespace crowd::tools {

// How `crowd render` names its frames (printf style), which ffmpeg reads back as a sequence.
inline constexpr const char* kFrameFilePattern = "frame_%05d.png";

// The ffmpeg on PATH, or nothing.
std::optional<std::filesystem::path> find_ffmpeg();

// How long ffmpeg may take for `frame_count` frames: 10 s + 0.5 s a frame, over ten times what
// libx264 needs for 4K frames on two cores, so only a hung or wedged ffmpeg reaches it.
double ffmpeg_deadline_seconds(int frame_count);

// Encodes `frame_count` frames `frames_folder/` kFrameFilePattern from `first_frame` at `fps`
// into `output` (through a temporary name, renamed when ffmpeg succeeds). Throws
// engine::EnvironmentError naming ffmpeg when it fails or passes the deadline (it is stopped), and
// Interrupted (ffmpeg stopped) on Ctrl-C or SIGTERM. Messages begin with `shown` ("--video a.mp4").
void encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_folder, int first_frame,
                  int frame_count, float fps, const std::filesystem::path& output, const std::string& shown);

}  // namespace crowd::tools
