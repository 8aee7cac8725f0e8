#include "engine/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

namespace crowd::engine {

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  return path.string() + ".tmp-" + std::to_string(::getpid());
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
  if (!file) throw OutputError(path.string() + ": cannot create file: " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError(path.string() + ": cannot write file: " + std::strerror(written ? errno : saved_errno));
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
