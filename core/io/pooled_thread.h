// A thread for one job, as std::thread, taken from a process-wide pool of idle threads and
// given back when joined: a run's log writer does not pay for a thread's creation and exit
// (about 60 us on a 2-core virtual machine, a fifth of a 0.5 s kinematic run). At most as
// many threads exist as jobs ever ran at once; idle ones wait on a condition variable and are
// joined when the process exits. A child process made by fork() does not have its parent's
// threads: there the pool starts empty.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace vmsim {

class PooledThread {
 public:
  PooledThread() = default;
  explicit PooledThread(std::function<void()> job);  // runs job on an idle or a new thread
  ~PooledThread();                                   // join()
  PooledThread(PooledThread&&) noexcept;
  PooledThread& operator=(PooledThread&&) noexcept;
  PooledThread(const PooledThread&) = delete;
  PooledThread& operator=(const PooledThread&) = delete;

  bool joinable() const { return worker_ != nullptr; }
  void join();  // waits for the job to return; the thread goes back to the pool

  static std::size_t threadsStarted();  // threads the pool has started in this process

  struct Worker;

 private:
  std::unique_ptr<Worker> worker_;
};

}  // namespace vmsim
