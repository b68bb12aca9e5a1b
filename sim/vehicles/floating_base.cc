#include "sim/vehicles/floating_base.h"

#include <algorithm>
#include <cmath>

#include "core/config/config_error.h"
#include "core/kinematics/floating_base_kinematics.h"

namespace vmsim {
namespace {

std::string namesText(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

FloatingBase::FloatingBase(const mjModel* m, const VehicleConfig& v, SimMode mode)
    : Vehicle(m, v, mode, VehicleType::Floating,
              {{"u", "surge", "m/s"},
               {"v", "sway", "m/s"},
               {"w", "heave", "m/s"},
               {"p", "roll_rate", "rad/s"},
               {"q", "pitch_rate", "rad/s"},
               {"r", "yaw_rate", "rad/s"}},
              "measured body twist of the vehicle (body frame)"),
      thrusters_(readThrusters(m, body_id_)) {
  const std::array<bool, 6> commanded = commandedDofs(v, mode);
  for (int i = 0; i < 6; ++i) {
    if (commanded[static_cast<size_t>(i)]) dof_index_.push_back(i);
  }
  all_six_ = dof_index_.size() == 6;
  keepDofs(dof_index_);
  if (!v.thruster_weights.empty() && static_cast<int>(v.thruster_weights.size()) != thrusters_.size()) {
    throw KeyError("vehicle.thruster_weights", "expected " + std::to_string(thrusters_.size()) +
                                                   " weights, one per thruster (" + namesText(thrusters_.names) +
                                                   "), got " + std::to_string(v.thruster_weights.size()));
  }
  hydrostatics_ = v.hydrostatics();
  if (hydrostatics_ && !(m->opt.density > 0)) {
    throw KeyError(v.buoyancy_volume > 0 ? "vehicle.buoyancy.volume" : "vehicle.buoyancy.center",
                   "vehicle.buoyancy needs a fluid: the model's <option density=\"...\"> is 0");
  }
  if (hydrostatics_) hull_ = hullBuoyancy(m, body_id_, v.buoyancy_volume, v.buoyancy_center);
  if (mode != SimMode::Dynamic) return;
  VelocityLoopSettings s;
  s.kv = v.kv;
  s.ki = v.ki;
  s.weights = v.thruster_weights;
  s.time_constant = v.thruster_time_constant;
  s.commanded = commanded;
  controller_ = std::make_unique<VehicleVelocityController>(m, dofadr_, thrusters_, s);
}

// vehicle.dofs, or the DOFs B actuates (all six without thrusters). Dynamic mode: each
// commanded DOF must be actuated. Throws KeyError.
std::array<bool, 6> FloatingBase::commandedDofs(const VehicleConfig& v, SimMode mode) const {
  std::array<bool, 6> c{};
  c.fill(thrusters_.size() == 0);
  if (thrusters_.size() > 0) c = thrusters_.actuated;
  if (!v.dofs.empty()) {
    c.fill(false);
    for (const std::string& name : v.dofs) {
      for (int i = 0; i < 6; ++i) c[static_cast<size_t>(i)] = c[static_cast<size_t>(i)] || name == kWrenchDofNames[i];
    }
  }
  if (mode != SimMode::Dynamic) return c;
  const char* key = v.dofs.empty() ? "vehicle.type" : "vehicle.dofs";
  if (thrusters_.size() == 0) {
    throw KeyError(key, "floating base '" + v.body +
                            "' has no thrusters; add <motor site=\"S\" gear=\"...\"/> actuators on sites S of the "
                            "vehicle body");
  }
  for (int i = 0; i < 6; ++i) {
    if (c[static_cast<size_t>(i)] && !thrusters_.actuated[static_cast<size_t>(i)]) {
      throw KeyError(key, std::string("the thrusters of '") + v.body + "' cannot produce a pure " + kWrenchDofNames[i] +
                              " wrench (B actuates " + thrusters_.actuatedText() +
                              "); command only those with vehicle.dofs, or add thrusters");
    }
  }
  if (std::none_of(c.begin(), c.end(), [](bool b) { return b; })) {
    throw KeyError(key, "floating base '" + v.body + "': its thrusters actuate no DOF on its own (B actuates none)");
  }
  return c;
}

bool FloatingBase::turnsFreely() const {
  const auto has = [this](int i) { return std::find(dof_index_.begin(), dof_index_.end(), i) != dof_index_.end(); };
  return has(3) && has(4) && has(5);
}

void FloatingBase::columns(const mjData* d, const Eigen::Vector3d& p_ee, Eigen::Ref<Matrix6Xd> J) const {
  if (all_six_) {
    J = floatingBaseColumns(rotation(d), position(d), p_ee);
    return;
  }
  const Matrix6d full = floatingBaseColumns(rotation(d), position(d), p_ee);
  for (size_t c = 0; c < dof_index_.size(); ++c) J.col(static_cast<Eigen::Index>(c)) = full.col(dof_index_[c]);
}

void FloatingBase::measuredNu(const mjData* d, Eigen::Ref<Eigen::VectorXd> nu) const {
  if (all_six_) {
    bodyTwist(d, rotation(d), nu);
    return;
  }
  Vector6d full;
  bodyTwist(d, rotation(d), full);
  for (size_t c = 0; c < dof_index_.size(); ++c) nu(static_cast<Eigen::Index>(c)) = full(dof_index_[c]);
}

void FloatingBase::bodyTwist(const mjData* d, const Eigen::Matrix3d& R, Eigen::Ref<Eigen::VectorXd> nu) const {
  const mjtNum* v = d->qvel + dofadr_;
  nu.head<3>() = R.transpose() * Eigen::Vector3d(v[0], v[1], v[2]);  // world -> body
  nu.tail<3>() = Eigen::Vector3d(v[3], v[4], v[5]);                  // already body frame
}

void FloatingBase::integrateKinematic(const mjModel*, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu_dofs,
                                      double dt) {
  Vector6d nu = Vector6d::Zero();  // the DOFs not commanded do not move
  for (size_t c = 0; c < dof_index_.size(); ++c) nu(dof_index_[c]) = nu_dofs(static_cast<Eigen::Index>(c));
  Eigen::Matrix3d R = rotation(d);
  Eigen::Vector3d p = position(d);
  const Eigen::Vector3d v_b = nu.head<3>(), w_b = nu.tail<3>();
  integrateBodyTwist(v_b, w_b, dt, &R, &p);
  setPose(d, p, R);
  const Eigen::Vector3d v_world = R * v_b;
  for (int k = 0; k < 3; ++k) {
    d->qvel[dofadr_ + k] = v_world[k];
    d->qvel[dofadr_ + 3 + k] = w_b[k];
  }
}

void FloatingBase::applyDynamic(const mjModel* /*m*/, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu_cmd,
                                double dt) {
  const Eigen::Matrix3d R = rotation(d);  // once a physics step, for the twist and the thrust
  Vector6d nu;
  bodyTwist(d, R, nu);
  if (all_six_) {
    controller_->apply(d, nu, nu_cmd, R, dt);
    return;
  }
  Vector6d cmd = nu;  // no error on the DOFs not commanded: the loop leaves them to the physics
  for (size_t c = 0; c < dof_index_.size(); ++c) cmd(dof_index_[c]) = nu_cmd(static_cast<Eigen::Index>(c));
  controller_->apply(d, nu, cmd, R, dt);
}

LogColumns FloatingBase::logColumns() const {
  LogColumns c = Vehicle::logColumns();
  if (!dynamic_) return c;
  const std::size_t first = c.names.size();
  for (int k = 0; k < 6; ++k) {
    c.add(std::string("wrench_") + kWrenchDofNames[k], k < 3 ? "N" : "N m",
          "thruster wrench on the vehicle (body frame) of the last physics step: B times the thrusts");
  }
  for (const std::string& name : thrusters_.names) {
    c.add("thrust_" + name, "N",
          "thrust of this thruster at the last physics step, after allocation, saturation and lag (gain x ctrl; "
          "N m for a thruster whose gear is a pure torque)");
  }
  c.fill = [this, base = std::move(c.fill), first](const TickRecord& k, double* out) {
    base(k, out);
    const Vector6d& w = controller_->lastWrench();
    for (int a = 0; a < 6; ++a) out[first + static_cast<std::size_t>(a)] = w[a];
    const Eigen::VectorXd& f = controller_->lastThrust();
    for (Eigen::Index j = 0; j < f.size(); ++j)
      out[first + 6 + static_cast<std::size_t>(j)] = thrusters_.gain(j) * f(j);
  };
  return c;
}

void FloatingBase::applyEnvironment(mjData* d) const {
  if (hydrostatics_) applyHullBuoyancy(hull_, d);
}

void FloatingBase::onStartRun() {
  saturation_ticks_ = 0;
  if (controller_) controller_->reset();
}

void FloatingBase::onPhysicsStep() { tick_at_bound_ = tick_at_bound_ || (controller_ && controller_->lastAtBound()); }

void FloatingBase::onTick() {
  if (tick_at_bound_) ++saturation_ticks_;
  tick_at_bound_ = false;
}

VehicleSummary FloatingBase::summary(const mjData* d, bool locked) const {
  VehicleSummary s = Vehicle::summary(d, locked);
  s.thruster_names = thrusters_.names;
  s.allocation = thrusters_.B;
  s.actuated_dofs = thrusters_.actuatedText();
  if (!controller_) return s;
  s.fields.emplace_back("thruster_saturation_ticks", static_cast<double>(saturation_ticks_));
  s.fields.emplace_back("max_thrust_fraction", controller_->maxThrustFraction());
  return s;
}

}  // namespace vmsim
