#include "tools/progress.h"

#include <cstdio>

#include <unistd.h>

#include "tools/interruption.h"

namespace crowd::tools {

Progress::Progress(std::string label, int total)
    : label_(std::move(label)), total_(total), terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::advance(int done) {
  throw_if_interrupted();  // every step of long work is a point at which Ctrl-C stops it cleanly
  if (total_ <= 1) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? done / seconds : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = done * kWidth / total_;
    std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d  %.1f/s ", label_.c_str(), filled, "##############################",
                 kWidth - filled, "", done, total_, rate);
    std::fflush(stderr);
  } else if (const int decile = done * 10 / total_; decile != last_decile_) {
    last_decile_ = decile;
    std::fprintf(stderr, "%s %d/%d (%.1f/s)\n", label_.c_str(), done, total_, rate);
  }
}

void Progress::finish() {
  if (finished_ || total_ <= 1) return;
  finished_ = true;
  if (terminal_) std::fprintf(stderr, "\n");
}

}  // namespace crowd::tools
