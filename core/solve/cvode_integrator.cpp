#include "core/solve/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdlib>
#include <type_traits>

#include "core/base/text.hpp"
#include "core/solve/sundials_kernels.hpp"

namespace smarm {
namespace {

// CVODE's Newton matrix I − γJ factorised and solved by Eigen's LU with partial pivoting: a
// SUNDIALS direct linear solver on CVODE's own dense matrix (which CVODE forms, by
// differences, and scales). The matrices live in fixed storage, so no step allocates, and the
// models' sizes (7 to 9 states: the plant's 7 and the controller's) are compiled for their
// size, which takes a factorisation and a solve half the instructions of a size known only
// at run time (docs/performance.md).
template <int Size>
struct EigenLu {
  static constexpr int kMaxSize = Size == Eigen::Dynamic ? 16 : Size;
  using Matrix = Eigen::Matrix<double, Size, Size, Eigen::ColMajor, kMaxSize, kMaxSize>;
  using Vector = Eigen::Matrix<double, Size, 1, Eigen::ColMajor, kMaxSize, 1>;
  Eigen::PartialPivLU<Matrix> lu;
  Vector rhs;

  static EigenLu& of(SUNLinearSolver s) { return *static_cast<EigenLu*>(s->content); }

  static SUNLinearSolver create(SUNContext ctx) {
    auto content = std::make_unique<EigenLu>();
    SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
    if (!s) return nullptr;
    s->content = content.release();
    s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
    s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
    s->ops->initialize = [](SUNLinearSolver) { return 0; };
    s->ops->setup = [](SUNLinearSolver self, SUNMatrix A) {
      const auto n = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(A));
      EigenLu& e = of(self);
      e.lu.compute(Eigen::Map<const Matrix>(SUNDenseMatrix_Data(A), n, n));
      // A zero pivot: recoverable, CVODE retries with a smaller step (as SUNDIALS' own).
      return (e.lu.matrixLU().diagonal().array() == 0.0).any() ? SUNLS_LUFACT_FAIL : 0;
    };
    s->ops->solve = [](SUNLinearSolver self, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype) {
      const auto n = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(A));
      EigenLu& e = of(self);
      e.rhs = Eigen::Map<const Vector>(N_VGetArrayPointer(b), n);  // b may be x
      Eigen::Map<Vector>(N_VGetArrayPointer(x), n) = e.lu.solve(e.rhs);
      return 0;
    };
    s->ops->free = [](SUNLinearSolver self) {
      if (self) {
        delete static_cast<EigenLu*>(self->content);
        self->content = nullptr;
        SUNLinSolFreeEmpty(self);
      }
      return 0;
    };
    return s;
  }
};

constexpr int kMostStates = EigenLu<Eigen::Dynamic>::kMaxSize;

SUNLinearSolver create_linear_solver(SUNContext ctx, int n) {
  switch (n) {
    case 7:
      return EigenLu<7>::create(ctx);
    case 8:
      return EigenLu<8>::create(ctx);
    case 9:
      return EigenLu<9>::create(ctx);
    default:
      return EigenLu<Eigen::Dynamic>::create(ctx);
  }
}

}  // namespace

struct CvodeIntegrator::Handles {
  struct ContextDeleter {
    void operator()(SUNContext c) const { SUNContext_Free(&c); }
  };
  struct VectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
  };
  struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
  };
  struct SolverDeleter {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
  };
  struct MemoryDeleter {
    void operator()(void* mem) const { CVodeFree(&mem); }
  };

  // Destroyed in reverse order: the CVODE memory first, the context last.
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> interpolated;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter> ls;
  std::unique_ptr<void, MemoryDeleter> mem;
};

struct CvodeIntegrator::Callbacks {
  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* self_ptr);
  static int root(sunrealtype t, N_Vector y, sunrealtype* g, void* self_ptr);
  static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* self_ptr,
                      N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);
  static void error(int code, const char* module, const char* function, char* msg, void* self_ptr);
};

