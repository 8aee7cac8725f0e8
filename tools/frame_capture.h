// A render's frames written as PNG files in the background: each frame's pixels are copied out
// of the render target and encoded on BackgroundWriter's workers while the next frame renders.
// At most one frame per worker, one waiting and the one being copied in are held, so memory
// stays bounded however slow the disk or the encoder; the files are byte for byte what a single
// thread would write.
#pragma once
#include <cstdint>
#include <span>
#include <string>

#include "tools/background_writer.h"
#include "tools/output_folder.h"

namespace crowd::tools {

class FrameCapture {
 public:
  FrameCapture(const OutputFolder& output, std::uint32_t width, std::uint32_t height);

  // Queues `output/name` (staged) with these RGBA8 pixels; blocks while the writer is full.
  // Rethrows an earlier frame's write failure (worded as OutputFolder::write_staged does).
  void add(const std::string& name, std::span<const std::uint8_t> rgba);
  // Waits until every frame is on disk (staged); rethrows the first failure.
  void finish() { writer_.finish(); }

 private:
  const OutputFolder& output_;
  std::uint32_t width_;
  std::uint32_t height_;
  BackgroundWriter writer_;
};

}  // namespace crowd::tools
