#include "core/study/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/ode_system.hpp"
#include "core/study/run_summary.hpp"

namespace smarm {
namespace {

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

SweepTally tally(const std::vector<SweepRow>& rows) {
  SweepTally t;
  for (const SweepRow& r : rows) {
    t.finished += r.finished;
    t.failed += r.finished && !r.error.empty();
  }
  return t;
}

void write_sweep_csv(std::ostream& out, const Sweep& sweep, const std::vector<SweepRow>& rows) {
  for (const auto& key : sweep.keys()) out << key << ',';
  for (const MetricInfo& m : kMetrics)
    if (m.reproducible) out << m.name << ',';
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
      if (!m.reproducible) continue;  // the file is the same bits on every run
      if (r.metrics) {
        put((*r.metrics).*m.member);
      } else {
        out << ',';
      }
    }
    out << csv_field(r.error) << '\n';
  }
}

std::string shard_comment(std::size_t index, std::size_t count, std::size_t begin, std::size_t end,
                          std::size_t total) {
  return "# smarm sweep shard " + std::to_string(index) + "/" + std::to_string(count) + ": runs [" +
         std::to_string(begin) + ", " + std::to_string(end) + ") of " + std::to_string(total);
}

void merge_sweep_shards(const std::vector<std::filesystem::path>& shards, std::ostream& out) {
  struct Part {
    std::size_t index, count, begin, end, total;
    std::string header;
    std::string rows;
  };
  std::vector<Part> parts;
  for (const auto& path : shards) {
    const std::string where = path.string();
    std::istringstream in(read_file(path, kMaxLogBytes));
    std::string first;
    std::getline(in, first);
    Part p{};
    char tail = 0;
    if (std::sscanf(first.c_str(), "# smarm sweep shard %zu/%zu: runs [%zu, %zu) of %zu%c",
                    &p.index, &p.count, &p.begin, &p.end, &p.total, &tail) != 5 ||
        p.count == 0 || p.index == 0 || p.index > p.count || p.begin > p.end || p.end > p.total) {
      throw std::runtime_error(where +
                               ": not a shard of a sweep (its first line should read \"# smarm "
                               "sweep shard K/N: runs [A, B) of TOTAL\"; run smarm sweep "
                               "--shard K/N)");
    }
    if (!std::getline(in, p.header) || p.header.empty()) {
      throw std::runtime_error(where + ": no header line after the shard line");
    }
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) {
      p.rows.append(line).append("\n");
      ++n;
    }
    if (n != p.end - p.begin) {
      throw std::runtime_error(where + ": shard " + std::to_string(p.index) + "/" +
                               std::to_string(p.count) + " has " + std::to_string(n) + " of its " +
                               std::to_string(p.end - p.begin) +
                               " runs (was it interrupted? run it again)");
    }
    parts.push_back(std::move(p));
  }
  if (parts.empty()) throw std::runtime_error("give the shards to merge");
  std::sort(parts.begin(), parts.end(),
            [](const Part& a, const Part& b) { return a.index < b.index; });
  const Part& lead = parts.front();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    if (p.count != lead.count || p.total != lead.total || p.header != lead.header) {
      throw std::runtime_error("shard " + std::to_string(p.index) + "/" + std::to_string(p.count) +
                               " is from another sweep than shard " + std::to_string(lead.index) +
                               "/" + std::to_string(lead.count) +
                               " (its runs, split or columns differ)");
    }
    if (i > 0 && p.index == parts[i - 1].index) {
      throw std::runtime_error("shard " + std::to_string(p.index) + "/" + std::to_string(p.count) +
                               " is given twice");
    }
    if (p.begin != (i == 0 ? 0 : parts[i - 1].end) || p.index != i + 1) {
      throw std::runtime_error("shard " + std::to_string(i + 1) + "/" + std::to_string(lead.count) +
                               " is missing");
    }
  }
  if (parts.size() != lead.count || parts.back().end != lead.total) {
    throw std::runtime_error("shard " + std::to_string(parts.size() + 1) + "/" +
                             std::to_string(lead.count) + " is missing");
  }
  out << lead.header << '\n';
  for (const Part& p : parts) out << p.rows;
}

}  // namespace smarm
