#include "sim/plant.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"

#include "sim/buoyancy.h"
#include "sim/model_cache.h"

namespace vmsim {

Plant::Plant(const Config& c, const mjModel* compiled) {
  model_ = compiled ? copyModel(compiled) : loadConfigModel(c);
  const std::string model_name = c.model.mjcf_path.empty() ? c.model.dh_source : c.model.mjcf_path;
  mjModel* m = model_.get();
  m->opt.timestep = c.sim.timestep;
  if (c.sim.mode == SimMode::Dynamic && m->opt.integrator == mjINT_RK4) {
    throw ConfigError(c.source + ": key 'sim.mode': dynamic mode needs the MJCF integrator Euler or implicit "
                      "(it splits mj_step into mj_step1/mj_step2); " + model_name + " uses RK4");
  }
  data_.reset(mj_makeData(m));
  applyBuoyancy(m, data_.get());  // fluid models only (sim/buoyancy.h)

  site_id_ = mj_name2id(m, mjOBJ_SITE, c.model.site.c_str());
  if (site_id_ < 0) {
    throw ConfigError(c.source + ": key 'model.site': site '" + c.model.site + "' not found in " + model_name +
                      "; sites are: " + objectNames(m, mjOBJ_SITE));
  }
  const int target_body = mj_name2id(m, mjOBJ_BODY, "target");
  if (target_body >= 0) target_mocap_ = m->body_mocapid[target_body];

  vehicle_ = makeVehicle(m, c);
  locked_ = c.vehicle.lock;
  auto vehicleJoint = [&](int j) {
    if (!vehicle_) return false;
    const std::vector<int>& own = vehicle_->ownJoints();
    return std::find(own.begin(), own.end(), j) != own.end();
  };
  if (c.model.joints.empty()) {
    for (int j = 0; j < m->njnt; ++j) {
      if ((m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) && !vehicleJoint(j)) arm_joint_ids_.push_back(j);
    }
    if (arm_joint_ids_.empty()) throw ConfigError(c.source + ": " + model_name + " has no hinge or slide joints to control");
  } else {
    for (const std::string& name : c.model.joints) {
      const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (j < 0) {
        throw ConfigError(c.source + ": key 'model.joints': joint '" + name + "' not found in " + model_name +
                          "; joints are: " + objectNames(m, mjOBJ_JOINT));
      }
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
        throw ConfigError(c.source + ": key 'model.joints': joint '" + name + "' is not a hinge or slide joint");
      }
      if (vehicleJoint(j)) {
        throw ConfigError(c.source + ": key 'model.joints': joint '" + name + "' belongs to the vehicle (a wheel), not the arm");
      }
      arm_joint_ids_.push_back(j);
    }
  }
  if (vehicle_ && !locked_) dof_names_ = vehicle_->nuNames();
  for (int j : arm_joint_ids_) {
    arm_qposadr_.push_back(m->jnt_qposadr[j]);
    arm_dofadr_.push_back(m->jnt_dofadr[j]);
    const char* n = mj_id2name(m, mjOBJ_JOINT, j);
    arm_names_.push_back(n && *n ? n : "joint" + std::to_string(j));
    dof_names_.push_back(arm_names_.back());
  }
  if (vehicle_ && !c.vehicle.eta0.empty()) {
    const std::vector<double>& e = c.vehicle.eta0;
    vehicle_->setPose(data_.get(), Eigen::Vector3d(e[0], e[1], e[2]), rotationFromRpy(e[3], e[4], e[5]));
  }
  if (vehicle_) {
    lock_qpos_.assign(data_->qpos + vehicle_->freeQposAdr(), data_->qpos + vehicle_->freeQposAdr() + 7);
  }
  if (!c.model.q0.empty()) {
    if (c.model.q0.size() != arm_qposadr_.size()) {
      throw ConfigError(c.source + ": key 'model.q0': " + std::to_string(c.model.q0.size()) +
                        " values given for " + std::to_string(arm_qposadr_.size()) + " controlled joints");
    }
    setArmPositions(Eigen::Map<const Eigen::VectorXd>(c.model.q0.data(), static_cast<Eigen::Index>(c.model.q0.size())));
  }
  jacp_.resize(3, m->nv);
  jacr_.resize(3, m->nv);
  qvel_tmp_.assign(static_cast<size_t>(m->nv), 0.0);
  mj_forward(m, data_.get());
}

