#include "retarget/scene/input_files.h"

#include <algorithm>
#include <mutex>

namespace crowd::retarget {

namespace {

std::mutex& files_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::filesystem::path>& files() {
  static std::vector<std::filesystem::path> list;
  return list;
}

}  // namespace

void note_input_file(const std::filesystem::path& path) {
  std::error_code error;
  // Absolute now: a later change of folder must not make a relative name point elsewhere.
  const std::filesystem::path absolute = std::filesystem::absolute(path, error);
  const std::lock_guard lock(files_mutex());
  auto& list = files();
  const auto& entry = error ? path : absolute;
  if (std::find(list.begin(), list.end(), entry) == list.end()) list.push_back(entry);
}

std::vector<std::filesystem::path> input_files() {
  const std::lock_guard lock(files_mutex());
  return files();
}

}  // namespace crowd::retarget
