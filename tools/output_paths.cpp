#include "tools/output_paths.h"

#include <system_error>

#include "retarget/input_error.h"

namespace crowd::tools {

namespace fs = std::filesystem;

void check_output_file(const std::string& path, const std::string& option) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw retarget::InputError(option + " " + path + ": is a folder, expected a file to write");
  const fs::path parent = fs::absolute(path, error).parent_path();
  if (!fs::is_directory(parent, error))
    throw retarget::InputError(option + " " + path + ": no folder " + parent.string() + " to write it in");
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::equivalent(a, b, error);
}

void check_not_input(const std::string& output, const std::string& option, const fs::path& input, const std::string& what) {
  if (same_file(output, input)) throw retarget::InputError(option + " " + output + ": is " + what + " itself");
}

}  // namespace crowd::tools
