#include "bench/kdl_tick_comparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "bench/stopwatch.h"
#include "core/control/rate_controller.h"
#include "sim/controller_setup.h"
#include "sim/plant.h"

namespace vmsim {
namespace {

using Clock = BenchClock;

KDL::Chain kdlChain(const std::vector<DhRow>& rows) {
  KDL::Chain chain;
  for (const DhRow& r : rows) {
    // KDL's Frame::DH is the standard convention Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha),
    // after the joint's own motion about / along z.
    const KDL::Joint joint(r.type == JointType::Revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ);
    chain.addSegment(KDL::Segment(joint, KDL::Frame::DH(r.a, r.alpha, r.d, r.theta)));
  }
  return chain;
}

// The KDL side of one tick, sized once.
struct KdlTick {
  explicit KdlTick(const KDL::Chain& chain, double damping, double gain, double speed_limit)
      : fk(chain),
        jac(chain),
        wdls(chain, 1e300),
        gain_(gain),
        limit_(speed_limit),
        qdot(chain.getNrOfJoints()),
        sigma(6) {
    // eps = 1e300: every singular value is "small", so KDL damps all of them with
    // lambda_scaled = lambda sqrt(1 - (sigma_min / eps)^2) = lambda: the same DLS as vmsim's.
    wdls.setLambda(damping);
  }
  // Returns sigma_min (the measures' input); qdot holds the command.
  double tick(const KDL::JntArray& q, const KDL::Frame& desired, const KDL::Twist& v_d) {
    fk.JntToCart(q, pose);
    const KDL::Twist e = KDL::diff(pose, desired);  // (p_d - p, rotation vector of R_d R^T)
    const KDL::Twist x_dot = v_d + e * gain_;
    wdls.CartToJnt(q, x_dot, qdot);
    wdls.getSigma(sigma);
    double s = 1.0;
    for (unsigned i = 0; i < qdot.rows(); ++i) s = std::min(s, limit_ / std::max(std::abs(qdot(i)), 1e-300));
    if (s < 1.0) qdot.data *= s;
    manipulability = sigma.prod();
    return sigma.minCoeff();
  }
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  KDL::ChainIkSolverVel_wdls wdls;
  double gain_, limit_;
  KDL::Frame pose;
  KDL::JntArray qdot;
  Eigen::VectorXd sigma;
  double manipulability = 0;
};

KDL::Frame kdlFrame(const TargetState& s) {
  const Eigen::Matrix3d& R = s.R;
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(s.p.x(), s.p.y(), s.p.z()));
}

}  // namespace

KdlTickComparison compareTickWithKdl(const Config& config, const TickStates& states, int repeats) {
  if (config.model.dh.empty() || config.model.dh_convention != DhConvention::Standard)
    throw std::invalid_argument("KDL comparison: the config must give the arm as a standard-convention model.dh");
  if (config.task != TaskSpace::Pose || config.controller.method != SolverMethod::Dls ||
      config.controller.gain.size() != 1 || config.controller.speed_limit.size() != 1 ||
      config.vehicle.type != VehicleType::None) {
    throw std::invalid_argument(
        "KDL comparison: needs a fixed-base arm, task.space pose, method dls, scalar gain and speed_limit");
  }
  Plant plant(config);
  RateController controller = makeRateController(config, plant);
  const int n = plant.armDof();
  const std::vector<Eigen::VectorXd>& qs = states.q;
  const std::vector<TargetState>& targets = states.target;

  const KDL::Chain chain = kdlChain(config.model.dh);
  KdlTick kdl(chain, config.controller.solver.damping, config.controller.gain[0], config.controller.speed_limit[0]);
  std::vector<KDL::JntArray> kq(qs.size(), KDL::JntArray(static_cast<unsigned>(n)));
  std::vector<KDL::Frame> kdesired;
  std::vector<KDL::Twist> kv;
  for (size_t k = 0; k < qs.size(); ++k) {
    kq[k].data = qs[k];
    kdesired.push_back(kdlFrame(targets[k]));
    kv.push_back(KDL::Twist(KDL::Vector(targets[k].v.x(), targets[k].v.y(), targets[k].v.z()),
                            KDL::Vector(targets[k].w.x(), targets[k].w.y(), targets[k].w.z())));
  }

  KdlTickComparison r;
  r.dof = n;
  // Same arm, same solve: compare the Jacobians and the commands state by state.
  Matrix6Xd J(6, n);
  Eigen::VectorXd q(n);
  const double dt = config.sim.timestep * config.sim.control_every;
  KDL::Jacobian kj(static_cast<unsigned>(n));
  for (size_t k = 0; k < qs.size(); ++k) {
    plant.setArmPositions(qs[k]);
    plant.jacobian(&J);
    kdl.jac.JntToJac(kq[k], kj);
    r.max_jacobian_diff = std::max(r.max_jacobian_diff, (J - kj.data).cwiseAbs().maxCoeff());
    const Eigen::VectorXd zeta = controller.tick(controllerInputs(plant, J, targets[k], &q), dt).zeta;
    kdl.tick(kq[k], kdesired[k], kv[k]);
    r.max_zeta_diff = std::max(r.max_zeta_diff, (zeta - kdl.qdot.data).cwiseAbs().maxCoeff());
  }

  const double inf = std::numeric_limits<double>::infinity();
  r.vmsim_us = r.vmsim_logged_us = r.vmsim_kinematics_us = r.kdl_us = r.kdl_fk_us = inf;
  const double per = 1e6 / static_cast<double>(qs.size());
  double sink = 0;
  for (int rep = 0; rep < repeats; ++rep) {  // side by side, best of `repeats`
    const TickCost v = benchmarkTick(config, states, 1);
    r.vmsim_us = std::min(r.vmsim_us, v.tick_us);
    r.vmsim_logged_us = std::min(r.vmsim_logged_us, v.logged_tick_us);
    r.vmsim_kinematics_us = std::min(r.vmsim_kinematics_us, v.kinematics_us);
    auto t0 = Clock::now();
    for (size_t k = 0; k < qs.size(); ++k) sink += kdl.tick(kq[k], kdesired[k], kv[k]);
    r.kdl_us = std::min(r.kdl_us, secondsSince(t0) * per);
    t0 = Clock::now();
    for (size_t k = 0; k < qs.size(); ++k) {
      kdl.fk.JntToCart(kq[k], kdl.pose);
      sink += kdl.pose.p.x();
    }
    r.kdl_fk_us = std::min(r.kdl_fk_us, secondsSince(t0) * per);
  }
  if (sink == 1234.5678) r.kdl_us += 0;  // keeps the loops
  return r;
}

}  // namespace vmsim
