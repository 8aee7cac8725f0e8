// Every file this process has read as input (scenes, curves, skeletons, mocap, characters), so
// that a command can refuse an output that would replace one of them, by identity rather than by
// name: another spelling, a hard link or a symbolic link to an input is caught too.
#pragma once
#include <filesystem>
#include <vector>

namespace crowd::retarget {

// Records `path` as read. The readers of this library and of assets/ call it; thread-safe.
void note_input_file(const std::filesystem::path& path);

// The files recorded so far, in the order first read.
std::vector<std::filesystem::path> input_files();

}  // namespace crowd::retarget