void CvodeIntegrator::check(int flag, const char* what, const std::string& detail) const {
  if (flag >= 0) return;
  // The simulated time CVODE has reached (0 before the first step), and the flag's name.
  double t = 0.0;
  if (h_ && h_->mem) CVodeGetCurrentTime(h_->mem.get(), &t);
  char* name = CVodeGetReturnFlagName(flag);
  const std::string flag_name = name ? name : std::to_string(flag);
  std::free(name);
  throw SolverError(
      t, std::string(what) + " failed (" + flag_name + ")" + (detail.empty() ? "" : ": " + detail));
}

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const IntegratorSettings& settings)
    : h_(std::make_unique<Handles>()), system_(system), settings_(settings) {
  const int n = system_.size();
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw SolverError(0.0, "SUNContext_Create failed");
  h_->ctx.reset(ctx);
  h_->y.reset(N_VNew_Serial(n, ctx));
  h_->interpolated.reset(N_VNew_Serial(n, ctx));
  if (!h_->y || !h_->interpolated) throw SolverError(0.0, "CVODE allocation failed");
  // CVODE's vectors are clones of y, and its copy of the Jacobian a clone of A: all of them
  // get the kernels compiled with the project (core/solve/sundials_kernels.hpp).
  use_compiled_kernels(h_->y.get());
  use_compiled_kernels(h_->interpolated.get());
  N_VConst(0.0, h_->y.get());
  h_->A.reset(SUNDenseMatrix(n, n, ctx));
  if (h_->A) use_compiled_kernels(h_->A.get());
  if (n > kMostStates) {
    throw SolverError(0.0, "a state of " + std::to_string(n) + " numbers is more than the " +
                               "linear solver's " + std::to_string(kMostStates));
  }
  h_->ls.reset(create_linear_solver(ctx, n));
  h_->mem.reset(CVodeCreate(CV_BDF, ctx));
  if (!h_->A || !h_->ls || !h_->mem) throw SolverError(0.0, "CVODE allocation failed");
  void* mem = h_->mem.get();
  check(CVodeSetErrHandlerFn(mem, &Callbacks::error, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem, &Callbacks::rhs, 0.0, h_->y.get()), "CVodeInit");
  check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  check(CVodeSetLinearSolver(mem, h_->ls.get(), h_->A.get()), "CVodeSetLinearSolver");
  if (system_.num_roots() > 0) {
    check(CVodeRootInit(mem, system_.num_roots(), &Callbacks::root), "CVodeRootInit");
    check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
  }
  roots_found_.assign(static_cast<std::size_t>(system_.num_roots()), 0);
  set_settings(settings);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::set_settings(const IntegratorSettings& s) {
  settings_ = s;
  void* mem = h_->mem.get();
  check(CVodeSStolerances(mem, s.rtol, s.atol), "CVodeSStolerances");
  check(CVodeSetMaxStep(mem, s.max_step), "CVodeSetMaxStep");
  check(CVodeSetEtaFixedStepBounds(mem, 0.0, s.step_growth), "CVodeSetEtaFixedStepBounds");
  // The system's own Jacobian, or (null) CVODE's by differences.
  const bool own = s.analytic_jacobian && system_.has_jacobian();
  check(CVodeSetJacFn(mem, own ? &Callbacks::jacobian : nullptr), "CVodeSetJacFn");
  // max_steps is counted by step(): CVODE's own bound is per call, and a call is one step.
}

IntegratorCounters& IntegratorCounters::operator+=(const IntegratorCounters& o) {
  steps += o.steps;
  rhs_evals += o.rhs_evals;
  jacobian_evals += o.jacobian_evals;
  jacobian_rhs_evals += o.jacobian_rhs_evals;
  newton_iters += o.newton_iters;
  newton_failures += o.newton_failures;
  error_test_failures += o.error_test_failures;
  linear_setups += o.linear_setups;
  switching_evals += o.switching_evals;
  return *this;
}

IntegratorCounters CvodeIntegrator::current() const {
  void* mem = h_->mem.get();
  IntegratorCounters c;
  CVodeGetNumSteps(mem, &c.steps);
  CVodeGetNumRhsEvals(mem, &c.rhs_evals);
  CVodeGetNumJacEvals(mem, &c.jacobian_evals);
  CVodeGetNumLinRhsEvals(mem, &c.jacobian_rhs_evals);
  CVodeGetNumNonlinSolvIters(mem, &c.newton_iters);
  CVodeGetNumNonlinSolvConvFails(mem, &c.newton_failures);
  CVodeGetNumErrTestFails(mem, &c.error_test_failures);
  CVodeGetNumLinSolvSetups(mem, &c.linear_setups);
  if (system_.num_roots() > 0) CVodeGetNumGEvals(mem, &c.switching_evals);
  return c;
}

IntegratorCounters CvodeIntegrator::counters() const {
  IntegratorCounters c = before_;
  c += current();
  return c;
}

void CvodeIntegrator::count_before_restart() { before_ += current(); }

void CvodeIntegrator::reinit(double t, std::span<const double> y) {
  count_before_restart();  // CVodeReInit zeroes CVODE's counters
  double* data = N_VGetArrayPointer(h_->y.get());
  for (std::size_t i = 0; i < y.size(); ++i) data[i] = y[i];
  check(CVodeReInit(h_->mem.get(), t, h_->y.get()), "CVodeReInit", last_error_);
  reached_ = t;
  steps_since_output_ = 0;
}

CvodeIntegrator::Result CvodeIntegrator::step(double tout, double tstop) {
  if (++steps_since_output_ > settings_.max_steps) {
    throw SolverError(reached_, "more than " + std::to_string(settings_.max_steps) +
                                    " steps without reaching the next output time "
                                    "(solver.max_steps)");
  }
  void* mem = h_->mem.get();
  // CVODE forgets the stop time once it reaches it, so it is set for every step.
  check(CVodeSetStopTime(mem, tstop), "CVodeSetStopTime");
  pending_exception_.clear();
  last_error_.clear();
  double tret = reached_;
  const int flag = CVode(mem, tout, h_->y.get(), &tret, CV_ONE_STEP);
  if (!pending_exception_.empty()) throw SolverError(tret, pending_exception_);
  if (flag < 0) {
    double tcur = tret;
    CVodeGetCurrentTime(mem, &tcur);
    char* name = CVodeGetReturnFlagName(flag);
    const std::string flag_name = name ? name : std::to_string(flag);
    std::free(name);
    throw SolverError(tcur, last_error_.empty() ? "CVODE failed (" + flag_name + ")" : last_error_);
  }
  reached_ = tret;
  if (flag == CV_ROOT_RETURN) {
    check(CVodeGetRootInfo(mem, roots_found_.data()), "CVodeGetRootInfo");
    return Result::root;
  }
  return flag == CV_TSTOP_RETURN ? Result::stop_time : Result::stepped;
}

void CvodeIntegrator::interpolate(double t, std::span<double> y) {
  steps_since_output_ = 0;
  peek(t, y);
}

void CvodeIntegrator::peek(double t, std::span<double> y) const {
  check(CVodeGetDky(h_->mem.get(), t, 0, h_->interpolated.get()), "CVodeGetDky");
  const double* data = N_VGetArrayPointer(h_->interpolated.get());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = data[i];
}

void CvodeIntegrator::reached_state(std::span<double> y) const {
  const double* data = N_VGetArrayPointer(h_->y.get());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = data[i];
}

long CvodeIntegrator::steps() const { return counters().steps; }

long CvodeIntegrator::rhs_evals() const { return counters().rhs_evals; }

int CvodeIntegrator::Callbacks::rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* self_ptr) {
  auto* self = static_cast<CvodeIntegrator*>(self_ptr);
  const int n = self->system_.size();
  std::span<const double> yv(N_VGetArrayPointer(y), n);
  std::span<double> dv(N_VGetArrayPointer(ydot), n);
  try {
    self->system_.rhs(t, yv, dv);
  } catch (const std::exception& e) {
    self->pending_exception_ = e.what();
    return -1;
  } catch (...) {
    self->pending_exception_ = "unknown exception in the right-hand side";
    return -1;
  }
  for (double d : dv) {
    if (!std::isfinite(d)) return 1;  // recoverable: CVODE retries with a smaller step
  }
  return 0;
}

