#include "core/study/sweep_map.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/control/controller_registry.hpp"
#include "core/model/parameters.hpp"

namespace smarm {
namespace {

const MetricInfo* find_metric(const std::string& name) {
  for (const MetricInfo& m : kMetrics) {
    if (m.name == name && m.reproducible) return &m;
  }
  return nullptr;
}

std::string with_unit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " (" + unit + ")";
}

}  // namespace

void check_sweep_map(const SweepPlan& plan, const std::string& metric) {
  if (plan.grid.size() != 2 || !plan.sampled.empty()) {
    throw std::invalid_argument("--map " + metric +
                                ": needs exactly two --grid axes and no --sample (a map has two "
                                "axes; this sweep has " +
                                std::to_string(plan.grid.size()) + " grid axes and " +
                                std::to_string(plan.sampled.size()) + " sampled keys)");
  }
  if (!find_metric(metric)) {
    std::string names;
    for (const MetricInfo& m : kMetrics) {
      if (m.reproducible) names += (names.empty() ? "" : ", ") + std::string(m.name);
    }
    throw std::invalid_argument("--map " + metric.substr(0, 40) + ": not a metric (one of " +
                                names + ")");
  }
}

std::string key_unit(const Scenario& base, const std::string& key) {
  const auto dot = key.find('.');
  const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
  const std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
  if (section == "plant") {
    for (const PlantParameterInfo& p : plant_parameter_table()) {
      if (p.key == name) return std::string(p.unit);
    }
  } else if (section == "controller") {
    if (const ControllerKind* kind = find_controller_kind(base.controller.type)) {
      if (const ControllerParam* p = kind->param(name)) return std::string(p->unit);
    }
  } else if (section == "actuator") {
    return name == "anti_windup_time_s" ? "s" : "V";
  } else if (section == "reference" && name.ends_with("_deg")) {
    return "deg";
  } else if (key.ends_with("_s")) {
    return "s";
  }
  return "";
}

HeatMap sweep_heat_map(const Sweep& sweep, const std::vector<SweepRow>& rows, const Scenario& base,
                       const std::string& metric) {
  check_sweep_map(sweep.plan(), metric);
  const MetricInfo& m = *find_metric(metric);
  const GridAxis& ax = sweep.plan().grid[0];
  const GridAxis& ay = sweep.plan().grid[1];
  HeatMap map;
  map.x = ax.values;
  map.y = ay.values;
  map.x_label = with_unit(ax.key, key_unit(base, ax.key));
  map.y_label = with_unit(ay.key, key_unit(base, ay.key));
  map.value_label = with_unit(metric, std::string(m.unit));
  map.verified = sweep.verify().has_value();
  map.value.assign(rows.size(), std::numeric_limits<double>::quiet_NaN());
  map.hatched.assign(rows.size(), 0);
  std::size_t sensitive = 0;
  std::size_t failed = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SweepRow& r = rows[i];
    if (r.finished && r.metrics) {
      map.value[i] = (*r.metrics).*m.member;
    } else {
      ++failed;
    }
    if (r.verdict && !r.verdict->robust()) {
      map.hatched[i] = 1;
      ++sensitive;
    }
  }
  map.title = base.name + ": " + metric;
  if (map.verified) {
    map.caption = std::to_string(sensitive) + " of " + std::to_string(rows.size()) +
                  " cells sensitive (hatched): a spread above max(1 %, 0.01) under --verify";
  } else {
    map.caption = "not verified (run with --verify to hatch the sensitive cells)";
  }
  if (failed) map.caption += "; " + std::to_string(failed) + " failed or unfinished (grey)";
  return map;
}

}  // namespace smarm
