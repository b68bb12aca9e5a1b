// vmsim replay: the video of a finished run from its log, without simulating again;
// vmsim export: the run's states as MJCF keyframes. Both read the run directory under its
// lock, check its log against its config (render/log_replay.h), and never write over what
// they read or over a run's outputs (app/replay_paths.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/keyframes_export.h"
#include "app/render_args.h"
#include "app/replay_paths.h"
#include "core/io/atomic_file.h"
#include "core/io/number_format.h"
#include "render/framing.h"
#include "render/log_replay.h"
#include "render/png_writer.h"
#include "render/progress_bar.h"
#include "render/render_observer.h"
#include "render/video_sink.h"
#include "sim/model/mujoco_model.h"

namespace vmsim::app {

namespace fs = std::filesystem;

namespace {

struct ReplayArgs {
  std::string dir;
  std::string out;
  VideoArgs video;
  bool quiet = false;
  bool allow_large = false;
};

struct ExportArgs {
  std::string dir;
  std::string keyframes;
  std::string every = "0.1";  // [s], parseKeyInterval
  bool allow_large = false;
};

// DIR must be a directory (ConfigError naming it).
void checkRunDirectory(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ConfigError("run directory '" + dir + "' " + (fs::exists(dir, ec) ? "is not a directory" : "does not exist") +
                      ": DIR must be the --out of `vmsim run` or `vmsim render`");
  }
}

// Where the frames go: OUT/frames/ with --png, else OUT/video.mp4 through ffmpeg; *written: the
// path that names them in messages.
std::unique_ptr<render::FrameSink> openReplaySink(const std::string& out, const VideoArgs& video, FrameSize size,
                                                  std::string* written) {
  *written = (fs::path(out) / "video.mp4").string();
  if (video.png) {
    *written = (fs::path(out) / "frames").string();
    ensureDirectory(*written);
    auto sink = std::make_unique<render::PngSequenceSink>(*written, size.width, size.height);
    *written += "/frame_NNNNNN.png";
    return sink;
  }
  render::VideoOptions vo;
  vo.fps = video.fps;
  return std::make_unique<render::VideoSink>(*written, size.width, size.height, vo);
}

// The box of the robot over the logged ticks (render/framing.h) for the free camera; the
// plant is left at the initial pose it had.
render::Box replayFraming(render::LoggedRun& run) {
  mjData* d = run.plant().data();
  const mjModel* m = run.plant().model();
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq);
  const std::vector<mjtNum> mocap_pos(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  const std::vector<mjtNum> mocap_quat(d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
  render::RunFraming framing;
  framing.onStart(run.plant(), run.config());
  for (std::size_t r = 0; r < run.rows(); ++r) {
    run.applyRow(r);
    framing.onTick(run.plant(), run.tick(r));
  }
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(mocap_pos.begin(), mocap_pos.end(), d->mocap_pos);
  std::copy(mocap_quat.begin(), mocap_quat.end(), d->mocap_quat);
  return framing.box();
}

// The same calls the run made: the initial pose, then every logged tick, then the end.
long replayFrames(render::LoggedRun& run, render::RenderObserver* observer) {
  run.plant().refreshKinematics();  // the initial pose, as the run had it at onStart
  observer->onStart(run.plant(), run.config());
  for (std::size_t r = 0; r < run.rows(); ++r) {
    run.applyRow(r);
    observer->onTick(run.plant(), run.tick(r));
  }
  observer->onFinish(run.plant(), run.result());
  return observer->framesWritten();
}

int runReplayCommand(const ReplayArgs& a) {
  const FrameSize size = parseFrameSize(a.video.size);
  checkFps(a.video.fps);
  render::RenderSettings settings = renderSettings(a.video, size);  // checks --overlay
  checkRunDirectory(a.dir);
  const std::string out = a.out.empty() ? a.dir : a.out;
  checkReplayOut(out, a.dir);
  const std::unique_ptr<OutputLock> input_lock = lockRunDirForReading(a.dir);  // no render writes DIR meanwhile
  installMujocoHooks();
  render::LoggedRun run(a.dir, a.allow_large);
  const long frames = checkedFrameCount(run.config(), a.video.fps);
  if (!a.video.png) requireFfmpeg(out);
  std::optional<OutputLock> output_lock;
  if (!sameDirectory(out, a.dir)) output_lock.emplace(out);  // creates --out; a second vmsim is refused
  std::string written;
  const std::unique_ptr<render::FrameSink> sink = openReplaySink(out, a.video, size, &written);
  render::ProgressBar bar(a.quiet ? 0 : frames, "replay", a.quiet ? -1 : 2);
  if (a.video.camera == "free") settings.framing = replayFraming(run);
  render::RenderObserver observer(sink.get(), settings, &bar);
  const long drawn = replayFrames(run, &observer);
  sink->close();
  bar.finish();
  if (!a.quiet) {
    std::cout << "replay " << a.dir << ": " << run.rows() << " logged ticks -> " << drawn << " frames at "
              << formatNumber(a.video.fps) << " fps, " << size.width << "x" << size.height << " -> " << written << "\n";
  }
  return kExitOk;
}

int runExportCommand(const ExportArgs& a) {
  const double every = parseKeyInterval(a.every);
  checkRunDirectory(a.dir);
  checkOutputPath("--keyframes", a.keyframes, {});  // a directory or a vmsim output name: before any work
  const std::unique_ptr<OutputLock> lock = lockRunDirForReading(a.dir);
  render::LoggedRun run(a.dir, a.allow_large);
  checkOutputPath("--keyframes", a.keyframes, replayInputs(a.dir, run.config()));
  const KeyframesXml k = keyframesXml(run, every, a.dir, fs::path(a.keyframes).filename().string());
  writeFileAtomically(a.keyframes, k.xml);
  std::cout << "export " << a.dir << ": " << k.keys << " keyframes (nq = " << run.plant().model()->nq << ") -> "
            << a.keyframes << "\n";
  if (k.non_finite > 0) {
    std::cerr << "vmsim export: note: " << k.non_finite
              << " rows due a key have a non-finite state (the first at t = " << formatNumber(k.first_non_finite)
              << " s) and are left out: MuJoCo loads finite values only\n";
  }
  return kExitOk;
}

}  // namespace

CommandRunner addReplayCommand(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Render the video of a finished run from DIR/log.csv and DIR/config.effective.yaml without simulating "
      "again: OUT/video.mp4, the frames `vmsim render` draws for the same config (same --fps, --size, --camera)");
  cmd->add_option("dir", a->dir, "Run directory (the --out of `vmsim run` or `vmsim render`)")->required();
  cmd->add_option("--out", a->out, "Output directory (default: DIR; else one without another run's outputs)");
  addVideoOptions(cmd, &a->video);
  addAllowLargeFlag(cmd, &a->allow_large);
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return [a] { return guarded("replay", [a] { return runReplayCommand(*a); }); };
}

CommandRunner addExportCommand(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export a finished run's states (DIR/log.csv, DIR/config.effective.yaml) as MJCF keyframes: FILE is a "
      "<mujoco><keyframe> file to <include> in the model, one <key> (time, qpos, mocap pose) per --every seconds, "
      "for MuJoCo's own viewer (its key slider)");
  cmd->add_option("dir", a->dir, "Run directory (the --out of `vmsim run` or `vmsim render`)")->required();
  cmd->add_option("--keyframes", a->keyframes,
                  "Output MJCF file (never a file the export reads, nor one named as a vmsim output)")
      ->required();
  cmd->add_option("--every", a->every,
                  "Seconds between keys, finite, 0 to 1e6 (0: a key for every logged tick); the last row always")
      ->capture_default_str();
  addAllowLargeFlag(cmd, &a->allow_large);
  return [a] { return guarded("export", [a] { return runExportCommand(*a); }); };
}

}  // namespace vmsim::app
