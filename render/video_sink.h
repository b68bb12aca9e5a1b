// MP4 (H.264, yuv420p, browser-playable) written by the ffmpeg CLI on a writer thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "render/frame_queue.h"
#include "render/frame_sink.h"
#include "render/subprocess.h"

namespace vmsim::render {

struct VideoOptions {
  double fps = 30.0;                // frames per second of the output video
  int crf = 20;                     // x264 constant rate factor (lower = better, 0..51)
  std::string preset = "veryfast";  // x264 preset: speed/size trade-off
  int queue_frames = 2;             // frames in flight between render and encode
};

// Why the MP4 file at `path` is not whole, or "" when it is: its top-level boxes (ISO BMFF:
// 32-bit big-endian size, 4-character type; size 1 = a 64-bit size follows, 0 = to the end)
// must tile the file exactly and include ftyp, moov (the index a player needs) and mdat.
std::string mp4FileProblem(const std::string& path);

// Pipes raw RGB frames into `ffmpeg -f rawvideo ... -c:v libx264 -pix_fmt yuv420p`.
// Frames go through a bounded FrameQueue to a writer thread, so encoding overlaps rendering.
// Output is written to a temporary file beside `path` and renamed onto `path` in close()
// only when ffmpeg exits 0, printed no error and the file is whole (mp4FileProblem): ffmpeg
// can exit 0 after a failed write (a full disk) with a file that has no moov box.
// Width and height must be even (yuv420p).
class VideoSink : public FrameSink {
 public:
  // Throws std::runtime_error (naming `path`) on odd/non-positive size, missing directory
  // or a missing ffmpeg executable (checked on $PATH before anything starts).
  VideoSink(const std::string& path, int width, int height, const VideoOptions& options = {});
  ~VideoSink() override;

  // Copies the frame (width*height*3 bytes, top-down RGB) into a queue buffer; blocks
  // only while the queue is full. Throws if ffmpeg has failed.
  void write(const std::uint8_t* rgb) override;
  // Flushes, waits for ffmpeg and renames the file into place; throws with ffmpeg's
  // message on failure (no file is left at `path` then).
  void close() override;

  int width() const override { return width_; }
  int height() const override { return height_; }
  const std::string& path() const { return path_; }
  long framesWritten() const { return frames_; }

 private:
  void writerLoop();
  void abandon() noexcept;

  std::string path_;
  std::string tmp_path_;
  int width_;
  int height_;
  long frames_ = 0;
  bool closed_ = false;
  std::unique_ptr<Subprocess> ffmpeg_;
  std::unique_ptr<FrameQueue> queue_;
  std::atomic<bool> pipe_broken_{false};
  std::thread writer_;
};

}  // namespace vmsim::render
