// Shared by `vmsim render`, `vmsim replay`, `vmsim plot` and `vmsim run --plots`: the video
// options (declared once for render and replay), checked frame size / fps from the command
// line, and the run plots.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/config/config.h"
#include "render/render_observer.h"

namespace vmsim::app {

struct FrameSize {
  int width = 0;   // [px]
  int height = 0;  // [px]
};

constexpr int kMinFrameSide = 16;      // [px]
constexpr int kMaxFrameWidth = 7680;   // [px]
constexpr int kMaxFrameHeight = 4320;  // [px]
constexpr double kMaxFps = 240.0;
constexpr long kMaxFrames = 1000000;

// The video options of render and replay: the same values draw the same frames.
struct VideoArgs {
  double fps = 30.0;             // frames per second of the video
  std::string size = "640x480";  // WIDTHxHEIGHT [px] (parseFrameSize)
  std::string camera = "free";   // free, follow, follow:<body> or a camera of the model
  bool png = false;              // PNG frames OUT/frames/frame_NNNNNN.png instead of OUT/video.mp4
  bool no_shadows = false;       // no shadows and no reflections (faster)
  std::string overlay = "full";  // full, compact or none (render::parseOverlayMode)
};

// --fps, --size, --camera, --png, --no-shadows, --overlay.
void addVideoOptions(CLI::App* cmd, VideoArgs* video);

// The RenderObserver's settings for the video options at `size` (parseFrameSize(video.size)).
// Throws std::invalid_argument (exit 2) for a bad --overlay.
render::RenderSettings renderSettings(const VideoArgs& video, FrameSize size);

// "WIDTHxHEIGHT", both even and within the limits above; throws std::invalid_argument
// (exit 2) with the text and the rule.
FrameSize parseFrameSize(const std::string& text);

// fps > 0 and <= kMaxFps; throws std::invalid_argument.
void checkFps(double fps);

// The frames of a render or replay of `config`, ceil(sim.duration * fps); throws
// std::invalid_argument (exit 2) naming sim.duration's line over kMaxFrames.
long checkedFrameCount(const Config& config, double fps);

// video.mp4 needs ffmpeg: throws std::runtime_error (exit 1) naming OUT/video.mp4 when it is
// not on PATH.
void requireFfmpeg(const std::string& out);

// The run figures (render/run_plots.h) in <run_dir> from <run_dir>/log.csv; log_y: logarithmic
// error axis. Returns the files written ("error_norm.png/.pdf, ..."). Throws std::invalid_argument for a malformed log,
// std::runtime_error if gnuplot fails.
std::string writePlotsFor(const std::string& run_dir, bool log_y);

// "error_norm.png/.pdf, velocities.png/.pdf, ...": what writePlotsFor may write, for help texts.
std::string runPlotFiles();

// --plots (when `plots` is given) and --log-y (alias --log-scale) of run, render and plot.
void addPlotOptions(CLI::App* cmd, bool* plots, bool* log_y);

}  // namespace vmsim::app
