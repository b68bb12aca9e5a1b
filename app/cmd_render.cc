// vmsim render: the run of `vmsim run` with a RenderObserver attached -> OUT/video.mp4
// (or OUT/frames/frame_NNNNNN.png), besides OUT/log.csv and OUT/summary.json.
// vmsim plot: the run figures of a finished run.
#include <atomic>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "app/commands.h"
#include "app/interrupt_guard.h"
#include "app/render_args.h"
#include "app/run_report.h"
#include "core/config/config.h"
#include "core/io/atomic_file.h"
#include "core/io/output_lock.h"
#include "render/framing.h"
#include "render/png_writer.h"
#include "render/progress_bar.h"
#include "render/render_observer.h"
#include "render/subprocess.h"
#include "render/video_sink.h"
#include "sim/experiment.h"
#include "sim/model/mujoco_model.h"

namespace vmsim::app {

namespace fs = std::filesystem;

namespace {

struct RenderArgs {
  std::string config;
  std::vector<std::string> sets;
  std::string out = "out/render";
  VideoArgs video;
  bool plots = false;
  bool log_y = false;
  bool quiet = false;
  bool allow_large = false;
};

// Where the frames go, and the path that names them in messages.
struct FrameOutput {
  std::unique_ptr<render::FrameSink> sink;
  std::string written;  // OUT/video.mp4 or OUT/frames/frame_NNNNNN.png
};

// With --png, OUT/frames/ (emptied of the frames of an earlier, longer render); else
// OUT/video.mp4 through ffmpeg.
FrameOutput openFrameOutput(const std::string& out, const VideoArgs& video, FrameSize size) {
  FrameOutput o;
  if (video.png) {
    const fs::path dir = fs::path(out) / "frames";
    ensureDirectory(dir.string());
    for (const auto& e : fs::directory_iterator(dir)) {  // no stale frames from a longer render
      const std::string name = e.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png") fs::remove(e.path());
    }
    o.sink = std::make_unique<render::PngSequenceSink>(dir.string(), size.width, size.height);
    o.written = (dir / "frame_NNNNNN.png").string();
  } else {
    render::VideoOptions vo;
    vo.fps = video.fps;
    o.written = (fs::path(out) / "video.mp4").string();
    o.sink = std::make_unique<render::VideoSink>(o.written, size.width, size.height, vo);
  }
  return o;
}

// The free camera frames the robot over the whole run: the run once without outputs first
// (RunFraming collects the box), so the rendered run's camera is known at its first frame.
std::optional<render::Box> frameTheRun(const Config& config, const RenderArgs& a, ModelCache* models,
                                       const std::atomic<bool>* cancel) {
  if (a.video.camera != "free") return std::nullopt;
  render::RunFraming framing;
  RunOptions options;
  options.allow_large = a.allow_large;
  options.models = models;
  options.observers.push_back(&framing);
  options.cancel = cancel;
  (void)runExperiment(config, options);
  return framing.box();
}

int runRenderCommand(const RenderArgs& a) {
  const FrameSize size = parseFrameSize(a.video.size);
  checkFps(a.video.fps);
  render::RenderSettings settings = renderSettings(a.video, size);  // checks --overlay
  const std::string path = a.config.empty() ? defaultConfigPath() : a.config;
  const Config config = loadConfigFile(path, a.sets);
  const long frames = checkedFrameCount(config, a.video.fps);
  installMujocoHooks();  // before anything reaches mjr_ (also done when the model loads)

  // Bad input and a missing ffmpeg fail here, before anything is written (not even --out).
  ModelCache models;  // compiled once: the run copies the model preflight compiled
  preflightRun(config, a.allow_large, &models);
  if (!a.video.png) requireFfmpeg(a.out);
  const OutputLock lock(a.out);  // creates --out; a second vmsim on it is refused (exit 2)
  InterruptGuard interrupt(
      "\nvmsim render: interrupted; finishing the video of the frames so far (Ctrl-C again to abort)\n");
  settings.framing = frameTheRun(config, a, &models, interrupt.flag());
  const FrameOutput output = openFrameOutput(a.out, a.video, size);
  render::ProgressBar bar(frames, "render");
  render::RenderObserver observer(output.sink.get(), settings, &bar);

  RunOptions options;
  options.out_dir = a.out;
  options.allow_large = a.allow_large;
  options.models = &models;
  options.observers.push_back(&observer);
  options.cancel = interrupt.flag();
  const RunResult r = runExperiment(config, options);
  output.sink->close();  // waits for ffmpeg; throws (and leaves no video.mp4) if it failed
  bar.finish();
  const std::string plots = a.plots ? writePlotsFor(a.out, a.log_y) : "";
  if (!a.quiet || r.status != RunStatus::Ok) {
    printRunReport(std::cout, config, r, a.out);
    printRenderReport(std::cout, observer.framesWritten(), a.video.fps, size, output.written, plots);
  }
  if (r.status == RunStatus::Cancelled) return static_cast<int>(kExitInterrupted);
  if (interrupt.interrupted()) {  // after the last tick: the outputs are whole, the signal is not dropped
    std::cerr << "vmsim render: interrupted after the run had finished; the outputs are whole\n";
    return static_cast<int>(kExitInterrupted);
  }
  return static_cast<int>(r.status == RunStatus::Ok ? kExitOk : kExitRunFailed);
}

}  // namespace

CommandRunner addRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      app.add_subcommand("render",
                         "Run an experiment and render it offscreen while it runs: OUT/video.mp4 (H.264, yuv420p) or "
                         "OUT/frames/frame_NNNNNN.png, plus the log.csv and summary.json of `vmsim run`. "
                         "Frames at t_i = i/fps for every t_i < sim.duration (ceil(duration*fps) frames)");
  cmd->add_option("config", a->config, "Experiment config (YAML); default: the shipped default experiment")
      ->check(CLI::ExistingFile);
  addSetOption(cmd, &a->sets, "Override a config key, e.g. --set sim.duration=2 (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->capture_default_str();
  addVideoOptions(cmd, &a->video);
  addAllowLargeFlag(cmd, &a->allow_large);
  addPlotOptions(cmd, &a->plots, &a->log_y);
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return [a] { return guarded("render", [a] { return runRenderCommand(*a); }); };
}

CommandRunner addPlotCommand(CLI::App& app) {
  struct Args {
    std::string dir;
    bool log_y = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("plot", "Plot a run from DIR/log.csv and DIR/summary.json into DIR: " + runPlotFiles() +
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
      std::cout << "wrote " << a->dir << "/: " << writePlotsFor(a->dir, a->log_y) << "\n";
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app
