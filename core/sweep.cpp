#include "core/sweep.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <system_error>
#include <thread>

#include "core/ode_system.hpp"
#include "core/scenario.hpp"
#include "core/simulator.hpp"
#include "core/text.hpp"

namespace smarm {
namespace {

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' ? ' ' : c;
  }
  return quoted + "\"";
}

}  // namespace

GridAxis parse_grid(std::string_view spec) {
  const std::string where = "--grid " + std::string(spec);
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ScenarioError(where, "", "expected KEY=FROM:TO:N, e.g. controller.K=1:10:4");
  }
  GridAxis axis;
  axis.key = std::string(spec.substr(0, eq));
  const std::string_view range = spec.substr(eq + 1);
  const auto c1 = range.find(':');
  const auto c2 = c1 == std::string_view::npos ? c1 : range.find(':', c1 + 1);
  double from = 0.0;
  double to = 0.0;
  double n = 0.0;
  if (c2 == std::string_view::npos || !parse_double(range.substr(0, c1), from) ||
      !parse_double(range.substr(c1 + 1, c2 - c1 - 1), to) ||
      !parse_double(range.substr(c2 + 1), n)) {
    throw ScenarioError(where, axis.key, "expected FROM:TO:N with three numbers");
  }
  if (n < 1.0 || n != std::floor(n) || n > 10000.0) {
    throw ScenarioError(where, axis.key,
                        "N must be a whole number from 1 to 10000 (got " + num(n) + ")");
  }
  if (n == 1.0 && from != to) {
    throw ScenarioError(where, axis.key, "N = 1 needs FROM = TO");
  }
  const int count = static_cast<int>(n);
  for (int i = 0; i < count; ++i) {
    axis.values.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
  }
  axis.values.back() = to;  // exactly TO, whatever the rounding
  return axis;
}

Sweep::Sweep(nlohmann::json base, std::string source, std::filesystem::path base_dir,
             std::vector<GridAxis> axes, double metrics_from_s)
    : base_(std::move(base)),
      source_(std::move(source)),
      base_dir_(std::move(base_dir)),
      axes_(std::move(axes)),
      metrics_from_s_(metrics_from_s) {
  std::size_t total = 1;
  for (const auto& a : axes_) total *= a.values.size();
  rows_.resize(axes_.empty() ? 0 : total);
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    std::size_t rest = i;
    rows_[i].grid_values.resize(axes_.size());
    // The last axis varies fastest, as nested loops in the order given.
    for (std::size_t k = axes_.size(); k-- > 0;) {
      rows_[i].grid_values[k] = axes_[k].values[rest % axes_[k].values.size()];
      rest /= axes_[k].values.size();
    }
  }
}

void Sweep::run_one(std::size_t index, const std::atomic<bool>& stop) {
  SweepRow& row = rows_[index];
  const auto start = std::chrono::steady_clock::now();
  try {
    nlohmann::json doc = base_;
    for (std::size_t k = 0; k < axes_.size(); ++k) {
      apply_override(doc, axes_[k].key + "=" + exact(row.grid_values[k]));
    }
    const Scenario scenario = scenario_from_json(doc, source_, base_dir_);
    if (metrics_from_s_ > scenario.duration_s) {
      throw ScenarioError(source_, "duration_s", "shorter than --metrics-from");
    }
    Simulator sim(scenario);
    sim.set_stop_flag(&stop);  // a stop request does not wait for a long run to end
    // Streamed through the metrics: a sweep's memory does not grow with jobs × samples.
    MetricsAccumulator metrics(metrics_from_s_);
    sim.stream_to_end([&metrics](const Sample& s) { metrics.add(s); });
    row.metrics = metrics.result();
    row.metrics->solver_steps = static_cast<double>(sim.stats().steps);
    row.metrics->solver_events = static_cast<double>(sim.stats().events);
  } catch (const Interrupted&) {
    return;  // not finished: the row is left out
  } catch (const ScenarioError& e) {
    row.error = e.what();
  } catch (const SolverError& e) {
    row.error = "solver failed at t = " + num(e.t_s()) + " s: " + e.what();
  } catch (const std::exception& e) {
    row.error = e.what();
  }
  row.wall_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (row.metrics) row.metrics->wall_time_ms = row.wall_time_ms;
  row.finished = true;
}

const std::vector<SweepRow>& Sweep::run(
    int jobs, const std::atomic<bool>& stop,
    const std::function<void(std::size_t, std::size_t, std::size_t)>& progress) {
  std::atomic<std::size_t> next{0};
  std::mutex report;
  std::size_t done = 0;
  std::size_t failed = 0;
  auto worker = [&] {
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= rows_.size()) return;
      run_one(i, stop);
      if (!rows_[i].finished) return;
      std::lock_guard lock(report);
      ++done;
      if (!rows_[i].error.empty()) ++failed;
      if (progress) progress(done, rows_.size(), failed);
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(rows_.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < n; ++j) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system gives no more threads: the ones running share the work
    }
  }
  worker();
  for (auto& t : threads) t.join();
  return rows_;
}

void write_sweep_csv(std::ostream& out, const Sweep& sweep, const std::vector<SweepRow>& rows) {
  for (const auto& a : sweep.axes()) out << a.key << ',';
  for (const MetricInfo& m : kMetrics) out << m.name << ',';
  out << "error\n";
  char buf[40];
  auto put = [&](double v) {
    if (std::isnan(v)) {
      out << "nan,";
      return;
    }
    std::snprintf(buf, sizeof buf, "%.10g", v);
    out << buf << ',';
  };
  for (const SweepRow& r : rows) {
    if (!r.finished) continue;
    for (double v : r.grid_values) put(v);
    for (const MetricInfo& m : kMetrics) {
      if (r.metrics) {
        put((*r.metrics).*m.member);
      } else if (m.known_when_failed) {
        put(r.wall_time_ms);  // a failed run still took its time
      } else {
        out << ',';
      }
    }
    out << csv_field(r.error) << '\n';
  }
}

}  // namespace smarm
