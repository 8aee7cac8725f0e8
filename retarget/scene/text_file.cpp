#include "retarget/scene/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <memory>

#include "retarget/scene/input_error.h"
#include "retarget/scene/input_files.h"

namespace crowd::retarget {

namespace {

// Larger than any scene, curve or mocap clip (CMU's longest are tens of MiB): a file past this is
// not one, and reading it would only exhaust memory.
constexpr std::uintmax_t kMaxBytes = std::uintmax_t{512} << 20;

std::string kind_of(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory: return "a folder";
    case std::filesystem::file_type::fifo: return "a FIFO (named pipe)";
    case std::filesystem::file_type::character: return "a character device";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

void check_input_file(const std::filesystem::path& path, const std::string& what) {
  // Checked before opening: opening a FIFO waits for a writer, and a device may never end.
  std::error_code status_error;
  const auto status = std::filesystem::status(path, status_error);
  if (status_error || !std::filesystem::exists(status)) return;
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path.string() + ": cannot read " + what + ": expected a regular file, got " + kind_of(status.type()));
  std::error_code size_error;
  const std::uintmax_t size = std::filesystem::file_size(path, size_error);
  if (!size_error && size > kMaxBytes)
    throw InputError(path.string() + ": cannot read " + what + ": it is " + std::to_string(size >> 20) +
                     " MiB, more than the " + std::to_string(kMaxBytes >> 20) + " MiB an input may be");
  note_input_file(path);
}

std::string read_text_file(const std::filesystem::path& path, const std::string& what) {
  check_input_file(path, what);
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    const int error = errno;  // before anything else can overwrite it
    throw InputError(path.string() + ": cannot open " + what + ": " + std::strerror(error));
  }
  note_input_file(path);  // also when check_input_file found nothing: it exists now
  std::string text;
  char buffer[1 << 16];
  std::size_t read = 0;
  while ((read = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    text.append(buffer, read);
    if (text.size() > kMaxBytes)  // a file that grows while it is read
      throw InputError(path.string() + ": cannot read " + what + ": more than the " + std::to_string(kMaxBytes >> 20) +
                       " MiB an input may be");
  }
  if (std::ferror(file.get())) {
    const int error = errno;
    throw InputError(path.string() + ": cannot read " + what + ": " + std::strerror(error));
  }
  return text;
}

}  // namespace crowd::retarget
