#include "tools/output_paths.h"

#include <system_error>

#include "engine/atomic_file.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/input_files.h"

namespace crowd::tools {

namespace fs = std::filesystem;

void check_replaceable_output(const std::string& path, const std::string& option) {
  try {
    engine::check_replaceable(path);
  } catch (const engine::OutputError& error) {
    throw retarget::InputError(option + " " + error.what());
  }
}

void check_output_file(const std::string& path, const std::string& option) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw retarget::InputError(option + " " + path + ": is a folder, expected a file to write");
  const fs::path parent = fs::absolute(path, error).parent_path();
  if (!fs::is_directory(parent, error))
    throw retarget::InputError(option + " " + path + ": no folder " + parent.string() + " to write it in");
  check_replaceable_output(path, option);
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::equivalent(a, b, error);
}

void check_not_an_input(const std::string& output, const std::string& option) {
  for (const fs::path& input : retarget::input_files())
    if (same_file(output, input))
      throw retarget::InputError(option + " " + output + ": is an input of this run (" + input.string() + ")");
}

void check_not_input(const std::string& output, const std::string& option, const fs::path& input, const std::string& what) {
  if (same_file(output, input)) throw retarget::InputError(option + " " + output + ": is " + what + " itself");
}

}  // namespace crowd::tools
