// The studies of `smarm sweep`, `smarm compare` and `smarm fit` from Python, through the
// core's own Sweep, run_comparison() and fit(): the same plans, the same rows, the same
// numbers; the GIL released and Ctrl-C heard while they run.
#pragma once

#include <pybind11/pybind11.h>

namespace smarm::python {

/// Registers smarm.sweep(), smarm.SweepResult, smarm.compare() and smarm.fit().
void bind_studies(pybind11::module_& m);

}  // namespace smarm::python
