#include "app/render_args.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "core/config/config_schema.h"
#include "core/io/number_format.h"
#include "render/render_observer.h"
#include "render/run_plots.h"
#include "render/subprocess.h"
#include "sim/log/run_log.h"

namespace vmsim::app {

namespace fs = std::filesystem;

void addVideoOptions(CLI::App* cmd, VideoArgs* video) {
  cmd->add_option("--fps", video->fps, "Frames per second of the video (> 0)")->capture_default_str();
  cmd->add_option("--size", video->size, "Frame size WIDTHxHEIGHT in pixels, both even")->capture_default_str();
  cmd->add_option("--camera", video->camera,
                  "free (frames the arm and the target's path), follow (the vehicle, else the first free "
                  "body, else the arm's base), follow:<body>, or a camera of the model")
      ->capture_default_str();
  cmd->add_flag("--png", video->png, "Write PNG frames OUT/frames/frame_000000.png ... instead of video.mp4");
  cmd->add_flag("--no-shadows", video->no_shadows, "Render without shadows and reflections (faster)");
  cmd->add_option("--overlay", video->overlay,
                  "Text in the frames: full (time, errors, gains, method, feedforward; top-left), compact (time "
                  "and position error in a small font, bottom-left corner) or none")
      ->capture_default_str();
}

render::RenderSettings renderSettings(const VideoArgs& video, FrameSize size) {
  render::RenderSettings rs;
  rs.width = size.width;
  rs.height = size.height;
  rs.fps = video.fps;
  rs.camera = video.camera;
  rs.shadows = !video.no_shadows;
  rs.reflections = !video.no_shadows;
  rs.overlay = render::parseOverlayMode(video.overlay);
  return rs;
}

FrameSize parseFrameSize(const std::string& text) {
  static const std::regex re("^([0-9]{1,5})x([0-9]{1,5})$");
  std::smatch m;
  if (!std::regex_match(text, m, re)) {
    throw std::invalid_argument("--size '" + clipForMessage(text) + "': expected WIDTHxHEIGHT in pixels, e.g. 640x480");
  }
  FrameSize s{std::stoi(m[1].str()), std::stoi(m[2].str())};
  if (s.width < kMinFrameSide || s.height < kMinFrameSide || s.width > kMaxFrameWidth || s.height > kMaxFrameHeight) {
    throw std::invalid_argument("--size '" + text + "': width must be in " + std::to_string(kMinFrameSide) + ".." +
                                std::to_string(kMaxFrameWidth) + " and height in " + std::to_string(kMinFrameSide) +
                                ".." + std::to_string(kMaxFrameHeight) + " pixels");
  }
  if (s.width % 2 != 0 || s.height % 2 != 0) {
    throw std::invalid_argument("--size '" + text + "': width and height must be even (H.264 yuv420p)");
  }
  return s;
}

void checkFps(double fps) {
  if (!std::isfinite(fps) || fps <= 0.0 || fps > kMaxFps) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%g", fps);
    throw std::invalid_argument(std::string("--fps ") + buf + ": must be > 0 and <= " +
                                std::to_string(static_cast<int>(kMaxFps)) + " frames per second");
  }
}

long checkedFrameCount(const Config& config, double fps) {
  const long frames = render::renderFrameCount(config.sim.duration, fps);
  if (frames > kMaxFrames) {
    throw std::invalid_argument(config.describeKey("sim.duration") + ": " + formatNumber(config.sim.duration) +
                                " s at " + formatNumber(fps) + " fps is " + std::to_string(frames) +
                                " frames; at most " + std::to_string(kMaxFrames) + " are rendered");
  }
  return frames;
}

void requireFfmpeg(const std::string& out) {
  if (render::findExecutable("ffmpeg").empty()) {
    throw std::runtime_error("cannot write " + (fs::path(out) / "video.mp4").string() +
                             ": the 'ffmpeg' executable was not found on PATH (install the Debian "
                             "package ffmpeg, or use --png for PNG frames)");
  }
}

std::string writePlotsFor(const std::string& run_dir, bool log_y) {
  try {
    (void)readCsvLog((fs::path(run_dir) / "log.csv").string());
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  render::PlotOptions po;
  po.log_y = log_y;
  std::string list;
  for (const std::string& name : render::writeRunPlots(run_dir, po))
    list += (list.empty() ? "" : ", ") + name + ".png/.pdf";
  return list;
}

std::string runPlotFiles() {
  std::string list;
  for (const std::string& name : render::runPlotNames()) {
    list += (list.empty() ? "" : ", ") + name + ".png/.pdf";
    if (name == "path") list += ", and where the run has them";
  }
  return list + " (a stack of more than one level, controlled joints, a moving vehicle, dynamic mode)";
}

void addPlotOptions(CLI::App* cmd, bool* plots, bool* log_y) {
  if (plots != nullptr) {
    cmd->add_flag("--plots", *plots, "Also write into OUT the figures of `vmsim plot`: " + runPlotFiles());
  }
  cmd->add_flag("--log-y,--log-scale", *log_y, "Logarithmic y axis for the error plot (error_norm.png)");
}

}  // namespace vmsim::app
