// Pooled threads run each job once, join waits for it, a joined thread runs the next job,
// jobs alive at once get threads of their own, and a forked child starts with no threads.
#include "core/io/pooled_thread.h"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vmsim {
namespace {

TEST(PooledThread, JoinWaitsForTheJob) {
  std::atomic<int> runs{0};
  PooledThread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++runs;
  });
  EXPECT_TRUE(t.joinable());
  t.join();
  EXPECT_FALSE(t.joinable());
  EXPECT_EQ(runs.load(), 1);
}

TEST(PooledThread, AJoinedThreadRunsTheNextJob) {
  PooledThread(([] {})).join();  // at least one idle thread from here on
  const std::size_t before = PooledThread::threadsStarted();
  int sum = 0;
  for (int i = 1; i <= 50; ++i) {
    PooledThread t([&sum, i] { sum += i; });
    t.join();
  }
  EXPECT_EQ(sum, 50 * 51 / 2);
  EXPECT_EQ(PooledThread::threadsStarted(), before);  // no thread started for them
}

TEST(PooledThread, JobsAliveAtOnceRunAtOnce) {
  constexpr int kJobs = 3;
  std::atomic<int> arrived{0};
  std::atomic<int> met{0};
  std::vector<PooledThread> threads;
  for (int i = 0; i < kJobs; ++i) {
    threads.emplace_back([&] {
      ++arrived;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (arrived.load() < kJobs && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
      if (arrived.load() == kJobs) ++met;  // every job was running while this one waited
    });
  }
  for (PooledThread& t : threads) t.join();
  EXPECT_EQ(met.load(), kJobs);
}

TEST(PooledThread, AForkedChildRunsJobsOnThreadsOfItsOwn) {
  PooledThread(([] {})).join();  // the parent has an idle thread, which the child does not have
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::alarm(10);  // a job handed to the parent's thread would never run: die rather than hang
    std::atomic<bool> ran{false};
    PooledThread t([&] { ran = true; });
    t.join();
    ::_exit(ran ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child was killed (signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0)
                                 << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace vmsim
