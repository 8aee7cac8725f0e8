#include "engine/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <signal.h>
#include <unistd.h>

namespace crowd::engine {

void throw_write_failure(const std::string& message, int error_number) {
  // A stream that failed without a C library error: nothing the user named was wrong.
  if (error_number == 0) throw EnvironmentError(message + ": the write failed");
  const std::string text = message + ": " + std::strerror(error_number);
  if (error_number == ENOSPC || error_number == EDQUOT || error_number == EFBIG || error_number == EIO)
    throw EnvironmentError(text);
  throw OutputError(text);
}

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  return path.string() + ".tmp-" + std::to_string(::getpid());
}

bool process_has_ended(std::string_view digits) {
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string_view::npos) return false;
  const pid_t pid = static_cast<pid_t>(std::stol(std::string(digits)));
  return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

void remove_abandoned_temporaries(const std::filesystem::path& path) {
  const std::string prefix = path.filename().string() + ".tmp-";
  const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    if (!process_has_ended(std::string_view(name).substr(prefix.size()))) continue;
    std::error_code ignored;
    if (entry.is_regular_file(ignored)) std::filesystem::remove(entry.path(), ignored);
  }
}

void check_replaceable(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::symlink_status(path, error);
  if (error || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return;
  const char* what = std::filesystem::is_symlink(status)     ? "a symbolic link"
                     : std::filesystem::is_directory(status) ? "a folder"
                     : std::filesystem::is_fifo(status)      ? "a FIFO (named pipe)"
                     : std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status)
                         ? "a device"
                         : "not a regular file";
  throw OutputError(path.string() + ": is " + what + "; an output replaces only a regular file (or nothing)");
}

void write_file_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes) {
  check_replaceable(path);
  const auto temporary = temporary_name(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) throw_write_failure(path.string() + ": cannot create file", errno);
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;  // a full disk often shows only here, at the flush
  const int close_errno = errno;
  if (!written || !closed) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw_write_failure(path.string() + ": cannot write file", written ? close_errno : write_errno);
  }
  std::error_code error;
  try {
    check_replaceable(path);  // again: it may have appeared while the file was written
  } catch (const OutputError&) {
    std::filesystem::remove(temporary, error);
    throw;
  }
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError(path.string() + ": cannot rename the finished file into place: " + error.message());
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  write_file_atomically(path, std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

}  // namespace crowd::engine
