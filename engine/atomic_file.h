// Output files appear whole or not at all: written under a temporary name in the same folder,
// then renamed over the final name. A crash or a full disk never leaves a half-written file.
#pragma once
#include <filesystem>
#include <span>
#include <string>
#include <stdexcept>
#include <string_view>

namespace crowd::engine {

// A file could not be written (permission, full disk, missing folder): the user's to fix.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The machine, not the input, failed the run: a full disk or quota, a file-size limit, an I/O
// error, a helper program (ffmpeg) that failed or hung. Retrying elsewhere may succeed.
class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws EnvironmentError when `error_number` says the machine failed (ENOSPC, EDQUOT, EFBIG, EIO),
// OutputError otherwise (permission, a missing folder): `message` followed by the C library's words.
[[noreturn]] void throw_write_failure(const std::string& message, int error_number);

// Writes `bytes` to `path` atomically. Throws OutputError naming the path on failure (and
// removes the temporary file), and when `path` is anything but a regular file or nothing (a
// symbolic link, a device, a pipe, a folder), which the rename would replace. No fsync: the rename protects against crashes of this process,
// not against power loss, which is the right trade for hundreds of frames a minute.
void write_file_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes);
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// OutputError unless `path` is a regular file or nothing: what a rename of a finished output onto
// it may replace. A device node, a pipe or a symbolic link (not what it points to) would be
// replaced by a regular file. Every output's final rename checks it first.
void check_replaceable(const std::filesystem::path& path);

// The temporary name used for `path` ("<name>.tmp-<pid>"), so callers can clean up after a failure.
std::filesystem::path temporary_name(const std::filesystem::path& path);

// Whether `pid` (the digits a temporary's or staging folder's name ends in) names a process that
// has ended: then what it left is debris. False for this process, a live one, or not a number.
bool process_has_ended(std::string_view pid);

// Removes temporaries of `path` ("<name>.tmp-<pid>") whose process is gone: what a run killed
// outright left. For outputs that stay open for a whole run (a pose dump), where that is likely.
void remove_abandoned_temporaries(const std::filesystem::path& path);

}  // namespace crowd::engine
