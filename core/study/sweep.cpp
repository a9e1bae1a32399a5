#include "core/study/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>

#include "core/base/text.hpp"
#include "core/base/worker_threads.hpp"
#include "core/io/csv.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/ode_system.hpp"
#include "core/study/run_summary.hpp"
#include "core/study/sweep_identity.hpp"

namespace smarm {
namespace {

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// One line, whatever the text: a line break (LF or CR) becomes a space.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' || c == '\r' ? ' ' : c;
  }
  return quoted + "\"";
}

}  // namespace

Sweep::Sweep(nlohmann::json base, std::string source, std::filesystem::path base_dir,
             std::vector<GridAxis> axes, double metrics_from_s)
    : Sweep(std::move(base), std::move(source), std::move(base_dir),
            SweepPlan{std::move(axes), {}, 0, 1}, metrics_from_s) {}

Sweep::Sweep(nlohmann::json base, std::string source, std::filesystem::path base_dir,
             SweepPlan plan, double metrics_from_s)
    : base_(std::move(base)),
      source_(std::move(source)),
      base_dir_(std::move(base_dir)),
      plan_(std::move(plan)),
      metrics_from_s_(metrics_from_s) {
  rows_.resize(plan_.size());
  for (std::size_t i = 0; i < rows_.size(); ++i) rows_[i].grid_values = plan_.values(i);
}

std::uint64_t Sweep::identity() const {
  // The scenario as every run reads it before its own values: defaults included, tables
  // inline.
  return sweep_identity(scenario_from_json(base_, source_, base_dir_), plan_, metrics_from_s_,
                        verify_);
}

std::vector<std::string> Sweep::keys() const {
  std::vector<std::string> out;
  for (const auto& a : plan_.grid) out.push_back(a.key);
  for (const auto& a : plan_.sampled) out.push_back(a.key);
  return out;
}

void Sweep::run_one(std::size_t index, const std::atomic<bool>& stop) {
  SweepRow& row = rows_[index];
  const auto start = std::chrono::steady_clock::now();
  try {
    nlohmann::json doc = base_;
    const std::vector<std::string> columns = keys();
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (!std::isfinite(row.grid_values[k])) {
        throw ScenarioError(source_, columns[k], "the sweep's value is not a finite number");
      }
      apply_override(doc, columns[k] + "=" + exact(row.grid_values[k]));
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
    set_solver_figures(*row.metrics, sim.stats());
    if (verify_) {
      row.verdict = verify_run(scenario, *row.metrics, metrics_from_s_, *verify_, 1, &stop);
    }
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
    const std::function<void(std::size_t, std::size_t, std::size_t)>& progress, std::size_t begin,
    std::size_t end) {
  end = std::min(end, rows_.size());
  begin = std::min(begin, end);
  const std::size_t total = end - begin;
  std::atomic<std::size_t> next{begin};
  std::mutex report;
  std::size_t done = 0;
  std::size_t failed = 0;
  auto worker = [&] {
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= end) return;
      run_one(i, stop);
      if (!rows_[i].finished) return;
      std::lock_guard lock(report);
      ++done;
      if (!rows_[i].error.empty()) ++failed;
      if (progress) progress(done, total, failed);
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(total)));
  run_on_threads(n, worker);
  return rows_;
}

SweepTally tally(const std::vector<SweepRow>& rows) {
  SweepTally t;
  for (const SweepRow& r : rows) {
    t.finished += r.finished;
    t.failed += r.finished && !r.error.empty();
    t.sensitive += r.finished && r.verdict && !r.verdict->robust();
  }
  return t;
}

std::string sweep_csv_header(const Sweep& sweep) {
  std::string header;
  for (const auto& key : sweep.keys()) header.append(key).append(",");
  for (const MetricInfo& m : kMetrics)
    if (m.reproducible) header.append(m.name).append(",");
  if (sweep.verify()) {
    for (const MetricInfo& m : kMetrics)
      if (m.reproducible && m.verified) header.append(m.name).append("_spread,");
    header.append("robust,");
  }
  return header + "error";
}

std::string sweep_csv_row(const SweepRow& r) { return sweep_csv_row(r, false); }

std::string sweep_csv_row(const SweepRow& r, bool verified) {
  std::ostringstream out;
  // A key exactly (the shortest text that reads back as the same double, as a log's time
  // column): `--set KEY=VALUE` with the row's values reruns the row's run.
  for (double v : r.grid_values) {
    write_csv_time(out, v);
    out << ',';
  }
  char buf[40];
  for (const MetricInfo& m : kMetrics) {
    if (!m.reproducible) continue;  // the file is the same bits on every run
    if (r.metrics) {
      const double v = (*r.metrics).*m.member;
      if (std::isnan(v)) {
        out << "nan";
      } else {
        std::snprintf(buf, sizeof buf, "%.10g", v);
        out << buf;
      }
    }
    out << ',';
  }
  if (verified) {
    for (const MetricInfo& m : kMetrics) {
      if (!m.reproducible || !m.verified) continue;
      const FigureSpread* f = r.verdict ? r.verdict->find(m.name) : nullptr;
      if (f) {
        const double v = f->spread();
        if (std::isnan(v)) {
          out << "nan";
        } else if (std::isinf(v)) {
          out << "inf";
        } else {
          std::snprintf(buf, sizeof buf, "%.10g", v);
          out << buf;
        }
      }
      out << ',';
    }
    if (r.verdict) out << (r.verdict->robust() ? '1' : '0');
    out << ',';
  }
  out << csv_field(r.error);
  return out.str();
}

void write_sweep_csv(std::ostream& out, const Sweep& sweep, const std::vector<SweepRow>& rows) {
  out << sweep_csv_header(sweep) << '\n';
  for (const SweepRow& r : rows) {
    if (r.finished) out << sweep_csv_row(r, sweep.verify().has_value()) << '\n';
  }
}

}  // namespace smarm
