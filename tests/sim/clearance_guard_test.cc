// The hard guarantees of the vehicle_altitude and obstacle tasks (sim/clearance_guard.h) in
// kinematic mode, checked on the logged states by an independent computation: the altitude is
// the hull's height over the flat seabed (vehicle_z + 2.5 m), the clearance the exact distance
// between the arm's capsules and spheres and the pillar, recomputed from the logged joint
// positions. Each test also runs the same targets without the task and shows the bound broken,
// so it can fail.
#include "sim/clearance_guard.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/distance_sensors.h"
#include "sim/experiment.h"
#include "sim/log/run_log.h"
#include "tests/sim/model/model_test_support.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::shippedConfig;

std::vector<double> runColumn(const Config& c, const std::string& dir, const std::string& column, CsvLog* log_out) {
  RunOptions o;
  o.out_dir = dir;
  const RunResult r = runExperiment(c, o);
  EXPECT_EQ(r.status, RunStatus::Ok) << r.reason;
  *log_out = readCsvLog(dir + "/log.csv");
  return log_out->column(column);
}

std::string point(const Eigen::Vector3d& p) {
  return "[" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + "]";
}

// Targets that pull the UVMS of configs/uvms_seabed.yaml down to (and into) the seabed at
// z = -2.5 m: with the vehicle_altitude task (min 1.45 m) the hull's height over it never drops
// below the bound at any tick; with the ee task alone it does.
TEST(ClearanceGuard, TheAltitudeIsNeverBelowItsMinimumInKinematicMode) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.6, 2.0), y(-1.0, 1.0), z(-2.9, -1.9);
  double worst_with = 1e9, worst_without = 1e9;
  for (int i = 0; i < 8; ++i) {
    const std::string target = "target.point=" + point({x(rng), y(rng), z(rng)});
    CsvLog log;
    for (bool with_task : {true, false}) {
      std::vector<std::string> sets = {target, "sim.duration=4"};
      if (!with_task) sets.push_back("tasks=[{type: ee}]");
      const std::vector<double> hull_z = runColumn(shippedConfig("uvms_seabed.yaml", sets),
                                                   ::testing::TempDir() + "/vmsim_altitude_guard", "vehicle_z", &log);
      double& worst = with_task ? worst_with : worst_without;
      for (double zv : hull_z) worst = std::min(worst, zv + 2.5);
      if (with_task) {
        const std::vector<double>& logged = log.column("altitude");
        for (size_t k = 0; k < hull_z.size(); ++k) EXPECT_NEAR(logged[k], hull_z[k] + 2.5, 1e-9) << k;
      }
    }
  }
  std::printf(
      "[ figures ] lowest hull altitude over 8 random targets: %.4f m with the task (min 1.45), %.4f m "
      "without\n",
      worst_with, worst_without);
  EXPECT_GE(worst_with, 1.45 - 1e-9);
  EXPECT_LT(worst_without, 1.45 - 0.05);  // the targets do pull the hull below the bound
}

// The smallest distance between a segment [a, b] (radius ra) and the pillar's segment [c, d]
// (radius rc): f(s) = |p(s) - closest point of [c, d]| is convex in s, minimised by golden
// section (independent of MuJoCo's collision functions).
double capsuleDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& d, double rc) {
  const auto toSegment = [&](double s) {
    const Eigen::Vector3d p = a + s * (b - a);
    const double t = std::clamp((p - c).dot(d - c) / (d - c).squaredNorm(), 0.0, 1.0);
    return (p - (c + t * (d - c))).norm();
  };
  double lo = 0, hi = 1;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 200; ++i) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    (toSegment(m1) < toSegment(m2) ? hi : lo) = toSegment(m1) < toSegment(m2) ? m2 : m1;
  }
  return toSegment((lo + hi) / 2) - ra - rc;
}

// The arm's smallest distance to the pillar at each logged tick, from the logged q_a1..q_a7.
std::vector<double> pillarClearances(const CsvLog& log) {
  char err[512] = "";
  mjModel* m = mj_loadXML(testing::repoPath("mjcf/arm7_obstacle.xml").c_str(), nullptr, err, sizeof err);
  EXPECT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  const int pillar = mj_name2id(m, mjOBJ_GEOM, "pillar");
  const auto ends = [&](int g, Eigen::Vector3d* a, Eigen::Vector3d* b) {
    const Eigen::Vector3d centre(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    const Eigen::Vector3d axis(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]);
    const double half = m->geom_type[g] == mjGEOM_CAPSULE ? m->geom_size[3 * g + 1] : 0.0;
    *a = centre - half * axis;
    *b = centre + half * axis;
  };
  std::vector<double> out;
  for (size_t k = 0; k < log.rows(); ++k) {
    for (int j = 0; j < 7; ++j) d->qpos[j] = log.column("q_a" + std::to_string(j + 1))[k];
    mj_kinematics(m, d);
    Eigen::Vector3d c, e, a, b;
    ends(pillar, &c, &e);
    double smallest = 1e9;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] < mj_name2id(m, mjOBJ_BODY, "link1")) continue;  // world geoms, the target
      ends(g, &a, &b);
      smallest = std::min(smallest, capsuleDistance(a, b, m->geom_size[3 * g], c, e, m->geom_size[3 * pillar]));
    }
    out.push_back(smallest);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return out;
}

