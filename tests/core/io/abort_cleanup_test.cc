// The abort cleanup: the registered temporary files are removed and the registered children
// killed; nothing else is touched, and a slot freed is reused.
#include "core/io/abort_cleanup.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vmsim {
namespace {

namespace fs = std::filesystem;

TEST(AbortCleanup, RemovesTheRegisteredFilesAndKillsTheRegisteredChildren) {
  const std::string d = ::testing::TempDir() + "/vmsim_abort_cleanup_test";
  fs::remove_all(d);
  fs::create_directories(d);
  for (const char* f : {"/a.tmp.1", "/b.tmp.1", "/done.tmp.1", "/user.txt"}) std::ofstream(d + f) << "x";
  ASSERT_TRUE(registerTemporaryFile(d + "/a.tmp.1"));
  ASSERT_TRUE(registerTemporaryFile(d + "/b.tmp.1"));
  ASSERT_TRUE(registerTemporaryFile(d + "/done.tmp.1"));
  unregisterTemporaryFile(d + "/done.tmp.1");  // committed: renamed away, no longer ours to remove
  const pid_t child = fork();
  if (child == 0) {
    pause();
    _exit(0);
  }
  ASSERT_GT(child, 0);
  ASSERT_TRUE(registerChildProcess(child));
  cleanUpForAbort();
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  unregisterChildProcess(child);
  EXPECT_FALSE(fs::exists(d + "/a.tmp.1"));
  EXPECT_FALSE(fs::exists(d + "/b.tmp.1"));
  EXPECT_TRUE(fs::exists(d + "/done.tmp.1"));
  EXPECT_TRUE(fs::exists(d + "/user.txt"));
  unregisterTemporaryFile(d + "/a.tmp.1");
  unregisterTemporaryFile(d + "/b.tmp.1");
  // Every slot can be taken and given back again; one more than the slots is refused.
  for (int round = 0; round < 2; ++round) {
    for (int i = 0; i < kAbortCleanupSlots; ++i) EXPECT_TRUE(registerTemporaryFile(d + "/f" + std::to_string(i)));
    EXPECT_FALSE(registerTemporaryFile(d + "/one_too_many"));
    for (int i = 0; i < kAbortCleanupSlots; ++i) unregisterTemporaryFile(d + "/f" + std::to_string(i));
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace vmsim
