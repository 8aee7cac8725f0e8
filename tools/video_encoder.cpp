#include "tools/video_encoder.h"

#include <cstdlib>
#include <string>
#include <system_error>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "engine/atomic_file.h"

namespace crowd::tools {

std::optional<std::filesystem::path> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string entries = path;
  std::size_t start = 0;
  while (start <= entries.size()) {
    const std::size_t end = entries.find(':', start);
    const std::string folder = entries.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::filesystem::path candidate = std::filesystem::path(folder.empty() ? "." : folder) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return std::nullopt;
}

void encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_folder, int first_frame,
                  float fps, const std::filesystem::path& output) {
  // ffmpeg picks the container from the name, so the temporary keeps the extension.
  const std::filesystem::path temporary =
      output.parent_path() / (".partial-" + std::to_string(::getpid()) + "-" + output.filename().string());
  const std::vector<std::string> arguments = {
      ffmpeg.string(), "-y", "-loglevel", "error", "-framerate", std::to_string(fps), "-start_number",
      std::to_string(first_frame), "-i", (frames_folder / kFrameFilePattern).string(), "-c:v", "libx264",
      "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", temporary.string()};
  std::vector<char*> argv;
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw engine::OutputError("--video " + output.string() + ": ffmpeg failed (exit status " +
                              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  std::error_code error;
  try {
    engine::check_replaceable(output);
  } catch (const engine::OutputError&) {
    std::filesystem::remove(temporary, error);
    throw;
  }
  std::filesystem::rename(temporary, output, error);
  if (error) throw engine::OutputError("--video " + output.string() + ": " + error.message());
}

}  // namespace crowd::tools
