#include "sim/plant.h"

#include <cmath>

#include "sim/mjcf_from_dh.h"

namespace vmsim {

Plant::Plant(const Config& c) {
  if (!c.model.mjcf_path.empty()) {
    model_ = loadMjcfFile(c.model.mjcf_path);
  } else {
    DhMjcfOptions o;
    model_ = loadMjcfString(mjcfFromDh(c.model.dh, o), c.model.dh_source);
  }
  const std::string model_name = c.model.mjcf_path.empty() ? c.model.dh_source : c.model.mjcf_path;
  mjModel* m = model_.get();
  m->opt.timestep = c.sim.timestep;
  data_.reset(mj_makeData(m));

  site_id_ = mj_name2id(m, mjOBJ_SITE, c.model.site.c_str());
  if (site_id_ < 0) {
    throw ConfigError(c.source + ": key 'model.site': site '" + c.model.site + "' not found in " + model_name +
                      "; sites are: " + objectNames(m, mjOBJ_SITE));
  }
  const int target_body = mj_name2id(m, mjOBJ_BODY, "target");
  if (target_body >= 0) target_mocap_ = m->body_mocapid[target_body];

  if (c.model.joints.empty()) {
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) arm_joint_ids_.push_back(j);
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
      arm_joint_ids_.push_back(j);
    }
  }
  for (int j : arm_joint_ids_) {
    arm_qposadr_.push_back(m->jnt_qposadr[j]);
    arm_dofadr_.push_back(m->jnt_dofadr[j]);
    const char* n = mj_id2name(m, mjOBJ_JOINT, j);
    dof_names_.push_back(n && *n ? n : "joint" + std::to_string(j));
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
  for (int i = 0; i < armDof(); ++i) {
    const int dof = arm_dofadr_[static_cast<size_t>(i)];
    J->col(i) << jacp_.col(dof), jacr_.col(dof);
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
  for (int i = 0; i < armDof(); ++i) qvel_tmp_[static_cast<size_t>(arm_dofadr_[static_cast<size_t>(i)])] = zeta[i];
  // Hinge and slide joints: q += q_dot dt is exact for a velocity held over dt.
  mj_integratePos(m, data_->qpos, qvel_tmp_.data(), dt);
  for (int i = 0; i < m->nv; ++i) data_->qvel[i] = qvel_tmp_[static_cast<size_t>(i)];
  data_->time += dt;
  refreshKinematics();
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
