#include "tools/output_folder.h"

#include <set>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "engine/atomic_file.h"
#include "retarget/scene/input_error.h"

namespace crowd::tools {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kStagingPrefix = ".crowd-partial-";

// Staging folders of runs whose process no longer exists: what a killed run left. A live one (a
// render into the same folder right now) is left alone.
void remove_abandoned_staging(const fs::path& folder) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(kStagingPrefix)) continue;
    if (!engine::process_has_ended(std::string_view(name).substr(kStagingPrefix.size()))) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

}  // namespace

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
  remove_abandoned_staging(folder_);
  staging_ = folder_ / (std::string(kStagingPrefix) + std::to_string(::getpid()));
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

void OutputFolder::write_staged(const std::function<void()>& write) const {
  const auto reworded = [&](std::string message) {
    const std::string staging = staging_.string() + "/";
    const std::string visible = folder_.string() + "/";
    for (std::size_t at = message.find(staging); at != std::string::npos; at = message.find(staging, at + visible.size()))
      message.replace(at, staging.size(), visible);
    return message;
  };
  try {
    write();
  } catch (const engine::EnvironmentError& error) {
    throw engine::EnvironmentError(reworded(error.what()));
  } catch (const engine::OutputError& error) {
    throw engine::OutputError(reworded(error.what()));
  }
}

void OutputFolder::commit(const std::function<bool(const std::string&)>& owned) {
  std::error_code error;
  // Every destination first, so that a refusal moves nothing.
  std::set<std::string> written;
  for (const auto& entry : fs::directory_iterator(staging_, error)) {
    engine::check_replaceable(folder_ / entry.path().filename());
    written.insert(entry.path().filename().string());
  }
  for (const std::string& name : written) {
    fs::rename(staging_ / name, folder_ / name, error);
    if (error) engine::throw_write_failure((folder_ / name).string() + ": cannot move into place", error.value());
  }
  committed_ = true;
  fs::remove_all(staging_, error);
  if (!owned) return;
  for (const auto& entry : fs::directory_iterator(folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (!written.contains(name) && owned(name) && entry.is_regular_file(error)) fs::remove(entry.path(), error);
  }
}

}  // namespace crowd::tools
