#include "render/csv_log.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>

#include "tests/render/render_test_support.h"

namespace vmsim::render {
namespace {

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

}  // namespace
}  // namespace vmsim::render
