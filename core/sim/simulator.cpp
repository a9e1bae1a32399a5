#include "core/sim/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/text.hpp"
#include "core/base/units.hpp"
#include "core/control/controller_registry.hpp"
#include "core/control/signal.hpp"
#include "core/model/plant.hpp"
#include "core/sim/grazing_watch.hpp"
#include "core/solve/cvode_integrator.hpp"

namespace smarm {
namespace {

// Layout of the integrated state. σ is integrated in MPa so that one absolute tolerance
// suits every component (°C, MPa, rad, rad/s, J, s, V).
constexpr int kT = 0;
constexpr int kSigma = 1;
constexpr int kTheta = 2;
constexpr int kOmega = 3;
constexpr int kLatent = 4;
constexpr int kEnergy = 5;
constexpr int kSatTime = 6;
constexpr int kController = 7;
constexpr double kPaPerMPa = units::kPaPerMPa;

// Root functions after the plant's: the two voltage limits, then the controller's own.
constexpr int kRootVmax = Plant::kNumSwitches;
constexpr int kRootVmin = Plant::kNumSwitches + 1;
constexpr int kRootController = Plant::kNumSwitches + 2;

// Events closer together than this count as happening at the same instant; this many of
// them in a row means the modes chatter and time cannot advance.
constexpr double kSameInstant_s = 1e-10;
constexpr int kMaxEventsAtOneInstant = 500;
// This many events within this much simulated time means the modes chatter faster than the
// model resolves (a loop gain so high that the solver's own error flips the wire between
// heating and cooling): time advances by nanoseconds an event, and the run would crawl for
// hours. A wire going slack against a stop takes some ten thousand events in a millisecond
// and must pass.
constexpr int kMaxEventsInWindow = 50000;
constexpr double kEventWindow_s = 10e-3;

// Two times this close are one instant: CVODE cannot integrate between them (it needs an
// interval of a few rounding units of t), so a breakpoint, an output time or the target
// within it of the present is merged with the present. 1e-12 relative is a thousand
// rounding units, and far below any time the model resolves (docs/model.md §6).
bool same_instant(double a, double b) {
  return std::isfinite(a) && std::isfinite(b) &&
         std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)});
}

constexpr double kDeg = units::kDegPerRad;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

int kind_index(std::string_view type) {
  return static_cast<int>(find_controller_kind(type) - controller_kinds().data());
}

}  // namespace

IntegratorSettings integrator_settings(const SolverSettings& s) {
  // The model's analytic Jacobian (docs/model.md §3.8, §4.7) only when asked: by default
  // CVODE forms it by differences. With the analytic one the Newton iteration rounds
  // differently, and a PID's clamping anti-windup on a saturating step then takes the
  // outcome its tighter-tolerance runs take (12.1° of overshoot, not 9.1°), which
  // PidController.AntiWindupCutsTheOvershootOfASaturatingStep does not allow. It saved 1.6 %
  // of the instructions (docs/performance.md, "Issue 25's targets").
  IntegratorSettings out{s.rtol, s.atol, s.max_step_s, s.max_steps, s.step_growth};
  out.analytic_jacobian = s.analytic_jacobian;
  return out;
}

class Simulator::Impl final : public OdeSystem {
 public:
  const std::atomic<bool>* stop_ = nullptr;

  explicit Impl(const Scenario& s) : scenario_(s), plant_(s.plant) {
    validate(scenario_, scenario_.name);
    plant_.set_switch_hysteresis(scenario_.solver.switch_hysteresis);
    controller_ = make_controller(scenario_.controller, scenario_.actuator);
    kind_index_ = kind_index(scenario_.controller.type);
    build_reference();
    start_from_initial_state();
  }

  // --- OdeSystem -------------------------------------------------------------------------
  int size() const override { return kController + controller_->state_size(); }
  int num_roots() const override { return kRootController + controller_->num_roots(); }