// Targets behind and through the pillar of mjcf/arm7_obstacle.xml: with the obstacle task
// (min_distance 0.05 m) no arm geom comes closer to the pillar than 0.05 m at any tick; with
// the ee task alone the arm runs into it.
TEST(ClearanceGuard, NoArmGeomComesCloserToTheObstacleThanItsMinimumInKinematicMode) {
  const std::string base =
      "model:\n  mjcf: ../mjcf/arm7_obstacle.xml\n  site: ee\n  q0: [0, 0.5, 0, -1.2, 0, 0.8, 0]\n"
      "sim:\n  mode: kinematic\n  duration: 4\ntarget:\n  path: static\ncontroller:\n  method: dls\n  gain: 2\n";
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.45, 0.8), y(-0.6, -0.15), z(0.1, 0.9);
  double worst_with = 1e9, worst_without = 1e9;
  for (int i = 0; i < 8; ++i) {
    const std::string target = "target.point=" + point({x(rng), y(rng), z(rng)});
    CsvLog log;
    for (bool with_task : {true, false}) {
      const std::string tasks = with_task ? "tasks=[{type: obstacle, geoms: [pillar], min_distance: 0.05}, {type: ee}]"
                                          : "tasks=[{type: ee}]";
      runColumn(inlineConfig(base, {target, tasks}), ::testing::TempDir() + "/vmsim_obstacle_guard", "t", &log);
      const std::vector<double> clearance = pillarClearances(log);
      double& worst = with_task ? worst_with : worst_without;
      for (double c : clearance) worst = std::min(worst, c);
      if (with_task) {
        const std::vector<double>& logged = log.column("clearance_obstacle");
        for (size_t k = 0; k < clearance.size(); ++k) {
          if (std::isfinite(logged[k])) {
            EXPECT_NEAR(logged[k], clearance[k], 1e-6) << k;
          }
        }
      }
    }
  }
  std::printf(
      "[ figures ] smallest arm-pillar distance over 8 random targets: %.4f m with the task (min 0.05), "
      "%.4f m without\n",
      worst_with, worst_without);
  EXPECT_GE(worst_with, 0.05 - 1e-9);
  EXPECT_LT(worst_without, 0.0);  // without the task the arm passes through the pillar
}

// A guard that may skip its prediction and one that always predicts, given the same commands:
// compare() checks that both answer every command the same way.
struct SkippingAndPredicting {
  SkippingAndPredicting(const Plant& plant, const DistanceSensors& sensors)
      : skipping(plant, sensors, 0.0, 0.0), predicting(plant, sensors, 0.0, 0.0, false) {}
  // Applies both to zeta (dt 0.05 s) on the sensors' readings now; counts the scaled commands.
  void compare(Plant* plant, const DistanceSensors& sensors, const Eigen::VectorXd& zeta, int trial) {
    Eigen::VectorXd a = zeta, b = zeta;
    const bool acted_a = skipping.apply(plant, sensors, 0.05, &a);
    const bool acted_b = predicting.apply(plant, sensors, 0.05, &b);
    ASSERT_EQ(acted_a, acted_b) << trial;
    ASSERT_EQ(a, b) << trial;
    scaled += acted_b ? 1 : 0;
  }
  ClearanceGuard skipping, predicting;
  int scaled = 0;
};

