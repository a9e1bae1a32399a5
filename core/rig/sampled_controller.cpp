#include "core/rig/sampled_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/base/text.hpp"
#include "core/base/units.hpp"
#include "core/control/controller_registry.hpp"

namespace smarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_settings(const ControllerSettings& c) {
  if (const auto e = check(c))
    throw std::invalid_argument("controller." + e->key + ": " + e->message);
  const ControllerKind* kind = find_controller_kind(c.type);
  if (kind && kind->has_program) {
    throw std::invalid_argument("controller.type: " + c.type +
                                " runs a voltage program, not a law: a rig runs a closed loop");
  }
}

}  // namespace

SampledController::SampledController(const ControllerSettings& c, const ActuatorSettings& a,
                                     const std::optional<SignalSpec>& reference, double rig_v_max_V,
                                     double omega_filter_s)
    : settings_(c), actuator_(a), tau_s_(omega_filter_s) {
  check_settings(c);
  if (const auto e = check(a))
    throw std::invalid_argument("actuator." + e->key + ": " + e->message);
  if (!(omega_filter_s >= 0.0) || !std::isfinite(omega_filter_s)) {
    throw std::invalid_argument("the rate filter's time constant must be a number >= 0 s");
  }
  v_lo_ = std::max(a.v_min_V, 0.0);
  v_hi_ = std::min(a.v_max_V, rig_v_max_V);
  if (!(v_lo_ < v_hi_)) {
    throw std::invalid_argument("no voltage is allowed: the actuator's [" + num(a.v_min_V) + ", " +
                                num(a.v_max_V) + "] V and the rig's [0, " + num(rig_v_max_V) +
                                "] V do not overlap");
  }
  // The law sees the limits that apply, so that its anti-windup acts at the rig's limit too.
  actuator_.v_min_V = v_lo_;
  actuator_.v_max_V = v_hi_;
  law_ = make_controller(settings_, actuator_);
  x_.assign(static_cast<std::size_t>(law_->state_size()), 0.0);
  law_->initial_state(x_);
  if (reference) reference_.emplace(*reference, units::kRadPerDeg);
}

SampledController::~SampledController() = default;
SampledController::SampledController(SampledController&&) noexcept = default;
SampledController& SampledController::operator=(SampledController&&) noexcept = default;

double SampledController::clamp(double u) const {
  return std::isnan(u) ? v_lo_ : std::clamp(u, v_lo_, v_hi_);
}

ControllerInput SampledController::input_at(double t_s) const {
  ControllerInput in;
  in.t_s = t_s;
  in.theta_rad = theta_rad_;
  in.omega_rad_s = omega_rad_s_;
  if (reference_) {
    const auto r = reference_->value_and_rate(t_s);
    in.theta_ref_rad = r.value;
    in.theta_ref_rate_rad_s = r.rate;
  } else {
    in.theta_ref_rad = in.theta_ref_rate_rad_s = kNaN;
  }
  return in;
}

void SampledController::advance_states(double t_to_s) {
  const std::size_t n = x_.size();
  if (n == 0) return;
  // The law's ODE ẋ = f(t, θ_k, ω̂_k, θ_d(t), x, u − sat(u)) with the measurement held
  // (docs/rig.md, eq. R2), by classical RK4.
  std::vector<double> k1(n), k2(n), k3(n), k4(n), y(n);
  const auto f = [&](double t, const std::vector<double>& x, std::vector<double>& dx) {
    const ControllerInput in = input_at(t);
    const double u = law_->command_V(in, x);
    law_->derivatives(in, x, u - clamp(u), dx);
  };
  const double span = t_to_s - t_s_;
  const int steps =
      std::max(1, static_cast<int>(std::ceil(span / kSampledControllerStep_s - 1e-9)));
  const double h = span / steps;
  double t = t_s_;
  for (int s = 0; s < steps; ++s) {
    f(t, x_, k1);
    for (std::size_t i = 0; i < n; ++i) y[i] = x_[i] + 0.5 * h * k1[i];
    f(t + 0.5 * h, y, k2);
    for (std::size_t i = 0; i < n; ++i) y[i] = x_[i] + 0.5 * h * k2[i];
    f(t + 0.5 * h, y, k3);
    for (std::size_t i = 0; i < n; ++i) y[i] = x_[i] + h * k3[i];
    f(t + h, y, k4);
    for (std::size_t i = 0; i < n; ++i) x_[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    t += h;
  }
}

SampledController::Step SampledController::sample(double t_s, double theta_deg) {
  if (!std::isfinite(theta_deg)) throw std::invalid_argument("the measured angle is not a number");
  if (!std::isfinite(t_s) || (started_ && !(t_s > t_s_))) {
    throw std::invalid_argument("the sample's time " + num(t_s) + " s does not follow " +
                                num(t_s_) + " s");
  }
  const double theta_rad = theta_deg * units::kRadPerDeg;
  if (!started_) {
    omega_rad_s_ = 0.0;
  } else {
    advance_states(t_s);
    const double dt = t_s - t_s_;
    const double raw = (theta_rad - theta_rad_) / dt;
    omega_rad_s_ += dt / (tau_s_ + dt) * (raw - omega_rad_s_);  // eq. R1
  }
  started_ = true;
  t_s_ = t_s;
  theta_rad_ = theta_rad;
  const ControllerInput in = input_at(t_s);
  double u = law_->command_V(in, x_);
  // The law's modes from its state and saturation now (its corners are not located between
  // samples: they take effect at the next one).
  law_->settle(in, x_, u - clamp(u));
  u = law_->command_V(in, x_);
  Step step;
  step.command_V = u;
  step.applied_V = clamp(u);
  step.theta_ref_deg = in.theta_ref_rad / units::kRadPerDeg;
  step.omega_deg_s = omega_rad_s_ / units::kRadPerDeg;
  last_applied_V_ = step.applied_V;
  return step;
}

void SampledController::set_controller(const ControllerSettings& c) {
  check_settings(c);
  if (c.type == settings_.type) {
    law_->set_parameters(c, actuator_);
  } else {
    auto law = make_controller(c, actuator_);
    std::vector<double> x(static_cast<std::size_t>(law->state_size()), 0.0);
    law->initial_state(x);
    if (started_) law->bumpless(input_at(t_s_), last_applied_V_, x);
    law_ = std::move(law);
    x_ = std::move(x);
  }
  settings_ = c;
}

}  // namespace smarm
