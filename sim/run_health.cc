#include "sim/run_health.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/model/drive_plan.h"
#include "sim/model/kinematic_chain.h"
#include "sim/model/mujoco_model.h"

namespace vmsim {

namespace {

// Whether body b lies in the subtree of `root` (b itself included).
bool inSubtree(const mjModel* m, int b, int root) {
  for (; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

std::string geomLabel(const mjModel* m, int g) {
  const char* gn = mj_id2name(m, mjOBJ_GEOM, g);
  const std::string body = bodyName(m, m->geom_bodyid[g]);
  return gn && *gn ? "geom '" + std::string(gn) + "' (body '" + body + "')" : "a geom of body '" + body + "'";
}

std::string seconds(double s) {
  std::ostringstream o;
  o.precision(3);
  o << s << " s";
  return o.str();
}

}  // namespace

void RunHealth::Stretch::sample(bool on, double t, double dt) {
  if (!on) {
    start = -1;
    return;
  }
  ++ticks;
  if (start < 0) start = t;
  longest = std::max(longest, t - start + dt);
}

RunHealth::RunHealth(const Plant& plant, const Config& config)
    : dt_(config.sim.timestep * config.sim.control_every),
      dynamic_(config.sim.mode == SimMode::Dynamic),
      settle_threshold_(config.settle_threshold),
      torque_limit_(config.low_level.torque_limit),
      dof_names_(plant.dofNames()),
      measured_(Eigen::VectorXd::Zero(plant.nzeta())) {
  const mjModel* m = plant.model();
  const Vehicle* vehicle = plant.vehicle();
  const int root = vehicle ? vehicle->bodyId() : m->jnt_bodyid[plant.armJointIds().front()];
  robot_body_.assign(static_cast<size_t>(m->nbody), 0);
  wheel_body_.assign(static_cast<size_t>(m->nbody), 0);
  for (int b = 1; b < m->nbody; ++b) robot_body_[static_cast<size_t>(b)] = inSubtree(m, b, root);
  arm_body_.assign(static_cast<size_t>(m->nbody), 0);
  const int arm_root = m->jnt_bodyid[plant.armJointIds().front()];
  for (int b = 1; b < m->nbody; ++b) arm_body_[static_cast<size_t>(b)] = inSubtree(m, b, arm_root);
  if (vehicle) {
    for (int j : vehicle->ownJoints()) {
      if (m->jnt_type[j] == mjJNT_HINGE) wheel_body_[static_cast<size_t>(m->jnt_bodyid[j])] = 1;
    }
    wheeled_ = vehicle->restsOnGround();
  }
  if (const DrivePlan* plan = plant.drivePlan()) {
    torque_loop_ = !plan->use_actuators || std::find(plan->joint_kind.begin(), plan->joint_kind.end(),
                                                     ActuatorKind::Motor) != plan->joint_kind.end();
    for (int a : plan->joint_actuator) {
      if (a >= 0) driven_actuators_.push_back(a);
    }
  }
  for (int a : plant.vehicleActuators()) driven_actuators_.push_back(a);
}

void RunHealth::sampleTick(const Plant& plant, double t, const Eigen::VectorXd* zeta_held) {
  ++ticks_;
  if (!dynamic_) return;  // kinematic mode: the command is the motion; contacts are not computed
  if (zeta_held) sampleLoops(plant, t, *zeta_held);
  sampleContacts(plant, t);
  sampleSaturation(plant, t);
}

void RunHealth::sampleLoops(const Plant& plant, double t, const Eigen::VectorXd& zeta_held) {
  const mjData* d = plant.data();
  const int nnu = plant.nnu();
  if (nnu > 0) plant.vehicle()->measuredNu(d, measured_.head(nnu));
  const std::vector<int>& adr = plant.armDofAddresses();
  for (size_t i = 0; i < adr.size(); ++i) measured_[nnu + static_cast<Eigen::Index>(i)] = d->qvel[adr[i]];
  bool off = false;
  for (Eigen::Index i = 0; i < measured_.size(); ++i) {
    const double dev = std::abs(measured_[i] - zeta_held[i]);
    if (dev <= kLoopRelative * std::abs(zeta_held[i]) + kLoopFloor) continue;
    off = true;
    if (dev > loop_.worst) {
      loop_.worst = dev;
      loop_.worst_t = t;
      loop_.worst_dof = static_cast<int>(i);
    }
  }
  loop_.sample(off, t, dt_);
}

void RunHealth::sampleContacts(const Plant& plant, double t) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  bool unmodelled = false;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& k = d->contact[c];
    const int b1 = m->geom_bodyid[k.geom1], b2 = m->geom_bodyid[k.geom2];
    const bool r1 = robot_body_[static_cast<size_t>(b1)], r2 = robot_body_[static_cast<size_t>(b2)];
    if (!r1 && !r2) continue;  // the world's own
    const size_t robot = static_cast<size_t>(r1 ? b1 : b2);
    if (r1 != r2 && wheel_body_[robot] != 0) continue;                      // a wheel on the ground
    if (r1 != r2 && wheeled_ && k.dim == 1 && !arm_body_[robot]) continue;  // a frictionless caster carries weight only
    if (!unmodelled && contact_geom_ < 0) {
      contact_geom_ = r1 ? k.geom1 : k.geom2;
      contact_other_ = r1 ? k.geom2 : k.geom1;
      contact_.worst_t = t;
    }
    unmodelled = true;
    if (wheeled_ && r1 != r2 && k.dim > 1 && k.friction[0] > 0.05) caster_drag_ = true;
  }
  contact_.sample(unmodelled, t, dt_);
}

void RunHealth::sampleSaturation(const Plant& plant, double t) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  bool saturated = false;
  for (int a : driven_actuators_) {
    if (!m->actuator_ctrllimited[a]) continue;
    const double lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
    const double eps = 1e-9 * std::max(hi - lo, 1e-300);
    if (d->ctrl[a] <= lo + eps || d->ctrl[a] >= hi - eps) {
      saturated = true;
      saturation_.worst_dof = a;
    }
  }
  if (torque_loop_) {
    for (int v : plant.armDofAddresses()) {
      if (std::abs(d->qfrc_applied[v]) >= torque_limit_ * (1 - 1e-12)) saturated = true;
    }
  }
  if (saturated && saturation_.worst_t == 0) saturation_.worst_t = t;
  saturation_.sample(saturated, t, dt_);
}

