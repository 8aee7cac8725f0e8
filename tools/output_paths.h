// Checks every command makes of an output file before any work, so that a bad path costs nothing
// and nothing of the user's is replaced: the file's folder exists, the path is not a folder, and
// it is none of the run's inputs (compared by identity, so another name or a link for the same
// file is caught too).
#pragma once
#include <filesystem>
#include <string>

namespace crowd::tools {

// InputError "OPTION PATH: ..." when `path` is a folder or its folder does not exist.
void check_output_file(const std::string& path, const std::string& option);

// InputError "OPTION OUTPUT: is WHAT itself" when `output` and `input` are one existing file.
void check_not_input(const std::string& output, const std::string& option, const std::filesystem::path& input,
                     const std::string& what);

// Whether `a` and `b` name one existing file.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace crowd::tools
