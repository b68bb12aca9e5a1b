// The run log: the reader selects by name and names file, line and column on bad input; the
// writer's header is runLogColumns' names and its rows are the observed ticks (every
// log_every-th), with the values the run reported.
#include "sim/log/run_log.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"
#include "core/solvers/jacobian_measures.h"
#include "sim/plant.h"
#include "sim/vehicles/floating_base.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

std::string runLogTempDir() {
  char dir[] = "/tmp/vmsim_run_log_test_XXXXXX";
  if (mkdtemp(dir) == nullptr) throw std::runtime_error("mkdtemp failed");
  return dir;
}

std::string writeFile(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/log.csv";
  std::ofstream(path) << text;
  return path;
}

TEST(CsvLog, SelectsColumnsByNameAndPrefix) {
  const std::string dir = runLogTempDir();
  const CsvLog log = readCsvLog(writeFile(dir, "t,zeta_a,pos_err,zeta_b\n0,1,2,3\n0.5,-1e-3,2.5,nan\n"));
  EXPECT_EQ(log.rows(), 2u);
  EXPECT_EQ(log.column("pos_err"), (std::vector<double>{2, 2.5}));
  EXPECT_DOUBLE_EQ(log.column("zeta_a")[1], -1e-3);
  EXPECT_TRUE(std::isnan(log.column("zeta_b")[1]));
  EXPECT_EQ(log.namesWithPrefix("zeta_"), (std::vector<std::string>{"zeta_a", "zeta_b"}));
  EXPECT_TRUE(log.has("t"));
  EXPECT_FALSE(log.has("q_x"));
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(CsvLog, MalformedRowNamesFileAndLine) {
  const std::string dir = runLogTempDir();
  const std::string path = writeFile(dir, "t,x\n0,1\n1,abc\n");
  try {
    readCsvLog(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(path + ":3: column 'x'"), std::string::npos) << what;
    EXPECT_NE(what.find("'x'"), std::string::npos) << what;
  }
  EXPECT_THROW(readCsvLog(writeFile(dir, "t,x\n0,1,2\n")), std::runtime_error);
  EXPECT_THROW(readCsvLog(writeFile(dir, "")), std::runtime_error);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(CsvLog, MissingColumnListsAvailableColumns) {
  const std::string dir = runLogTempDir();
  const CsvLog log = readCsvLog(writeFile(dir, "t,pos_err\n0,1\n"));
  try {
    log.column("sigma_min");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("columns are: t, pos_err"), std::string::npos) << e.what();
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

// Records every tick's values, to compare with what the log holds.
struct TickValues : RunObserver {
  std::vector<double> t, pos_err, zeta0;
  void onTick(const Plant&, const TickRecord& r) override {
    t.push_back(r.t);
    pos_err.push_back(r.pos_err);
    zeta0.push_back((*r.zeta)[0]);
  }
};

TEST(RunLogWriter, HeaderIsTheColumnBlocksAndRowsAreEveryLogEveryThTick) {
  const std::string dir = runLogTempDir();
  const Config c = vmsim::testing::shippedConfig("wheeled_kinematic.yaml", {"sim.duration=0.5", "output.log_every=3"});
  std::vector<std::string> expected;
  {
    const Plant plant(c);
    for (const LogColumns& b : runLogColumns(plant)) expected.insert(expected.end(), b.names.begin(), b.names.end());
  }
  TickValues ticks;
  RunOptions o;
  o.out_dir = dir;
  o.observers = {&ticks};
  const RunResult r = runExperiment(c, o);
  ASSERT_EQ(r.status, RunStatus::Ok);
  const CsvLog log = readCsvLog(dir + "/log.csv");
  EXPECT_EQ(log.names, expected);
  EXPECT_TRUE(log.has("vehicle_slip"));  // the wheeled base's own column
  ASSERT_EQ(log.rows(), (ticks.t.size() + 2) / 3);
  const std::string zeta0 = log.namesWithPrefix(log_column::kZetaPrefix).front();
  for (size_t i = 0; i < log.rows(); ++i) {
    EXPECT_EQ(log.column(log_column::kTime)[i], ticks.t[3 * i]);  // shortest round-trip text: exact
    EXPECT_EQ(log.column(log_column::kPositionError)[i], ticks.pos_err[3 * i]);
    EXPECT_EQ(log.column(zeta0)[i], ticks.zeta0[3 * i]);
  }
  std::filesystem::remove_all(dir);
}

std::map<std::string, std::string> unitsOf(const Config& c) {
  const Plant plant(c);
  std::map<std::string, std::string> u;
  const std::vector<LogColumnInfo> table = logColumnTable(runLogColumns(plant));
  for (const LogColumnInfo& col : table) {
    EXPECT_FALSE(col.meaning.empty()) << col.name;
    u[col.name] = col.unit;
  }
  EXPECT_EQ(u.size(), table.size());  // names are unique
  return u;
}

TEST(RunLogColumns, EachConfigGetsItsStateColumnsWithUnits) {
  {
    const auto u = unitsOf(vmsim::testing::shippedConfig("uvms_dynamic.yaml"));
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
    const auto u = unitsOf(vmsim::testing::shippedConfig("wheeled_dynamic.yaml"));
    EXPECT_EQ(u.at("nu_v_forward"), "m/s");
    EXPECT_EQ(u.at("nu_omega"), "rad/s");
    EXPECT_EQ(u.at("zeta_v_forward"), "m/s");
    EXPECT_EQ(u.at("wheel_cmd_wheel_left"), "rad/s");
    EXPECT_EQ(u.at("wheel_angle_wheel_right"), "rad");
    EXPECT_EQ(u.count("wrench_surge"), 0u);
  }
  {
    const auto u = unitsOf(vmsim::testing::shippedConfig("uvms_kinematic.yaml"));
    EXPECT_EQ(u.count("wrench_surge") + u.count("tau_arm_yaw"), 0u);  // kinematic: no actuators
  }
  {
    const Config c = vmsim::testing::shippedConfig("scara_dh.yaml");  // revolute, revolute, prismatic; kinematic
    const auto u = unitsOf(c);
    const std::string slide = Plant(c).armJointNames().back();
    EXPECT_EQ(u.at("q_" + slide), "m");
    EXPECT_EQ(u.at("qdot_" + slide), "m/s");
    EXPECT_EQ(u.at("zeta_" + slide), "m/s");
    EXPECT_EQ(u.count("tau_" + slide), 0u);  // kinematic: no torques
    EXPECT_EQ(u.count("vehicle_x"), 0u);
  }
}

TEST(RunLogColumns, QuaternionsAndMeasuredVelocitiesMatchIndependentValues) {
  const std::string dir = runLogTempDir();
  RunOptions o;
  o.out_dir = dir;
  const Config c = vmsim::testing::shippedConfig("uvms_kinematic.yaml", {"sim.duration=1"});
  ASSERT_EQ(runExperiment(c, o).status, RunStatus::Ok);
  const CsvLog log = readCsvLog(dir + "/log.csv");
  ASSERT_EQ(log.rows(), 101u);
  const auto at = [&](const std::string& name, size_t k) { return log.column(name)[k]; };
  const Plant plant(c);
  for (size_t k = 1; k < log.rows(); ++k) {
    // The vehicle quaternion is the rotation of eta's roll, pitch, yaw (up to sign).
    const Eigen::Matrix3d R = rotationFromRpy(at("vehicle_roll", k), at("vehicle_pitch", k), at("vehicle_yaw", k));
    const Eigen::Quaterniond q(at("vehicle_qw", k), at("vehicle_qx", k), at("vehicle_qy", k), at("vehicle_qz", k));
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    EXPECT_NEAR((q.toRotationMatrix() - R).norm(), 0.0, 1e-9) << k;
    const Eigen::Quaterniond e(at("ee_qw", k), at("ee_qx", k), at("ee_qy", k), at("ee_qz", k));
    EXPECT_NEAR(e.norm(), 1.0, 1e-12);
    // Exact integration applies the previous tick's command: measured qdot = that zeta.
    for (const std::string& j : plant.armJointNames()) {
      EXPECT_DOUBLE_EQ(at("qdot_" + j, k), at("zeta_" + j, k - 1)) << j << " row " << k;
    }
  }
  std::filesystem::remove_all(dir);
}

// Dynamic mode's actuator columns against what the simulation applied: an observer reads
// qfrc_applied + qfrc_actuator of the arm DOFs, the floating base's thruster wrench equals
// B times the thrusters' ctrl, and the wheel commands are the wheel servos' ctrl.
TEST(RunLogColumns, DynamicModeActuatorColumnsAreWhatTheSimulationApplied) {
  const std::string dir = runLogTempDir();
  const Config c = vmsim::testing::shippedConfig("uvms_dynamic.yaml", {"sim.duration=0.5"});
  struct Applied : RunObserver {
    std::vector<std::vector<double>> tau, wrench;
    std::vector<int> adr;
    void onStart(const Plant& p, const Config&) override { adr = p.armDofAddresses(); }
    void onTick(const Plant& p, const TickRecord& k) override {
      std::vector<double> row;
      for (int a : adr) row.push_back(k.data->qfrc_applied[a] + k.data->qfrc_actuator[a]);
      tau.push_back(row);
      row.clear();
      const ThrusterLayout& t = static_cast<const FloatingBase*>(p.vehicle())->thrusters();
      Eigen::VectorXd ctrl(t.size());
      for (int j = 0; j < t.size(); ++j) ctrl(j) = k.data->ctrl[t.actuators[static_cast<size_t>(j)]];
      const Vector6d w = t.B * ctrl;  // the body wrench of these ctrl values
      wrench.emplace_back(w.data(), w.data() + 6);
    }
  } applied;
  RunOptions o;
  o.out_dir = dir;
  o.observers = {&applied};
  ASSERT_EQ(runExperiment(c, o).status, RunStatus::Ok);
  const CsvLog log = readCsvLog(dir + "/log.csv");
  const Plant plant(c);
  ASSERT_EQ(log.rows(), applied.tau.size());
  double largest = 0;
  for (size_t k = 0; k < log.rows(); ++k) {
    for (size_t j = 0; j < plant.armJointNames().size(); ++j) {
      EXPECT_EQ(log.column("tau_" + plant.armJointNames()[j])[k], applied.tau[k][j]);
      largest = std::max(largest, std::abs(applied.tau[k][j]));
    }
  }
  EXPECT_GT(largest, 0.1);  // the arm is driven: the column is not a column of zeros
  const char* axes[6] = {"wrench_surge", "wrench_sway", "wrench_heave", "wrench_roll", "wrench_pitch", "wrench_yaw"};
  double thrust = 0;
  for (size_t k = 0; k < log.rows(); ++k) {
    for (size_t a = 0; a < 6; ++a) {
      EXPECT_NEAR(log.column(axes[a])[k], applied.wrench[k][a], 1e-9 * (1 + std::abs(applied.wrench[k][a]))) << axes[a];
      thrust = std::max(thrust, std::abs(applied.wrench[k][a]));
    }
  }
  EXPECT_GT(thrust, 1.0);
  std::filesystem::remove_all(dir);
}

// log.csv's sigma_min, manipulability and condition, computed on the writer thread from the
// ee task Jacobian the tick copied, are the measures of that tick's Jacobian computed here on
// the control thread (read back exactly: the shortest round-trip form): dls on the 6-DOF arm,
// pinv, a projected ee level (task priority), and a planar arm at its singularity (degraded
// ticks). With output.log_every > 1 the run's min_sigma_min is still that of every tick.
// (EXPECT_NEAR with a tolerance 0 is exact equality.)
TEST(RunLogWriter, MeasureColumnsFromTheWriterThreadAreThoseOfEveryTicksEeJacobian) {
  struct Measures : RunObserver {
    JacobianMeasurer measurer;
    std::vector<JacobianMeasures> ticks;
    void onTick(const Plant&, const TickRecord& r) override {
      ticks.push_back(measurer.of(r.controller->eeJacobian()));
    }
  };
  const std::vector<Config> configs = {
      testing::shippedConfig("default.yaml", {"sim.duration=1"}),
      testing::shippedConfig("default.yaml", {"sim.duration=1", "controller.method=pinv"}),
      testing::shippedConfig("uvms_task_priority.yaml", {"sim.duration=1"}),
      testing::shippedConfig("planar_dls_outside.yaml", {"sim.duration=3"})};
  const std::string dir = runLogTempDir();
  for (int every : {1, 7}) {
    for (Config c : configs) {
      c.log_every = every;
      Measures m;
      RunOptions o;
      o.out_dir = dir;
      o.observers = {&m};
      const RunResult r = runExperiment(c, o);
      const CsvLog log = readCsvLog(dir + "/log.csv");
      ASSERT_EQ(log.rows(), (m.ticks.size() + static_cast<size_t>(every) - 1) / static_cast<size_t>(every)) << c.source;
      ASSERT_GT(m.ticks.size(), 50u) << c.source;
      double min = std::numeric_limits<double>::infinity();
      for (const JacobianMeasures& t : m.ticks) min = std::min(min, t.sigma_min);
      EXPECT_EQ(r.metrics.min_sigma_min, min) << c.source << " every " << every;
      // Every row written: the writer measures the ticks this test measures, to the bit. Every
      // 7th: the ticks between are only certified not to lower the run's smallest sigma_min,
      // so a pose task's tracked extremes start from older vectors: the same values to their
      // certificate, 1e-10 relative (core/solvers/tracked_extremes.h).
      const double tol = every == 1 ? 0.0 : 1e-10;
      for (size_t row = 0; row < log.rows(); ++row) {
        const size_t k = row * static_cast<size_t>(every);
        const JacobianMeasures& t = m.ticks[k];
        EXPECT_NEAR(log.column("sigma_min")[row], t.sigma_min, tol * t.sigma_min) << c.source << " tick " << k;
        EXPECT_NEAR(log.column("manipulability")[row], t.manipulability, tol * t.manipulability)
            << c.source << " tick " << k;
        EXPECT_NEAR(log.column("condition")[row], t.condition, tol * t.condition) << c.source << " tick " << k;
      }
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vmsim
