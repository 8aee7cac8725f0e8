// Ctrl-C (SIGINT) and SIGTERM during long work: the signal only sets a flag; the work checks it
// between steps (a frame, a benchmark point, an acquired frame, the viewer's frame, the wait for
// ffmpeg; Progress::advance checks it too) and throws Interrupted, so that every staged output is
// removed by the destructors that own it and the command exits 128 + the signal (130, 143),
// leaving nothing. A second signal before the work reaches a check ends the process at once, as
// the default action would: Ctrl-C twice always stops it, and the next run into the same folder
// removes what a killed run staged.
#pragma once
#include <stdexcept>

namespace crowd::tools {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Installs the handlers (once, at start).
void install_interruption_handlers();
// Throws Interrupted when a signal arrived since the start.
void throw_if_interrupted();
// Whether a signal arrived since the start (for loops that must stop a child process first).
bool interruption_requested();

}  // namespace crowd::tools
