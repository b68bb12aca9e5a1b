#include "render/render_observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/control/target.h"
#include "sim/model/mujoco_model.h"

namespace vmsim::render {
namespace {

constexpr double kTimeEps = 1e-9;   // [s] tick time vs frame time comparisons
constexpr double kFrameEps = 1e-6;  // [frames] in the frame count rule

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

// The distance [m] at which a sphere of `radius` fills the narrower field of view, 10% margin.
double fitDistance(const mjModel* m, double radius, double aspect) {
  const double half_v = 0.5 * m->vis.global.fovy * M_PI / 180.0;
  const double half_h = std::atan(std::max(aspect, 1e-3) * std::tan(half_v));
  return 1.1 * radius / std::sin(std::min(half_v, half_h));
}

// The arm seen from its side, riding with the vehicle: a tracking camera on the first arm
// joint's body (lookat = the arm's centre of mass), at the distance that fits the arm's reach
// (its geoms at the initial pose around their centre), looking across the arm's initial
// direction (azimuth = arm heading - 60 deg) from slightly above (floating base: -8 deg, the
// arm hangs under the hull) or from above (wheeled: -22 deg).
mjvCamera vehicleArmCamera(const Plant& plant, double aspect) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int j0 = mj_name2id(m, mjOBJ_JOINT, plant.armJointNames().front().c_str());
  const int arm_body = m->jnt_bodyid[j0];
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> radii;
  for (int g = 0; g < m->ngeom; ++g) {
    int b = m->geom_bodyid[g];
    while (b > 0 && b != arm_body) b = m->body_parentid[b];
    if (b != arm_body) continue;
    pts.emplace_back(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    radii.push_back(std::min(static_cast<double>(m->geom_rbound[g]), 0.5));
  }
  const int site = plant.siteId();
  const Eigen::Vector3d ee(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  const Eigen::Vector3d anchor(d->xanchor[3 * j0], d->xanchor[3 * j0 + 1], d->xanchor[3 * j0 + 2]);
  pts.push_back(ee);
  radii.push_back(0.05);
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : pts) center += p;
  center /= static_cast<double>(pts.size());
  // The arm can swing around its first joint: frame its reach from there.
  double reach = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) reach = std::max(reach, (pts[i] - anchor).norm() + radii[i]);
  mjvCamera cam;
  mjv_defaultFreeCamera(m, &cam);
  cam.type = mjCAMERA_TRACKING;
  cam.trackbodyid = arm_body;  // lookat = the arm's centre of mass, wherever the vehicle is
  for (int a = 0; a < 3; ++a) cam.lookat[a] = center[a];
  const Eigen::Vector3d dir = ee - anchor;
  const double heading = std::hypot(dir.x(), dir.y()) > 1e-6 ? std::atan2(dir.y(), dir.x()) * 180.0 / M_PI : 0.0;
  cam.azimuth = heading - 60.0;
  // a hull in open water seen from nearly level, a base on the ground from above
  cam.elevation = plant.vehicle()->restsOnGround() ? -22.0 : -8.0;
  cam.distance = fitDistance(m, std::max(0.75 * reach, 0.2), aspect);
  return cam;
}

}  // namespace

mjvCamera runFreeCamera(const Plant& plant, const Config& config, double aspect) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  if (plant.vehicle() != nullptr && !plant.armJointNames().empty()) return vehicleArmCamera(plant, aspect);
  const int target_body =
      plant.targetMocapId() >= 0
          ? static_cast<int>(std::find(m->body_mocapid, m->body_mocapid + m->nbody, plant.targetMocapId()) -
                             m->body_mocapid)
          : -1;
  // Points to frame, with a radius each: the moving bodies' geoms at the initial pose and
  // the target's path over the run.
  std::vector<std::pair<Eigen::Vector3d, double>> pts;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0 || b == target_body || m->geom_type[g] == mjGEOM_PLANE) continue;
    pts.emplace_back(Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]),
                     std::min(static_cast<double>(m->geom_rbound[g]), 1.0));
  }
  const Target target(config.target);
  const int samples = 200;
  for (int i = 0; i <= samples; ++i) {
    const double t = config.sim.duration * static_cast<double>(i) / samples;
    pts.emplace_back(target.at(t).p, 0.05);
  }
  Eigen::Vector3d lo = pts.front().first, hi = pts.front().first;
  for (const auto& [p, r] : pts) {
    lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
  }
  const Eigen::Vector3d center = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const auto& [p, r] : pts) radius = std::max(radius, (p - center).norm() + r);
  radius = std::max(radius, 0.2);

  mjvCamera cam;
  mjv_defaultFreeCamera(m, &cam);
  for (int a = 0; a < 3; ++a) cam.lookat[a] = center[a];
  const bool planar = config.task == TaskSpace::Planar;
  cam.azimuth = planar ? 90.0 : 135.0;
  cam.elevation = planar ? -65.0 : -25.0;
  cam.distance = fitDistance(m, radius, aspect);
  return cam;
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
  const mjvCamera camera =
      so.camera.mode == CameraMode::kFree
          ? runFreeCamera(plant, config, static_cast<double>(so.width) / static_cast<double>(so.height))
          : makeCamera(model_, so.camera);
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
  renderer_->setOverlay(experimentOverlay(*config_, state_t_, state_pos_err_, state_ori_err_));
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
