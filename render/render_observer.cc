#include "render/render_observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/model/mujoco_model.h"

namespace vmsim::render {
namespace {

constexpr double kTimeEps = 1e-9;       // [s] tick time vs frame time comparisons
constexpr double kFrameEps = 1e-6;      // [frames] in the frame count rule
constexpr double kFramingMargin = 0.1;  // of the frame's half-width / half-height on every side

std::string formatNumbers(const std::vector<double>& v) {
  std::string text;
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%g", v[i]);
    if (i > 0) text += ", ";
    text += buf;
  }
  return v.size() > 1 ? "[" + text + "]" : text;
}

bool hasFreeJoint(const mjModel* m, int body) {
  for (int j = 0; j < m->body_jntnum[body]; ++j) {
    if (m->jnt_type[m->body_jntadr[body] + j] == mjJNT_FREE) return true;
  }
  return false;
}

}  // namespace

long renderFrameCount(double duration, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw std::invalid_argument("fps must be > 0, got " + std::to_string(fps));
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("sim.duration must be > 0 to render, got " + std::to_string(duration));
  }
  // Every i >= 0 with i / fps < duration (to a millionth of a frame).
  const double n = std::ceil(duration * fps - kFrameEps);
  return std::max(1L, static_cast<long>(n));
}

std::string defaultFollowBody(const mjModel* m, const Config& config, const Plant& plant) {
  if (plant.vehicle() != nullptr) {
    const char* n = mj_id2name(m, mjOBJ_BODY, plant.vehicle()->bodyId());
    if (n != nullptr && n[0] != '\0') return n;
    return config.vehicle.body;
  }
  for (int b = 1; b < m->nbody; ++b) {
    if (hasFreeJoint(m, b)) {
      const char* n = mj_id2name(m, mjOBJ_BODY, b);
      if (n != nullptr && n[0] != '\0') return n;
    }
  }
  if (!plant.armJointNames().empty()) {
    const int j = mj_name2id(m, mjOBJ_JOINT, plant.armJointNames().front().c_str());
    if (j >= 0) {
      int b = m->jnt_bodyid[j];
      if (m->body_parentid[b] > 0) b = m->body_parentid[b];
      const char* n = mj_id2name(m, mjOBJ_BODY, b);
      if (n != nullptr && n[0] != '\0') return n;
    }
  }
  throw std::invalid_argument(
      "camera 'follow': the model has no vehicle, free body or named arm base body to follow; "
      "use 'follow:<body>', 'free' or a model camera");
}

CameraSpec resolveCamera(const std::string& text, const Plant& plant, const Config& config) {
  const mjModel* m = plant.model();
  CameraSpec spec;
  try {
    spec = parseCameraSpec(text == "follow" ? "follow:" + defaultFollowBody(m, config, plant) : text);
    (void)makeCamera(m, spec);  // checks the body / camera name
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::invalid_argument("--camera '" + text + "': " + e.what() +
                                " (choices: free, follow, follow:<body>, <model camera>)");
  }
  return spec;
}

namespace {

// The direction to see a vehicle's arm from: across the arm's initial direction (azimuth =
// arm heading - 60 deg) from slightly above (floating base: -8 deg, the arm hangs under the
// hull) or from above (wheeled: -22 deg).
void vehicleViewAngles(const Plant& plant, double* azimuth, double* elevation) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int j0 = mj_name2id(m, mjOBJ_JOINT, plant.armJointNames().front().c_str());
  const int site = plant.siteId();
  const Eigen::Vector3d ee(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  const Eigen::Vector3d anchor(d->xanchor[3 * j0], d->xanchor[3 * j0 + 1], d->xanchor[3 * j0 + 2]);
  const Eigen::Vector3d dir = ee - anchor;
  const double heading = std::hypot(dir.x(), dir.y()) > 1e-6 ? std::atan2(dir.y(), dir.x()) * 180.0 / M_PI : 0.0;
  *azimuth = heading - 60.0;
  *elevation = plant.vehicle()->restsOnGround() ? -22.0 : -8.0;
}

}  // namespace

mjvCamera runFreeCamera(const Plant& plant, const Config& config, double aspect, const Box* run_box) {
  const bool planar = config.task == TaskSpace::Planar;
  double azimuth = planar ? 90.0 : 135.0;
  double elevation = planar ? -65.0 : -25.0;
  if (plant.vehicle() != nullptr && !plant.armJointNames().empty()) vehicleViewAngles(plant, &azimuth, &elevation);
  Box box;
  if (run_box != nullptr) {
    box = *run_box;
  } else {
    box = targetPathBox(config);
    box.add(robotBox(plant.model(), plant.data(), targetBody(plant)));
  }
  return fitCamera(plant.model(), box, azimuth, elevation, aspect, kFramingMargin);
}

