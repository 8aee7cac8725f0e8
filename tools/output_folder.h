// The folder a command writes into. Everything a run writes goes first into a hidden staging
// folder inside it and is moved into place only when the run succeeds, so a failed or
// interrupted run leaves neither half-written files nor a half-finished set of them — and no
// output folder at all if this run created it. A run that was killed outright (SIGKILL, a second
// Ctrl-C, a crash) leaves its staging folder behind; the next run into the folder removes it once
// that process is gone.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

namespace crowd::tools {

class OutputFolder {
 public:
  // Creates `folder` (and parents) if needed and its staging folder, proving it writable.
  // Throws retarget::InputError naming the folder and the reason.
  explicit OutputFolder(std::filesystem::path folder);
  ~OutputFolder();  // without commit(): removes the staging folder, and `folder` if created here
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write the file that will be `folder/name` after commit().
  std::filesystem::path staged(const std::string& name) const { return staging_ / name; }
  // Moves every staged file into the folder (replacing files of the same name). Then files the
  // command owns there (`owned` says which names: a render's frame_NNNNN.png) that this run did
  // not write are removed, so the folder holds one run's set, never a mix of two.
  void commit(const std::function<bool(const std::string&)>& owned = {});
  const std::filesystem::path& path() const { return folder_; }
  // Runs `write` (which writes staged files) and rewords its engine::OutputError or
  // EnvironmentError to name the file where the user will look for it, not the hidden staging
  // folder: "out/frame_00003.png: cannot write file: No space left on device".
  void write_staged(const std::function<void()>& write) const;

 private:
  std::filesystem::path folder_;
  std::filesystem::path staging_;
  std::filesystem::path created_root_;  // the topmost folder this run created, empty if none
  bool committed_ = false;
};

}  // namespace crowd::tools
