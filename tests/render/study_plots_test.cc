// The study figures: which apply to a log, the panels by unit, the range bands and margin
// zones at the model's numbers, the limit lines, the activation columns of either name.
#include "render/study_plots.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>

#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"
#include "tests/required_tools.h"

namespace vmsim::render {
namespace {

// A log of 11 rows at t = 0, 0.1, .. 1 with the given columns, each filled by f(column, t).
CsvLog makeLog(const std::vector<std::string>& names, double (*f)(const std::string&, double)) {
  CsvLog log;
  log.path = "log.csv";
  log.names = {"t"};
  for (const std::string& n : names) log.names.push_back(n);
  log.columns.resize(log.names.size());
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    log.columns[0].push_back(t);
    for (std::size_t i = 1; i < log.names.size(); ++i) log.columns[i].push_back(f(log.names[i], t));
  }
  return log;
}

double ramp(const std::string&, double t) { return 0.5 + t; }
double still(const std::string&, double) { return 1.0; }

// The figure `name` of `figures` (none: not drawn).
std::optional<Figure> find(const std::vector<std::pair<std::string, Figure>>& figures, const std::string& name) {
  for (const auto& [n, f] : figures) {
    if (n == name) return f;
  }
  return std::nullopt;
}

TEST(TaskErrorUnit, FromTheTaskTypeAndTheEeSpace) {
  EXPECT_EQ(taskErrorUnit("ee", "position"), "m");
  EXPECT_EQ(taskErrorUnit("ee", "pose"), "");  // m and rad rows: mixed
  EXPECT_EQ(taskErrorUnit("joint_limits", "position"), "rad");
  EXPECT_EQ(taskErrorUnit("vehicle_attitude_2", "position"), "rad");  // a repeated type
  EXPECT_EQ(taskErrorUnit("manipulability", "position"), "");
  EXPECT_EQ(taskErrorUnit("obstacle_2", "position"), "m");
  EXPECT_EQ(taskErrorUnit("vehicle_altitude", "position"), "m");
}

TEST(StudyFigures, TasksOnlyForAStackWithOnePanelPerUnitAndEitherActivationName) {
  const CsvLog one = makeLog({"err_ee"}, ramp);
  EXPECT_FALSE(find(studyFigures(one, {}, "position", {}), "tasks"));
  const CsvLog log = makeLog(
      {"err_joint_limits", "err_ee", "err_vehicle_attitude", "activation_joint_limits", "active_vehicle_attitude"},
      ramp);
  const std::optional<Figure> f = find(studyFigures(log, {}, "position", {}), "tasks");
  ASSERT_TRUE(f);
  ASSERT_EQ(f->panels.size(), 4u);
  EXPECT_EQ(f->panels[0].ylabel, "error norm [rad]");  // joint_limits and vehicle_attitude
  EXPECT_TRUE(f->panels[0].log_y);
  ASSERT_EQ(f->panels[0].series.size(), 2u);
  EXPECT_EQ(f->panels[0].series[0].title, "level 1: joint_limits");
  EXPECT_EQ(f->panels[0].series[1].title, "level 3: vehicle_attitude");
  EXPECT_EQ(f->panels[1].ylabel, "error norm [m]");
  EXPECT_EQ(f->panels[2].ylabel, "activation [0, 1]");
  EXPECT_FALSE(f->panels[2].log_y);
  EXPECT_EQ(f->panels[3].ylabel, "active rows");
}

TEST(StudyFigures, AStackLevelAlwaysAtZeroGetsALinearAxis) {
  const CsvLog log = makeLog({"err_joint_limits", "err_ee"},
                             [](const std::string& n, double t) { return n == "err_ee" ? 0.5 + t : 0.0; });
  const std::optional<Figure> f = find(studyFigures(log, {}, "position", {}), "tasks");
  ASSERT_TRUE(f);
  EXPECT_FALSE(f->panels[0].log_y);  // nothing positive to put on a log axis
  EXPECT_TRUE(f->panels[1].log_y);
}

TEST(StudyFigures, JointsAgainstTheirRangeBandsAndMarginZones) {
  const CsvLog log = makeLog({"q_a", "q_b", "qdot_a"}, ramp);
  RunModelInfo model;
  model.joints = {{"a", -1.0, 2.0, 0.25}, {"b", -0.1, 0.1, 0.5}};  // b: margin capped at half its range
  const std::optional<Figure> f = find(studyFigures(log, model, "position", {{"q_a", "rad"}}), "joints");
  ASSERT_TRUE(f);
  ASSERT_EQ(f->panels.size(), 2u);  // qdot_ is no joint position
  EXPECT_EQ(f->panels[0].ylabel, "a [rad]");
  const std::vector<PlotSeries>& a = f->panels[0].series;
  ASSERT_EQ(a.size(), 4u);  // range, lower zone, upper zone, q
  EXPECT_EQ(a[0].style, SeriesStyle::kBand);
  EXPECT_EQ(a[0].y, (std::vector<double>{-1.0, -1.0}));
  EXPECT_EQ(a[0].y2, (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(a[1].y, (std::vector<double>{-1.0, -1.0}));
  EXPECT_EQ(a[1].y2, (std::vector<double>{-0.75, -0.75}));
  EXPECT_EQ(a[2].y, (std::vector<double>{1.75, 1.75}));
  EXPECT_EQ(a[2].y2, (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(a[3].title, "q_a");
  EXPECT_EQ(a[3].y, log.column("q_a"));
  const std::vector<PlotSeries>& b = f->panels[1].series;
  ASSERT_EQ(b.size(), 4u);
  EXPECT_NEAR(b[1].y2[0], 0.0, 1e-15);  // -0.1 + min(0.5, 0.1)
  // Unknown ranges (no model): the positions alone.
  const std::optional<Figure> bare = find(studyFigures(log, {}, "position", {}), "joints");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->panels[0].series.size(), 1u);
}

TEST(StudyFigures, VehicleOnlyWhenTheBaseMovesWithAltitudeWhereLogged) {
  const std::vector<std::string> pose = {"vehicle_x",     "vehicle_y",   "vehicle_z", "vehicle_roll",
                                         "vehicle_pitch", "vehicle_yaw", "nu_surge",  "zeta_surge"};
  EXPECT_FALSE(find(studyFigures(makeLog(pose, still), {}, "position", {}), "vehicle"));
  std::vector<std::string> with_altitude = pose;
  with_altitude.push_back("altitude");
  const std::optional<Figure> f =
      find(studyFigures(makeLog(with_altitude, ramp), {}, "position", {{"nu_surge", "m/s"}}), "vehicle");
  ASSERT_TRUE(f);
  ASSERT_EQ(f->panels.size(), 4u);
  EXPECT_EQ(f->panels[0].ylabel, "position [m]");
  EXPECT_EQ(f->panels[1].ylabel, "attitude [rad]");
  EXPECT_EQ(f->panels[2].ylabel, "altitude [m]");
  EXPECT_EQ(f->panels[3].ylabel, "nu [m/s]");
  ASSERT_EQ(f->panels[3].series.size(), 2u);  // measured, commanded in the same colour
  EXPECT_EQ(f->panels[3].series[1].color, paletteStyle(f->panels[3].series[0].palette_index).color);
  EXPECT_EQ(f->panels[3].series[1].dash, 2);
}

TEST(StudyFigures, EffortWithTheLimitsAsLinesAtPlusMinusTheirValue) {
  EXPECT_FALSE(find(studyFigures(makeLog({"q_a"}, ramp), {}, "position", {}), "effort"));  // kinematic
  const CsvLog log = makeLog({"tau_a", "tau_b", "wheel_cmd_l", "wheel_cmd_r"}, ramp);
  RunModelInfo model;
  model.effort_limit = {{"tau_a", 80.0}, {"tau_b", 12.0}, {"wheel_cmd_l", 40.0}, {"wheel_cmd_r", 40.0}};
  const std::optional<Figure> f =
      find(studyFigures(log, model, "position",
                        {{"tau_a", "N m"}, {"tau_b", "N m"}, {"wheel_cmd_l", "rad/s"}, {"wheel_cmd_r", "rad/s"}}),
           "effort");
  ASSERT_TRUE(f);
  ASSERT_EQ(f->panels.size(), 2u);
  EXPECT_EQ(f->panels[0].ylabel, "joint effort [N m]");
  // Different limits: one pair per joint in its colour; the same limit: one grey pair.
  ASSERT_EQ(f->panels[0].series.size(), 6u);
  EXPECT_EQ(f->panels[0].series[2].title, "a limit");
  EXPECT_EQ(f->panels[0].series[2].y, (std::vector<double>{80.0, 80.0}));
  EXPECT_EQ(f->panels[0].series[3].y, (std::vector<double>{-80.0, -80.0}));
  EXPECT_EQ(f->panels[0].series[5].y, (std::vector<double>{-12.0, -12.0}));
  EXPECT_EQ(f->panels[0].series[4].color, paletteStyle(1).color);
  ASSERT_EQ(f->panels[1].series.size(), 4u);
  EXPECT_EQ(f->panels[1].series[2].title, "limit +-40");
  EXPECT_GT(f->panels[1].y_pad, 0.0);  // the lines drawn inside the frame
}

TEST(StudyFigures, ThrustsAgainstTheirForwardAndReverseLimits) {
  const CsvLog log = makeLog({"thrust_a", "thrust_b", "wrench_surge"}, ramp);
  RunModelInfo model;
  model.effort_limit = {{"thrust_a", 50.0}, {"thrust_b", 50.0}};
  model.effort_lower = {{"thrust_a", 40.0}, {"thrust_b", 40.0}};
  const std::optional<Figure> f = find(
      studyFigures(log, model, "position", {{"thrust_a", "N"}, {"thrust_b", "N"}, {"wrench_surge", "N"}}), "effort");
  ASSERT_TRUE(f);
  ASSERT_EQ(f->panels.size(), 2u);
  EXPECT_EQ(f->panels[0].ylabel, "thrust [N]");
  ASSERT_EQ(f->panels[0].series.size(), 4u);
  EXPECT_EQ(f->panels[0].series[2].title, "limit +50 / -40");
  EXPECT_EQ(f->panels[0].series[2].y, (std::vector<double>{50.0, 50.0}));
  EXPECT_EQ(f->panels[0].series[3].y, (std::vector<double>{-40.0, -40.0}));
  EXPECT_EQ(f->panels[1].ylabel, "thrust wrench [N]");
  EXPECT_EQ(f->panels[1].series.size(), 1u);  // the wrench has no limit of its own
}

TEST(RunModelInfo, ThrusterLimitsOfADynamicFloatingBaseFromItsModel) {
  const std::string dir = testing::makeTempDir();
  std::ifstream in(std::string(VMSIM_SOURCE_DIR) + "/configs/rov8_task_priority.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("../mjcf/"), 8, std::string(VMSIM_SOURCE_DIR) + "/mjcf/");
  std::ofstream(dir + "/config.effective.yaml") << text;
  const RunModelInfo info = runModelInfo(dir);
  // mjcf/rov8_arm4.xml: eight thrusters, ctrlrange -40 .. 50 at gear 1: 50 N forward, 40 N reverse.
  for (const char* t : {"front_right", "rear_left", "vert_front_left", "vert_rear_right"}) {
    ASSERT_EQ(info.effort_limit.count(std::string("thrust_") + t), 1u) << t;
    EXPECT_DOUBLE_EQ(info.effort_limit.at(std::string("thrust_") + t), 50.0);
    EXPECT_DOUBLE_EQ(info.effort_lower.at(std::string("thrust_") + t), 40.0);
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

// What the figures read from a run directory's config.effective.yaml and the model it names.
TEST(RunModelInfo, RangesMarginAndNoLimitsOfAKinematicRunFromItsConfig) {
  const std::string dir = testing::makeTempDir();
  std::ofstream(dir + "/config.effective.yaml") << "model:\n  mjcf: " << VMSIM_SOURCE_DIR
                                                << "/mjcf/arm7.xml\n  site: ee\nsim:\n  mode: kinematic\n"
                                                   "  duration: 1\ntask:\n  space: position\n"
                                                   "target:\n  path: static\n  point: [-0.74, 0.007, 0.841]\n";
  const RunModelInfo info = runModelInfo(dir);
  ASSERT_EQ(info.joints.size(), 7u);
  EXPECT_EQ(info.joints[0].name, "a1");
  EXPECT_DOUBLE_EQ(info.joints[0].lo, -2.9670597283903604);  // mjcf/arm7.xml's range of a1
  EXPECT_DOUBLE_EQ(info.joints[0].hi, 2.9670597283903604);
  EXPECT_DOUBLE_EQ(info.joints[0].margin, 0.1);  // the default stack's joint_limits task, its default margin
  EXPECT_TRUE(info.effort_limit.empty());        // kinematic: no torque loop limit, no actuators
  EXPECT_TRUE(runModelInfo(dir + "/nonexistent").joints.empty());
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace vmsim::render
