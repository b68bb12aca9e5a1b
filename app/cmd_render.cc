// vmsim render: the run of `vmsim run` with a RenderObserver attached -> OUT/video.mp4
// (or OUT/frames/frame_NNNNNN.png), besides OUT/log.csv and OUT/summary.json.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <stdexcept>

#include "app/commands.h"
#include "app/interrupt_guard.h"
#include "app/render_args.h"
#include "app/run_report.h"
#include "core/config/config.h"
#include "core/io/number_format.h"
#include "core/io/output_lock.h"
#include "render/run_plots.h"
#include "render/png_writer.h"
#include "render/progress_bar.h"
#include "render/render_observer.h"
#include "render/subprocess.h"
#include "render/video_sink.h"
#include "core/io/atomic_file.h"
#include "sim/experiment.h"
#include "sim/model/mujoco_model.h"
#include "sim/log/run_log.h"

namespace vmsim::app {

namespace fs = std::filesystem;

FrameSize parseFrameSize(const std::string& text) {
  static const std::regex re("^([0-9]{1,5})x([0-9]{1,5})$");
  std::smatch m;
  if (!std::regex_match(text, m, re)) {
    throw std::invalid_argument("--size '" + text + "': expected WIDTHxHEIGHT in pixels, e.g. 640x480");
  }
  FrameSize s{std::stoi(m[1].str()), std::stoi(m[2].str())};
  if (s.width < kMinFrameSide || s.height < kMinFrameSide || s.width > kMaxFrameWidth ||
      s.height > kMaxFrameHeight) {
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

void writePlotsFor(const std::string& run_dir, bool log_y) {
  try {
    (void)readCsvLog((fs::path(run_dir) / "log.csv").string());
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  render::PlotOptions po;
  po.log_y = log_y;
  render::writeRunPlots(run_dir, po);
}

std::string runPlotFiles() {
  std::string list;
  for (const std::string& name : render::runPlotNames()) list += (list.empty() ? "" : ", ") + name + ".png/.pdf";
  return list;
}

void addPlotOptions(CLI::App* cmd, bool* plots, bool* log_y) {
  if (plots != nullptr) {
    cmd->add_flag("--plots", *plots, "Also write into OUT the figures of `vmsim plot`: " + runPlotFiles());
  }
  cmd->add_flag("--log-y,--log-scale", *log_y, "Logarithmic y axis for the error plot (error_norm.png)");
}

CommandRunner addRenderCommand(CLI::App& app) {
  struct Args {
    std::string config;
    std::vector<std::string> sets;
    std::string out = "out/render";
    double fps = 30.0;
    std::string size = "640x480";
    std::string camera = "free";
    bool png = false;
    bool no_shadows = false;
    bool plots = false;
    bool log_y = false;
    bool quiet = false;
    bool allow_large = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Run an experiment and render it offscreen while it runs: OUT/video.mp4 (H.264, yuv420p) or "
      "OUT/frames/frame_NNNNNN.png, plus the log.csv and summary.json of `vmsim run`. "
      "Frames at t_i = i/fps for every t_i < sim.duration (ceil(duration*fps) frames)");
  cmd->add_option("config", a->config, "Experiment config (YAML); default: the shipped default experiment")
      ->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key, e.g. --set sim.duration=2 (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->capture_default_str();
  cmd->add_option("--fps", a->fps, "Frames per second of the video (> 0)")->capture_default_str();
  cmd->add_option("--size", a->size, "Frame size WIDTHxHEIGHT in pixels, both even")->capture_default_str();
  cmd->add_option("--camera", a->camera,
                  "free (frames the arm and the target's path), follow (the vehicle, else the first free "
                  "body, else the arm's base), follow:<body>, or a camera of the model")
      ->capture_default_str();
  cmd->add_flag("--png", a->png, "Write PNG frames OUT/frames/frame_000000.png ... instead of video.mp4");
  addAllowLargeFlag(cmd, &a->allow_large);
  cmd->add_flag("--no-shadows", a->no_shadows, "Render without shadows and reflections (faster)");
  addPlotOptions(cmd, &a->plots, &a->log_y);
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return [a] {
    return guarded("render", [a] {
      const FrameSize size = parseFrameSize(a->size);
      checkFps(a->fps);
      const std::string path = a->config.empty() ? defaultConfigPath() : a->config;
      const Config config = loadConfigFile(path, a->sets);
      const long frames = render::renderFrameCount(config.sim.duration, a->fps);
      if (frames > kMaxFrames) {
        throw std::invalid_argument("sim.duration " + std::to_string(config.sim.duration) + " s at " +
                                    std::to_string(a->fps) + " fps is " + std::to_string(frames) +
                                    " frames; at most " + std::to_string(kMaxFrames) + " are rendered");
      }
      installMujocoHooks();  // before anything reaches mjr_ (also done when the model loads)

      // Bad input and a missing ffmpeg fail here, before anything is written (not even --out).
      preflightRun(config, a->allow_large);
      if (!a->png && render::findExecutable("ffmpeg").empty()) {
        throw std::runtime_error("cannot write " + (fs::path(a->out) / "video.mp4").string() +
                                 ": the 'ffmpeg' executable was not found on PATH (install the Debian "
                                 "package ffmpeg, or use --png for PNG frames)");
      }
      const OutputLock lock(a->out);  // creates --out; a second vmsim on it is refused (exit 2)
      std::unique_ptr<render::FrameSink> sink;
      std::string written;
      if (a->png) {
        const fs::path dir = fs::path(a->out) / "frames";
        ensureDirectory(dir.string());
        for (const auto& e : fs::directory_iterator(dir)) {  // no stale frames from a longer render
          const std::string name = e.path().filename().string();
          if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png") fs::remove(e.path());
        }
        sink = std::make_unique<render::PngSequenceSink>(dir.string(), size.width, size.height);
        written = (dir / "frame_NNNNNN.png").string();
      } else {
        render::VideoOptions vo;
        vo.fps = a->fps;
        const std::string video = (fs::path(a->out) / "video.mp4").string();
        sink = std::make_unique<render::VideoSink>(video, size.width, size.height, vo);
        written = video;
      }

      render::RenderSettings rs;
      rs.width = size.width;
      rs.height = size.height;
      rs.fps = a->fps;
      rs.camera = a->camera;
      rs.shadows = !a->no_shadows;
      rs.reflections = !a->no_shadows;
      render::ProgressBar bar(frames, "render");
      render::RenderObserver observer(sink.get(), rs, &bar);

      RunOptions options;
      options.out_dir = a->out;
      options.allow_large = a->allow_large;
      options.observers.push_back(&observer);
      InterruptGuard interrupt(
          "\nvmsim render: interrupted; finishing the video of the frames so far (Ctrl-C again to abort)\n");
      options.cancel = interrupt.flag();
      const RunResult r = runExperiment(config, options);
      sink->close();  // waits for ffmpeg; throws (and leaves no video.mp4) if it failed
      bar.finish();
      if (a->plots) writePlotsFor(a->out, a->log_y);
      if (!a->quiet || r.status != RunStatus::Ok) {
        printRunReport(std::cout, config, r, a->out);
        std::cout << "frames        " << observer.framesWritten() << " at " << formatNumber(a->fps) << " fps, " << size.width
                  << "x" << size.height << " -> " << written << "\n";
        if (a->plots) std::cout << "plots         " << runPlotFiles() << "\n";
      }
      if (r.status == RunStatus::Cancelled) return static_cast<int>(kExitInterrupted);
      return static_cast<int>(r.status == RunStatus::Ok ? kExitOk : kExitRunFailed);
    });
  };
}

CommandRunner addPlotCommand(CLI::App& app) {
  struct Args {
    std::string dir;
    bool log_y = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Plot a run from DIR/log.csv and DIR/summary.json into DIR: " + runPlotFiles() +
                  " (PNG and a PDF copy; SVG where gnuplot has no cairo)");
  cmd->add_option("dir", a->dir, "Run output directory (holds log.csv)")->required();
  addPlotOptions(cmd, nullptr, &a->log_y);
  return [a] {
    return guarded("plot", [a] {
      if (!fs::is_directory(a->dir)) throw std::invalid_argument("run directory '" + a->dir + "' does not exist");
      const std::string log = (fs::path(a->dir) / "log.csv").string();
      if (!fs::is_regular_file(log)) {
        throw std::invalid_argument("'" + log + "' not found: DIR must be the --out of `vmsim run` or `vmsim render`");
      }
      writePlotsFor(a->dir, a->log_y);
      std::cout << "wrote " << a->dir << "/: " << runPlotFiles() << "\n";
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
