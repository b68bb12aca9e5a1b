// The run log: the reader selects by name and names file, line and column on bad input; the
// writer's header is runLogColumns' names and its rows are the observed ticks (every
// log_every-th), with the values the run reported.
#include "sim/run_log.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim/plant.h"
#include "sim_test_support.h"

namespace vmsim {
namespace {

namespace testing {
inline std::string makeTempDir() {
  char dir[] = "/tmp/vmsim_run_log_test_XXXXXX";
  if (mkdtemp(dir) == nullptr) throw std::runtime_error("mkdtemp failed");
  return dir;
}
}  // namespace testing

std::string writeFile(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/log.csv";
  std::ofstream(path) << text;
  return path;
}

TEST(CsvLog, SelectsColumnsByNameAndPrefix) {
  const std::string dir = testing::makeTempDir();
  const CsvLog log =
      readCsvLog(writeFile(dir, "t,zeta_a,pos_err,zeta_b\n0,1,2,3\n0.5,-1e-3,2.5,nan\n"));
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
  const std::string dir = testing::makeTempDir();
  const std::string path = writeFile(dir, "t,x\n0,1\n1,abc\n");
  try {
    readCsvLog(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;
    EXPECT_NE(what.find("'x'"), std::string::npos) << what;
  }
  EXPECT_THROW(readCsvLog(writeFile(dir, "t,x\n0,1,2\n")), std::runtime_error);
  EXPECT_THROW(readCsvLog(writeFile(dir, "")), std::runtime_error);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(CsvLog, MissingColumnListsAvailableColumns) {
  const std::string dir = testing::makeTempDir();
  const CsvLog log = readCsvLog(writeFile(dir, "t,pos_err\n0,1\n"));
  try {
    log.column("sigma_min");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("columns are: t, pos_err"), std::string::npos)
        << e.what();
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
  const std::string dir = testing::makeTempDir();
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

}  // namespace
}  // namespace vmsim
