// What an abort from a signal handler must undo: the temporary files being written (so no
// "<name>.tmp.<pid>" is left) and the child processes being fed (ffmpeg, gnuplot, which would
// otherwise go on writing, or re-create, their temporary file). Registration is lock-free
// and cleanUpForAbort() is async-signal-safe (atomics, kill(2), waitid(2), unlink(2) only).
// At most kAbortCleanupSlots files and as many children at once; beyond that, registration
// returns false and the abort leaves that one behind.
#pragma once

#include <string>

#include <sys/types.h>

namespace vmsim {

constexpr int kAbortCleanupSlots = 64;

bool registerTemporaryFile(const std::string& path) noexcept;
void unregisterTemporaryFile(const std::string& path) noexcept;  // after its rename or removal
bool registerChildProcess(pid_t pid) noexcept;
void unregisterChildProcess(pid_t pid) noexcept;  // after it was reaped

// SIGKILLs the registered children and waits until they are dead (waitid, not reaping),
// then unlinks the registered files. From a signal handler
// just before _exit(); also callable from normal code (tests).
void cleanUpForAbort() noexcept;

}  // namespace vmsim
