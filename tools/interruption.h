// Ctrl-C (SIGINT) and SIGTERM during long work: the signal only sets a flag; the work checks it
// between steps (a frame) and throws Interrupted, so that every staged output is removed by the
// destructors that own it and the command exits 128 + the signal (130, 143), leaving nothing.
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

}  // namespace crowd::tools
