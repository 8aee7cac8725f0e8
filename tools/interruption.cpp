#include "tools/interruption.h"

#include <csignal>
#include <string>

namespace crowd::tools {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int signal) {
  if (received != 0) {
    // The second one: the user means it. Die of the signal, as without a handler.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  received = signal;
}

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(signal == SIGINT ? "interrupted (SIGINT)" : "terminated (signal " + std::to_string(signal) + ")"),
      signal_(signal) {}

void install_interruption_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interruption_requested() { return received != 0; }

void throw_if_interrupted() {
  if (const int signal = received) throw Interrupted(signal);
}

}  // namespace crowd::tools
