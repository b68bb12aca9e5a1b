// A RunObserver that renders a run into a FrameSink (MP4 / PNG sequence): frames at
// t_i = i / fps, i = 0 .. N-1, N = renderFrameCount(duration, fps) = ceil(duration * fps - 1e-6)
// (at least 1; 10 s at 30 fps = 300 frames). Frame i shows the latest control tick t_k <= t_i
// (sample and hold); a run that diverges or is cancelled ends its video at its last tick.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "render/camera.h"
#include "render/frame_sink.h"
#include "render/framing.h"
#include "render/progress_bar.h"
#include "render/scene_renderer.h"
#include "sim/experiment.h"

namespace vmsim::render {

// N above; throws std::invalid_argument for fps <= 0 or a non-positive/non-finite duration.
long renderFrameCount(double duration, double fps);

// t_i = i / fps [s].
inline double frameTime(long i, double fps) { return static_cast<double>(i) / fps; }

// The body `--camera follow` tracks: the config's vehicle body when it has a vehicle, else
// the model's first body with a free joint, else the arm's base (the parent of the first arm
// joint's body, or that body itself when its parent is the world).
std::string defaultFollowBody(const mjModel* m, const Config& config, const Plant& plant);

// Camera text as the CLI takes it: "free", "follow" (defaultFollowBody), "follow:<body>" or a
// model camera name. Throws std::invalid_argument naming the valid choices.
CameraSpec resolveCamera(const std::string& text, const Plant& plant, const Config& config);

// The free camera for a run: a fixed camera (render/framing.h, fitCamera) that sees `run_box`
// (the robot over the whole run and the target's path, RunFraming) with a 10% margin on every
// side; without a run box, the robot at the plant's current (initial) pose and the target's
// path sampled over the run. Seen from azimuth 135 deg (the arm from its front-left) and
// elevation -25 deg; configs whose task is planar (the arm in the xy plane) from azimuth 90,
// elevation -65 deg (x to the right, y up the picture); with a vehicle, across the arm's
// initial direction (azimuth = arm heading - 60 deg) from slightly above (floating base:
// -8 deg, the arm hangs under the hull) or from above (wheeled: -22 deg). Uses the model's
// fovy; `aspect` = width / height.
mjvCamera runFreeCamera(const Plant& plant, const Config& config, double aspect, const Box* run_box = nullptr);

// What the frames say in text (--overlay):
//   full     every line of experimentOverlay(), top-left, its font scaled with the frame height
//            (150% at 480 px);
//   compact  one line, time and position error, in the bottom-left corner in a small font
//            (compactFontScale: about 1/30 of the frame height), so it never covers the middle of the frame;
//   none     no text.
enum class OverlayMode { kFull, kCompact, kNone };
// "full", "compact" or "none"; throws std::invalid_argument "--overlay 'X': allowed: full, compact, none".
OverlayMode parseOverlayMode(const std::string& text);
const char* toString(OverlayMode mode);
// mjFONTSCALE_* of the compact overlay for a frame `height` px high.
int compactFontScale(int height);
// The compact overlay's line: {"t 1.250 s", "error 0.0031 m"}.
std::vector<std::pair<std::string, std::string>> compactOverlay(double t, double pos_err);

// The overlay of one frame: time [s], position error [m], orientation error [rad] (pose
// tasks), gains K [1/s], method (and damping), feedforward on/off.
std::vector<std::pair<std::string, std::string>> experimentOverlay(const Config& config, double t, double pos_err,
                                                                   double ori_err);

struct RenderSettings {
  int width = 640;              // [px]; must equal the sink's size
  int height = 480;             // [px]
  double fps = 30.0;            // frames per second of the output
  std::string camera = "free";  // see resolveCamera()
  bool shadows = true;
  bool reflections = true;
  int msaa_samples = 4;
  double trail_seconds = 5.0;  // [s] of end-effector trail kept (one point per new frame state)
  OverlayMode overlay = OverlayMode::kFull;
  // The robot's box over the whole run (RunFraming) for the free camera; unset: the initial pose.
  std::optional<Box> framing;
};

// Whether a render of this model gets the render-only floor (SceneOptions::floor): a fixed-base
// model (no vehicle) without a plane geom of its own, such as a URDF arm.
bool needsRenderFloor(const Plant& plant);

// Renders each frame at the frame times into `sink` (not owned; width/height must match).
// The scene is drawn from a private mjData holding a copy of the plant's positions (qpos,
// mocap) with its own kinematics, so the run itself is untouched: a render run logs exactly what `vmsim run` logs.
// `progress` (optional, not owned) is updated with the number of frames written.
class RenderObserver : public RunObserver {
 public:
  RenderObserver(FrameSink* sink, RenderSettings settings, ProgressBar* progress = nullptr);
  ~RenderObserver() override;
  RenderObserver(const RenderObserver&) = delete;
  RenderObserver& operator=(const RenderObserver&) = delete;

  // Builds the renderer for the plant's model: throws std::invalid_argument for a bad
  // camera, std::runtime_error if OSMesa fails. Frame 0 comes with the first tick.
  void onStart(const Plant& plant, const Config& config) override;
  void onTick(const Plant& plant, const TickRecord& tick) override;
  // Renders the frames still due (t_i < duration) with the last state when the run ended Ok.
  void onFinish(const Plant& plant, const RunResult& result) override;

  long framesWritten() const { return frames_written_; }
  long framesExpected() const { return frames_total_; }
  // The renderer (after onStart), e.g. for its camera.
  SceneRenderer* renderer() { return renderer_.get(); }
  // The duration [s] of the run being rendered and the frame rule's N for it.
  double duration() const { return duration_; }

 private:
  void copyState(const Plant& plant);
  void setFloor(const Plant& plant, const Box* run_box, SceneOptions* so);
  void updateDrawData();
  void renderDueFrames(double upto_t, bool inclusive);
  void renderOne();

  FrameSink* sink_;
  RenderSettings settings_;
  ProgressBar* progress_;
  const Config* config_ = nullptr;
  const mjModel* model_ = nullptr;
  mjData* data_ = nullptr;  // private mjData the frames are drawn from
  // The held tick's positions (copied every tick; moved into data_ when a frame is drawn).
  std::vector<mjtNum> qpos_, mocap_pos_, mocap_quat_;
  double time_ = 0;
  bool data_stale_ = true;
  std::unique_ptr<SceneRenderer> renderer_;
  double duration_ = 0;
  long frames_total_ = 0;
  long frames_written_ = 0;
  bool have_state_ = false;
  bool new_state_ = false;  // state changed since the last rendered frame (trail point due)
  // The held tick's values for the overlay and decorations.
  double state_t_ = 0, state_pos_err_ = 0, state_ori_err_ = 0;
  Eigen::Vector3d state_target_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d state_ee_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d state_target_R_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d state_ee_R_ = Eigen::Matrix3d::Identity();
};

}  // namespace vmsim::render