  void rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    const ControllerInput in = input(t, y);
    const auto xc = y.subspan(kController);
    const double u = controller_->command_V(in, xc);
    const double V = applied_voltage(u);
    const PlantRates r = plant_.rates(plant_state(y), V);
    ydot[kT] = r.dT_C_per_s;
    ydot[kSigma] = r.dsigma_Pa_per_s / kPaPerMPa;
    ydot[kTheta] = r.dtheta_rad_per_s;
    ydot[kOmega] = r.domega_rad_per_s2;
    ydot[kLatent] = r.latent_W;
    ydot[kEnergy] = V * V / plant_.parameters().wire_resistance_ohm();
    ydot[kSatTime] = sat_ == Saturation::none ? 0.0 : 1.0;
    controller_->derivatives(in, xc, u - V, ydot.subspan(kController));
  }

  bool has_jacobian() const override { return controller_->has_partials(); }

  // ∂f/∂y of rhs() at fixed modes (docs/model.md §3.8, §4.7): the plant's partials and the
  // law's, chained through u → V (dV/du = 1 inside the limits, 0 at one) and the excess u − V.
  void jacobian(double t, std::span<const double> y, std::span<const double> /*f*/,
                std::span<double> J) override {
    using P = PlantRatePartials;
    const ControllerInput in = input(t, y);
    const auto xc = y.subspan(kController);
    const double u = controller_->command_V(in, xc);
    const double V = applied_voltage(u);
    ControllerPartials c;
    controller_->partials(in, xc, u - V, c);
    const PlantRatePartials pp = plant_.rate_partials(plant_state(y), V);
    const ActuatorSettings& a = scenario_.actuator;
    const double dV_du = sat_ == Saturation::none && u > a.v_min_V && u < a.v_max_V ? 1.0 : 0.0;
    const int n = size();
    const int nc = controller_->state_size();
    std::fill(J.begin(), J.end(), 0.0);
    auto at = [&](int row, int col) -> double& {
      return J[static_cast<std::size_t>(row + n * col)];
    };
    // ∂u/∂y_j for every column.
    auto du = [&](int col) {
      if (col == kTheta) return c.du_dtheta;
      if (col == kOmega) return c.du_domega;
      if (col >= kController) return c.du_dx[static_cast<std::size_t>(col - kController)];
      return 0.0;
    };
    // The plant's inputs per column: T, σ (MPa in y, Pa in the plant), θ, ω.
    auto plant_column = [&](int col) {
      if (col == kT) return static_cast<int>(P::T);
      if (col == kSigma) return static_cast<int>(P::sigma);
      if (col == kTheta) return static_cast<int>(P::theta);
      if (col == kOmega) return static_cast<int>(P::omega);
      return -1;
    };
    const double R = plant_.parameters().wire_resistance_ohm();
    for (int col = 0; col < n; ++col) {
      const int pc = plant_column(col);
      const double scale = col == kSigma ? kPaPerMPa : 1.0;  // ∂/∂σ_MPa = 10⁶ ∂/∂σ_Pa
      const double dV = dV_du * du(col);
      auto plant = [&](P::Row row) {
        return (pc >= 0 ? pp.d[row][static_cast<std::size_t>(pc)] * scale : 0.0) +
               pp.d[row][P::voltage] * dV;
      };
      at(kT, col) = plant(P::dT);
      at(kSigma, col) = plant(P::dsigma) / kPaPerMPa;
      at(kOmega, col) = plant(P::domega);
      at(kLatent, col) = plant(P::latent);
      at(kEnergy, col) = 2.0 * V / R * dV;
      const double dexcess = du(col) - dV;
      for (int i = 0; i < nc; ++i) {
        const auto ci = static_cast<std::size_t>(i);
        double v = c.ddx_dexcess[ci] * dexcess;
        if (col == kTheta) v += c.ddx_dtheta[ci];
        if (col == kOmega) v += c.ddx_domega[ci];
        if (col >= kController) v += c.ddx_dx[ci][static_cast<std::size_t>(col - kController)];
        at(kController + i, col) = v;
      }
    }
    at(kTheta, kOmega) = 1.0;  // dθ/dt = ω
  }

  void roots(double t, std::span<const double> y, std::span<double> g) override {
    const ControllerInput in = input(t, y);
    const auto xc = y.subspan(kController);
    const double u = controller_->command_V(in, xc);
    const double V = applied_voltage(u);
    plant_.switching_functions(plant_state(y), V, g.first(Plant::kNumSwitches));
    // CVODE waits on a function exactly zero where it (re)starts until it moves away; once
    // it has, an exact zero is a root to CVODE, and the plant says which of its zeros are
    // a graze instead (docs/model.md §6).
    const auto plant_g = g.first(Plant::kNumSwitches);
    if (t == restart_s_) {
      for (std::size_t i = 0; i < waiting_.size(); ++i) waiting_[i] = plant_g[i] == 0.0;
    } else {
      for (std::size_t i = 0; i < waiting_.size(); ++i)
        waiting_[i] = waiting_[i] && plant_g[i] == 0.0;
      plant_.side_exact_zeros(plant_state(y), V, plant_g);
      for (std::size_t i = 0; i < waiting_.size(); ++i)
        if (waiting_[i]) plant_g[i] = 0.0;
    }
    g[kRootVmax] = u - scenario_.actuator.v_max_V;
    g[kRootVmin] = u - scenario_.actuator.v_min_V;
    controller_->roots(in, xc, u - V, g.subspan(kRootController));
  }

  // --- stepping --------------------------------------------------------------------------
  void advance_to(double t_target, std::vector<Sample>& out) {
    while (true) {
      if (stop_ && stop_->load(std::memory_order_relaxed)) throw Interrupted(t_);
      const double t_sample = static_cast<double>(next_sample_) / scenario_.output_rate_hz;
      if (same_instant(t_sample, t_) || t_sample < t_) {
        // On the grid, exactly: a root found a rounding error before a sample time is
        // that sample's time.
        Sample s = sample_at(t_, y_);
        s.t_s = t_sample;
        out.push_back(s);
        last_emitted_s_ = t_sample;
        ++next_sample_;
        continue;
      }
      if (same_instant(segment_end_, t_)) {
        // A breakpoint within rounding of now is now: CVODE cannot integrate the
        // zero-length interval before it (docs/model.md §6).
        t_ = std::max(t_, segment_end_);
        update_segment_end();
        settle_and_restart();
        continue;
      }
      if (t_ >= t_target || same_instant(t_target, t_)) {
        t_ = std::max(t_, t_target);
        return;
      }
      // The solver steps as far as its error control allows and the times inside a step are
      // interpolated: up to the next output time, the target or the next breakpoint, or
      // the event the step found, whichever comes first. A target within rounding of the
      // next output time or breakpoint is that time: stopping a rounding error short of it
      // would give the sample or the restart there the state of another instant, and a run
      // cut there would be another run.
      const double next_stop = std::min(t_sample, segment_end_);
      const double tout =
          same_instant(t_target, next_stop) ? next_stop : std::min(next_stop, t_target);
      const double reached = integrator_->reached();
      // An event found at tout is handled before the sample there (as CVODE reports it).
      if (root_pending_ ? tout < reached : tout <= reached) {
        t_ = tout;
        integrator_->interpolate(t_, y_);
      } else if (root_pending_) {
        t_ = reached;
        integrator_->interpolate(t_, y_);
        handle_roots(integrator_->root_directions());
      } else {
        // The step is aimed past the target: CVODE sizes its first step after a restart by
        // the distance to the time it is given, so aiming at the target would make a run cut
        // into calls elsewhere another run. Aimed at the next output time or breakpoint, the
        // samples and the state at any time are the same bits however the calls cut the run
        // (a live change at t applies to the same state; docs/model.md §6).
        const double tstop = std::isfinite(segment_end_) ? segment_end_ : next_stop + 1e9;
        root_pending_ = integrator_->step(next_stop, tstop) == CvodeIntegrator::Result::root;
        watch_step();
        continue;
      }
      if (t_ >= segment_end_) {
        // A discontinuity of the reference or the voltage program: restart just after it.
        update_segment_end();
        settle_and_restart();
      }
    }
  }

  Sample sample_at(double t, std::span<const double> y) const {
    const ControllerInput in = input(t, y);
    const auto xc = y.subspan(kController);
    const double u = controller_->command_V(in, xc);
    Sample s;
    s.t_s = t;
    s.theta_deg = y[kTheta] * kDeg;
    s.theta_ref_deg = in.theta_ref_rad * kDeg;
    s.voltage_V = applied_voltage(u);
    s.temperature_C = y[kT];
    s.martensite = plant_.martensite_fraction(plant_state(y));
    s.stress_MPa = y[kSigma];
    s.omega_deg_s = y[kOmega] * kDeg;
    s.controller_kind = kind_index_;
    s.controller_state.fill(kNaN);
    std::copy(xc.begin(), xc.end(), s.controller_state.begin());
    s.error_deg = s.theta_ref_deg - s.theta_deg;
    s.energy_J = y[kEnergy];
    s.saturated_time_s = y[kSatTime];
    s.command_V = u;
    s.latent_heat_J = y[kLatent];
    return s;
  }

  Sample current_sample() const { return sample_at(t_, y_); }
  double time_s() const { return t_; }
  const Scenario& scenario() const { return scenario_; }

  const GrazingLog& grazings() const { return grazing_.log(); }

  const std::vector<double>& state() const { return y_; }

  SolverStats stats() const {
    SolverStats s = retired_;
    s += integrator_->counters();
    s.warnings += integrator_->warnings();
    s.events = events_;
    s.restarts = restarts_;
    return s;
  }

  void reset() {
    plant_.reset();
    start_from_initial_state();
  }

  // --- live changes ----------------------------------------------------------------------
  void set_plant_parameters(const PlantParameters& p) {
    if (const auto errors = validate(p); !errors.empty()) {
      throw ScenarioError("plant parameters", errors.front().field, errors.front().message);
    }
    PlantState x = plant_state(y_);
    plant_.set_parameters(p, x, current_voltage());
    store_plant_state(x);
    scenario_.plant = p;
    settle_and_restart();
  }

  void set_controller(const ControllerSettings& c) {
    Scenario trial = scenario_;
    trial.controller = c;
    validate(trial, "controller");
    if (c.type == scenario_.controller.type) {
      // The same law with new gains: its state carries on.
      controller_->set_parameters(c, scenario_.actuator);
      scenario_.controller = c;
      update_segment_end();
      settle_and_restart();
      return;
    }
    const ControllerInput in = input(t_, y_);
    const double V_now = current_voltage();
    auto controller = make_controller(c, scenario_.actuator);
    scenario_.controller = c;
    controller_ = std::move(controller);
    kind_index_ = kind_index(c.type);
    y_.resize(static_cast<std::size_t>(size()));
    controller_->bumpless(in, V_now, std::span<double>(y_).subspan(kController));
    new_integrator();
    update_segment_end();
    settle_and_restart();
  }

  void set_actuator(const ActuatorSettings& a) {
    Scenario trial = scenario_;
    trial.actuator = a;
    validate(trial, "actuator");
    scenario_.actuator = a;
    controller_->set_parameters(scenario_.controller, a);
    settle_and_restart();
  }

  void set_reference(const std::optional<SignalSpec>& reference) {
    Scenario trial = scenario_;
    trial.reference = reference;
    validate(trial, "reference");
    scenario_.reference = reference;
    build_reference();
    update_segment_end();
    settle_and_restart();
  }

  void set_solver(const SolverSettings& s) {
    Scenario trial = scenario_;
    trial.solver = s;
    validate(trial, "solver");
    scenario_.solver = s;
    plant_.set_switch_hysteresis(s.switch_hysteresis);
    integrator_->set_settings(integrator_settings(s));
    settle_and_restart();
  }

  void set_output_rate(double hz) {
    Scenario trial = scenario_;
    trial.output_rate_hz = hz;
    validate(trial, "output_rate_hz");
    scenario_.output_rate_hz = hz;
    // The next grid time after the last emitted sample.
    next_sample_ =
        last_emitted_s_ < 0.0 ? 0 : static_cast<long>(std::floor(last_emitted_s_ * hz)) + 1;
    while (static_cast<double>(next_sample_) / hz <= last_emitted_s_) ++next_sample_;
  }

 private:
  PlantState plant_state(std::span<const double> y) const {
    PlantState x;
    x.T_C = y[kT];
    x.sigma_Pa = y[kSigma] * kPaPerMPa;
    x.theta_rad = y[kTheta];
    x.omega_rad_s = y[kOmega];
    x.latent_J = y[kLatent];
    return x;
  }

  void store_plant_state(const PlantState& x) {
    y_[kT] = x.T_C;
    y_[kSigma] = x.sigma_Pa / kPaPerMPa;
    y_[kTheta] = x.theta_rad;
    y_[kOmega] = x.omega_rad_s;
    y_[kLatent] = x.latent_J;
  }

  ControllerInput input(double t, std::span<const double> y) const {
    // Up to a breakpoint the signals take their values from the left of it.
    const double ts = t >= segment_end_ ? std::nextafter(segment_end_, -kInf) : t;
    ControllerInput in;
    in.t_s = ts;
    in.theta_rad = y[kTheta];
    in.omega_rad_s = y[kOmega];
    // The solver asks again and again at one time (a step's Newton iterations, then its
    // switching functions at its end): the last time's value is kept (the same numbers).
    if (!(ts == reference_at_s_)) {
      reference_at_s_ = ts;
      reference_value_ =
          reference_ ? reference_->value_and_rate(ts) : Signal::ValueAndRate{kNaN, kNaN};
    }
    in.theta_ref_rad = reference_value_.value;
    in.theta_ref_rate_rad_s = reference_value_.rate;
    return in;
  }

  double applied_voltage(double u) const {
    const ActuatorSettings& a = scenario_.actuator;
    switch (sat_) {
      case Saturation::high:
        return a.v_max_V;
      case Saturation::low:
        return a.v_min_V;
      case Saturation::none:
        break;
    }
    // Inside the limits by the mode; the clamp only guards a crossing the root finder missed.
    return std::clamp(u, a.v_min_V, a.v_max_V);
  }

  double current_voltage() const {
    return applied_voltage(
        controller_->command_V(input(t_, y_), std::span(y_).subspan(kController)));
  }

  void build_reference() {
    reference_.reset();
    reference_at_s_ = kNaN;
    if (scenario_.reference) reference_.emplace(*scenario_.reference, units::kRadPerDeg);
  }

  void update_segment_end() {
    double next = kInf;
    if (reference_) next = std::min(next, reference_->next_breakpoint(t_).value_or(kInf));
    next = std::min(next, controller_->next_breakpoint(t_).value_or(kInf));
    segment_end_ = next;
  }

  void new_integrator() {
    if (integrator_) {
      retired_ += integrator_->counters();
      retired_.warnings += integrator_->warnings();
    }
    integrator_ = std::make_unique<CvodeIntegrator>(*this, integrator_settings(scenario_.solver));
  }

  void start_from_initial_state() {
    t_ = 0.0;
    next_sample_ = 0;
    last_emitted_s_ = -1.0;
    events_ = 0;
    restarts_ = 0;
    retired_ = {};
    last_event_s_ = -1.0;
    events_at_instant_ = 0;
    window_start_s_ = -1.0;
    events_in_window_ = 0;
    integrator_.reset();
    grazing_.clear();
    y_.assign(static_cast<std::size_t>(size()), 0.0);
    store_plant_state(plant_.initial_state());
    controller_->initial_state(std::span<double>(y_).subspan(kController));
    sat_ = Saturation::none;
    new_integrator();
    update_segment_end();
    settle_and_restart();
  }

  // Chooses every mode from the state and inputs at t_ (just after a discontinuity).
  void settle_and_restart() {
    const ControllerInput in = input(t_, y_);
    const auto xc = std::span<const double>(y_).subspan(kController);
    const double u = controller_->command_V(in, xc);
    const ActuatorSettings& a = scenario_.actuator;
    sat_ = u > a.v_max_V ? Saturation::high : u < a.v_min_V ? Saturation::low : Saturation::none;
    const double V = applied_voltage(u);
    controller_->settle(in, xc, u - V);
    PlantState x = plant_state(y_);
    plant_.settle_modes(x, V);
    store_plant_state(x);
    grazing_.restart();
    restart();
  }

  // The switching functions of the branch rule at the end of the step just taken, for the
  // near-grazings (docs/model.md §10). Reads the step's end, changes nothing.
  void watch_step() {
    const double t = integrator_->reached();
    step_end_.resize(y_.size());
    integrator_->reached_state(step_end_);
    const ControllerInput in = input(t, step_end_);
    const double u =
        controller_->command_V(in, std::span<const double>(step_end_).subspan(kController));
    grazing_.add(t, plant_.grazing_gaps(plant_state(step_end_), applied_voltage(u)));
  }

  // Restarts the solver from (t_, y_), forgetting any step it took beyond t_.
  void restart() {
    restart_s_ = t_;
    integrator_->reinit(t_, y_);
    root_pending_ = false;
    ++restarts_;
  }

  void handle_roots(const std::vector<int>& dirs) {
    if (t_ - last_event_s_ < kSameInstant_s) {
      if (++events_at_instant_ > kMaxEventsAtOneInstant) {
        throw SolverError(t_, "the model's modes chatter: more than " +
                                  std::to_string(kMaxEventsAtOneInstant) +
                                  " events without time advancing");
      }
    } else {
      events_at_instant_ = 0;
    }
    last_event_s_ = t_;
    ++events_;
    if (t_ - window_start_s_ > kEventWindow_s) {
      window_start_s_ = t_;
      events_in_window_ = 0;
    } else if (++events_in_window_ > kMaxEventsInWindow) {
      throw SolverError(t_, "the model's modes chatter: more than " +
                                std::to_string(kMaxEventsInWindow) + " events within " +
                                num(kEventWindow_s * 1e3) +
                                " ms (a loop gain too high for the model to resolve, e.g. a "
                                "sliding-mode boundary layer too thin)");
    }

    // The saturation first: the plant's modes are settled under the voltage after the event.
    const Saturation before = sat_;
    if (const int d = dirs[kRootVmax]; d > 0 && sat_ == Saturation::none)
      sat_ = Saturation::high;
    else if (d < 0 && sat_ == Saturation::high)
      sat_ = Saturation::none;
    if (const int d = dirs[kRootVmin]; d < 0 && sat_ == Saturation::none)
      sat_ = Saturation::low;
    else if (d > 0 && sat_ == Saturation::low)
      sat_ = Saturation::none;
    const ControllerInput in = input(t_, y_);
    const auto xc = std::span<const double>(y_).subspan(kController);
    const double u = controller_->command_V(in, xc);
    const double V = applied_voltage(u);
    if (sat_ != before) {
      controller_->settle(in, xc, u - V);  // its modes may hang on the saturation
    } else {
      controller_->on_roots(std::span(dirs).subspan(kRootController), in, xc, u - V);
    }
    PlantState x = plant_state(y_);
    plant_.on_events(std::span(dirs).first(Plant::kNumSwitches), x, V);
    if (sat_ != before) {
      // The root is located to within CVODE's tolerance, so the applied voltage steps by
      // that much here (u is a hair past the limit). Where the wire sits at a stationary
      // temperature, that step alone can flip the sign of dT/dt, or of any other switching
      // function, with no crossing for the root finder to see (docs/model.md §6): settle
      // every mode as at an input discontinuity.
      plant_.settle_modes(x, V);
    }
    store_plant_state(x);
    grazing_.restart();
    restart();
  }

  Scenario scenario_;
  Plant plant_;
  std::unique_ptr<Controller> controller_;
  int kind_index_ = -1;  ///< of the controller in controller_kinds()
  std::optional<Signal> reference_;
  mutable double reference_at_s_ = kNaN;  ///< The time of reference_value_ (input()).
  mutable Signal::ValueAndRate reference_value_{kNaN, kNaN};
  std::unique_ptr<CvodeIntegrator> integrator_;
  bool root_pending_ = false;  ///< The last step found an event at integrator_->reached().
  double restart_s_ = kNaN;    ///< Where CVODE last (re)started.
  /// The plant's switching functions CVODE still waits on: exactly zero where it restarted
  /// and at every evaluation since.
  std::array<bool, Plant::kNumSwitches> waiting_{};
  GrazingWatch grazing_;
  std::vector<double> step_end_;  ///< The state at the end of the last step (watch_step()).
  std::vector<double> y_;
  double t_ = 0.0;
  double segment_end_ = kInf;
  long next_sample_ = 0;
  double last_emitted_s_ = -1.0;
  Saturation sat_ = Saturation::none;
  SolverStats retired_;
  long events_ = 0;
  long restarts_ = 0;
  double last_event_s_ = -1.0;
  int events_at_instant_ = 0;
  double window_start_s_ = -1.0;
  int events_in_window_ = 0;
};

