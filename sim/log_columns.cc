#include "sim/log_columns.h"

#include <Eigen/Geometry>

#include "sim/floating_base.h"

namespace vmsim {
namespace {

void addQuaternion(std::vector<LogColumn>& c, const std::string& prefix, const std::string& what) {
  for (const char* a : {"qw", "qx", "qy", "qz"}) {
    c.push_back({prefix + a, "", what + " orientation, unit quaternion (w, x, y, z), world frame"});
  }
}

void putQuaternion(const Eigen::Matrix3d& R, double* row, std::size_t& i) {
  const Eigen::Quaterniond q(R);
  row[i++] = q.w();
  row[i++] = q.x();
  row[i++] = q.y();
  row[i++] = q.z();
}

bool isSlide(const mjModel* m, const std::string& joint) {
  const int j = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
  return j >= 0 && m->jnt_type[j] == mjJNT_SLIDE;
}

}  // namespace

std::vector<std::string> vehicleLogNames(const Vehicle& vehicle) {
  if (vehicle.type() == VehicleType::Floating) {
    return {"surge", "sway", "heave", "roll_rate", "pitch_rate", "yaw_rate"};
  }
  if (vehicle.type() == VehicleType::Wheeled) return {"v_forward", "omega"};
  return vehicle.nuNames();
}

LogRow::LogRow(const Plant& plant, const Config& config) : dynamic_(config.sim.mode == SimMode::Dynamic) {
  const mjModel* m = plant.model();
  std::vector<LogColumn>& c = columns_;
  c.push_back({"t", "s", "time of the control tick"});
  for (const char* a : {"x", "y", "z"}) c.push_back({std::string("target_") + a, "m", "target position, world frame"});
  addQuaternion(c, "target_", "target");
  for (const char* a : {"x", "y", "z"}) c.push_back({std::string("ee_") + a, "m", "end-effector position, world frame"});
  addQuaternion(c, "ee_", "end-effector");
  c.push_back({"pos_err", "m", "|p_d - p|"});
  c.push_back({"ori_err", "rad", "|rotvec(R_d R^T)| (pose task; computed for every task)"});
  std::vector<std::string> veh_names;
  if (const Vehicle* v = plant.vehicle()) {
    for (const char* a : {"x", "y", "z"}) c.push_back({std::string("vehicle_") + a, "m", "vehicle body origin, world frame (eta)"});
    addQuaternion(c, "vehicle_", "vehicle body (free joint)");
    for (const char* a : {"roll", "pitch", "yaw"}) {
      c.push_back({std::string("vehicle_") + a, "rad", "vehicle orientation, R = Rz(yaw) Ry(pitch) Rx(roll) (eta)"});
    }
    veh_names = vehicleLogNames(*v);
    const bool floating = v->type() == VehicleType::Floating;
    for (std::size_t k = 0; k < veh_names.size(); ++k) {
      const bool linear = floating ? k < 3 : k == 0;
      c.push_back({"nu_" + veh_names[k], linear ? "m/s" : "rad/s",
                   floating ? "measured body twist of the vehicle (body frame)" : "measured speed of the axle midpoint / turn rate"});
    }
    if (v->type() == VehicleType::Wheeled) {
      c.push_back({"vehicle_slip", "m/s", "signed lateral speed of the axle midpoint"});
      for (int j : v->ownJoints()) {
        if (m->jnt_type[j] != mjJNT_HINGE) continue;
        const char* n = mj_id2name(m, mjOBJ_JOINT, j);
        c.push_back({std::string("wheel_angle_") + (n ? n : ""), "rad", "wheel joint angle"});
        wheel_qposadr_.push_back(m->jnt_qposadr[j]);
        int act = -1;
        for (int a = 0; a < m->nu; ++a) {
          if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j) act = a;
        }
        wheel_actuator_.push_back(act);
      }
      if (dynamic_) {
        for (int j : v->ownJoints()) {
          if (m->jnt_type[j] != mjJNT_HINGE) continue;
          const char* n = mj_id2name(m, mjOBJ_JOINT, j);
          c.push_back({std::string("wheel_cmd_") + (n ? n : ""), "rad/s", "wheel speed command (the servo's ctrl)"});
        }
      }
    }
    if (floating && dynamic_) {
      const char* w[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
      for (int k = 0; k < 6; ++k) {
        c.push_back({std::string("wrench_") + w[k], k < 3 ? "N" : "N m", "thruster wrench on the vehicle (body frame), after clipping"});
      }
    }
  }
  for (const std::string& n : plant.armJointNames()) {
    c.push_back({"q_" + n, isSlide(m, n) ? "m" : "rad", "arm joint position"});
  }
  for (std::size_t j = 0; j < plant.armJointNames().size(); ++j) {
    const std::string& n = plant.armJointNames()[j];
    c.push_back({"qdot_" + n, isSlide(m, n) ? "m/s" : "rad/s", "arm joint velocity (measured, qvel)"});
    arm_dofadr_.push_back(plant.armDofAddresses()[j]);
  }
  if (dynamic_) {
    for (const std::string& n : plant.armJointNames()) {
      c.push_back({"tau_" + n, isSlide(m, n) ? "N" : "N m", "joint torque (force) of the low-level loop (qfrc_applied)"});
    }
  }
  const std::vector<std::string>& dofs = plant.dofNames();
  const std::size_t nnu = static_cast<std::size_t>(plant.nnu());
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    if (k < nnu) {
      std::string unit;  // that of the matching nu_ column
      for (const LogColumn& col : columns_) {
        if (col.name == "nu_" + veh_names[k]) unit = col.unit;
      }
      c.push_back({"zeta_" + veh_names[k], unit, "commanded vehicle quasi-velocity"});
    } else {
      c.push_back({"zeta_" + dofs[k], isSlide(m, dofs[k]) ? "m/s" : "rad/s", "commanded joint velocity"});
    }
  }
  c.push_back({"sigma_min", "", "smallest singular value of the task Jacobian (m, or m and rad rows)"});
  c.push_back({"manipulability", "", "sqrt(det(J J^T)) of the task Jacobian"});
  c.push_back({"condition", "", "sigma_max / sigma_min of the task Jacobian"});
  c.push_back({"limit_scale", "", "factor the velocity limits scaled zeta by (1 = not limited)"});
}

