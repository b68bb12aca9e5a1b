#include "python/interruptible.h"

#include <chrono>
#include <exception>
#include <future>
#include <thread>

#include <pybind11/pybind11.h>

namespace vmsim::python {

namespace py = pybind11;

void runInterruptibly(const std::function<void(const std::atomic<bool>* cancel)>& work) {
  std::atomic<bool> cancel{false};
  std::promise<void> finished;
  std::future<void> done = finished.get_future();
  std::thread worker([&] {
    try {
      work(&cancel);
      finished.set_value();
    } catch (...) {
      finished.set_exception(std::current_exception());
    }
  });
  bool signalled = false;
  for (;;) {
    std::future_status s;
    {
      const py::gil_scoped_release release;
      s = done.wait_for(std::chrono::milliseconds(50));
    }
    if (s == std::future_status::ready) break;
    if (!signalled && PyErr_CheckSignals() != 0) {  // a handler raised: stop the work, keep the exception
      signalled = true;
      cancel.store(true);
    }
  }
  worker.join();
  if (signalled) {
    // The work's own outcome (normally a cancelled result) is superseded by the signal's
    // exception, which is pending: an error in the work is dropped only here.
    try {
      done.get();
    } catch (...) {
    }
    throw py::error_already_set();
  }
  done.get();
}

}  // namespace vmsim::python
