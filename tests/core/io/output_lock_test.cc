// The --out lock: one holder at a time (flock is per open file, so a second OutputLock in the
// same process is refused just as a second process is), released on destruction, stale
// temporary files removed, and a non-directory --out refused as bad input.
#include "core/io/output_lock.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/config/config_schema.h"

namespace vmsim {
namespace {
namespace fs = std::filesystem;

std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/vmsim_lock_" + name;
  fs::remove_all(d);
  return d;
}

std::string errorOf(const std::string& dir) {
  try {
    OutputLock second(dir);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OutputLock, CreatesTheDirectoryAndRefusesASecondHolderUntilReleased) {
  const std::string d = tempDir("two") + "/nested/out";
  {
    OutputLock first(d);
    EXPECT_TRUE(fs::is_directory(d));
    const std::string e = errorOf(d);
    EXPECT_EQ(e, "--out " + d + ": another vmsim process (pid " + std::to_string(getpid()) +
                     ") is writing this directory (it holds " + d +
                     "/.vmsim.lock); wait for it to finish or give another --out");
  }
  EXPECT_EQ(errorOf(d), "(no error)");
}

TEST(OutputLock, ANonDirectoryIsBadInput) {
  const std::string d = tempDir("file");
  fs::create_directories(d);
  std::ofstream(d + "/f") << "x";
  EXPECT_EQ(errorOf(d + "/f"),
            "--out " + d + "/f: exists and is not a directory; give a directory (it is created when missing)");
}

TEST(OutputLock, RemovesOnlyVmsimsTemporaryFilesOfGoneProcesses) {
  const std::string d = tempDir("stale");
  fs::create_directories(d);
  // 999999991.. are beyond any pid_max: their processes are gone. A live pid (ours) is kept, and
  // so is every name vmsim does not write.
  const std::string mine = "log.csv.tmp." + std::to_string(getpid()) + ".0";
  for (const std::string& name : {std::string("log.csv.tmp.999999991.0"), std::string("summary.json.tmp.999999992.3"),
                                  mine, std::string("backup.tmp.999999993.0"), std::string("log.csv"),
                                  std::string("notes.tmp.txt"), std::string("log.csv.tmp.12b.0")}) {
    std::ofstream(d + "/" + name) << "x";
  }
  { OutputLock lock(d); }
  EXPECT_FALSE(fs::exists(d + "/log.csv.tmp.999999991.0"));
  EXPECT_FALSE(fs::exists(d + "/summary.json.tmp.999999992.3"));
  for (const std::string& kept : {mine, std::string("backup.tmp.999999993.0"), std::string("log.csv"),
                                  std::string("notes.tmp.txt"), std::string("log.csv.tmp.12b.0")}) {
    EXPECT_TRUE(fs::exists(d + "/" + kept)) << kept;
  }
}

TEST(OutputLock, StaleTempNamesAreVmsimsOwnOfAGoneProcess) {
  EXPECT_TRUE(isStaleTempName("log.csv.tmp.999999999.0"));
  EXPECT_TRUE(isStaleTempName("summary.json.tmp.999999999.12"));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp." + std::to_string(getpid()) + ".0"));
  EXPECT_FALSE(isStaleTempName(".tmp.999999999.0"));
  EXPECT_FALSE(isStaleTempName("data.tmp.999999999.0"));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp."));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp.999999999"));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp.999999999."));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp.999999999.0.png"));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp.4x.0"));
  EXPECT_FALSE(isStaleTempName("log.csv"));
}

}  // namespace
}  // namespace vmsim
