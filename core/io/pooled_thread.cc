#include "core/io/pooled_thread.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>

namespace vmsim {

// One pooled thread: it runs `job` when one is given, then waits for the next or for quit.
struct PooledThread::Worker {
  std::mutex mutex;
  std::condition_variable wake;      // a job was given, or quit
  std::condition_variable finished;  // the job returned
  std::function<void()> job;         // set from the start of a job to its join
  bool done = false;                 // the job returned
  bool quit = false;
  std::thread thread;

  void loop() {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return quit || (job && !done); });
      if (quit) return;
      lock.unlock();
      job();  // nobody else touches job until done is set
      lock.lock();
      done = true;
      finished.notify_all();
    }
  }
};

namespace {

std::atomic<std::size_t> threads_started{0};

class Pool {
 public:
  ~Pool() {  // at exit: the idle threads are told to quit and joined
    std::vector<std::unique_ptr<PooledThread::Worker>> idle;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      idle.swap(idle_);
    }
    for (std::unique_ptr<PooledThread::Worker>& w : idle) {
      {
        std::lock_guard<std::mutex> lock(w->mutex);
        w->quit = true;
      }
      w->wake.notify_one();
      w->thread.join();
    }
  }

  // An idle worker, or null.
  std::unique_ptr<PooledThread::Worker> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pid_ != ::getpid()) {  // a child made by fork(): the parent's threads are not in it
      for (std::unique_ptr<PooledThread::Worker>& w : idle_) static_cast<void>(w.release());  // left alone
      idle_.clear();
      pid_ = ::getpid();
    }
    if (idle_.empty()) return nullptr;
    std::unique_ptr<PooledThread::Worker> w = std::move(idle_.back());
    idle_.pop_back();
    return w;
  }

  void giveBack(std::unique_ptr<PooledThread::Worker> w) {
    std::lock_guard<std::mutex> lock(mutex_);
    idle_.push_back(std::move(w));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<PooledThread::Worker>> idle_;
  pid_t pid_ = ::getpid();
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

PooledThread::PooledThread(std::function<void()> job) : worker_(pool().take()) {
  if (!worker_) {
    worker_ = std::make_unique<Worker>();
    worker_->job = std::move(job);  // before the thread starts: its first wait finds it
    Worker* w = worker_.get();
    w->thread = std::thread([w] { w->loop(); });
    threads_started.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(worker_->mutex);
    worker_->job = std::move(job);
  }
  worker_->wake.notify_one();
}

PooledThread::~PooledThread() { join(); }

PooledThread::PooledThread(PooledThread&& other) noexcept = default;

PooledThread& PooledThread::operator=(PooledThread&& other) noexcept {
  if (this != &other) {
    join();
    worker_ = std::move(other.worker_);
  }
  return *this;
}

void PooledThread::join() {
  if (!worker_) return;
  {
    std::unique_lock<std::mutex> lock(worker_->mutex);
    worker_->finished.wait(lock, [&] { return worker_->done; });
    worker_->job = nullptr;
    worker_->done = false;
  }
  pool().giveBack(std::move(worker_));
}

std::size_t PooledThread::threadsStarted() { return threads_started.load(std::memory_order_relaxed); }

}  // namespace vmsim
