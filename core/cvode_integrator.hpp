// SUNDIALS CVODE (BDF, Newton, dense direct linear solver) behind a small C++ interface.
// All SUNDIALS handles are owned here; exceptions from the system are caught inside the
// callbacks and rethrown as SolverError after CVODE returns.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/ode_system.hpp"

namespace smarm {

struct IntegratorSettings {
  double rtol = 1e-6;
  double atol = 1e-8;
  double max_step = 0.05;
  long max_steps = 100000;
};

/// CVODE's work, summed over restarts (CVodeReInit zeroes CVODE's own counters).
struct IntegratorCounters {
  long steps = 0;               ///< Internal steps.
  long rhs_evals = 0;           ///< Right-hand sides for the steps (Newton iterations).
  long jacobian_evals = 0;      ///< Jacobians formed.
  long jacobian_rhs_evals = 0;  ///< Right-hand sides spent forming them by differences.
  long newton_iters = 0;        ///< Nonlinear (Newton) iterations.
  long newton_failures = 0;     ///< Newton convergence failures.
  long error_test_failures = 0;
  long linear_setups = 0;    ///< LU factorisations of the Newton matrix.
  long switching_evals = 0;  ///< Evaluations of the switching (root) functions.
  IntegratorCounters& operator+=(const IntegratorCounters& o);
};

class CvodeIntegrator {
 public:
  enum class Result { reached, stop_time, root };

  CvodeIntegrator(OdeSystem& system, const IntegratorSettings& settings);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Restarts at (t, y): after an event, a discontinuity or a change of the system.
  void reinit(double t, std::span<const double> y);
  void set_settings(const IntegratorSettings& settings);

  /// Integrates towards tout without passing tstop (≥ tout to not stop early). On return
  /// t and y hold the point reached: tout, tstop, or the first root.
  Result advance(double tout, double tstop, double& t, std::span<double> y);
  /// After Result::root: +1 / −1 for each root function that crossed upwards / downwards.
  const std::vector<int>& root_directions() const { return roots_found_; }

  long steps() const;      ///< Internal steps since construction (across restarts).
  long rhs_evals() const;  ///< Right-hand-side evaluations since construction.
  /// All of CVODE's counters since construction (across restarts).
  IntegratorCounters counters() const;
  long warnings() const { return warnings_; }
  const std::string& last_warning() const { return last_warning_; }

 private:
  struct Callbacks;  // the C callbacks, defined with SUNDIALS' types in the .cpp
  friend struct Callbacks;
  void count_before_restart();
  /// Throws SolverError for a negative CVODE flag, with the simulated time reached and the
  /// flag's name (CV_TOO_CLOSE, …).
  void check(int flag, const char* what, const std::string& detail = {}) const;

  struct Handles;
  std::unique_ptr<Handles> h_;
  OdeSystem& system_;
  IntegratorSettings settings_;
  std::vector<int> roots_found_;
  std::string pending_exception_;
  std::string last_error_;
  std::string last_warning_;
  long warnings_ = 0;
  IntegratorCounters before_;  ///< Counted up to the last restart.
  IntegratorCounters current() const;
};

}  // namespace smarm