bool needsRenderFloor(const Plant& plant) {
  const mjModel* m = plant.model();
  if (plant.vehicle() != nullptr) return false;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE) return false;
  }
  return true;
}

OverlayMode parseOverlayMode(const std::string& text) {
  if (text == "full") return OverlayMode::kFull;
  if (text == "compact") return OverlayMode::kCompact;
  if (text == "none") return OverlayMode::kNone;
  throw std::invalid_argument("--overlay '" + text + "': allowed: full, compact, none");
}

const char* toString(OverlayMode mode) {
  switch (mode) {
    case OverlayMode::kFull: return "full";
    case OverlayMode::kCompact: return "compact";
    case OverlayMode::kNone: return "none";
  }
  return "full";
}

int compactFontScale(int height) {
  if (height <= 500) return mjFONTSCALE_50;
  if (height <= 900) return mjFONTSCALE_100;
  if (height <= 1400) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

std::vector<std::pair<std::string, std::string>> compactOverlay(double t, double pos_err) {
  char time_text[48];
  char err_text[48];
  std::snprintf(time_text, sizeof(time_text), "t %.3f s", t);
  std::snprintf(err_text, sizeof(err_text), "error %.4f m", pos_err);
  return {{time_text, err_text}};
}

std::vector<std::pair<std::string, std::string>> experimentOverlay(const Config& config, double t, double pos_err,
                                                                   double ori_err) {
  const ControllerConfig& c = config.controller;
  std::string method = toString(c.method);
  if (c.method == SolverMethod::Dls || c.method == SolverMethod::Wdls) {
    char buf[48];
    std::snprintf(buf, sizeof(buf), " (lambda %g)", c.solver.damping);
    method += buf;
  }
  std::vector<std::pair<std::string, std::string>> lines =
      runOverlay(t, pos_err, "K = " + formatNumbers(c.gain) + " 1/s", method);
  if (config.task == TaskSpace::Pose) {
    char buf[48];
    std::snprintf(buf, sizeof(buf), "%.4f rad", ori_err);
    lines.insert(lines.begin() + 2, {"ori error", buf});
  }
  lines.emplace_back("feedforward", c.open_loop ? "open loop" : (c.feedforward ? "on" : "off"));
  return lines;
}

RenderObserver::RenderObserver(FrameSink* sink, RenderSettings settings, ProgressBar* progress)
    : sink_(sink), settings_(std::move(settings)), progress_(progress) {
  if (sink_ == nullptr) throw std::invalid_argument("RenderObserver: no frame sink");
  if (sink_->width() != settings_.width || sink_->height() != settings_.height) {
    throw std::invalid_argument("RenderObserver: sink is " + std::to_string(sink_->width()) + "x" +
                                std::to_string(sink_->height()) + ", frames are " + std::to_string(settings_.width) +
                                "x" + std::to_string(settings_.height));
  }
  if (!(settings_.fps > 0.0)) {
    throw std::invalid_argument("fps must be > 0, got " + std::to_string(settings_.fps));
  }
  // mju_error must throw (not exit) before any mjr_ call.
  installMujocoHooks();
}

RenderObserver::~RenderObserver() {
  renderer_.reset();
  if (data_ != nullptr) mj_deleteData(data_);
}

void RenderObserver::onStart(const Plant& plant, const Config& config) {
  config_ = &config;
  model_ = plant.model();
  duration_ = config.sim.duration;
  frames_total_ = renderFrameCount(duration_, settings_.fps);
  frames_written_ = 0;
  have_state_ = false;

  SceneOptions so;
  so.width = settings_.width;
  so.height = settings_.height;
  so.msaa_samples = settings_.msaa_samples;
  so.shadows = settings_.shadows;
  so.reflections = settings_.reflections;
  so.camera = resolveCamera(settings_.camera, plant, config);
  so.trail_points = std::max(2, static_cast<int>(std::lround(settings_.trail_seconds * settings_.fps)));
  const Box* run_box = settings_.framing ? &*settings_.framing : nullptr;
  const mjvCamera camera =
      so.camera.mode == CameraMode::kFree
          ? runFreeCamera(plant, config, static_cast<double>(so.width) / static_cast<double>(so.height), run_box)
          : makeCamera(model_, so.camera);
  if (settings_.overlay == OverlayMode::kCompact) {
    so.fontscale = compactFontScale(so.height);
    so.overlay_grid = mjGRID_BOTTOMLEFT;
  }
  if (needsRenderFloor(plant)) setFloor(plant, run_box, &so);
  // Pose axes a constant share of the picture: 12% of the viewing distance (0.24 m at 2 m).
  so.axes_length = 0.12 * camera.distance;
  renderer_ = std::make_unique<SceneRenderer>(model_, so);
  if (so.camera.mode == CameraMode::kFree) renderer_->camera() = camera;
  if (data_ != nullptr) mj_deleteData(data_);
  data_ = mj_makeData(model_);
  qpos_.assign(static_cast<std::size_t>(model_->nq), 0.0);
  mocap_pos_.assign(static_cast<std::size_t>(3 * model_->nmocap), 0.0);
  mocap_quat_.assign(static_cast<std::size_t>(4 * model_->nmocap), 0.0);
  copyState(plant);
}

void RenderObserver::setFloor(const Plant& plant, const Box* run_box, SceneOptions* so) {
  Box box = run_box != nullptr ? *run_box : robotBox(model_, plant.data(), targetBody(plant));
  if (box.empty()) box.add(Eigen::Vector3d::Zero());
  const Eigen::Vector3d size = box.hi - box.lo;
  const double extent = std::max({size.x(), size.y(), size.z(), 0.2});
  so->floor = true;
  so->floor_z = std::min(0.0, box.lo.z());
  so->floor_center[0] = box.center().x();
  so->floor_center[1] = box.center().y();
  so->floor_half = 3.0 * extent;
  // grid lines 0.1, 0.25, 0.5 or 1 m (times a power of ten) apart, about 12 across the floor
  const double raw = 2.0 * so->floor_half / 12.0;
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  so->floor_spacing =
      raw / p10 < 2.0 ? p10 : (raw / p10 < 4.0 ? 2.5 * p10 : (raw / p10 < 7.0 ? 5.0 * p10 : 10.0 * p10));
}

void RenderObserver::copyState(const Plant& plant) {
  // Raw positions only (a few hundred bytes); the kinematics run when a frame needs them.
  const mjModel* m = model_;
  const mjData* src = plant.data();
  std::copy(src->qpos, src->qpos + m->nq, qpos_.begin());
  std::copy(src->mocap_pos, src->mocap_pos + 3 * m->nmocap, mocap_pos_.begin());
  std::copy(src->mocap_quat, src->mocap_quat + 4 * m->nmocap, mocap_quat_.begin());
  time_ = src->time;
  data_stale_ = true;
}

void RenderObserver::updateDrawData() {
  if (!data_stale_) return;
  const mjModel* m = model_;
  std::copy(qpos_.begin(), qpos_.end(), data_->qpos);
  std::copy(mocap_pos_.begin(), mocap_pos_.end(), data_->mocap_pos);
  std::copy(mocap_quat_.begin(), mocap_quat_.end(), data_->mocap_quat);
  data_->time = time_;
  // What mjv_updateScene reads: body/geom/site poses, subtree COMs (tracking camera),
  // camera and light poses, tendon paths.
  mj_kinematics(m, data_);
  mj_comPos(m, data_);
  mj_camlight(m, data_);
  mj_tendon(m, data_);
  data_stale_ = false;
}

void RenderObserver::renderOne() {
  if (new_state_) {
    renderer_->pushTrailPoint(state_ee_);
    new_state_ = false;
  }
  updateDrawData();
  renderer_->setTarget(state_target_);
  if (config_->task == TaskSpace::Pose) renderer_->setFrameAxes(state_target_, state_target_R_, state_ee_, state_ee_R_);
  switch (settings_.overlay) {
    case OverlayMode::kFull:
      renderer_->setOverlay(experimentOverlay(*config_, state_t_, state_pos_err_, state_ori_err_));
      break;
    case OverlayMode::kCompact: renderer_->setOverlay(compactOverlay(state_t_, state_pos_err_)); break;
    case OverlayMode::kNone: break;
  }
  sink_->write(renderer_->render(data_));
  ++frames_written_;
  if (progress_ != nullptr) progress_->update(frames_written_);
}

void RenderObserver::renderDueFrames(double upto_t, bool inclusive) {
  while (frames_written_ < frames_total_) {
    const double ti = frameTime(frames_written_, settings_.fps);
    if (inclusive ? ti > upto_t + kTimeEps : ti >= upto_t - kTimeEps) break;
    renderOne();
  }
}

void RenderObserver::onTick(const Plant& plant, const TickRecord& tick) {
  if (!renderer_) return;
  // Frames before this tick show the held (previous) tick's state.
  if (have_state_) renderDueFrames(tick.t, false);
  copyState(plant);
  state_t_ = tick.t;
  state_pos_err_ = tick.pos_err;
  state_ori_err_ = tick.ori_err;
  state_target_ = tick.target.p;
  state_ee_ = tick.ee.p;
  state_target_R_ = tick.target.R;
  state_ee_R_ = tick.ee.R;
  have_state_ = true;
  new_state_ = true;
  renderDueFrames(tick.t, true);
}

void RenderObserver::onFinish(const Plant&, const RunResult& result) {
  if (!renderer_ || !have_state_ || result.status != RunStatus::Ok) return;
  // The last tick may fall short of a frame time (duration not a multiple of the control
  // period): hold the last state up to the end.
  while (frames_written_ < frames_total_) renderOne();
}

}  // namespace vmsim::render
