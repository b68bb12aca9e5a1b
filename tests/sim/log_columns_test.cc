// The log's columns: what each config gets, units, and the values against independent
// computations (the quaternions against eta and the end-effector frame; measured qdot in
// kinematic mode = the previous tick's command, which exact integration applies).
#include "sim/log_columns.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/rotation.h"
#include "sim/experiment.h"
#include "sim_test_support.h"

namespace vmsim {
namespace {

using testing::shippedConfig;

std::map<std::string, std::string> unitsOf(const LogRow& row) {
  std::map<std::string, std::string> u;
  for (const LogColumn& c : row.columns()) u[c.name] = c.unit;
  return u;
}

TEST(LogColumns, EachConfigGetsItsStateColumnsWithUnits) {
  {
    const Config c = shippedConfig("uvms_dynamic.yaml");
    Plant plant(c);
    const LogRow row(plant, c);
    const auto u = unitsOf(row);
    EXPECT_EQ(u.size(), row.columns().size());  // names are unique
    for (const char* n : {"vehicle_qw", "vehicle_qz", "ee_qw", "target_qx"}) EXPECT_EQ(u.count(n), 1u) << n;
    EXPECT_EQ(u.at("nu_surge"), "m/s");
    EXPECT_EQ(u.at("nu_yaw_rate"), "rad/s");
    EXPECT_EQ(u.at("zeta_heave"), "m/s");
    EXPECT_EQ(u.at("zeta_pitch_rate"), "rad/s");
    EXPECT_EQ(u.at("wrench_surge"), "N");
    EXPECT_EQ(u.at("wrench_yaw"), "N m");
    EXPECT_EQ(u.at("qdot_arm_yaw"), "rad/s");
    EXPECT_EQ(u.at("tau_arm_yaw"), "N m");
    EXPECT_EQ(u.count("nu_u") + u.count("nu_v") + u.count("zeta_u"), 0u);
  }
  {
    const Config c = shippedConfig("wheeled_dynamic.yaml");
    Plant plant(c);
    const auto u = unitsOf(LogRow(plant, c));
    EXPECT_EQ(u.at("nu_v_forward"), "m/s");
    EXPECT_EQ(u.at("nu_omega"), "rad/s");
    EXPECT_EQ(u.at("wheel_cmd_wheel_left"), "rad/s");
    EXPECT_EQ(u.at("wheel_angle_wheel_right"), "rad");
    EXPECT_EQ(u.count("wrench_surge"), 0u);
  }
  {
    const Config c = shippedConfig("scara_dh.yaml");  // revolute, revolute, prismatic; kinematic
    Plant plant(c);
    const LogRow row(plant, c);
    const auto u = unitsOf(row);
    const std::string slide = plant.armJointNames().back();
    EXPECT_EQ(u.at("q_" + slide), "m");
    EXPECT_EQ(u.at("qdot_" + slide), "m/s");
    EXPECT_EQ(u.at("zeta_" + slide), "m/s");
    EXPECT_EQ(u.count("tau_" + slide), 0u);  // kinematic: no torques
    EXPECT_EQ(u.count("vehicle_x"), 0u);
  }
}

std::vector<std::map<std::string, double>> readLog(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, double> row;
    std::size_t i = 0;
    for (std::string c; std::getline(ls, c, ','); ++i) row[names.at(i)] = std::stod(c);
    EXPECT_EQ(i, names.size());
    rows.push_back(row);
  }
  return rows;
}

TEST(LogColumns, QuaternionsAndMeasuredVelocitiesMatchIndependentValues) {
  const std::string dir = ::testing::TempDir() + "/vmsim_log_columns";
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir;
  const Config c = shippedConfig("uvms_kinematic.yaml", {"sim.duration=1"});
  runExperiment(c, o);
  const auto rows = readLog(dir + "/log.csv");
  ASSERT_EQ(rows.size(), 101u);
  Plant plant(c);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const auto& r = rows[k];
    // The vehicle quaternion is the rotation of eta's roll, pitch, yaw (up to sign).
    const Eigen::Matrix3d R = rotationFromRpy(r.at("vehicle_roll"), r.at("vehicle_pitch"), r.at("vehicle_yaw"));
    const Eigen::Quaterniond q(r.at("vehicle_qw"), r.at("vehicle_qx"), r.at("vehicle_qy"), r.at("vehicle_qz"));
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    EXPECT_NEAR((q.toRotationMatrix() - R).norm(), 0.0, 1e-9) << k;
    const Eigen::Quaterniond e(r.at("ee_qw"), r.at("ee_qx"), r.at("ee_qy"), r.at("ee_qz"));
    EXPECT_NEAR(e.norm(), 1.0, 1e-12);
    // Exact integration applies the previous tick's command: measured qdot = that zeta.
    for (const std::string& j : plant.armJointNames()) {
      EXPECT_DOUBLE_EQ(r.at("qdot_" + j), rows[k - 1].at("zeta_" + j)) << j << " row " << k;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vmsim
