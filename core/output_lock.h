// An exclusive lock on an output directory, so two vmsim processes never write the same
// --out at once: DIR/.vmsim.lock is opened and flock(2)ed (LOCK_EX | LOCK_NB) for the life of
// the OutputLock. The kernel drops the lock when the process ends in any way (exit, signal,
// SIGKILL), so a stale lock file never blocks a later run; the file itself stays (removing a
// locked file would let a third process lock a new inode while the second still holds the old).
#pragma once

#include <string>

namespace vmsim {

class OutputLock {
 public:
  // Creates DIR (and its parents) when missing, then takes the lock. Throws ConfigError
  // (exit 2) when DIR exists and is not a directory, or another process holds the lock (its
  // pid named); std::runtime_error (exit 1) when DIR or the lock file cannot be created.
  // Holding the lock, it removes DIR's stale temporary files ("NAME.tmp.PID", see
  // sim/atomic_file.h) that a killed vmsim left: no live process can be writing them.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static constexpr const char* kFileName = ".vmsim.lock";

 private:
  int fd_ = -1;
};

// True for the names of vmsim's temporary files, "NAME.tmp.PID" (PID all digits).
bool isStaleTempName(const std::string& name);

}  // namespace vmsim
