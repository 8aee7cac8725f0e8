// Exit status of every `crowd` subcommand.
#pragma once

namespace crowd::tools {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInternal = 1;   // our bug, a driver failure, or validation messages
inline constexpr int kExitEnvironment = 1;  // the machine failed the run: full disk, ffmpeg, memory
inline constexpr int kExitBadInput = 2;   // the user's to fix: a file, an argument, a missing device

}  // namespace crowd::tools
