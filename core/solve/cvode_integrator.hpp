// SUNDIALS CVODE (BDF, Newton, dense direct linear solver) behind a small C++ interface.
// All SUNDIALS handles are owned here; exceptions from the system are caught inside the
// callbacks and rethrown as SolverError after CVODE returns.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/solve/ode_system.hpp"

namespace smarm {

/// The versions of the numerical libraries this build links: SUNDIALS (CVODE) and Eigen (the
/// Newton matrix's LU), "6.4.1" and "3.4.0" (the About box and --version name them).
std::string sundials_version();
/// Which CVODE is linked and how it was built, one line (cmake/Cvode.cmake): "bundled: CVODE
/// of Debian's sundials 6.4.1+dfsg1-3 source, static, built with GNU 12.2.0 -O3 -DNDEBUG" or
/// "system: Debian's libsundials-dev 6.4.1, shared".
std::string cvode_build();
/// The numerical libraries in one line, for --version: "CVODE 6.4.1 (bundled: …), Eigen 3.4.0".
std::string numerics_description();
std::string eigen_version();

struct IntegratorSettings {
  double rtol = 1e-6;
  double atol = 1e-8;
  double max_step = 0.05;
  long max_steps = 100000;  ///< Steps allowed between two outputs.
  /// A step grows when the error test allows this factor or more (CVODE's default waits for
  /// 1.5, to spare factorisations, which Eigen's LU makes cheap here): docs/model.md §6.
  double step_growth = 1.1;
  /// Take the system's own Jacobian where it has one (OdeSystem::has_jacobian); otherwise,
  /// or when false, CVODE forms it by differences of the right-hand side.
  bool analytic_jacobian = true;
};

/// CVODE's work, summed over restarts (CVodeReInit zeroes CVODE's own counters).
struct IntegratorCounters {
  long steps = 0;               ///< Internal steps.
  long rhs_evals = 0;           ///< Right-hand sides for the steps (Newton iterations).
  long jacobian_evals = 0;      ///< Jacobians formed.
  long jacobian_rhs_evals = 0;  ///< Right-hand sides spent forming them by differences (0
                                ///< with the system's own Jacobian).
  long newton_iters = 0;        ///< Nonlinear (Newton) iterations.
  long newton_failures = 0;     ///< Newton convergence failures.
  long error_test_failures = 0;
  long linear_setups = 0;    ///< LU factorisations of the Newton matrix.
  long switching_evals = 0;  ///< Evaluations of the switching (root) functions.
  IntegratorCounters& operator+=(const IntegratorCounters& o);
};

class CvodeIntegrator {
 public:
  enum class Result { stepped, stop_time, root };

  CvodeIntegrator(OdeSystem& system, const IntegratorSettings& settings);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Restarts at (t, y): after an event, a discontinuity or a change of the system.
  void reinit(double t, std::span<const double> y);
  void set_settings(const IntegratorSettings& settings);

  /// Takes one internal step from reached(), not past tstop; tout, ahead of reached(), bounds
  /// the first step after a restart (CVODE sizes it from the distance to tout). On return
  /// reached() is where it stopped: the step's end, tstop, or the first root in the step.
  /// Outputs inside the step are interpolated (interpolate), so the solver never stops at
  /// them: an output time costs neither a call into CVODE nor a switching-function check.
  Result step(double tout, double tstop);
  /// The solution at t, which lies in the last step (not before its start, not after
  /// reached()), from CVODE's interpolating polynomial: the same values CVODE returns when
  /// asked to stop at t.
  void interpolate(double t, std::span<double> y);
  /// The same values, for a look at the state that is not an output (the simulator's
  /// grazing watch): it does not count as reaching an output for solver.max_steps.
  void peek(double t, std::span<double> y) const;
  /// The solution at reached(), as the last step returned it: the values peek(reached())
  /// gives, without evaluating the polynomial (the end of a step is its first coefficient;
  /// a root's or a stop time's state CVODE has interpolated already).
  void reached_state(std::span<double> y) const;
  /// The time the last step reached (after a root, the root's time): the solution is known
  /// up to here.
  double reached() const { return reached_; }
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
  double reached_ = 0.0;
  long steps_since_output_ = 0;  ///< Steps since the last interpolation or restart.
  IntegratorCounters current() const;
};

}  // namespace smarm
