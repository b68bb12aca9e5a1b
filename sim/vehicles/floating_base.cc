#include "sim/vehicles/floating_base.h"

#include <cmath>

#include "core/kinematics/floating_base_kinematics.h"

namespace vmsim {
namespace {

const char* const kAxisNames[6] = {"surge (gear 1 0 0 0 0 0)", "sway (gear 0 1 0 0 0 0)",  "heave (gear 0 0 1 0 0 0)",
                                   "roll (gear 0 0 0 1 0 0)",  "pitch (gear 0 0 0 0 1 0)", "yaw (gear 0 0 0 0 0 1)"};

}  // namespace

FloatingBase::FloatingBase(const mjModel* m, const VehicleConfig& v, SimMode mode)
    : Vehicle(m, v, mode, VehicleType::Floating,
              {{"u", "surge", "m/s"},
               {"v", "sway", "m/s"},
               {"w", "heave", "m/s"},
               {"p", "roll_rate", "rad/s"},
               {"q", "pitch_rate", "rad/s"},
               {"r", "yaw_rate", "rad/s"}},
              "measured body twist of the vehicle (body frame)") {
  // Thrusters: site actuators on a site of the vehicle body at its origin, one unit axis each.
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_SITE) continue;
    const int site = m->actuator_trnid[2 * a];
    if (m->site_bodyid[site] != body_id_) continue;
    const mjtNum* g = m->actuator_gear + 6 * a;
    int axis = -1, nonzero = 0;
    for (int k = 0; k < 6; ++k) {
      if (g[k] != 0) {
        axis = k;
        ++nonzero;
      }
    }
    const mjtNum* sp = m->site_pos + 3 * site;
    const mjtNum* sq = m->site_quat + 4 * site;
    const bool at_origin = std::abs(sp[0]) + std::abs(sp[1]) + std::abs(sp[2]) < 1e-9 &&
                           std::abs(sq[0] - 1.0) + std::abs(sq[1]) + std::abs(sq[2]) + std::abs(sq[3]) < 1e-9;
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, a);
    if (nonzero != 1 || !at_origin || m->actuator_trnid[2 * a + 1] >= 0) {
      throw KeyError("vehicle.body",
                     std::string("actuator '") + (name ? name : "?") +
                         "' drives a site of the vehicle but is not a thruster: it needs a site at the body origin "
                         "(pos 0 0 0, no rotation), no refsite, and a gear with exactly one non-zero entry");
    }
    Thruster& t = thrusters_[static_cast<size_t>(axis)];
    if (t.actuator >= 0) {
      throw KeyError("vehicle.body", std::string("two thruster actuators for ") + kAxisNames[axis]);
    }
    t.actuator = a;
    t.gear = g[axis];
    if (m->actuator_ctrllimited[a]) {
      t.lo = m->actuator_ctrlrange[2 * a];
      t.hi = m->actuator_ctrlrange[2 * a + 1];
    }
  }
  for (int k = 0; k < 6; ++k) {
    if (thrusters_[static_cast<size_t>(k)].actuator < 0 && mode == SimMode::Dynamic) {
      throw KeyError("vehicle.type", "floating base '" + v.body + "' has no thruster for " + kAxisNames[k] +
                                         "; add <motor site=\"S\" gear=\"...\"/> with S a site at the vehicle origin");
    }
  }
  controller_ = std::make_unique<VehicleVelocityController>(m, dofadr_, thrusters_, v.kv, v.ki);
}

void FloatingBase::columns(const mjData* d, const Eigen::Vector3d& p_ee, Eigen::Ref<Matrix6Xd> J) const {
  J = floatingBaseColumns(rotation(d), position(d), p_ee);
}

void FloatingBase::measuredNu(const mjData* d, Eigen::Ref<Eigen::VectorXd> nu) const { bodyTwist(d, rotation(d), nu); }

void FloatingBase::bodyTwist(const mjData* d, const Eigen::Matrix3d& R, Eigen::Ref<Eigen::VectorXd> nu) const {
  const mjtNum* v = d->qvel + dofadr_;
  nu.head<3>() = R.transpose() * Eigen::Vector3d(v[0], v[1], v[2]);  // world -> body
  nu.tail<3>() = Eigen::Vector3d(v[3], v[4], v[5]);                  // already body frame
}

void FloatingBase::integrateKinematic(const mjModel*, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu,
                                      double dt) {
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
  controller_->apply(d, nu, nu_cmd, R, dt);
}

LogColumns FloatingBase::logColumns() const {
  LogColumns c = Vehicle::logColumns();
  if (!dynamic_) return c;
  const std::size_t first = c.names.size();
  const char* axes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int k = 0; k < 6; ++k) {
    c.add(std::string("wrench_") + axes[k], k < 3 ? "N" : "N m",
          "thruster wrench on the vehicle (body frame) of the last physics step, after clipping");
  }
  c.fill = [this, base = std::move(c.fill), first](const TickRecord& k, double* out) {
    base(k, out);
    const Vector6d& w = controller_->lastWrench();
    for (int a = 0; a < 6; ++a) out[first + static_cast<std::size_t>(a)] = w[a];
  };
  return c;
}

}  // namespace vmsim