std::vector<std::string> LogRow::names() const {
  std::vector<std::string> n;
  for (const LogColumn& c : columns_) n.push_back(c.name);
  return n;
}

void LogRow::fill(const Plant& plant, double t, const TargetState& ts, const Frame& ee, const RateCommand& cmd,
                  const Eigen::VectorXd& zeta, const Eigen::VectorXd& nu_meas, double slip, double* row) const {
  const mjData* d = plant.data();
  std::size_t i = 0;
  row[i++] = t;
  for (int a = 0; a < 3; ++a) row[i++] = ts.p[a];
  putQuaternion(ts.R, row, i);
  for (int a = 0; a < 3; ++a) row[i++] = ee.p[a];
  putQuaternion(ee.R, row, i);
  row[i++] = cmd.pos_err;
  row[i++] = cmd.ori_err;
  if (const Vehicle* v = plant.vehicle()) {
    const int a = v->freeQposAdr();
    for (int k = 0; k < 7; ++k) row[i++] = d->qpos[a + k];
    const Vector6d eta = v->pose(d);
    for (int k = 3; k < 6; ++k) row[i++] = eta[k];
    for (Eigen::Index k = 0; k < nu_meas.size(); ++k) row[i++] = nu_meas[k];
    if (v->type() == VehicleType::Wheeled) {
      row[i++] = slip;
      for (int adr : wheel_qposadr_) row[i++] = d->qpos[adr];
      if (dynamic_) {
        for (int act : wheel_actuator_) row[i++] = act >= 0 ? d->ctrl[act] : 0.0;
      }
    }
    if (v->type() == VehicleType::Floating && dynamic_) {
      const Vector6d& w = static_cast<const FloatingBase*>(v)->controller().lastWrench();
      for (int k = 0; k < 6; ++k) row[i++] = w[k];
    }
  }
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(plant.armQposAddresses().size()); ++k) {
    row[i++] = d->qpos[plant.armQposAddresses()[static_cast<std::size_t>(k)]];
  }
  for (int adr : arm_dofadr_) row[i++] = d->qvel[adr];
  if (dynamic_) {
    for (int adr : arm_dofadr_) row[i++] = d->qfrc_applied[adr];
  }
  for (Eigen::Index k = 0; k < zeta.size(); ++k) row[i++] = zeta[k];
  row[i++] = cmd.measures.sigma_min;
  row[i++] = cmd.measures.manipulability;
  row[i++] = cmd.measures.condition;
  row[i++] = cmd.limit_scale;
}

}  // namespace vmsim
