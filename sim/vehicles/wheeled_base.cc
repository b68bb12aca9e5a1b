#include "sim/vehicles/wheeled_base.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "sim/model/mujoco_model.h"

namespace vmsim {
namespace {

Eigen::Matrix3d quatToMatrix(const mjtNum* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

Eigen::Vector3d headingVector(double psi) { return Eigen::Vector3d(std::cos(psi), std::sin(psi), 0.0); }

}  // namespace

WheeledBase::WheeledBase(const mjModel* m, const VehicleConfig& v, SimMode mode)
    : Vehicle(m, v, mode, VehicleType::Wheeled, {{"v", "v_forward", "m/s"}, {"omega", "omega", "rad/s"}},
              "measured forward speed of the axle midpoint / turn rate") {
  const char* key = "vehicle.wheel_joints";
  std::array<Eigen::Vector3d, 2> anchor;  // chassis frame
  std::array<double, 2> geom_radius{0, 0};
  for (size_t i = 0; i < 2; ++i) {
    const std::string& name = v.wheel_joints[i];
    Wheel& w = wheels_[i];
    w.name = name;
    w.joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (w.joint < 0) throw KeyError(key, "joint '" + name + "' not found; joints are: " + objectNames(m, mjOBJ_JOINT));
    if (m->jnt_type[w.joint] != mjJNT_HINGE) throw KeyError(key, "joint '" + name + "' is not a hinge joint");
    const int body = m->jnt_bodyid[w.joint];
    if (m->body_parentid[body] != body_id_) {
      throw KeyError(key, "joint '" + name + "' must be on a child body of the chassis '" + v.body + "'");
    }
    w.qposadr = m->jnt_qposadr[w.joint];
    w.dofadr = m->jnt_dofadr[w.joint];
    // Axis and anchor in the chassis frame.
    const Eigen::Matrix3d R_cw = quatToMatrix(m->body_quat + 4 * body);
    const Eigen::Vector3d axis =
        R_cw * Eigen::Vector3d(m->jnt_axis[3 * w.joint], m->jnt_axis[3 * w.joint + 1], m->jnt_axis[3 * w.joint + 2]);
    if (std::abs(std::abs(axis.y()) - 1.0) > 1e-6) {
      throw KeyError(key, "wheel joint '" + name + "' must turn about the chassis y axis (its axis is [" +
                              std::to_string(axis.x()) + ", " + std::to_string(axis.y()) + ", " +
                              std::to_string(axis.z()) + "])");
    }
    w.sign = axis.y() > 0 ? 1.0 : -1.0;  // rotation about +y rolls the wheel towards +x
    anchor[i] =
        Eigen::Vector3d(m->body_pos[3 * body], m->body_pos[3 * body + 1], m->body_pos[3 * body + 2]) +
        R_cw * Eigen::Vector3d(m->jnt_pos[3 * w.joint], m->jnt_pos[3 * w.joint + 1], m->jnt_pos[3 * w.joint + 2]);
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == w.joint) w.actuator = a;
    }
    // A <velocity> actuator: gain kv, bias [0, 0, -kv] (force = kv (ctrl - gear qdot)).
    const bool is_velocity = w.actuator >= 0 && m->actuator_biastype[w.actuator] == mjBIAS_AFFINE &&
                             m->actuator_biasprm[mjNBIAS * w.actuator + 1] == 0 &&
                             m->actuator_biasprm[mjNBIAS * w.actuator + 2] < 0;
    if (!is_velocity) {
      throw KeyError(key, "wheel joint '" + name + "' needs a <velocity joint=\"" + name +
                              "\" kv=\"...\"/> actuator (ctrl = wheel speed in rad/s)");
    }
    w.gear = m->actuator_gear[6 * w.actuator];
    for (int k = 0; k < m->body_geomnum[body]; ++k) {
      const int g = m->body_geomadr[body] + k;
      const bool collides = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
      if (collides && (m->geom_type[g] == mjGEOM_CYLINDER || m->geom_type[g] == mjGEOM_SPHERE ||
                       m->geom_type[g] == mjGEOM_ELLIPSOID)) {
        geom_radius[i] = m->geom_size[3 * g];
        break;
      }
    }
    own_joints_.push_back(w.joint);
  }
  axle_c_ = 0.5 * (anchor[0] + anchor[1]);
  wheel_ki_ = v.wheel_ki;
  track_ = v.track_width > 0 ? v.track_width : (anchor[0] - anchor[1]).norm();
  if (v.wheel_radius > 0) {
    radius_ = v.wheel_radius;
  } else if (geom_radius[0] > 0) {
    radius_ = geom_radius[0];
  } else {
    throw KeyError("vehicle.wheel_radius",
                   "the wheel '" + v.wheel_joints[0] +
                       "' has no colliding cylinder/sphere geom to take the radius from; set vehicle.wheel_radius");
  }
  if (anchor[0].y() < anchor[1].y()) {
    throw KeyError(key, "the first wheel must be the left one (larger chassis y); swap them");
  }
}

Eigen::Vector3d WheeledBase::referencePoint(const mjData* d) const { return position(d) + rotation(d) * axle_c_; }

void WheeledBase::columns(const mjData* d, const Eigen::Vector3d& p_ee, Eigen::Ref<Matrix6Xd> J) const {
  J = unicycleColumns(headingOf(rotation(d)), referencePoint(d), p_ee);
}

