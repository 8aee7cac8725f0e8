// Checks every command makes of an output file before any work, so that a bad path costs nothing
// and nothing of the user's is replaced: the file's folder exists, the path is not a folder, and
// it is none of the run's inputs (compared by identity, so another name or a link for the same
// file is caught too).
#pragma once
#include <filesystem>
#include <string>

namespace crowd::tools {

// InputError "OPTION PATH: ..." when `path` is a folder, its folder does not exist, or it is
// something a rename would replace other than a regular file (check_replaceable_output).
void check_output_file(const std::string& path, const std::string& option);

// InputError "OPTION OUTPUT: is WHAT itself" when `output` and `input` are one existing file.
void check_not_input(const std::string& output, const std::string& option, const std::filesystem::path& input,
                     const std::string& what);

// InputError "OPTION OUTPUT: is an input of this run (PATH)" when `output` is any file this process
// has read (retarget::input_files()).
void check_not_an_input(const std::string& output, const std::string& option);

// InputError unless `path` is a regular file or nothing: a symbolic link, device, pipe or folder
// would be replaced by the final rename (engine::check_replaceable, worded for OPTION).
void check_replaceable_output(const std::string& path, const std::string& option);

// Whether `a` and `b` name one existing file.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace crowd::tools
