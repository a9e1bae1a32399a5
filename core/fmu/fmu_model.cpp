#include "core/fmu/fmu_model.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>

#include "core/base/text.hpp"
#include "core/solve/cvode_integrator.hpp"

namespace smarm {
namespace {

std::string modes_text(std::initializer_list<FmuMode> modes) {
  std::string s;
  for (FmuMode m : modes) s += (s.empty() ? "" : ", ") + std::string(fmu_mode_name(m));
  return s;
}

// A communication point within rounding of the time reached is that time: a master adds its
// steps up in its own order.
bool same_time(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

std::string_view type_name(FmuType t) {
  return t == FmuType::real ? "Real" : t == FmuType::integer ? "Integer" : "Boolean";
}

// What is wrong with `x` as a value of `v` on its own (the scenario's rules between values are
// validate()'s), or nothing.
std::optional<std::string> value_error(const FmuVariable& v, double x) {
  if (!std::isfinite(x)) return v.name + " = " + num(x) + ": not a finite number";
  if (v.type != FmuType::real && x != std::floor(x))
    return v.name + " = " + num(x) + ": not a whole number";
  if (v.has_range && (x < v.min || x > v.max)) {
    return v.name + " = " + num(x) + ": outside [" + num(v.min) + ", " + num(v.max) + "]";
  }
  return std::nullopt;
}

// The longest simulated time a deserialized state may have, s: far beyond any scenario's
// duration (1e6 s), and a bound on the time restoring it takes.
constexpr double kMaxStateTime_s = 1e7;

}  // namespace

FmuModel::FmuModel(const Scenario& scenario, bool plant_only, std::filesystem::path base_dir,
                   Logger logger)
    : scenario_(fmu_model_scenario(scenario, plant_only)),
      plant_only_(plant_only),
      base_dir_(std::move(base_dir)),
      logger_(std::move(logger)),
      variables_(fmu_variables(scenario_, plant_only)) {
  validate(scenario_, "FMU scenario");
  state_.start = scenario_;
}

FmuModel::~FmuModel() = default;

double FmuModel::time_s() const { return state_.start_time_s + (sim_ ? sim_->time_s() : 0.0); }

FmuStatus FmuModel::report(FmuStatus status, const std::string& message) {
  if (logger_) {
    const char* category = status == FmuStatus::ok        ? "logAll"
                           : status == FmuStatus::warning ? "logStatusWarning"
                           : status == FmuStatus::discard ? "logStatusDiscard"
                                                          : "logStatusError";
    logger_(status, category, message);
  }
  return status;
}

bool FmuModel::allowed(const char* call, std::initializer_list<FmuMode> modes) {
  if (std::find(modes.begin(), modes.end(), state_.mode) != modes.end()) return true;
  report(FmuStatus::error, std::string(call) + ": not allowed in the state " +
                               std::string(fmu_mode_name(state_.mode)) + " (allowed in " +
                               modes_text(modes) + ")");
  return false;
}

const FmuVariable* FmuModel::variable(unsigned vr) const {
  const auto it = std::lower_bound(variables_.begin(), variables_.end(), vr,
                                   [](const FmuVariable& v, unsigned r) { return v.vr < r; });
  return it != variables_.end() && it->vr == vr ? &*it : nullptr;
}

FmuStatus FmuModel::setup_experiment(std::optional<double> tolerance, double start_time_s) {
  if (!allowed("fmi2SetupExperiment", {FmuMode::instantiated})) return FmuStatus::error;
  if (!std::isfinite(start_time_s)) {
    return report(FmuStatus::error, "fmi2SetupExperiment: the start time is not a finite number");
  }
  Scenario s = state_.start;
  if (tolerance) {
    s.solver.rtol = *tolerance;
    try {
      validate(s, "fmi2SetupExperiment");
    } catch (const ScenarioError& e) {
      return report(FmuStatus::error, std::string("fmi2SetupExperiment: tolerance ") +
                                          num(*tolerance) + ": " + e.what());
    }
  }
  state_.start = s;
  state_.start_time_s = start_time_s;
  return FmuStatus::ok;
}

void FmuModel::build_simulator() { sim_ = std::make_unique<Simulator>(state_.start); }

FmuStatus FmuModel::enter_initialization() {
  if (!allowed("fmi2EnterInitializationMode", {FmuMode::instantiated})) return FmuStatus::error;
  try {
    build_simulator();
  } catch (const std::exception& e) {
    return report(FmuStatus::error, std::string("fmi2EnterInitializationMode: ") + e.what());
  }
  state_.mode = FmuMode::initialization;
  return FmuStatus::ok;
}

FmuStatus FmuModel::exit_initialization() {
  if (!allowed("fmi2ExitInitializationMode", {FmuMode::initialization})) return FmuStatus::error;
  state_.mode = FmuMode::step_complete;
  return FmuStatus::ok;
}

FmuStatus FmuModel::terminate() {
  if (!allowed("fmi2Terminate", {FmuMode::step_complete})) return FmuStatus::error;
  state_.mode = FmuMode::terminated;
  return FmuStatus::ok;
}

FmuStatus FmuModel::reset() {
  sim_.reset();
  state_ = FmuSnapshot{};
  state_.start = scenario_;
  return FmuStatus::ok;
}

Scenario FmuModel::current_scenario() const {
  Scenario s = sim_ && state_.mode != FmuMode::instantiated ? sim_->scenario() : state_.start;
  for (const FmuChange& c : state_.pending) set_parameter_value(*variable(c.vr), s, c.value);
  return s;
}

FmuStatus FmuModel::get(FmuType type, std::span<const unsigned> vr, std::span<double> values) {
  const char* call = type == FmuType::real      ? "fmi2GetReal"
                     : type == FmuType::integer ? "fmi2GetInteger"
                                                : "fmi2GetBoolean";
  if (!allowed(call, {FmuMode::initialization, FmuMode::step_complete, FmuMode::terminated,
                      FmuMode::error})) {
    return FmuStatus::error;
  }
  const Scenario s = current_scenario();
  const Sample now = sim_->current_sample();
  for (std::size_t i = 0; i < vr.size(); ++i) {
    const FmuVariable* v = variable(vr[i]);
    if (!v || v->type != type) {
      return report(FmuStatus::error, std::string(call) + ": no " + std::string(type_name(type)) +
                                          " variable has the value reference " +
                                          std::to_string(vr[i]));
    }
    if (v->causality == FmuCausality::output) {
      values[i] = output_value(*v, now);
    } else if (v->source == FmuSource::input_reference && !state_.reference_set) {
      values[i] = v->start;
    } else {
      values[i] = parameter_value(*v, s);
    }
  }
  return FmuStatus::ok;
}

FmuStatus FmuModel::set(FmuType type, std::span<const unsigned> vr,
                        std::span<const double> values) {
  const char* call = type == FmuType::real      ? "fmi2SetReal"
                     : type == FmuType::integer ? "fmi2SetInteger"
                                                : "fmi2SetBoolean";
  if (!allowed(call, {FmuMode::instantiated, FmuMode::initialization, FmuMode::step_complete})) {
    return FmuStatus::error;
  }
  const bool running = state_.mode == FmuMode::step_complete;
  Scenario s = current_scenario();
  std::vector<FmuChange> changes;
  bool reference_set = state_.reference_set;
  for (std::size_t i = 0; i < vr.size(); ++i) {
    const FmuVariable* v = variable(vr[i]);
    const std::string what = std::string(call) + ": ";
    if (!v || v->type != type) {
      return report(FmuStatus::error, what + "no " + std::string(type_name(type)) +
                                          " variable has the value reference " +
                                          std::to_string(vr[i]));
    }
    if (v->causality == FmuCausality::output) {
      return report(FmuStatus::error, what + v->name + " is an output: it cannot be set");
    }
    const double x = values[i];
    if (const auto wrong = value_error(*v, x)) return report(FmuStatus::error, what + *wrong);
    if (v->source == FmuSource::input_reference) {
      // An importer gives every input its start value before the run, connected or not: that
      // leaves the scenario's own reference (docs/fmu.md). Any other value, or any value
      // once the run has started, is the input taking over.
      if (!running && !reference_set && x == v->start) continue;
      reference_set = true;
    }
    set_parameter_value(*v, s, x);
    changes.push_back({v->vr, x});
  }
  try {
    validate(s, call);
  } catch (const ScenarioError& e) {
    return report(FmuStatus::error, e.what());
  }
  state_.reference_set = reference_set;
  if (!running) {
    // Before the run: the scenario it starts from (the initialization mode's outputs follow).
    state_.start = s;
    if (state_.mode == FmuMode::initialization) {
      try {
        build_simulator();
      } catch (const std::exception& e) {
        return report(FmuStatus::error, std::string(call) + ": " + e.what());
      }
    }
    return FmuStatus::ok;
  }
  for (const FmuChange& c : changes) {
    auto it = std::find_if(state_.pending.begin(), state_.pending.end(),
                           [&](const FmuChange& p) { return p.vr == c.vr; });
    if (it != state_.pending.end()) {
      it->value = c.value;
    } else {
      state_.pending.push_back(c);
    }
  }
  return FmuStatus::ok;
}

void FmuModel::apply(const std::vector<FmuChange>& changes) {
  // The sections in the order a change of settings sets them (core/sim/run_journal.cpp);
  // one that did not change is not set, for setting it would restart the solver.
  Scenario next = sim_->scenario();
  for (const FmuChange& c : changes) set_parameter_value(*variable(c.vr), next, c.value);
  const Scenario& now = sim_->scenario();
  if (!(next.actuator == now.actuator)) sim_->set_actuator(next.actuator);
  if (!(next.controller == now.controller)) sim_->set_controller(next.controller);
  if (!(next.plant == now.plant)) sim_->set_plant_parameters(next.plant);
  if (!(next.reference == now.reference)) sim_->set_reference(next.reference);
}

void FmuModel::advance(double t_s) {
  // In blocks ending on the output grid, as Simulator::stream_to_end() makes them: the
  // samples are dropped, and memory stays constant however long the step.
  const double rate = sim_->scenario().output_rate_hz;
  while (sim_->time_s() < t_s) {
    const double grid = std::floor(sim_->time_s() * rate + 1e-9);
    const double block_end = (grid + static_cast<double>(Simulator::kStreamBlock)) / rate;
    sim_->advance_to(std::min(t_s, block_end), scratch_);
    scratch_.clear();
    if (block_end >= t_s) break;
  }
  if (sim_->time_s() < t_s) sim_->advance_to(t_s, scratch_);
  scratch_.clear();
}

FmuStatus FmuModel::do_step(double communication_point_s, double step_s) {
  if (!allowed("fmi2DoStep", {FmuMode::step_complete})) return FmuStatus::error;
  if (!std::isfinite(step_s) || step_s <= 0.0) {
    return report(FmuStatus::error,
                  "fmi2DoStep: the step size " + num(step_s) + " s is not a positive number");
  }
  if (!std::isfinite(communication_point_s) || !same_time(communication_point_s, time_s())) {
    return report(FmuStatus::error,
                  "fmi2DoStep: the communication point " + num(communication_point_s) +
                      " s is not the time the FMU reached, " + num(time_s()) + " s");
  }
  const double target = communication_point_s + step_s - state_.start_time_s;
  try {
    if (!state_.pending.empty()) {
      FmuJournalEntry entry{sim_->time_s(), std::move(state_.pending)};
      state_.pending.clear();
      state_.journal.push_back(std::move(entry));
      apply(state_.journal.back().changes);
    }
    advance(target);
  } catch (const SolverError& e) {
    state_.mode = FmuMode::error;
    return report(FmuStatus::error,
                  "fmi2DoStep: the solver failed at t = " + num(e.t_s()) + " s: " + e.what());
  } catch (const std::exception& e) {
    state_.mode = FmuMode::error;
    return report(FmuStatus::error, std::string("fmi2DoStep: ") + e.what());
  }
  state_.t_s = sim_->time_s();
  return FmuStatus::ok;
}

FmuStatus FmuModel::check_state_call(const char* call) {
  return allowed(call, {FmuMode::instantiated, FmuMode::initialization, FmuMode::step_complete,
                        FmuMode::terminated, FmuMode::error})
             ? FmuStatus::ok
             : FmuStatus::error;
}

FmuStatus FmuModel::get_state(FmuSnapshot& out) {
  if (check_state_call("fmi2GetFMUstate") != FmuStatus::ok) return FmuStatus::error;
  state_.t_s = sim_ ? sim_->time_s() : 0.0;
  out = state_;
  return FmuStatus::ok;
}

FmuStatus FmuModel::set_state(const FmuSnapshot& s) {
  if (check_state_call("fmi2SetFMUstate") != FmuStatus::ok) return FmuStatus::error;
  // The run again from t = 0, each change at its time (docs/fmu.md, "State"); the instance
  // keeps what it had when the state cannot be made.
  std::unique_ptr<Simulator> sim;
  try {
    if (s.mode != FmuMode::instantiated) {
      sim = std::make_unique<Simulator>(s.start);
      std::swap(sim, sim_);
      for (const FmuJournalEntry& e : s.journal) {
        advance(e.t_s);
        apply(e.changes);
      }
      advance(s.t_s);
      std::swap(sim, sim_);
    }
  } catch (const std::exception& e) {
    if (sim) std::swap(sim, sim_);
    return report(FmuStatus::error,
                  std::string("fmi2SetFMUstate: the state cannot be made again: ") + e.what());
  }
  sim_ = std::move(sim);
  state_ = s;
  return FmuStatus::ok;
}

FmuStatus FmuModel::deserialize(std::string_view bytes, FmuSnapshot& out) {
  if (check_state_call("fmi2DeSerializeFMUstate") != FmuStatus::ok) return FmuStatus::error;
  try {
    FmuSnapshot s = deserialize_snapshot(bytes, base_dir_);
    // Bytes from elsewhere are checked as the values a master sets are: the replay must meet
    // only what a live run could have made.
    validate(s.start, "FMU state");
    auto check = [&](const std::vector<FmuChange>& changes) {
      for (const FmuChange& c : changes) {
        const FmuVariable* v = variable(c.vr);
        if (!v || v->causality == FmuCausality::output) {
          throw std::runtime_error("a change of value reference " + std::to_string(c.vr) +
                                   ", which is no parameter or input of this FMU");
        }
        if (const auto wrong = value_error(*v, c.value)) throw std::runtime_error(*wrong);
      }
    };
    double last = 0.0;
    for (const auto& e : s.journal) {
      if (e.t_s < last || e.t_s > s.t_s)
        throw std::runtime_error("the changes are out of time order");
      last = e.t_s;
      check(e.changes);
    }
    check(s.pending);
    if (s.t_s < 0.0 || s.t_s > kMaxStateTime_s) {
      throw std::runtime_error("the time " + num(s.t_s) + " s is not one a run reaches");
    }
    out = std::move(s);
  } catch (const std::exception& e) {
    return report(FmuStatus::error, std::string("fmi2DeSerializeFMUstate: ") + e.what());
  }
  return FmuStatus::ok;
}

FmuStatus FmuModel::last_successful_time(double& t_s) {
  if (!allowed("fmi2GetRealStatus",
               {FmuMode::step_complete, FmuMode::terminated, FmuMode::error})) {
    return FmuStatus::error;
  }
  t_s = time_s();
  return FmuStatus::ok;
}

FmuStatus FmuModel::terminated(bool& yes) {
  if (!allowed("fmi2GetBooleanStatus",
               {FmuMode::step_complete, FmuMode::terminated, FmuMode::error})) {
    return FmuStatus::error;
  }
  yes = state_.mode == FmuMode::terminated;
  return FmuStatus::ok;
}

}  // namespace smarm
