#include "tools/file_checksum.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include <zlib.h>

#include "retarget/scene/input_error.h"

namespace crowd::tools {

std::uint32_t crc32_update(std::uint32_t crc, std::string_view bytes) {
  return static_cast<std::uint32_t>(
      ::crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<z_size_t>(bytes.size())));
}

FileChecksum checksum_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw retarget::InputError(path.string() + ": cannot read: " + std::strerror(errno));
  FileChecksum sum;
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    sum.crc32 = crc32_update(sum.crc32, std::string_view(block.data(), got));
    sum.bytes += got;
  }
  if (in.bad()) throw retarget::InputError(path.string() + ": reading failed");
  return sum;
}

std::string checksum_text(std::uint32_t crc) {
  char text[9];
  std::snprintf(text, sizeof(text), "%08x", crc);
  return text;
}

}  // namespace crowd::tools
