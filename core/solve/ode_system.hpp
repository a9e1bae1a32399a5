// What an integrator integrates: y' = f(t, y) with root (switching) functions g(t, y).
#pragma once

#include <span>
#include <stdexcept>
#include <string>

namespace smarm {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual int num_roots() const = 0;
  /// May throw; integrators must not let the exception cross C code.
  virtual void rhs(double t, std::span<const double> y, std::span<double> ydot) = 0;
  virtual void roots(double t, std::span<const double> y, std::span<double> g) = 0;
  /// Whether jacobian() gives ∂f/∂y; without it the integrator forms it by differences.
  virtual bool has_jacobian() const { return false; }
  /// ∂f/∂y at (t, y), column-major into `J` of size() × size() numbers, J[i + n j] = ∂f_i/∂y_j,
  /// every entry written; `f` is f(t, y). May throw, as rhs() may.
  virtual void jacobian(double /*t*/, std::span<const double> /*y*/, std::span<const double> /*f*/,
                        std::span<double> /*J*/) {}
};

/// The integrator could not go on: at which simulated time, and why.
class SolverError : public std::runtime_error {
 public:
  SolverError(double t_s, const std::string& message) : std::runtime_error(message), t_s_(t_s) {}
  double t_s() const { return t_s_; }

 private:
  double t_s_;
};

}  // namespace smarm
