// Shared fixtures of the task and priority tests: the shipped 7-DOF DH arm (mjcf/arm7_dh.yaml),
// its ranges, task inputs at a configuration, random numbers on fixed seeds.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/config.h"
#include "core/control/joint_ranges.h"
#include "core/kinematics/dh.h"
#include "core/kinematics/geometric_jacobian.h"
#include "core/tasks/task.h"

namespace vmsim::test {

inline std::vector<DhRow> arm7Rows() {
  const std::string path = std::string(VMSIM_SOURCE_DIR) + "/mjcf/arm7_dh.yaml";
  return parseDhRows(YAML::LoadFile(path)["joints"], path);
}

inline JointRanges rangesOf(const std::vector<DhRow>& rows) {
  JointRanges r = JointRanges::unlimited(static_cast<int>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    r.lo[static_cast<Eigen::Index>(i)] = rows[i].lo;
    r.hi[static_cast<Eigen::Index>(i)] = rows[i].hi;
  }
  return r;
}

inline TaskModel armModel(const DhChain& chain, const Eigen::VectorXd& q0) {
  TaskModel m;
  m.nzeta = chain.dof();
  m.q0 = q0;
  for (const DhRow& r : chain.rows()) m.revolute.push_back(r.type == JointType::Revolute);
  return m;
}

// Task inputs of a fixed-base DH arm at q; J and q are stored in the caller's buffers.
inline TaskInputs armInputs(const DhChain& chain, const Eigen::VectorXd& q, const TargetState& target, Matrix6Xd* J,
                            Eigen::VectorXd* q_store) {
  *q_store = q;
  *J = geometricJacobian(chain, q);
  TaskInputs in;
  in.ee_jacobian = J;
  const Eigen::Isometry3d T = chain.forward(q);
  in.ee.p = T.translation();
  in.ee.R = T.linear();
  in.target = target;
  in.q_arm = q_store;
  return in;
}

inline Eigen::VectorXd uniformVector(std::mt19937* rng, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  Eigen::VectorXd v(lo.size());
  for (Eigen::Index i = 0; i < lo.size(); ++i) v[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(*rng);
  return v;
}

inline Eigen::VectorXd gaussianVector(std::mt19937* rng, Eigen::Index n) {
  std::normal_distribution<double> g;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = g(*rng);
  return v;
}

}  // namespace vmsim::test