std::string RunHealth::dofName(int i) const {
  return i >= 0 && i < static_cast<int>(dof_names_.size()) ? dof_names_[static_cast<size_t>(i)] : "?";
}

std::vector<RunWarning> RunHealth::warnings(const Plant& plant, const TrackingSummary& metrics) const {
  const mjModel* m = plant.model();
  std::vector<RunWarning> out;
  std::ostringstream o;
  o.precision(4);
  if (metrics.ticks > 0 && std::isnan(metrics.settle_time)) {
    o << "the end-effector error never stayed below metrics.settle_threshold = " << settle_threshold_ << " m (final "
      << metrics.final_position_error << " m, max " << metrics.max_position_error << " m)";
    out.push_back({"not_settled", o.str()});
  }
  if (loop_.longest > kLoopSeconds) {
    o.str("");
    o << "the low-level velocity loop of " << dofName(loop_.worst_dof) << " did not follow its command: off by up to "
      << loop_.worst << " (rad/s or m/s) at t = " << seconds(loop_.worst_t) << ", off for " << seconds(loop_.longest)
      << " in a row (off: |measured - commanded| > " << kLoopRelative * 100 << "% of the command + " << kLoopFloor
      << ", for more than " << seconds(kLoopSeconds) << ")";
    out.push_back({"velocity_loop", o.str()});
  }
  if (contact_.ticks > kContactTicks) {
    o.str("");
    o << "contacts the controller does not model at " << contact_.ticks << " of " << ticks_
      << " control ticks: " << geomLabel(m, contact_geom_) << " touched " << geomLabel(m, contact_other_)
      << " first at t = " << seconds(contact_.worst_t);
    if (caster_drag_) {
      o << "; a geom of the wheeled base other than its wheels drags on the ground with friction (a caster): give it "
           "condim=\"1\" (frictionless) so that the wheels alone carry the motion";
    }
    out.push_back({"contact", o.str()});
  }
  const bool long_saturation = saturation_.longest > kSaturationSeconds;
  if (long_saturation || static_cast<double>(saturation_.ticks) > kSaturationFraction * static_cast<double>(ticks_)) {
    o.str("");
    o << "actuators at their limits at " << saturation_.ticks << " of " << ticks_ << " control ticks (longest "
      << seconds(saturation_.longest) << " in a row, first at t = " << seconds(saturation_.worst_t) << ")";
    if (saturation_.worst_dof >= 0)
      o << ", e.g. '" << actuatorName(m, saturation_.worst_dof) << "' at its ctrlrange end";
    else
      o << ", the joint torque at low_level.torque_limit = " << torque_limit_;
    o << ": the command asks for more than they give";
    out.push_back({"saturation", o.str()});
  }
  return out;
}

}  // namespace vmsim
