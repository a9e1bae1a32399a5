#include "python/interruptible.hpp"

#include <chrono>
#include <exception>
#include <future>

#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace smarm::python {
namespace {

// How often the waiting thread looks for a signal: Ctrl-C stops a run within a blink.
constexpr std::chrono::milliseconds kSignalCheck{20};

}  // namespace

void run_interruptible(const std::function<void()>& work, std::atomic<bool>& stop) {
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* trace = nullptr;
  std::exception_ptr failure;
  {
    py::gil_scoped_release unlocked;
    std::future<void> done = std::async(std::launch::async, work);
    while (done.wait_for(kSignalCheck) != std::future_status::ready) {
      if (type) continue;  // interrupted: waiting for the work to reach its next check
      py::gil_scoped_acquire locked;
      // Signals are handled on Python's main thread only; elsewhere this returns 0.
      if (PyErr_CheckSignals() != 0) {
        PyErr_Fetch(&type, &value, &trace);
        stop.store(true);
      }
    }
    try {
      done.get();
    } catch (...) {
      failure = std::current_exception();
    }
  }
  if (type) {
    PyErr_Restore(type, value, trace);
    throw py::error_already_set();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace smarm::python