Simulator::Simulator(const Scenario& scenario) : impl_(std::make_unique<Impl>(scenario)) {}
Simulator::~Simulator() = default;

void Simulator::advance_to(double t_s, std::vector<Sample>& out) { impl_->advance_to(t_s, out); }

std::vector<Sample> Simulator::run_to_end(const std::function<void(double)>& progress) {
  std::vector<Sample> out;
  out.reserve(
      static_cast<std::size_t>(std::max(0.0, (impl_->scenario().duration_s - impl_->time_s()) *
                                                 impl_->scenario().output_rate_hz) +
                               2.0));
  stream_to_end([&out](const Sample& s) { out.push_back(s); }, progress);
  return out;
}

std::size_t Simulator::stream_to_end(const std::function<void(const Sample&)>& sink,
                                     const std::function<void(double)>& progress) {
  const double end = impl_->scenario().duration_s;
  const double rate = impl_->scenario().output_rate_hz;
  std::vector<Sample> block;
  block.reserve(kStreamBlock + 1);
  std::size_t count = 0;
  double last_t = -std::numeric_limits<double>::infinity();
  int heard = 0;  // hundredths of the run reported
  while (impl_->time_s() < end && !same_instant(impl_->time_s(), end)) {
    // Blocks end on the output grid, so the solver stops where it would anyway.
    const double grid = std::floor(impl_->time_s() * rate + 1e-9);
    try {
      impl_->advance_to(std::min(end, (grid + static_cast<double>(kStreamBlock)) / rate), block);
    } catch (...) {
      for (const Sample& s : block) sink(s);  // the samples before a failure are the run's
      throw;
    }
    for (const Sample& s : block) sink(s);
    count += block.size();
    if (!block.empty()) last_t = block.back().t_s;
    block.clear();
    if (progress) {
      const int now = end > 0.0 ? static_cast<int>(100.0 * impl_->time_s() / end) : 100;
      if (now > heard || impl_->time_s() >= end) {
        heard = now;
        progress(impl_->time_s());
      }
    }
  }
  if (count == 0 && impl_->time_s() >= end) {
    impl_->advance_to(end, block);  // a run of zero length: its sample at t = 0
    for (const Sample& s : block) sink(s);
    count += block.size();
    if (!block.empty()) last_t = block.back().t_s;
  }
  // The end of the run is always sampled, even off the output grid (but not twice when a
  // grid time is within rounding of it).
  if (count == 0 || (last_t < end && !same_instant(last_t, end))) {
    sink(impl_->current_sample());
    ++count;
  }
  return count;
}

