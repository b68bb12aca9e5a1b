// A FrameSink for render tests that keeps every frame (rows of RGB bytes) in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/frame_sink.h"

namespace vmsim::render::testing {

class CaptureSink : public FrameSink {
 public:
  CaptureSink(int w, int h) : w_(w), h_(h) {}
  void write(const std::uint8_t* rgb) override {
    frames.emplace_back(rgb, rgb + static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_) * 3);
  }
  void close() override {}
  int width() const override { return w_; }
  int height() const override { return h_; }
  std::vector<std::vector<std::uint8_t>> frames;

 private:
  int w_, h_;
};

}  // namespace vmsim::render::testing
