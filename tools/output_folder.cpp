#include "tools/output_folder.h"

#include <string>
#include <system_error>

#include <unistd.h>

#include "engine/atomic_file.h"
#include "retarget/input_error.h"

namespace crowd::tools {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(fs::path folder) : folder_(std::move(folder)) {
  const std::string name = folder_.string();
  std::error_code error;
  if (fs::exists(folder_, error) && !fs::is_directory(folder_, error))
    throw retarget::InputError(name + ": output folder exists but is not a folder");
  // Remember the topmost missing ancestor, to remove exactly what this run created.
  for (fs::path p = fs::absolute(folder_, error); !p.empty() && !fs::exists(p, error); p = p.parent_path()) {
    created_root_ = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(folder_, error);
  if (error) throw retarget::InputError(name + ": cannot create output folder: " + error.message());
  staging_ = folder_ / (".crowd-partial-" + std::to_string(::getpid()));
  fs::create_directory(staging_, error);
  if (error) {
    if (!created_root_.empty()) fs::remove_all(created_root_, error);
    throw retarget::InputError(name + ": output folder is not writable: " + error.message());
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  if (!committed_ && !created_root_.empty()) fs::remove_all(created_root_, ignored);
}

void OutputFolder::commit() {
  std::error_code error;
  // Every destination first, so that a refusal moves nothing.
  for (const auto& entry : fs::directory_iterator(staging_, error)) engine::check_replaceable(folder_ / entry.path().filename());
  for (const auto& entry : fs::directory_iterator(staging_, error)) {
    fs::rename(entry.path(), folder_ / entry.path().filename(), error);
    if (error)
      throw engine::OutputError((folder_ / entry.path().filename()).string() + ": cannot move into place: " +
                                error.message());
  }
  committed_ = true;
  fs::remove_all(staging_, error);
}

}  // namespace crowd::tools
