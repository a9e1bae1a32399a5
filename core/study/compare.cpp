#include "core/study/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"
#include "core/io/csv.hpp"
#include "core/solve/ode_system.hpp"
#include "core/study/run_summary.hpp"

namespace smarm {

ControllerSettings parse_controller_spec(const std::string& spec, const Scenario& base) {
  const std::string where = "--controller " + spec;
  const auto colon = spec.find(':');
  const std::string type = spec.substr(0, colon);
  if (!find_controller_kind(type)) {
    throw ScenarioError(
        where, "controller.type",
        "unknown controller type '" + excerpt(type) + "' (known: " + controller_type_list() + ")");
  }
  ControllerSettings start = default_controller_settings(type);
  start.voltage = base.controller.voltage;
  if (base.controller.type == type) start = base.controller;
  for (const ControllerSettings& c : base.compare) {
    if (c.type == type) {
      start = c;
      break;
    }
  }
  // A program is the scenario's (an open-loop scenario) or given here (voltage.type=…).
  const bool has_program = find_controller_kind(type)->has_program;
  const bool scenario_has_program = find_controller_kind(base.controller.type)->has_program;
  if (has_program && !scenario_has_program && spec.find(":voltage.") == std::string::npos &&
      spec.find(",voltage.") == std::string::npos) {
    throw ScenarioError(where, "controller.voltage",
                        "an " + type +
                            " controller needs its voltage program: give it inline, "
                            "e.g. " +
                            type + ":voltage.type=constant,voltage.offset_V=2");
  }
  if (colon == std::string::npos) return start;
  // KEY=VALUE,… as --set would give them, so the values read and are checked the same way.
  nlohmann::json doc = scenario_to_json(compared_scenario(base, start));
  std::set<std::string> given;
  std::size_t begin = colon + 1;
  while (begin <= spec.size()) {
    const auto comma = spec.find(',', begin);
    const std::string item = spec.substr(begin, comma == std::string::npos ? comma : comma - begin);
    if (item.empty() || item.find('=') == std::string::npos || item.front() == '=') {
      throw ScenarioError(where, "", "expected TYPE:KEY=VALUE,KEY=VALUE (e.g. pid:Kp=2,Ki=0.5)");
    }
    const std::string key = "controller." + item.substr(0, item.find('='));
    if (item.starts_with("type=")) {
      throw ScenarioError(where, "controller.type", "the type is the part before ':'");
    }
    if (!given.insert(key).second) {
      throw ScenarioError(where, key, "given twice: which value is meant?");
    }
    try {
      apply_override(doc, "controller." + item);
    } catch (const ScenarioError& e) {  // it names "--set …", which was not given
      throw ScenarioError(where, e.key(), e.reason());
    }
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  try {
    return scenario_from_json(doc, where).controller;
  } catch (const ScenarioError& e) {
    throw ScenarioError(where, e.key(), e.reason());
  }
}

Scenario compared_scenario(const Scenario& base, const ControllerSettings& c) {
  Scenario s = base;
  s.controller = c;
  if (!find_controller_kind(c.type)->has_program) s.controller.voltage = base.controller.voltage;
  return s;
}

std::vector<std::string> comparison_labels(const std::vector<ControllerSettings>& controllers) {
  std::map<std::string, int> count;
  for (const auto& c : controllers) ++count[c.type];
  std::map<std::string, int> seen;
  std::vector<std::string> labels;
  for (const auto& c : controllers) {
    labels.push_back(count[c.type] > 1 ? c.type + "_" + std::to_string(++seen[c.type]) : c.type);
  }
  return labels;
}

std::vector<std::string> comparison_names(const std::vector<ControllerSettings>& controllers) {
  std::map<std::string, int> count;
  for (const auto& c : controllers) ++count[c.type];
  std::map<std::string, int> seen;
  std::vector<std::string> names;
  for (const auto& c : controllers) {
    const ControllerKind* kind = find_controller_kind(c.type);
    std::string name = kind ? std::string(kind->name) : c.type;
    if (count[c.type] > 1) name += " " + std::to_string(++seen[c.type]);
    names.push_back(std::move(name));
  }
  return names;
}

void check_comparison(const Scenario& base, const std::vector<ControllerSettings>& controllers) {
  if (controllers.size() < kMinCompared || controllers.size() > kMaxCompared) {
    throw ScenarioError("command line", "--controller",
                        "a comparison runs " + std::to_string(kMinCompared) + " to " +
                            std::to_string(kMaxCompared) + " controllers (got " +
                            std::to_string(controllers.size()) +
                            "): give --controller TYPE for each, or a scenario with a compare "
                            "list (e.g. --preset compare-step)");
  }
  const auto labels = comparison_labels(controllers);
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    try {
      validate(compared_scenario(base, controllers[i]), labels[i]);
    } catch (const ScenarioError& e) {
      throw ScenarioError("controller " + labels[i], e.key(), e.reason());
    }
  }
}

std::vector<ComparedRun> run_comparison(const Scenario& base,
                                        const std::vector<ControllerSettings>& controllers,
                                        double metrics_from_s, const std::atomic<bool>* stop) {
  check_comparison(base, controllers);
  const auto labels = comparison_labels(controllers);
  const auto names = comparison_names(controllers);
  std::vector<ComparedRun> runs(controllers.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    runs[i].label = labels[i];
    runs[i].name = names[i];
    runs[i].colour = static_cast<int>(i);
    runs[i].controller = controllers[i];
    threads.emplace_back([&, i] {
      ComparedRun& r = runs[i];
      Simulator sim(compared_scenario(base, controllers[i]));
      sim.set_stop_flag(stop);
      try {
        // Streamed, so that a failure keeps the samples made before it (docs/model.md §8).
        sim.stream_to_end([&r](const Sample& s) { r.samples.push_back(s); });
      } catch (const Interrupted& e) {
        r.error = "interrupted at t = " + num(e.t_s()) + " s";
      } catch (const SolverError& e) {
        r.error = "solver failed at t = " + num(e.t_s()) + " s: " + e.what();
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      if (r.error.empty() || !r.samples.empty()) {
        try {
          if (r.error.empty()) r.metrics = compute_metrics(r.samples, metrics_from_s);
        } catch (const std::exception& e) {
          r.error = e.what();
        }
      }
      r.stats = sim.stats();
      if (r.metrics) set_solver_figures(*r.metrics, r.stats);
    });
  }
  for (auto& t : threads) t.join();
  return runs;
}

void verify_comparison(const Scenario& base, std::vector<ComparedRun>& runs, double metrics_from_s,
                       const VerifySettings& v, int threads, const std::atomic<bool>* stop,
                       std::atomic<int>* finished) {
  std::vector<std::future<std::vector<PerturbedRun>>> perturbed(runs.size());
  const int each = std::max(1, threads / std::max<int>(1, static_cast<int>(runs.size())));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].metrics) continue;
    perturbed[i] = std::async(std::launch::async, [&, i] {
      return run_perturbations(compared_scenario(base, runs[i].controller), metrics_from_s, v, each,
                               stop, finished);
    });
  }
  bool interrupted = false;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!perturbed[i].valid()) continue;
    try {
      runs[i].verdict = verdict_of(*runs[i].metrics, perturbed[i].get(),
                                   compared_scenario(base, runs[i].controller), v);
    } catch (const Interrupted&) {
      interrupted = true;  // the others are collected before reporting it
    }
  }
  if (interrupted) throw Interrupted(0.0);
}

