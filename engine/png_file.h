// PNG files: written with libspng (fast encoding for frame capture), read with stb_image (both
// from Debian).
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace crowd::engine {

struct RgbaImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;  // RGBA8, rows top to bottom
};

// Encodes RGBA8 pixels as an RGB PNG (alpha is always opaque here). The same pixels always give
// the same bytes. Throws std::invalid_argument for too few pixels.
std::vector<std::uint8_t> encode_png(std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba);

// encode_png, then writes the file atomically.
void write_png(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
               std::span<const std::uint8_t> rgba);

// Reads a PNG as RGBA8. Throws std::runtime_error naming the file when it cannot.
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace crowd::engine
