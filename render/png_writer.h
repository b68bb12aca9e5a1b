// PNG files via libpng: single images and numbered frame sequences.
#pragma once

#include <cstdint>
#include <string>

#include "render/frame_sink.h"

namespace vmsim::render {

// Writes `rgb` (width*height*3 bytes, top-down, 8-bit RGB) to `path` as a PNG, through a
// temporary file in the same directory renamed onto `path`. Throws naming the path.
void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height);

// Frame sequence <dir>/<prefix>000000.png, <prefix>000001.png, ... written synchronously.
// Each file appears complete (temp + rename). `dir` must exist.
class PngSequenceSink : public FrameSink {
 public:
  PngSequenceSink(const std::string& dir, int width, int height, const std::string& prefix = "frame_");
  void write(const std::uint8_t* rgb) override;
  void close() override {}
  int width() const override { return width_; }
  int height() const override { return height_; }
  long framesWritten() const { return frames_; }
  // Path of frame `index` (0-based).
  std::string framePath(long index) const;

 private:
  std::string dir_;
  std::string prefix_;
  int width_;
  int height_;
  long frames_ = 0;
};

}  // namespace vmsim::render