int CvodeIntegrator::Callbacks::root(sunrealtype t, N_Vector y, sunrealtype* g, void* self_ptr) {
  auto* self = static_cast<CvodeIntegrator*>(self_ptr);
  const int n = self->system_.size();
  std::span<const double> yv(N_VGetArrayPointer(y), n);
  try {
    self->system_.roots(t, yv, std::span<double>(g, self->system_.num_roots()));
  } catch (const std::exception& e) {
    self->pending_exception_ = e.what();
    return -1;
  } catch (...) {
    self->pending_exception_ = "unknown exception in a switching function";
    return -1;
  }
  return 0;
}

int CvodeIntegrator::Callbacks::jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J,
                                         void* self_ptr, N_Vector /*tmp1*/, N_Vector /*tmp2*/,
                                         N_Vector /*tmp3*/) {
  auto* self = static_cast<CvodeIntegrator*>(self_ptr);
  const auto n = static_cast<std::size_t>(self->system_.size());
  std::span<double> jv(SUNDenseMatrix_Data(J), n * n);
  try {
    self->system_.jacobian(t, std::span<const double>(N_VGetArrayPointer(y), n),
                           std::span<const double>(N_VGetArrayPointer(fy), n), jv);
  } catch (const std::exception& e) {
    self->pending_exception_ = e.what();
    return -1;
  } catch (...) {
    self->pending_exception_ = "unknown exception in the Jacobian";
    return -1;
  }
  for (double d : jv) {
    if (!std::isfinite(d)) return 1;  // recoverable, as a right-hand side's
  }
  return 0;
}

void CvodeIntegrator::Callbacks::error(int code, const char* /*module*/, const char* function,
                                       char* msg, void* self_ptr) {
  auto* self = static_cast<CvodeIntegrator*>(self_ptr);
  std::string text = std::string(function ? function : "CVODE") + ": " + (msg ? msg : "");
  if (code > 0) {  // CV_WARNING
    ++self->warnings_;
    self->last_warning_ = std::move(text);
  } else {
    self->last_error_ = std::move(text);
  }
}

std::string sundials_version() { return SUNDIALS_VERSION; }
std::string cvode_build() { return SMARM_CVODE_BUILD; }
std::string numerics_description() {
  return "CVODE " + sundials_version() + " (" + cvode_build() + "), Eigen " + eigen_version();
}

std::string eigen_version() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace smarm
