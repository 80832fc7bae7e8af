#include "python/src/interruptible.h"

#include <pybind11/pybind11.h>

#include <chrono>
#include <future>

namespace gdch::python {

namespace py = pybind11;

void RunInterruptible(const std::function<void()>& work, std::atomic<bool>* cancel, bool* interrupted) {
  std::exception_ptr failure;
  bool signalled = false;
  {
    std::future<void> done;
    py::gil_scoped_release release;
    done = std::async(std::launch::async, [&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
    });
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      if (signalled) continue;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {  // a KeyboardInterrupt is now pending
        signalled = true;
        if (cancel) cancel->store(true);
      }
    }
    done.get();
  }
  // an interrupt wins over what the work threw on seeing it cancelled
  if (failure && !signalled) {
    PyErr_Clear();
    std::rethrow_exception(failure);
  }
  if (signalled) {
    if (interrupted) {
      PyErr_Clear();  // the caller keeps what finished; the Python side raises KeyboardInterrupt
      *interrupted = true;
      return;
    }
    throw py::error_already_set();
  }
}

}  // namespace gdch::python
