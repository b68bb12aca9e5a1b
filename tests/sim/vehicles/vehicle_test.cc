// The vehicle-manipulator system through the whole loop (sim/vehicles/vehicle.h, sim/plant.h,
// sim/experiment.h): reach, lock, weights, error decay and dynamic tracking bounds for both
// bases, and the config errors.
#include "sim/vehicles/vehicle.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/log/run_summary.h"
#include "tests/sim/vehicle_test_support.h"

namespace vmsim {
namespace {

using testing::Recorder;
using testing::runRecorded;
using testing::shippedConfig;

// --- out of reach: free vs locked -----------------------------------------------------

// A static target 2.0 m ahead of the UVMS end-effector: the shoulder is 1.0 m from the
// end-effector's start, the arm's reach from the shoulder is 0.97 m (0.4 + 0.35 + 0.12 +
// 0.1), so the target is ~2.0 m beyond it. With the vehicle free, K = 2 1/s and dls it is
// reached (< 1 mm after 8 s). Locked, the arm can only stretch towards it: the error ends
// between the distance to the reach sphere and that plus 5 cm, while DLS keeps every speed
// below its bound |zeta| <= |x_dot| / (2 lambda) (here K e0 / (2 lambda)). (The speeds do not
// die out: at the stretched-arm singularity the sampled DLS loop chatters within that bound.)
const std::vector<std::string> kFarTarget = {"target.path=static",         "target.point=[3.239, 0, -0.308]",
                                             "controller.method=dls",      "controller.damping=0.05",
                                             "controller.speed_limit=1e9", "sim.duration=10"};

TEST(Vehicle, FloatingBaseReachesAFarTargetOnlyWhenFree) {
  for (const char* mode : {"kinematic", "dynamic"}) {
    SCOPED_TRACE(mode);
    std::vector<std::string> o = kFarTarget;
    o.push_back(std::string("sim.mode=") + mode);
    Recorder free_rec;
    const RunResult free_run = runRecorded(shippedConfig("uvms_kinematic.yaml", o), &free_rec);
    ASSERT_EQ(free_run.status, RunStatus::Ok);
    EXPECT_LT(free_run.metrics.final_position_error, 1e-3);
    EXPECT_GT(free_run.vehicle.distance, 1.5);

    o.push_back("vehicle.lock=true");
    const Config locked_cfg = shippedConfig("uvms_kinematic.yaml", o);
    Plant plant(locked_cfg);
    EXPECT_EQ(plant.nzeta(), 5);  // nu removed from zeta
    const Eigen::Vector3d shoulder(0.4, 0, -0.28);
    const double e0 = 2.0, reach = 0.97;
    const double gap = (Eigen::Vector3d(3.239, 0, -0.308) - shoulder).norm() - reach;
    Recorder rec;
    const RunResult locked = runRecorded(locked_cfg, &rec);
    ASSERT_EQ(locked.status, RunStatus::Ok);
    EXPECT_GT(locked.metrics.final_position_error, gap - 1e-3);
    EXPECT_LT(locked.metrics.final_position_error, gap + 0.05);
    EXPECT_LE(locked.metrics.peak_speed, 2.0 * e0 / (2 * 0.05));
    // truly held: the vehicle pose never changes (bitwise in kinematic mode, pinned in dynamic)
    for (const auto& s : rec.ticks) EXPECT_EQ(s.eta, rec.ticks.front().eta);
    EXPECT_EQ(locked.vehicle.distance, 0.0);
    EXPECT_TRUE(locked.vehicle.locked);
  }
}

// The same for the wheeled base: a target 2.5 m ahead and 1 m to the left.
TEST(Vehicle, WheeledBaseReachesAFarTargetOnlyWhenFree) {
  const std::vector<std::string> far = {"target.path=static", "target.point=[3.1, 1.0, 0.4786]",
                                        "controller.method=dls", "controller.damping=0.05", "sim.duration=15"};
  for (const char* mode : {"kinematic", "dynamic"}) {
    SCOPED_TRACE(mode);
    std::vector<std::string> o = far;
    o.push_back(std::string("sim.mode=") + mode);
    const RunResult free_run = runExperiment(shippedConfig("wheeled_kinematic.yaml", o), RunOptions{});
    ASSERT_EQ(free_run.status, RunStatus::Ok);
    EXPECT_LT(free_run.metrics.final_position_error, 5e-3);
    o.push_back("vehicle.lock=true");
    Recorder rec;
    const RunResult locked = runRecorded(shippedConfig("wheeled_kinematic.yaml", o), &rec);
    ASSERT_EQ(locked.status, RunStatus::Ok);
    EXPECT_GT(locked.metrics.final_position_error, 1.5);
    EXPECT_LE(locked.metrics.peak_speed, 1.5 + 1e-12);  // the config's speed limits (m/s, rad/s)
    for (const auto& s : rec.ticks) EXPECT_EQ(s.eta, rec.ticks.front().eta);
  }
}

// --- the (1 - K dt) error decay in kinematic mode ------------------------------------------

// Kinematic mode, static target, pinv (J J# = I on the 3-D position task): one control
// period gives e_{k+1} = e_k - J zeta dt + O(dt^2) = (1 - K dt) e_k + O(|zeta|^2 dt^2).
// With K = 2 1/s, dt = 0.01 s, |e| <= 0.3 m the second-order term is < 2e-5 m, i.e. the
// per-tick ratio |e_{k+1}| / |e_k| matches 0.98 to 1e-3 relative; after 200 ticks the
// error is 0.98^200 e0 to 2%.
void expectGeometricDecay(const char* config, const Eigen::Vector3d& offset) {
  Plant plant(shippedConfig(config));
  const Eigen::Vector3d goal = plant.endEffector().p + offset;
  const std::string point = "target.point=[" + std::to_string(goal.x()) + ", " + std::to_string(goal.y()) + ", " +
                            std::to_string(goal.z()) + "]";
  Recorder rec;
  const RunResult r =
      runRecorded(shippedConfig(config, {"target.path=static", point, "controller.method=pinv", "controller.gain=2",
                                         "controller.speed_limit=1e9", "sim.duration=2"}),
                  &rec);
  ASSERT_EQ(r.status, RunStatus::Ok);
  const double expected = 1.0 - 2.0 * 0.01;
  for (size_t k = 1; k < rec.ticks.size(); ++k) {
    if (rec.ticks[k - 1].pos_err < 1e-9) break;
    EXPECT_NEAR(rec.ticks[k].pos_err / rec.ticks[k - 1].pos_err, expected, 1e-3) << "tick " << k;
  }
  EXPECT_NEAR(rec.ticks[200].pos_err, std::pow(expected, 200) * offset.norm(),
              0.02 * std::pow(expected, 200) * offset.norm());
  // pinv spreads the motion over every DOF of zeta: the vehicle (whose columns are non-zero)
  // carried part of the offset, so its reference point moved.
  EXPECT_GT((rec.ticks.back().ref - rec.ticks.front().ref).norm(), 0.01 * offset.norm());
}

TEST(Vehicle, KinematicErrorDecaysAsOneMinusKDtForTheFloatingBase) {
  expectGeometricDecay("uvms_kinematic.yaml", Eigen::Vector3d(0.2, -0.15, 0.1));
}

TEST(Vehicle, KinematicErrorDecaysAsOneMinusKDtForTheWheeledBase) {
  expectGeometricDecay("wheeled_kinematic.yaml", Eigen::Vector3d(0.2, 0.15, -0.1));
}

// --- weights ----------------------------------------------------------------------------

// wdls minimises sum w_i zeta_i^2 subject to the task: with the vehicle 1000x dearer than
// the arm the vehicle barely moves and the arm does the work, and the reverse with the arm
// 1000x dearer. Static target 0.27 m away, well inside the arm's reach (the arm alone can
// reach it: 0.73 m from the UVMS shoulder, reach 0.97 m) and, for the wheeled base,
// level with the end-effector (the base cannot move it up or down, so the arm would have to).
// Motion is the commanded speed integrated over the run, int |zeta_nu| dt for the vehicle and
// int |zeta_arm| dt for the arm (the vehicle's travelled distance would miss rotations about
// its origin). A DOF's share of the work scales like |column|^2 / w: the weight ratio of 1000
// outweighs the columns' length ratio (lever arms of 0.5 m to 1.3 m, i.e. <= 10x in |col|^2)
// and moves each share by more than 10x between the two settings.
void expectWeightsShiftMotion(const char* config, int nnu, int narm, const Eigen::Vector3d& offset) {
  auto run = [&](double w_vehicle, double w_arm, double* vehicle_motion, double* arm_motion) {
    std::string w = "controller.weights=[";
    for (int i = 0; i < nnu + narm; ++i) w += (i ? ", " : "") + std::to_string(i < nnu ? w_vehicle : w_arm);
    w += "]";
    Plant plant(shippedConfig(config));
    const Eigen::Vector3d goal = plant.endEffector().p + offset;
    const std::string point = "target.point=[" + std::to_string(goal.x()) + ", " + std::to_string(goal.y()) + ", " +
                              std::to_string(goal.z()) + "]";
    Recorder rec;
    const RunResult r = runRecorded(shippedConfig(config, {"target.path=static", point, "controller.method=wdls", w,
                                                           "controller.speed_limit=1e9", "sim.duration=6"}),
                                    &rec);
    ASSERT_EQ(r.status, RunStatus::Ok);
    EXPECT_LT(r.metrics.final_position_error, 1e-3);
    const double dt = 0.01;  // the shipped configs' control period [s]
    *vehicle_motion = *arm_motion = 0;
    for (const auto& s : rec.ticks) {
      *vehicle_motion += s.zeta.head(nnu).norm() * dt;
      *arm_motion += s.zeta.tail(narm).norm() * dt;
    }
  };
  double veh_a = 0, arm_a = 0, veh_b = 0, arm_b = 0;
  run(1000, 1, &veh_a, &arm_a);  // vehicle expensive
  run(1, 1000, &veh_b, &arm_b);  // arm expensive
  EXPECT_LT(veh_a, 0.1 * veh_b) << "vehicle motion (vehicle dear vs cheap)";
  EXPECT_LT(arm_b, 0.1 * arm_a) << "arm motion (arm dear vs cheap)";
}

TEST(Vehicle, WeightsShiftMotionBetweenFloatingBaseAndArm) {
  expectWeightsShiftMotion("uvms_kinematic.yaml", 6, 5, Eigen::Vector3d(-0.15, 0.2, -0.1));
}
TEST(Vehicle, WeightsShiftMotionBetweenWheeledBaseAndArm) {
  expectWeightsShiftMotion("wheeled_kinematic.yaml", 2, 4, Eigen::Vector3d(-0.15, 0.2, 0.0));
}

// --- the shipped configs ----------------------------------------------------------------

// Stated tracking bounds of the shipped runs (docs/vehicles.md). Kinematic: rms < 2 mm.
// Dynamic (mj_step physics, vehicle and arm through their low-level loops): floating base
// rms < 1 cm and max < 4 cm; wheeled base rms < 2 cm and max < 10 cm (the base starts at
// rest while the target starts at 0.68 m/s, so the peak is at the start); after the first
// 3 s both stay below 3 cm.
TEST(Vehicle, ShippedConfigsTrackWithinTheStatedBounds) {
  struct Case {
    const char* file;
    double rms, max, after3;
  } cases[] = {{"uvms_kinematic.yaml", 2e-3, 5e-3, 5e-3},
               {"wheeled_kinematic.yaml", 2e-3, 5e-3, 5e-3},
               {"uvms_dynamic.yaml", 0.01, 0.04, 0.03},
               {"wheeled_dynamic.yaml", 0.02, 0.10, 0.03}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    Recorder rec;
    const RunResult r = runRecorded(shippedConfig(c.file), &rec);
    ASSERT_EQ(r.status, RunStatus::Ok);
    EXPECT_LT(r.metrics.rms_position_error, c.rms);
    EXPECT_LT(r.metrics.max_position_error, c.max);
    double late = 0;
    for (const auto& s : rec.ticks)
      if (s.t >= 3.0) late = std::max(late, s.pos_err);
    EXPECT_LT(late, c.after3);
    EXPECT_GT(r.vehicle.distance, 3.0);  // the target is out of the arm's reach: the base moved
  }
}

// Dynamic mode couples vehicle and arm: with the vehicle commanded (almost) still and the
// arm moving, the arm's reaction and the drag push the floating vehicle, and its velocity
// loop pulls it back: it moves measurably (> 0.1 mm of path) but drifts little (< 2 cm). In
// kinematic mode the same command moves it only by its tiny commanded share (weights 1e6:
// ~2e-5 m of path), less than 5% of the dynamic-mode motion (~1.6e-3 m).
TEST(Vehicle, ArmMotionDisturbsTheFloatingVehicleInDynamicMode) {
  const std::vector<std::string> o = {"controller.weights=[1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1, 1, 1, 1, 1]",
                                      "target.path=circle",
                                      "target.radius=0.15",
                                      "target.period=4",
                                      "target.point=[1.089, 0, -0.308]",
                                      "target.phase=0",
                                      "sim.duration=8"};
  std::vector<std::string> od = o;
  od.push_back("sim.mode=dynamic");
  const RunResult dyn = runExperiment(shippedConfig("uvms_dynamic.yaml", od), RunOptions{});
  ASSERT_EQ(dyn.status, RunStatus::Ok);
  const double drift = dyn.vehicle.final_pose.head<3>().norm();
  EXPECT_GT(dyn.vehicle.distance, 1e-4);
  EXPECT_LT(drift, 0.02);
  std::vector<std::string> ok = o;
  ok.push_back("sim.mode=kinematic");
  const RunResult kin = runExperiment(shippedConfig("uvms_dynamic.yaml", ok), RunOptions{});
  EXPECT_LT(kin.vehicle.distance, 0.05 * dyn.vehicle.distance);
}

// --- summary and config errors ----------------------------------------------------------

TEST(Vehicle, SummaryHasPoseDistanceAndSlip) {
  // The summary's vehicle fields against the same quantities recomputed from the recorded
  // ticks: final pose = eta at the last tick (the run ends there), distance = the sum of the
  // reference point's steps between ticks, peak slip = max |lateral slip| (kinematic mode
  // samples it once per tick).
  const Config c = shippedConfig("wheeled_kinematic.yaml", {"sim.duration=1"});
  Recorder rec;
  const RunResult r = runRecorded(c, &rec);
  ASSERT_EQ(r.status, RunStatus::Ok);
  ASSERT_GT(rec.ticks.size(), 2u);
  double distance = 0, peak_slip = 0;
  for (size_t k = 1; k < rec.ticks.size(); ++k) {
    distance += (rec.ticks[k].ref - rec.ticks[k - 1].ref).norm();
    peak_slip = std::max(peak_slip, std::abs(rec.ticks[k].slip));
  }
  ASSERT_GT(distance, 0.05);  // it drove
  const nlohmann::json j = nlohmann::json::parse(summaryJson(c, r));
  const nlohmann::json& v = j.at("vehicle");
  EXPECT_EQ(v.at("type"), "wheeled");
  EXPECT_EQ(v.at("body"), c.vehicle.body);
  EXPECT_EQ(v.at("locked"), false);
  const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int a = 0; a < 6; ++a) {
    EXPECT_NEAR(v.at("final_pose").at(names[a]).get<double>(), rec.ticks.back().eta[a], 1e-12) << names[a];
  }
  EXPECT_NEAR(v.at("distance_m").get<double>(), distance, 1e-12 * distance);
  EXPECT_NEAR(v.at("peak_lateral_slip_mps").get<double>(), peak_slip, 1e-15);
}

std::string errorOf(const char* config, const std::vector<std::string>& o) {
  try {
    const Config c = shippedConfig(config, o);
    Plant plant(c);
    runExperiment(c, RunOptions{});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Vehicle, ConfigErrorsNameTheKeyAndTheChoices) {
  EXPECT_NE(errorOf("uvms_kinematic.yaml", {"vehicle.type=floatin"}).find("choices are: none, floating, wheeled"),
            std::string::npos);
  EXPECT_NE(errorOf("uvms_kinematic.yaml", {"vehicle.body=hull"}).find("key 'vehicle.body': body 'hull' not found"),
            std::string::npos);
  EXPECT_NE(errorOf("uvms_kinematic.yaml", {"vehicle.body=arm_base"}).find("needs a free joint"), std::string::npos);
  EXPECT_NE(errorOf("wheeled_kinematic.yaml", {"vehicle.wheel_joints=[wheel_left]"}).find("vehicle.wheel_joints"),
            std::string::npos);
  EXPECT_NE(errorOf("wheeled_kinematic.yaml", {"vehicle.wheel_joints=[wheel_left, wheel_rigth]"}).find("joints are:"),
            std::string::npos);
  EXPECT_NE(errorOf("wheeled_kinematic.yaml", {"vehicle.wheel_joints=[wheel_right, wheel_left]"}).find("left"),
            std::string::npos);
  EXPECT_NE(errorOf("wheeled_kinematic.yaml", {"model.joints=[wheel_left, arm_yaw]"}).find("belongs to the vehicle"),
            std::string::npos);
  EXPECT_NE(errorOf("uvms_kinematic.yaml", {"vehicle.eta0=[1, 2, 3]"}).find("vehicle.eta0"), std::string::npos);
  EXPECT_NE(errorOf("uvms_kinematic.yaml", {"controller.weights=[1, 2]"}).find("zeta = [u, v, w, p, q, r, arm_yaw"),
            std::string::npos);
  EXPECT_NE(errorOf("uvms_kinematic.yaml", {"vehicle.whel_radius=1"}).find("did you mean 'vehicle.wheel_radius'"),
            std::string::npos);
}

}  // namespace
}  // namespace vmsim
