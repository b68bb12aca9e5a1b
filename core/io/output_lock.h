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
  // Holding the lock, it removes DIR's stale temporary files (isStaleTempName) that a killed
  // vmsim left: their process is gone and no other vmsim can be writing DIR. `named_as`: what
  // the messages call DIR ("--out", or "run directory" for the directory a replay reads).
  explicit OutputLock(const std::string& dir, const std::string& named_as = "--out");
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static constexpr const char* kFileName = ".vmsim.lock";

 private:
  int fd_ = -1;
};

// True for a temporary file that vmsim run/render wrote ("log.csv.tmp.PID.N",
// "summary.json.tmp.PID.N", core/io/atomic_file.h) whose process is gone. Nothing else is removed.
bool isStaleTempName(const std::string& name);

}  // namespace vmsim
