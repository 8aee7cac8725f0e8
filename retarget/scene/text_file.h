// Reading a whole text file for the parsers of this library, with errors the user can act on.
#pragma once
#include <filesystem>
#include <string>

namespace crowd::retarget {

// The bytes of the file at `path`. `what` ("curve file") words the InputError, which names the
// path and says why in the C library's words: "PATH: cannot open curve file: No such file or
// directory". A path that is not a regular file (a FIFO, a device, a folder) is refused before it
// is opened, and so is a file of more than 512 MiB: neither can be an input, and reading them
// would hang or exhaust memory.
std::string read_text_file(const std::filesystem::path& path, const std::string& what);

// The checks read_text_file makes before it opens a file, for readers that open it themselves
// (images, videos, glTF): InputError "PATH: cannot read WHAT: ..." for a path that is not a
// regular file, or that is larger than an input may be; nothing for a regular file or a missing
// one (whose reader says it is missing). Records the path as an input (retarget/scene/input_files.h).
void check_input_file(const std::filesystem::path& path, const std::string& what);

}  // namespace crowd::retarget
