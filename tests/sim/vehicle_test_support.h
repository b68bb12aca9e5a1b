// Helpers for the vehicle tests: load a shipped config with overrides, run it and keep the
// per-tick vehicle and tracking data (no files written).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/config/config.h"
#include "core/kinematics/rotation.h"
#include "sim/experiment.h"
#include "sim/plant.h"
#include "tests/repo_path.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim::testing {

struct TickSample {
  double t = 0, pos_err = 0, slip = 0;
  Vector6d eta = Vector6d::Zero();
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();  // vehicle reference point (world)
  Eigen::VectorXd q_arm, zeta, nu;                // arm positions, command, measured nu
};

class Recorder : public RunObserver {
 public:
  void onTick(const Plant& p, const TickRecord& r) override {
    TickSample s;
    s.t = r.t;
    s.pos_err = r.pos_err;
    s.zeta = *r.zeta;
    s.q_arm = p.armPositions();
    if (const Vehicle* v = p.vehicle()) {
      s.eta = v->pose(p.data());
      s.ref = v->referencePoint(p.data());
      s.slip = v->lateralSlip(p.data());
      s.nu.resize(v->nnu());
      v->measuredNu(p.data(), s.nu);
    }
    ticks.push_back(std::move(s));
  }
  std::vector<TickSample> ticks;
};

inline RunResult runRecorded(const Config& c, Recorder* rec) {
  RunOptions o;
  o.observers.push_back(rec);
  return runExperiment(c, o);
}

// Central finite differences of the end-effector pose (6 x nzeta) under the plant's own
// kinematic integration of each unit quasi-velocity for +-h (the vehicle's motion model for
// nu, q += q_dot dt for the arm). Restores the state afterwards.
inline Matrix6Xd finiteDifferenceJacobian(Plant* plant, double h) {
  const mjModel* m = plant->model();
  mjData* d = plant->data();
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  const double time = d->time;
  auto restore = [&] {
    std::copy(qpos.begin(), qpos.end(), d->qpos);
    std::copy(qvel.begin(), qvel.end(), d->qvel);
    d->time = time;
    plant->refreshKinematics();
  };
  const int n = plant->nzeta();
  Matrix6Xd J(6, n);
  for (int i = 0; i < n; ++i) {
    Frame f[2];
    for (int s = 0; s < 2; ++s) {
      restore();
      Eigen::VectorXd zeta = Eigen::VectorXd::Zero(n);
      zeta[i] = s == 0 ? 1.0 : -1.0;
      plant->integrateKinematic(zeta, h);
      f[s] = plant->endEffector();
    }
    J.col(i) << (f[0].p - f[1].p) / (2 * h), rotationVector(f[0].R * f[1].R.transpose()) / (2 * h);
  }
  restore();
  return J;
}

// Every column of the plant's J over zeta equals finiteDifferenceJacobian(plant, h) to `tol`.
inline void expectJacobianEqualsFiniteDifferences(Plant* plant, double h, double tol) {
  plant->refreshKinematics();
  Matrix6Xd J;
  plant->jacobian(&J);
  const Matrix6Xd J_fd = finiteDifferenceJacobian(plant, h);
  for (int i = 0; i < plant->nzeta(); ++i) {
    EXPECT_NEAR((J.col(i) - J_fd.col(i)).norm(), 0.0, tol) << "column " << plant->dofNames()[static_cast<size_t>(i)];
  }
}

// MuJoCo's own Jacobian of the end-effector site w.r.t. qvel (mj_jacSite), 6 x nv, linear
// rows first: the independent reference for the vehicle columns.
inline Eigen::MatrixXd mujocoSiteJacobian(const Plant& plant) {
  const mjModel* m = plant.model();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
  mj_jacSite(m, plant.data(), jp.data(), jr.data(), plant.siteId());
  Eigen::MatrixXd J(6, m->nv);
  J << jp, jr;
  return J;
}

}  // namespace vmsim::testing
