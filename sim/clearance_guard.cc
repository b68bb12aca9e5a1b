#include "sim/clearance_guard.h"

#include <algorithm>
#include <cmath>

#include "sim/arm_reach.h"

namespace vmsim {

ClearanceGuard::ClearanceGuard(const Plant& plant, const DistanceSensors& sensors, double braking_time, double band,
                               bool may_skip)
    : active_(!sensors.empty()), braking_time_(braking_time), band_(band), predicted_(sensors) {
  if (!active_) return;
  scratch_.reset(mj_makeData(plant.model()));
  nu_.setZero(plant.nnu());
  qdot_.setZero(plant.armDof());
  if (may_skip && plant.nnu() == 0 && sensors.exactClearancesOnly(plant.model()))
    reach_ = armJointReach(plant.model(), plant.armJointIds());
  // A floating base's nu is (part of) its body twist at the origin: the origin moves at most
  // |nu| T. The arm does not move it.
  altitude_skips_ = may_skip && plant.vehicle() && !plant.vehicle()->restsOnGround();
}

bool ClearanceGuard::certainlyClear(const Plant& plant, const DistanceSensors& now, double T,
                                    const Eigen::VectorXd& zeta) const {
  double moved = 0;  // [m]: the farthest any arm point moves
  for (size_t i = 0; i < reach_.size(); ++i) moved += std::abs(zeta[static_cast<Eigen::Index>(i)]) * T * reach_[i];
  const double origin_moved = T * zeta.head(plant.nnu()).norm();  // [m]: the vehicle origin
  for (size_t k = 0; k < now.readings().size(); ++k) {
    const int sensor = static_cast<int>(k);
    if (now.isAltitude(sensor)) {
      if (!altitude_skips_) return false;
      const double lowest = now.altitudeLowerBound(plant.model(), plant.data(), origin_moved);
      if (!(lowest >= now.bound(sensor) + band_)) return false;
      continue;
    }
    if (reach_.empty()) return false;
    const double floor = now.bound(sensor) + band_ + moved;
    for (Eigen::Index r = 0; r < now.readings()[k].d.size(); ++r) {
      if (!(std::min(now.readings()[k].d[r], now.range(sensor)) >= floor)) return false;
    }
  }
  return true;
}

bool ClearanceGuard::clearAt(Plant* plant, const DistanceSensors& now, double s, double T,
                             const Eigen::VectorXd& zeta) {
  const mjModel* m = plant->model();
  const mjData* d = plant->data();
  mjData* x = scratch_.get();
  std::copy(d->qpos, d->qpos + m->nq, x->qpos);
  std::copy(d->mocap_pos, d->mocap_pos + 3 * m->nmocap, x->mocap_pos);
  std::copy(d->mocap_quat, d->mocap_quat + 4 * m->nmocap, x->mocap_quat);
  const int nnu = plant->nnu();
  const std::vector<int>& adr = plant->armQposAddresses();
  for (size_t i = 0; i < adr.size(); ++i) x->qpos[adr[i]] += s * zeta[nnu + static_cast<Eigen::Index>(i)] * T;
  if (nnu > 0) {
    nu_ = s * zeta.head(nnu);
    plant->vehicle()->integrateKinematic(m, x, nu_, T);
  }
  mj_kinematics(m, x);
  predicted_.measure(plant, x, false);
  for (size_t k = 0; k < predicted_.readings().size(); ++k) {
    const int sensor = static_cast<int>(k);
    const Eigen::VectorXd& after = predicted_.readings()[k].d;
    const Eigen::VectorXd& before = now.readings()[k].d;
    const double floor = now.bound(sensor) + band_;
    for (Eigen::Index r = 0; r < after.size(); ++r) {
      // clear, or (already inside) not getting closer
      if (!(after[r] >= floor) && !(before[r] < floor && after[r] >= before[r])) return false;
    }
  }
  return true;
}

bool ClearanceGuard::apply(Plant* plant, const DistanceSensors& now, double dt, Eigen::VectorXd* zeta) {
  if (!active_) return false;
  const double T = dt + braking_time_;
  if (certainlyClear(*plant, now, T, *zeta)) {
    ++skipped_;
    return false;
  }
  if (clearAt(plant, now, 1.0, T, *zeta)) return false;
  double lo = 0.0, hi = 1.0;  // clear at lo (s = 0 keeps every reading where it is), not at hi
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (clearAt(plant, now, mid, T, *zeta))
      lo = mid;
    else
      hi = mid;
  }
  *zeta *= lo;
  return true;
}

}  // namespace vmsim
