// The Python module `smarm` (docs/python.md): scenarios, runs, live simulations and studies
// of the core, with the CLI's keys, messages and files. The core's errors arrive as Python's:
// a bad scenario, key or value (ScenarioError, FitError) as ValueError with the CLI's text, a
// file that cannot be read or written as OSError, the solver's failure as RuntimeError.
#include <pybind11/pybind11.h>

#include "core/base/file_io.hpp"
#include "core/fit/fit_log.hpp"
#include "core/scenario/scenario_error.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/ode_system.hpp"
#include "python/py_scenario.hpp"
#include "python/py_simulator.hpp"
#include "python/py_studies.hpp"
#include "python/run_result.hpp"
#include "smarm_version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(smarm, m) {
  m.doc() =
      "SMArm Workbench's core: an SMA-wire-actuated one-joint arm under adaptive control. "
      "Scenario, run, Simulator, sweep, compare, fit; docs/python.md.";
  m.attr("__version__") = smarm::kVersion;

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const smarm::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const smarm::FitError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const smarm::FileError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const smarm::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const smarm::SolverError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  smarm::python::bind_scenario(m);
  smarm::python::bind_run(m);
  smarm::python::bind_simulator(m);
  smarm::python::bind_studies(m);
}