Eigen::Vector3d WheeledBase::axleVelocity(const mjData* d) const {
  const Eigen::Matrix3d R = rotation(d);
  const mjtNum* q = d->qvel + dofadr_;
  const Eigen::Vector3d v_origin(q[0], q[1], q[2]);
  const Eigen::Vector3d w_world = R * Eigen::Vector3d(q[3], q[4], q[5]);
  return v_origin + w_world.cross(R * axle_c_);
}

void WheeledBase::measuredNu(const mjData* d, Eigen::Ref<Eigen::VectorXd> nu) const {
  const Eigen::Matrix3d R = rotation(d);
  const mjtNum* q = d->qvel + dofadr_;
  nu[0] = headingVector(headingOf(R)).dot(axleVelocity(d));
  nu[1] = (R * Eigen::Vector3d(q[3], q[4], q[5])).z();
}

LogColumns WheeledBase::logColumns() const {
  LogColumns c = Vehicle::logColumns();
  const std::size_t slip = c.names.size();
  c.add("vehicle_slip", "m/s", "signed lateral speed of the axle midpoint (the nonholonomic constraint's violation)");
  for (const Wheel& w : wheels_) c.add("wheel_angle_" + w.name, "rad", "wheel joint angle");
  if (dynamic_) {
    for (const Wheel& w : wheels_)
      c.add("wheel_cmd_" + w.name, "rad/s", "wheel speed command (the wheel servo's ctrl)");
  }
  c.fill = [this, base = std::move(c.fill), slip](const TickRecord& k, double* out) {
    base(k, out);
    out += slip;
    *out++ = lateralSlip(k.data);
    for (const Wheel& w : wheels_) *out++ = k.data->qpos[w.qposadr];
    if (dynamic_) {
      for (const Wheel& w : wheels_) *out++ = k.data->ctrl[w.actuator];
    }
  };
  return c;
}

VehicleSummary WheeledBase::summary(const mjData* d, bool locked) const {
  VehicleSummary s = Vehicle::summary(d, locked);
  s.fields.emplace_back("peak_lateral_slip_mps", peak_slip_);
  return s;
}

double WheeledBase::lateralSlip(const mjData* d) const {
  const double psi = headingOf(rotation(d));
  return Eigen::Vector3d(-std::sin(psi), std::cos(psi), 0.0).dot(axleVelocity(d));
}

WheelSpeeds WheeledBase::wheelSpeeds(const mjData* d) const {
  return {wheels_[0].sign * d->qvel[wheels_[0].dofadr], wheels_[1].sign * d->qvel[wheels_[1].dofadr]};
}

void WheeledBase::integrateKinematic(const mjModel*, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu,
                                     double dt) {
  const double v = nu[0], omega = nu[1];
  const Eigen::Matrix3d R = rotation(d);
  const Eigen::Vector3d A = referencePoint(d);
  const UnicyclePose next = integrateUnicycle({A.x(), A.y(), headingOf(R)}, v, omega, dt);
  const Eigen::Matrix3d R_next = Eigen::AngleAxisd(omega * dt, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  const Eigen::Vector3d A_next(next.x, next.y, A.z());
  const Eigen::Vector3d p_next = A_next - R_next * axle_c_;
  setPose(d, p_next, R_next);
  // The matching velocities: A moves along the new heading, the chassis turns about z.
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d v_origin = v * headingVector(next.psi) + omega * z.cross(p_next - A_next);
  const Eigen::Vector3d w_body = R_next.transpose() * (omega * z);
  for (int k = 0; k < 3; ++k) {
    d->qvel[dofadr_ + k] = v_origin[k];
    d->qvel[dofadr_ + 3 + k] = w_body[k];
  }
  const WheelSpeeds ws = wheelSpeedsFor(v, omega, radius_, track_);
  const double speeds[2] = {ws.left, ws.right};
  for (size_t i = 0; i < 2; ++i) {
    const Wheel& w = wheels_[i];
    d->qpos[w.qposadr] += w.sign * speeds[i] * dt;
    d->qvel[w.dofadr] = w.sign * speeds[i];
  }
}

void WheeledBase::applyDynamic(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& nu_cmd,
                               double dt) {
  const WheelSpeeds ws = wheelSpeedsFor(nu_cmd[0], nu_cmd[1], radius_, track_);
  const double speeds[2] = {ws.left, ws.right};
  for (size_t i = 0; i < 2; ++i) {
    const Wheel& w = wheels_[i];
    const double measured = w.sign * d->qvel[w.dofadr];
    const int a = w.actuator;
    // actuator_force is from the previous step (mj_step2 computes it): freeze at the limit.
    const bool at_limit =
        m->actuator_forcelimited[a] && (d->actuator_force[a] >= m->actuator_forcerange[2 * a + 1] - 1e-9 ||
                                        d->actuator_force[a] <= m->actuator_forcerange[2 * a] + 1e-9);
    // ... and while the command would leave the actuator's ctrlrange (MuJoCo clips it there):
    // no integrator wind-up in either case.
    const double lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
    const bool limited = m->actuator_ctrllimited[a];
    const double err = speeds[i] - measured;
    const double next = w.gear * w.sign * (speeds[i] + wheel_ki_ * (integral_[i] + err * dt));
    if (!at_limit && !(limited && (next > hi || next < lo))) integral_[i] += err * dt;
    const double u = w.gear * w.sign * (speeds[i] + wheel_ki_ * integral_[i]);
    d->ctrl[a] = limited ? std::clamp(u, lo, hi) : u;
  }
}

}  // namespace vmsim
