// main() for the replay builds of the fuzz targets: every file of the given paths once through
// LLVMFuzzerTestOneInput, without libFuzzer, so that ctest keeps every seed and every input that
// once crashed a parser passing in the normal build.
//
//   crowd_fuzz_replay_TARGET [--ext=.a,.b] [--optional|--required] PATH...
//
// A PATH is a file, or a folder whose files (not its subfolders; names starting with '.' left
// out) are replayed in name order. --ext= keeps only the files of later folders whose names end
// so (empty: all files); --optional lets later paths be absent (noted, then skipped), --required
// makes them necessary again (the default). Exit status: 0 when every input was accepted or
// refused with InputError, 1 when one threw anything else (each such file is named), 2 for a
// usage error or a missing required path, 77 when there was nothing to replay (ctest: skipped).
// A crash or a sanitizer report ends the process on the spot, after "replaying PATH" names it.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_extensions(const std::string& list) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t comma = std::min(list.find(',', begin), list.size());
    if (comma > begin) out.push_back(list.substr(begin, comma - begin));
    begin = comma + 1;
  }
  return out;
}

bool wanted(const fs::path& file, const std::vector<std::string>& extensions) {
  const std::string name = file.filename().string();
  if (name.starts_with('.')) return false;
  if (extensions.empty()) return true;
  return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& e) { return name.ends_with(e); });
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> inputs;
  std::vector<std::string> extensions;
  bool optional = false;
  for (int a = 1; a < argc; ++a) {
    const std::string argument = argv[a];
    if (argument.starts_with("--ext=")) {
      extensions = split_extensions(argument.substr(6));
      continue;
    }
    if (argument == "--optional" || argument == "--required") {
      optional = argument == "--optional";
      continue;
    }
    if (argument.starts_with("--")) {
      std::fprintf(stderr, "%s: unknown option %s\n", argv[0], argument.c_str());
      return 2;
    }
    const fs::path path(argument);
    std::error_code error;
    if (fs::is_regular_file(path, error)) {
      inputs.push_back(path);
    } else if (fs::is_directory(path, error)) {
      std::vector<fs::path> files;
      for (const fs::directory_entry& entry : fs::directory_iterator(path))
        if (entry.is_regular_file() && wanted(entry.path(), extensions)) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      std::printf("%s: %zu files\n", path.c_str(), files.size());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (optional) {
      std::printf("%s: absent, left out\n", path.c_str());
    } else {
      std::fprintf(stderr, "%s: %s: no such file or folder\n", argv[0], path.c_str());
      return 2;
    }
  }
  if (inputs.empty()) {
    std::printf("nothing to replay\n");
    return 77;
  }

  std::size_t failures = 0;
  for (const fs::path& input : inputs) {
    std::printf("replaying %s\n", input.c_str());
    std::fflush(stdout);
    const std::string bytes = bytes_of(input);
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: uncaught exception: %s\n", input.c_str(), e.what());
      ++failures;
    } catch (...) {
      std::fprintf(stderr, "%s: uncaught exception of an unknown type\n", input.c_str());
      ++failures;
    }
  }
  std::printf("%zu inputs: %zu accepted, %zu refused as bad input, %zu failed\n", inputs.size(),
              crowd::fuzz::accepted, crowd::fuzz::refused, failures);
  return failures == 0 ? 0 : 1;
}
