#include "render/video_sink.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/io/atomic_file.h"

namespace vmsim::render {

std::string mp4FileProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return "cannot be opened";
  const auto file_size = static_cast<std::uint64_t>(in.tellg());
  if (file_size == 0) return "is empty";
  bool ftyp = false, moov = false, mdat = false;
  std::uint64_t pos = 0;
  while (pos < file_size) {
    unsigned char h[16];
    const std::uint64_t left = file_size - pos;
    if (left < 8) return "ends inside a box header at byte " + std::to_string(pos);
    in.seekg(static_cast<std::streamoff>(pos));
    in.read(reinterpret_cast<char*>(h), 8);
    if (!in) return "cannot be read at byte " + std::to_string(pos);
    std::uint64_t size = (std::uint64_t{h[0]} << 24) | (std::uint64_t{h[1]} << 16) | (std::uint64_t{h[2]} << 8) | h[3];
    const std::string type(reinterpret_cast<const char*>(h + 4), 4);
    std::uint64_t header = 8;
    if (size == 1) {
      if (left < 16) return "ends inside the header of box '" + type + "'";
      in.read(reinterpret_cast<char*>(h + 8), 8);
      if (!in) return "cannot be read at byte " + std::to_string(pos + 8);
      size = 0;
      for (int i = 8; i < 16; ++i) size = (size << 8) | h[i];
      header = 16;
    } else if (size == 0) {
      size = left;
    }
    if (size < header || size > left) {
      return "is cut short: box '" + type + "' at byte " + std::to_string(pos) + " claims " + std::to_string(size) +
             " bytes, " + std::to_string(left) + " are left";
    }
    ftyp = ftyp || type == "ftyp";
    moov = moov || type == "moov";
    mdat = mdat || type == "mdat";
    pos += size;
  }
  if (!ftyp || !moov || !mdat) {
    return std::string("lacks the ") +
           (!moov   ? "moov (index)"
            : !mdat ? "mdat (media data)"
                    : "ftyp (file type)") +
           " box";
  }
  return "";
}

VideoSink::VideoSink(const std::string& path, int width, int height, const VideoOptions& options)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    std::ostringstream msg;
    msg << "video '" << path << "': width and height must be positive and even for "
        << "H.264 yuv420p, got " << width << "x" << height;
    throw std::runtime_error(msg.str());
  }
  if (!(options.fps > 0.0)) {
    throw std::runtime_error("video '" + path + "': fps must be > 0, got " + std::to_string(options.fps));
  }
  if (findExecutable("ffmpeg").empty()) {
    throw std::runtime_error("cannot write video '" + path +
                             "': the 'ffmpeg' executable was not found on PATH "
                             "(install the ffmpeg package)");
  }
  tmp_path_ = temporaryPathFor(path, ".mp4");
  std::ostringstream size, fps;
  size << width << "x" << height;
  fps.precision(10);
  fps << options.fps;
  const std::vector<std::string> argv = {"ffmpeg",
                                         "-y",
                                         "-loglevel",
                                         "error",
                                         "-hide_banner",
                                         "-nostats",
                                         "-f",
                                         "rawvideo",
                                         "-pixel_format",
                                         "rgb24",
                                         "-video_size",
                                         size.str(),
                                         "-framerate",
                                         fps.str(),
                                         "-i",
                                         "-",
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         options.preset,
                                         "-crf",
                                         std::to_string(options.crf),
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-movflags",
                                         "+faststart",
                                         "-f",
                                         "mp4",
                                         tmp_path_};
  ffmpeg_ = std::make_unique<Subprocess>(argv, "write video '" + path + "'");
  const std::size_t frame_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
  queue_ = std::make_unique<FrameQueue>(static_cast<std::size_t>(options.queue_frames < 1 ? 1 : options.queue_frames),
                                        frame_bytes);
  writer_ = std::thread([this] { writerLoop(); });
}

VideoSink::~VideoSink() {
  if (!closed_) abandon();
}

void VideoSink::writerLoop() {
  while (std::uint8_t* frame = queue_->pop()) {
    if (!pipe_broken_.load() && !ffmpeg_->writeAll(frame, queue_->frameBytes())) {
      pipe_broken_.store(true);  // keep draining so the producer never blocks forever
    }
    queue_->release(frame);
  }
}

void VideoSink::write(const std::uint8_t* rgb) {
  if (closed_) throw std::runtime_error("video '" + path_ + "': write() after close()");
  if (pipe_broken_.load()) {
    close();  // throws with ffmpeg's message
    return;
  }
  std::uint8_t* frame = queue_->acquire();
  std::memcpy(frame, rgb, queue_->frameBytes());
  queue_->push(frame);
  ++frames_;
}

void VideoSink::close() {
  if (closed_) return;
  closed_ = true;
  queue_->closeInput();
  if (writer_.joinable()) writer_.join();
  const int status = ffmpeg_->wait();
  // -loglevel error: whatever ffmpeg printed is an error, even when it exits 0.
  if (status != 0 || pipe_broken_.load() || !ffmpeg_->stderrText().empty()) {
    discardFile(tmp_path_);
    throw std::runtime_error("ffmpeg failed writing video '" + path_ + "' (exit status " + std::to_string(status) +
                             "): " + ffmpeg_->stderrText());
  }
  const std::string problem = mp4FileProblem(tmp_path_);
  if (!problem.empty()) {
    discardFile(tmp_path_);
    throw std::runtime_error("video '" + path_ + "' was not written whole (disk full?): the file ffmpeg wrote " +
                             problem);
  }
  publishFile(tmp_path_, path_);
}

void VideoSink::abandon() noexcept {
  closed_ = true;
  if (queue_) queue_->closeInput();
  if (writer_.joinable()) writer_.join();
  ffmpeg_.reset();  // kills and reaps ffmpeg
  discardFile(tmp_path_);
}

}  // namespace vmsim::render
