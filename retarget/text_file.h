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

}  // namespace crowd::retarget
