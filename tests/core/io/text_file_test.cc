// Input files: only regular files of a bounded size are read, so a device, a FIFO or a
// directory given as a config / sweep / DH table / model is a clear error, not a hang.
#include "core/io/text_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "core/config/config_schema.h"

namespace vmsim {
namespace {

namespace fs = std::filesystem;

std::string tempDir() {
  const std::string d = ::testing::TempDir() + "/vmsim_text_file_test";
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(TextFile, OnlyRegularFilesOfBoundedSizeAreRead) {
  const std::string d = tempDir();
  std::ofstream(d + "/ok.yaml") << "sim: {duration: 1}\n";
  std::string text = "stale";
  ASSERT_TRUE(readTextFile(d + "/ok.yaml", &text));
  EXPECT_EQ(text, "sim: {duration: 1}\n");
  EXPECT_EQ(inputFileProblem(d + "/ok.yaml"), "");
  // 19 bytes against a limit of 10: refused, nothing returned.
  EXPECT_EQ(inputFileProblem(d + "/ok.yaml", 10), "is 19 bytes, more than the 10 bytes that vmsim reads");
  EXPECT_FALSE(readTextFile(d + "/ok.yaml", &text, 10));
  EXPECT_EQ(text, "");

  // /dev/zero never ends: reading it used to grow memory without bound.
  EXPECT_EQ(inputFileProblem("/dev/zero"), "is not a regular file (a character device)");
  EXPECT_FALSE(readTextFile("/dev/zero", &text));
  EXPECT_EQ(inputFileProblem(d), "is a directory");
  EXPECT_FALSE(readTextFile(d, &text));
  ASSERT_EQ(mkfifo((d + "/fifo").c_str(), 0600), 0);
  EXPECT_EQ(inputFileProblem(d + "/fifo"), "is not a regular file (a FIFO / pipe)");
  EXPECT_FALSE(readTextFile(d + "/fifo", &text));  // opening it would block without a writer
  EXPECT_EQ(inputFileProblem(d + "/missing"), "does not exist");
  fs::create_symlink(d + "/ok.yaml", d + "/link.yaml");
  EXPECT_EQ(inputFileProblem(d + "/link.yaml"), "");  // a symlink to a regular file is fine

  try {
    readInputFile("/dev/zero", "config file");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "/dev/zero: cannot read the config file: it is not a regular file (a character device); "
                 "vmsim reads only regular files of at most 64 MiB");
  }
  EXPECT_THROW(checkInputFile(d, "MJCF model"), ConfigError);
  EXPECT_EQ(readInputFile(d + "/ok.yaml", "config file"), "sim: {duration: 1}\n");
  fs::remove_all(d);
}

}  // namespace
}  // namespace vmsim
