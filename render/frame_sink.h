// Where rendered frames go: a video file, a PNG sequence, ...
#pragma once

#include <cstdint>

namespace vmsim::render {

// Consumer of RGB frames: width*height*3 bytes, rows top-down, 8 bits per channel.
// The frame size is fixed when the sink is created.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes one frame; the caller may reuse `rgb` as soon as this returns.
  virtual void write(const std::uint8_t* rgb) = 0;
  // Finishes the output and publishes it under its final name; throws on failure.
  // Without close() the destructor discards the unfinished output.
  virtual void close() = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

}  // namespace vmsim::render
