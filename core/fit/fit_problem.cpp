#include "core/fit/fit_problem.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/base/text.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

constexpr std::string_view kPlantPrefix = "plant.";

bool read_number(std::string_view text, double& x) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(x);
}

}  // namespace

std::pair<double, double> default_fit_range(const PlantParameterInfo& info, double value) {
  double lo = 0.0, hi = 0.0;
  if (info.unit == "°C") {
    lo = value - 20.0;
    hi = value + 20.0;
  } else {
    lo = std::min(0.5 * value, 1.5 * value);
    hi = std::max(0.5 * value, 1.5 * value);
  }
  if (info.rule == PlantRule::positive && lo <= 0.0) lo = std::max(lo, 1e-12 * std::abs(value));
  if (info.rule == PlantRule::non_negative) lo = std::max(lo, 0.0);
  lo = std::max(lo, info.min);
  hi = std::min(hi, info.max);
  return {lo, hi};
}

FitParameter parse_fit_parameter(std::string_view text, const Scenario& base) {
  const auto eq = text.find('=');
  const std::string_view key = text.substr(0, eq);
  const PlantParameterInfo* found = nullptr;
  if (key.starts_with(kPlantPrefix)) {
    for (const auto& info : plant_parameter_table()) {
      if (info.key == key.substr(kPlantPrefix.size())) found = &info;
    }
  }
  if (!found) {
    throw FitError("--param " + excerpt(key) +
                   ": not a plant parameter (give its --set key, e.g. plant.h0_W_per_m2K)");
  }
  FitParameter p;
  p.key = std::string(key);
  p.info = found;
  const double value = base.plant.*found->member / found->to_si;
  std::tie(p.lo, p.hi) = default_fit_range(*found, value);
  if (eq != std::string_view::npos) {
    const std::string_view range = text.substr(eq + 1);
    const auto colon = range.find(':');
    if (colon == std::string_view::npos || !read_number(range.substr(0, colon), p.lo) ||
        !read_number(range.substr(colon + 1), p.hi)) {
      throw FitError("--param " + p.key + ": '" + excerpt(range) + "' is not LO:HI");
    }
  }
  if (!(p.lo < p.hi)) {
    throw FitError("--param " + p.key + ": the range " + num(p.lo) + ":" + num(p.hi) +
                   " is empty (LO must be below HI)");
  }
  if (p.lo < found->min || p.hi > found->max) {
    throw FitError("--param " + p.key + ": the range " + num(p.lo) + ":" + num(p.hi) +
                   " leaves the plausible " + num(found->min) + " … " + num(found->max));
  }
  return p;
}

FitProblem::FitProblem(const Scenario& base, FitData data, std::vector<FitParameter> parameters)
    : base_(base), data_(std::move(data)), parameters_(std::move(parameters)) {
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (parameters_[i].key == parameters_[j].key) {
        throw FitError("--param " + parameters_[i].key + " is given twice");
      }
    }
  }
  base_.controller = default_controller_settings("open_loop");
  base_.controller.voltage = voltage_program(data_);
  base_.compare.clear();
  base_.compare_colours.clear();
  base_.reference.reset();
  const auto [vmin, vmax] = std::minmax_element(data_.voltage_V.begin(), data_.voltage_V.end());
  base_.actuator.v_min_V = std::min(base_.actuator.v_min_V, *vmin);
  base_.actuator.v_max_V = std::max(base_.actuator.v_max_V, *vmax);
  base_.duration_s = std::max(data_.t_s.back(), kMinSignalTime_s);
  base_.metrics_from_s = 0.0;
  // The log's own rate (its median step), so that `smarm run` of the fitted scenario gives
  // its samples at the log's times.
  std::vector<double> steps;
  for (std::size_t i = 1; i < data_.t_s.size(); ++i)
    steps.push_back(data_.t_s[i] - data_.t_s[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  if (!steps.empty()) base_.output_rate_hz = std::min(1e4, 1.0 / steps[steps.size() / 2]);
}

std::vector<Sample> FitProblem::samples(std::span<const double> values) const {
  Simulator sim(scenario_at(values));
  std::vector<Sample> grid, out;
  out.reserve(data_.t_s.size());
  for (const double t : data_.t_s) {
    sim.advance_to(t, grid);
    grid.clear();
    out.push_back(sim.current_sample());
    out.back().t_s = t + data_.t0_s;
  }
  return out;
}

Scenario FitProblem::scenario_at(std::span<const double> values) const {
  Scenario s = base_;
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    s.plant.*parameters_[i].info->member = values[i] * parameters_[i].info->to_si;
  }
  return s;
}

std::optional<std::vector<std::vector<double>>> FitProblem::simulate(
    std::span<const double> values, const std::atomic<bool>* stop) const {
  const Scenario s = scenario_at(values);
  if (!validate(s.plant).empty()) return std::nullopt;
  std::vector<const SampleField*> fields;
  for (const auto& o : data_.outputs) fields.push_back(sample_field(o.column));
  std::vector<std::vector<double>> out(fields.size());
  for (auto& o : out) o.reserve(data_.t_s.size());
  try {
    Simulator sim(s);
    sim.set_stop_flag(stop);
    std::vector<Sample> grid;  // the output grid's samples: not the log's times
    for (const double t : data_.t_s) {
      sim.advance_to(t, grid);
      grid.clear();
      const Sample now = sim.current_sample();
      for (std::size_t k = 0; k < fields.size(); ++k) out[k].push_back(now.*fields[k]->member);
    }
  } catch (const SolverError&) {
    return std::nullopt;
  } catch (const ScenarioError&) {
    return std::nullopt;
  }
  return out;
}

}  // namespace smarm
