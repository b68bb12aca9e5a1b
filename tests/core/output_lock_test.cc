// The --out lock: one holder at a time (flock is per open file, so a second OutputLock in the
// same process is refused just as a second process is), released on destruction, stale
// temporary files removed, and a non-directory --out refused as bad input.
#include "core/output_lock.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/config_schema.h"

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
                     ") is writing this directory (it holds " + d + "/.vmsim.lock); wait for it to finish or give another --out");
  }
  EXPECT_EQ(errorOf(d), "(no error)");
}

TEST(OutputLock, ANonDirectoryIsBadInput) {
  const std::string d = tempDir("file");
  fs::create_directories(d);
  std::ofstream(d + "/f") << "x";
  EXPECT_EQ(errorOf(d + "/f"), "--out " + d + "/f: exists and is not a directory; give a directory (it is created when missing)");
}

TEST(OutputLock, RemovesOnlyStaleTemporaryFiles) {
  const std::string d = tempDir("stale");
  fs::create_directories(d);
  for (const char* name : {"log.csv.tmp.123", "summary.json.tmp.9", "log.csv", "notes.tmp.txt", "x.tmp.", "a.tmp.12b"}) {
    std::ofstream(d + "/" + name) << "x";
  }
  { OutputLock lock(d); }
  EXPECT_FALSE(fs::exists(d + "/log.csv.tmp.123"));
  EXPECT_FALSE(fs::exists(d + "/summary.json.tmp.9"));
  for (const char* kept : {"log.csv", "notes.tmp.txt", "x.tmp.", "a.tmp.12b"}) EXPECT_TRUE(fs::exists(d + "/" + kept)) << kept;
}

TEST(OutputLock, TempNamesAreNameDotTmpDotPid) {
  EXPECT_TRUE(isStaleTempName("log.csv.tmp.42"));
  EXPECT_FALSE(isStaleTempName(".tmp.42"));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp."));
  EXPECT_FALSE(isStaleTempName("log.csv.tmp.4x"));
  EXPECT_FALSE(isStaleTempName("log.csv"));
}

}  // namespace
}  // namespace vmsim