std::string comparison_table(const Scenario& base, const std::vector<ComparedRun>& runs,
                             double metrics_from_s) {
  std::string out = base.name + ": " + std::to_string(runs.size()) + " controllers, " +
                    num(base.duration_s) + " s (metrics over t >= " + num(metrics_from_s) + " s)\n";
  const bool verified = std::any_of(runs.begin(), runs.end(),
                                    [](const ComparedRun& r) { return r.verdict.has_value(); });
  // A value ± its spread takes more room (and '±' is two bytes for one column).
  const int width = verified ? 25 : 14;
  char cell[96];
  std::snprintf(cell, sizeof cell, "  %-20s %-6s", "", "");
  out += cell;
  for (const auto& r : runs) {
    std::snprintf(cell, sizeof cell, " %*s", width, r.label.c_str());
    out += cell;
  }
  out += "\n";
  for (const MetricInfo& m : kMetrics) {
    if (m.member == &RunMetrics::wall_time_ms) continue;  // the threads share the cores
    std::snprintf(cell, sizeof cell, "  %-20s %-6s", std::string(m.name).c_str(),
                  std::string(m.unit).c_str());
    out += cell;
    for (const auto& r : runs) {
      std::string value = "failed";
      if (r.metrics) {
        const double v = (*r.metrics).*m.member;
        const FigureSpread* f = r.verdict ? r.verdict->find(m.name) : nullptr;
        value = f                ? value_with_spread(*f)
                : m.whole_number ? std::to_string(static_cast<long long>(v))
                                 : num(v);
      }
      const bool plus_minus = value.find("±") != std::string::npos;
      std::snprintf(cell, sizeof cell, " %*s", width + (plus_minus ? 1 : 0), value.c_str());
      out += cell;
    }
    out += "\n";
  }
  if (verified) {
    std::snprintf(cell, sizeof cell, "  %-20s %-6s", "verdict", "");
    out += cell;
    for (const auto& r : runs) {
      std::snprintf(cell, sizeof cell, " %*s", width,
                    !r.verdict            ? "failed"
                    : r.verdict->robust() ? "robust"
                                          : "sensitive");
      out += cell;
    }
    out += "\n";
  }
  for (const auto& r : runs) {
    if (!r.error.empty()) out += "  " + r.label + " failed: " + r.error + "\n";
    if (r.verdict && !r.verdict->robust()) {
      out += "  " + r.label + ": " + verdict_text(*r.verdict) + "\n";
    }
  }
  for (const auto& r : runs) {
    out += "  " + (r.label == r.controller.type ? "" : r.label + " = ") + summary(r.controller, 6) +
           "\n";
  }
  return out;
}