// The skipped prediction (sim/arm_reach.h's bound) never changes the guard's answer: over
// random arm poses near and far from the pillar and random commands, a guard that may skip
// and one that always predicts return the same scaling, and the first skips where the arm is
// far enough.
TEST(ClearanceGuard, SkippingThePredictionNeverChangesTheCommand) {
  const Config c = inlineConfig(
      "model:\n  mjcf: ../mjcf/arm7_obstacle.xml\n  site: ee\n  q0: [0, 0.5, 0, -1.2, 0, 0.8, 0]\n"
      "sim:\n  mode: kinematic\ntarget:\n  path: static\n"
      "tasks: [{type: obstacle, geoms: [pillar], min_distance: 0.05, margin: 0.3}, {type: ee}]\n");
  Plant plant(c);
  DistanceSensors sensors(c, plant);
  SkippingAndPredicting guards(plant, sensors);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> q(-1.5, 1.5), speed(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXd pose(7), zeta(7);
    for (int i = 0; i < 7; ++i) {
      pose[i] = q(rng);
      zeta[i] = speed(rng);
    }
    plant.setArmPositions(pose);
    sensors.measure(&plant, plant.data());
    guards.compare(&plant, sensors, zeta, trial);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(guards.skipping.predictionsSkipped(), 500);
  EXPECT_EQ(guards.predicting.predictionsSkipped(), 0);
  EXPECT_GT(guards.scaled, 10);  // the trials include commands the guard must scale
}

// A UVMS over uneven ground, written as a user writes a model (default classes, a tilted
// seabed plane, a box rock and an ellipsoid boulder, a mocap target): the skipped altitude
// prediction (the vehicle origin's distance bound, DistanceSensors::altitudeLowerBound) never
// changes the guard's answer over random vehicle poses and commands, and the bound is never
// above the measured altitude.
TEST(ClearanceGuard, SkippingTheAltitudePredictionNeverChangesTheCommand) {
  const std::string mjcf = testing::writeModelFile("rocky_uvms.xml", R"(<mujoco model="rocky_uvms">
  <default>
    <default class="rov"><geom type="box" contype="0" conaffinity="0" density="1000" rgba=".9 .7 .1 1"/></default>
    <default class="rock"><geom rgba=".4 .4 .4 1"/></default>
  </default>
  <worldbody>
    <geom name="seabed" type="plane" pos="0 0 -2.5" euler="0.15 -0.1 0" size="20 20 .1"/>
    <geom name="rock" class="rock" type="box" pos="0.8 0.3 -2.2" euler="0 0 0.6" size=".4 .3 .35"/>
    <geom name="boulder" class="rock" type="ellipsoid" pos="-0.7 -0.5 -2.3" size=".6 .4 .5"/>
    <body name="target" mocap="true" pos="1 0 -1"><geom type="sphere" size=".04" contype="0" conaffinity="0"/></body>
    <body name="rov">
      <freejoint/>
      <geom class="rov" size=".5 .3 .2"/>
      <body name="link1" pos=".4 0 -.2">
        <joint name="j1" type="hinge" axis="0 0 1" range="-2 2"/>
        <geom class="rov" pos=".15 0 0" size=".15 .03 .03"/>
        <body name="link2" pos=".3 0 0">
          <joint name="j2" type="hinge" axis="0 1 0" range="-2 2"/>
          <geom class="rov" pos=".15 0 0" size=".15 .03 .03"/>
          <site name="tool" pos=".3 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)");
  const Config c = inlineConfig("model:\n  mjcf: " + mjcf +
                                "\n  site: tool\nvehicle:\n  type: floating\n  body: rov\n"
                                "sim:\n  mode: kinematic\ntask:\n  space: position\ntarget:\n  path: static\n"
                                "tasks: [{type: vehicle_altitude, min: 0.9, margin: 0.3}, {type: ee}]\n");
  Plant plant(c);
  DistanceSensors sensors(c, plant);
  SkippingAndPredicting guards(plant, sensors);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), z(-1.8, 0.5), angle(-0.4, 0.4), speed(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    mjData* d = plant.data();
    const int adr = plant.vehicle()->freeQposAdr();
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(3 * angle(rng), Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    plant.vehicle()->setPose(d, p, R);
    d->qpos[adr + 7] = angle(rng), d->qpos[adr + 8] = angle(rng);
    mj_kinematics(plant.model(), d);
    sensors.measure(&plant, d);
    ASSERT_LE(sensors.altitudeLowerBound(plant.model(), d, 0.0), sensors.readings()[0].d[0] + 1e-12) << trial;
    Eigen::VectorXd zeta(8);
    for (int i = 0; i < 8; ++i) zeta[i] = speed(rng);
    guards.compare(&plant, sensors, zeta, trial);
    if (HasFatalFailure()) return;
  }
  std::printf("[ figures ] altitude predictions skipped: %ld of 2000; commands scaled: %d\n",
              guards.skipping.predictionsSkipped(), guards.scaled);
  EXPECT_GT(guards.skipping.predictionsSkipped(), 300);
  EXPECT_EQ(guards.predicting.predictionsSkipped(), 0);
  EXPECT_GT(guards.scaled, 10);  // the trials include commands the guard must scale
}

}  // namespace
}  // namespace vmsim