Eigen::VectorXd Plant::armPositions() const {
  Eigen::VectorXd q(armDof());
  for (int i = 0; i < armDof(); ++i) q[i] = data_->qpos[arm_qposadr_[static_cast<size_t>(i)]];
  return q;
}

Eigen::VectorXd Plant::armVelocities() const {
  Eigen::VectorXd v(armDof());
  for (int i = 0; i < armDof(); ++i) v[i] = data_->qvel[arm_dofadr_[static_cast<size_t>(i)]];
  return v;
}

void Plant::setArmPositions(const Eigen::VectorXd& q) {
  for (int i = 0; i < armDof(); ++i) data_->qpos[arm_qposadr_[static_cast<size_t>(i)]] = q[i];
  refreshKinematics();
}

Frame Plant::endEffector() const {
  Frame f;
  const mjtNum* p = data_->site_xpos + 3 * site_id_;
  const mjtNum* R = data_->site_xmat + 9 * site_id_;  // row-major
  f.p = Eigen::Vector3d(p[0], p[1], p[2]);
  f.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R);
  return f;
}

void Plant::jacobian(Matrix6Xd* J) {
  const mjModel* m = model_.get();
  mj_jacSite(m, data_.get(), jacp_.data(), jacr_.data(), site_id_);
  J->resize(6, nzeta());
  const int nv_veh = nnu();
  if (nv_veh > 0) {
    const mjtNum* p = data_->site_xpos + 3 * site_id_;
    vehicle_->columns(data_.get(), Eigen::Vector3d(p[0], p[1], p[2]), J->leftCols(nv_veh));
  }
  for (int i = 0; i < armDof(); ++i) {
    const int dof = arm_dofadr_[static_cast<size_t>(i)];
    J->col(nv_veh + i) << jacp_.col(dof), jacr_.col(dof);
  }
}

void Plant::showTarget(const TargetState& s) {
  if (target_mocap_ < 0) return;
  mjtNum* p = data_->mocap_pos + 3 * target_mocap_;
  mjtNum* q = data_->mocap_quat + 4 * target_mocap_;
  const Eigen::Quaterniond quat(s.R);
  p[0] = s.p.x(); p[1] = s.p.y(); p[2] = s.p.z();
  q[0] = quat.w(); q[1] = quat.x(); q[2] = quat.y(); q[3] = quat.z();
}

void Plant::integrateKinematic(const Eigen::VectorXd& zeta, double dt) {
  const mjModel* m = model_.get();
  std::fill(qvel_tmp_.begin(), qvel_tmp_.end(), 0.0);
  const int nv_veh = nnu();
  for (int i = 0; i < armDof(); ++i) qvel_tmp_[static_cast<size_t>(arm_dofadr_[static_cast<size_t>(i)])] = zeta[nv_veh + i];
  // Hinge and slide joints: q += q_dot dt is exact for a velocity held over dt. The vehicle's
  // joints get zero velocity here (their qpos is unchanged) ...
  mj_integratePos(m, data_->qpos, qvel_tmp_.data(), dt);
  for (int i = 0; i < m->nv; ++i) data_->qvel[i] = qvel_tmp_[static_cast<size_t>(i)];
  // ... and then move by the vehicle's own exact model (a locked vehicle stays).
  if (nv_veh > 0) vehicle_->integrateKinematic(m, data_.get(), zeta.head(nv_veh), dt);
  data_->time += dt;
  refreshKinematics();
}

void Plant::holdVehicle() {
  if (!vehicleLocked()) return;
  std::copy(lock_qpos_.begin(), lock_qpos_.end(), data_->qpos + vehicle_->freeQposAdr());
  std::fill(data_->qvel + vehicle_->freeDofAdr(), data_->qvel + vehicle_->freeDofAdr() + 6, 0.0);
}

void Plant::refreshKinematics() {
  mj_kinematics(model_.get(), data_.get());
  mj_comPos(model_.get(), data_.get());
}

bool Plant::stateIsFinite() const {
  const mjModel* m = model_.get();
  for (int i = 0; i < m->nq; ++i) if (!std::isfinite(data_->qpos[i])) return false;
  for (int i = 0; i < m->nv; ++i) if (!std::isfinite(data_->qvel[i])) return false;
  return data_->warning[mjWARN_BADQACC].number == 0;
}

}  // namespace vmsim
