// Long C++ work (a run, a sweep) with the GIL released and Ctrl-C honoured: the work runs on
// a thread of its own while the calling thread waits without the GIL, taking it back every
// 50 ms to let Python see a signal. On KeyboardInterrupt (or any exception a signal handler
// raises) the work is asked to stop through its cancel flag, as the CLI's first Ctrl-C asks
// it: it finishes cleanly (its outputs whole), then the Python exception propagates.
#pragma once

#include <atomic>
#include <functional>

namespace vmsim::python {

// Runs work(cancel) as described; an exception the work throws is re-thrown here (with the
// GIL held). Called with the GIL held.
void runInterruptibly(const std::function<void(const std::atomic<bool>* cancel)>& work);

}  // namespace vmsim::python
