// CRC-32 (zlib's) of files and bytes, written as eight hex digits: what a shard's manifest
// records of each file it wrote, so that `crowd merge` can tell a complete file from a truncated
// or changed one before it assembles anything.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace crowd::tools {

struct FileChecksum {
  std::uint64_t bytes = 0;
  std::uint32_t crc32 = 0;
};

// Reads the file whole, in blocks. Throws retarget::InputError naming it when it cannot be read.
FileChecksum checksum_file(const std::filesystem::path& path);

// Continues `crc` (0 to start) over `bytes`.
std::uint32_t crc32_update(std::uint32_t crc, std::string_view bytes);

// "0a1b2c3d".
std::string checksum_text(std::uint32_t crc);

}  // namespace crowd::tools
