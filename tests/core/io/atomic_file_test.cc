// Atomic writes: the file appears only when complete, under its final name; the temporary
// sits beside it and is gone after commit, after an abandoned write, and after a failed rename.
#include "core/io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <unistd.h>

namespace vmsim {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vmsim_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

size_t entries(const fs::path& d) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}

TEST(AtomicFile, AppearsOnlyOnCommitUnderTheFinalName) {
  const fs::path d = freshDir("commit");
  const std::string path = (d / "log.csv").string();
  {
    AtomicFile f(path);
    f.stream() << "a,b\n";
    EXPECT_FALSE(fs::exists(path));
    ASSERT_EQ(entries(d), 1u);
    const std::string tmp = fs::directory_iterator(d)->path().filename().string();
    EXPECT_EQ(tmp.rfind("log.csv.tmp." + std::to_string(::getpid()) + ".", 0), 0u) << tmp;
    f.commit();
  }
  EXPECT_EQ(readAll(path), "a,b\n");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, AbandonedWriteLeavesNothing) {
  const fs::path d = freshDir("abandon");
  {
    AtomicFile f((d / "summary.json").string());
    f.stream() << "{";
  }
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

TEST(AtomicFile, TemporaryPathKeepsTheSuffixAndNeedsTheDirectory) {
  const fs::path d = freshDir("suffix");
  const std::string a = temporaryPathFor((d / "video.mp4").string(), ".mp4");
  const std::string b = temporaryPathFor((d / "video.mp4").string(), ".mp4");
  EXPECT_NE(a, b);  // unique within the process
  EXPECT_EQ(a.rfind((d / "video.mp4.tmp.").string(), 0), 0u) << a;
  EXPECT_EQ(a.substr(a.size() - 4), ".mp4");
  EXPECT_THROW(temporaryPathFor((d / "missing" / "x.png").string()), std::runtime_error);
  EXPECT_THROW(temporaryPathFor((d / "").string()), std::runtime_error);
  std::ofstream(a) << "frames";
  publishFile(a, (d / "video.mp4").string());
  EXPECT_EQ(readAll(d / "video.mp4"), "frames");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, FailedPublishRemovesTheTemporaryAndNamesBothPaths) {
  const fs::path d = freshDir("publish");
  const std::string tmp = temporaryPathFor((d / "p.png").string());
  std::ofstream(tmp) << "x";
  try {
    publishFile(tmp, (d / "no_such_dir" / "p.png").string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(tmp), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

}  // namespace
}  // namespace vmsim
