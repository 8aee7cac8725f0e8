#include "tools/video_encoder.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "engine/atomic_file.h"
#include "tools/interruption.h"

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

double ffmpeg_deadline_seconds(int frame_count) { return 10.0 + 0.5 * frame_count; }

namespace {

// Waits for `child` until `deadline_s` passes or the user interrupts; then stops it. Returns its
// wait status, or nothing when it was stopped. A process left running would hold the frames.
std::optional<int> wait_for(pid_t child, double deadline_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(deadline_s);
  while (true) {
    int status = 0;
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) {
      ::kill(-child, SIGKILL);  // anything it left running in its group
      return status;
    }
    if (done < 0 && errno != EINTR) return std::nullopt;
    const bool interrupted = interruption_requested();
    if (interrupted || std::chrono::steady_clock::now() >= until) {
      ::kill(-child, SIGKILL);
      while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
      }
      throw_if_interrupted();
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

void encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_folder, int first_frame,
                  int frame_count, float fps, const std::filesystem::path& output, const std::string& shown) {
  // ffmpeg picks the container from the name, so the temporary keeps the extension.
  const std::filesystem::path temporary =
      output.parent_path() / (".partial-" + std::to_string(::getpid()) + "-" + output.filename().string());
  // -nostdin: ffmpeg otherwise reads the terminal for its keyboard commands, and stops in the
  // background waiting for it.
  const std::vector<std::string> arguments = {
      ffmpeg.string(), "-nostdin", "-y", "-loglevel", "error", "-framerate", std::to_string(fps), "-start_number",
      std::to_string(first_frame), "-i", (frames_folder / kFrameFilePattern).string(), "-c:v", "libx264",
      "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", temporary.string()};
  std::vector<char*> argv;
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto remove_temporary = [&] {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  };
  const std::string where = shown + ": ";
  // ffmpeg's own words go to a file and the last line into our one-line message, so that the
  // terminal gets one error, and it says why.
  const std::filesystem::path log = frames_folder / ".ffmpeg-stderr";
  const auto last_words = [&] {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    std::error_code ignored;
    std::filesystem::remove(log, ignored);
    return last.empty() ? std::string() : ": " + last.substr(0, 300);
  };
  const pid_t child = ::fork();
  if (child > 0) ::setpgid(child, child);  // also here: no race with the kill below
  if (child == 0) {
    // Its own process group, so that stopping it stops whatever it started too (a wrapper
    // script's children would otherwise outlive it, holding our output open).
    ::setpgid(0, 0);
    const int stderr_file = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (stderr_file >= 0) ::dup2(stderr_file, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  if (child < 0) throw engine::EnvironmentError(where + "cannot start ffmpeg: " + std::strerror(errno));
  const double deadline = ffmpeg_deadline_seconds(frame_count);
  std::optional<int> status;
  try {
    status = wait_for(child, deadline);
  } catch (...) {
    remove_temporary();
    throw;
  }
  if (!status) {
    remove_temporary();
    (void)last_words();
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%.0f", deadline);
    throw engine::EnvironmentError(where + ffmpeg.string() + " did not finish within " + seconds + " s (10 s + 0.5 s per frame for " +
                                   std::to_string(frame_count) + " frames) and was stopped");
  }
  if (!WIFEXITED(*status) || WEXITSTATUS(*status) != 0) {
    remove_temporary();
    const std::string how = WIFEXITED(*status) ? "exit status " + std::to_string(WEXITSTATUS(*status))
                                               : "signal " + std::to_string(WTERMSIG(*status));
    throw engine::EnvironmentError(where + ffmpeg.string() + " failed (" + how + ")" + last_words());
  }
  const std::string said = last_words();
  std::error_code missing;
  if (!std::filesystem::is_regular_file(temporary, missing))
    throw engine::EnvironmentError(where + ffmpeg.string() + " reported success but wrote no video" + said);
  std::error_code error;
  try {
    engine::check_replaceable(output);
  } catch (const engine::OutputError&) {
    remove_temporary();
    throw;
  }
  std::filesystem::rename(temporary, output, error);
  if (error) {
    remove_temporary();
    throw engine::OutputError(where + error.message());
  }
}

}  // namespace crowd::tools