double Simulator::time_s() const { return impl_->time_s(); }
Sample Simulator::current_sample() const { return impl_->current_sample(); }
const Scenario& Simulator::scenario() const { return impl_->scenario(); }
SolverStats Simulator::stats() const { return impl_->stats(); }
std::vector<double> Simulator::solver_state() const { return impl_->state(); }
void Simulator::solver_rhs(std::span<const double> y, std::span<double> f) {
  impl_->rhs(impl_->time_s(), y, f);
}
bool Simulator::solver_jacobian(std::span<const double> y, std::span<double> J) {
  if (!impl_->has_jacobian()) return false;
  std::vector<double> f(y.size());
  impl_->rhs(impl_->time_s(), y, f);
  impl_->jacobian(impl_->time_s(), y, f, J);
  return true;
}

const GrazingLog& Simulator::grazings() const { return impl_->grazings(); }
void Simulator::reset() { impl_->reset(); }
void Simulator::set_stop_flag(const std::atomic<bool>* stop) { impl_->stop_ = stop; }
void Simulator::set_plant_parameters(const PlantParameters& p) { impl_->set_plant_parameters(p); }
void Simulator::set_actuator(const ActuatorSettings& a) { impl_->set_actuator(a); }
void Simulator::set_controller(const ControllerSettings& c) { impl_->set_controller(c); }
void Simulator::set_reference(const std::optional<SignalSpec>& r) { impl_->set_reference(r); }
void Simulator::set_solver(const SolverSettings& s) { impl_->set_solver(s); }
void Simulator::set_output_rate(double hz) { impl_->set_output_rate(hz); }

}  // namespace smarm
