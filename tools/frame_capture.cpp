#include "tools/frame_capture.h"

#include <vector>

#include "engine/png_file.h"

namespace crowd::tools {

FrameCapture::FrameCapture(const OutputFolder& output, std::uint32_t width, std::uint32_t height)
    : output_(output),
      width_(width),
      height_(height),
      writer_(BackgroundWriter::default_workers(), BackgroundWriter::default_workers() + 1) {}

void FrameCapture::add(const std::string& name, std::span<const std::uint8_t> rgba) {
  std::vector<std::uint8_t> pixels(rgba.begin(), rgba.end());
  writer_.submit([this, path = output_.staged(name), pixels = std::move(pixels)] {
    output_.write_staged([&] { engine::write_png(path, width_, height_, pixels); });
  });
}

}  // namespace crowd::tools