nlohmann::json comparison_json(const Scenario& base, const std::vector<ComparedRun>& runs,
                               double metrics_from_s) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : runs) {
    nlohmann::json j = {
        {"label", r.label},
        {"controller", scenario_to_json(compared_scenario(base, r.controller))["controller"]}};
    if (!find_controller_kind(r.controller.type)->has_program) j["controller"].erase("voltage");
    j["error"] = r.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.error);
    for (const MetricInfo& m : kMetrics) {
      const double v = r.metrics ? (*r.metrics).*m.member : std::nan("");
      j[std::string(m.name)] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
    if (r.verdict) j["verify"] = verdict_json(*r.verdict);
    list.push_back(j);
  }
  return {{"scenario", base.name},
          {"duration_s", base.duration_s},
          {"metrics_from_s", metrics_from_s},
          {"controllers", list}};
}

void write_comparison_csv(std::ostream& out, const std::vector<ComparedRun>& runs) {
  // The longest run gives the rows; all share the output grid.
  std::size_t rows = 0;
  const ComparedRun* longest = nullptr;
  for (const auto& r : runs) {
    if (r.samples.size() >= rows) {
      rows = r.samples.size();
      longest = &r;
    }
  }
  out << "t_s,theta_ref_deg";
  std::vector<std::vector<std::string_view>> states;
  for (const auto& r : runs) {
    for (const SampleField& f : kSampleFields) {
      if (f.column == "t_s" || f.column == "theta_ref_deg") continue;
      out << ',' << r.label << '.' << f.column;
    }
    states.push_back(find_controller_kind(r.controller.type)->states);
    for (const auto name : states.back()) out << ',' << r.label << '.' << name;
  }
  out << '\n';
  for (std::size_t i = 0; i < rows; ++i) {
    const Sample& t = longest->samples[i];
    write_csv_time(out, t.t_s);
    write_csv_cell(out, t.theta_ref_deg);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto& s = runs[k].samples;
      const std::size_t cells = kSampleFields.size() - 2 + states[k].size();
      if (i >= s.size()) {
        for (std::size_t c = 0; c < cells; ++c) out << ',';
        continue;
      }
      for (const SampleField& f : kSampleFields) {
        if (f.column == "t_s" || f.column == "theta_ref_deg") continue;
        write_csv_cell(out, s[i].*f.member);
      }
      for (std::size_t j = 0; j < states[k].size(); ++j) {
        write_csv_cell(out, s[i].controller_state[j]);
      }
    }
    out << '\n';
  }
}

}  // namespace smarm
