// The core's work off the GIL, and Ctrl-C during it: the caller's thread (holding the GIL)
// hands the work to a thread of its own, releases the GIL (other Python threads run, and
// two runs run at once), and checks for signals every few hundredths of a second. A
// KeyboardInterrupt raises the stop flag the core's runs check between solver calls
// (Simulator::set_stop_flag, Sweep::run), waits for the work to stop at a consistent state,
// and is raised in Python.
#pragma once

#include <atomic>
#include <functional>

namespace smarm::python {

/// Runs `work` with the GIL released; `stop` is the flag it gives the core. Rethrows what
/// `work` throws, unless a signal handler raised (KeyboardInterrupt): then that is raised
/// (pybind11::error_already_set), whatever `work` threw when it stopped (Interrupted).
/// Call with the GIL held.
void run_interruptible(const std::function<void()>& work, std::atomic<bool>& stop);

}  // namespace smarm::python
