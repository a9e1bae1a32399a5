#include "core/study/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <numbers>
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

std::size_t SweepPlan::size() const {
  if (grid.empty() && sampled.empty()) return 0;
  std::size_t total = 1;
  for (const auto& a : grid) total *= a.values.size();
  return sampled.empty() ? total : total * samples;
}

namespace {

// SplitMix64: a counter-based generator, so a draw depends on its indices alone.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform number in (0, 1) for (seed, sample, axis, which).
double uniform01(std::uint64_t seed, std::size_t sample, std::size_t axis, unsigned which) {
  const std::uint64_t h = mix(
      mix(mix(mix(seed) ^ static_cast<std::uint64_t>(sample)) ^ static_cast<std::uint64_t>(axis)) ^
      which);
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace

double draw(const SampleAxis& law, std::uint64_t seed, std::size_t sample, std::size_t axis) {
  const double u1 = uniform01(seed, sample, axis, 0);
  if (law.law == SampleAxis::Law::uniform) return law.a + (law.b - law.a) * u1;
  // Box–Muller: a standard normal from two uniforms.
  const double u2 = uniform01(seed, sample, axis, 1);
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  if (law.law == SampleAxis::Law::normal) return law.a + law.b * z;
  return law.a * std::exp(law.b * z);  // lognormal: median · e^(σz)
}

SampleAxis parse_sample(std::string_view spec, const nlohmann::json& base) {
  const std::string where = "--sample " + std::string(spec);
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ScenarioError(where, "",
                        "expected KEY=LAW:…, e.g. plant.R=normal:10% or controller.K=uniform:5:15");
  }
  SampleAxis axis;
  axis.key = std::string(spec.substr(0, eq));
  const std::string_view rest = spec.substr(eq + 1);
  const auto colon = rest.find(':');
  const std::string_view law = rest.substr(0, colon);
  if (law == "normal") {
    axis.law = SampleAxis::Law::normal;
  } else if (law == "uniform") {
    axis.law = SampleAxis::Law::uniform;
  } else if (law == "lognormal") {
    axis.law = SampleAxis::Law::lognormal;
  } else {
    throw ScenarioError(where, axis.key,
                        "unknown law \"" + std::string(law) +
                            "\" (normal:MEAN:SD, uniform:LO:HI, lognormal:MEDIAN:SIGMA, or "
                            "LAW:P% about the scenario's value)");
  }
  const nlohmann::json* node = find_key(base, axis.key);
  if (!node || !node->is_number()) {
    throw ScenarioError(where, axis.key,
                        "is not a numeric key of the scenario (see docs/model.md §7)");
  }
  const std::string_view params = colon == std::string_view::npos ? "" : rest.substr(colon + 1);
  if (!params.empty() && params.back() == '%' && params.find(':') == std::string_view::npos) {
    double percent = 0.0;
    if (!parse_double(params.substr(0, params.size() - 1), percent) || !(percent > 0.0) ||
        percent >= 100.0) {
      throw ScenarioError(where, axis.key, "expected a percentage in (0, 100), e.g. 10%");
    }
    const double v = node->get<double>();
    const double f = percent / 100.0;
    switch (axis.law) {
      case SampleAxis::Law::normal:
        axis.a = v, axis.b = std::abs(v) * f;
        break;
      case SampleAxis::Law::uniform:
        axis.a = v - std::abs(v) * f, axis.b = v + std::abs(v) * f;
        break;
      case SampleAxis::Law::lognormal:
        axis.a = v, axis.b = std::log1p(f);
        break;
    }
  } else {
    const auto c = params.find(':');
    if (c == std::string_view::npos || !parse_double(params.substr(0, c), axis.a) ||
        !parse_double(params.substr(c + 1), axis.b)) {
      throw ScenarioError(where, axis.key,
                          "expected two numbers after the law (" + std::string(law) +
                              ":A:B) or a percentage (" + std::string(law) + ":10%)");
    }
    if (axis.law == SampleAxis::Law::uniform && !(axis.b > axis.a)) {
      throw ScenarioError(where, axis.key, "uniform:LO:HI needs LO < HI");
    }
    if (axis.law != SampleAxis::Law::uniform && !(axis.b > 0.0)) {
      throw ScenarioError(where, axis.key, "the spread (the second number) must be positive");
    }
    if (axis.law == SampleAxis::Law::lognormal && !(axis.a > 0.0)) {
      throw ScenarioError(where, axis.key, "lognormal:MEDIAN:SIGMA needs a positive median");
    }
  }
  return axis;
}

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
  const auto& grid = plan_.grid;
  const std::size_t per_point = plan_.sampled.empty() ? 1 : plan_.samples;
  rows_.resize(plan_.size());
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    std::size_t rest = i / per_point;
    const std::size_t sample = i % per_point;
    auto& values = rows_[i].grid_values;
    values.resize(grid.size() + plan_.sampled.size());
    // The last axis varies fastest, as nested loops in the order given; the samples of one
    // point follow each other.
    for (std::size_t k = grid.size(); k-- > 0;) {
      values[k] = grid[k].values[rest % grid[k].values.size()];
      rest /= grid[k].values.size();
    }
    for (std::size_t k = 0; k < plan_.sampled.size(); ++k) {
      values[grid.size() + k] = draw(plan_.sampled[k], plan_.seed, sample, k);
    }
  }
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

std::pair<std::size_t, std::size_t> shard_range(std::size_t index, std::size_t count,
                                                std::size_t total) {
  // Shard k of n holds runs [⌊(k−1)·total/n⌋, ⌊k·total/n⌋) (a sweep has at most 10⁶ runs
  // and as many shards: the product fits 64 bits).
  const auto at = [&](std::size_t k) {
    return static_cast<std::size_t>(static_cast<std::uint64_t>(total) * k / count);
  };
  return {at(index - 1), at(index)};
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

std::vector<MetricSpread> metric_spread(const std::vector<SweepRow>& rows) {
  std::vector<MetricSpread> out;
  for (const MetricInfo& m : kMetrics) {
    std::vector<double> v;
    for (const SweepRow& r : rows) {
      if (!r.finished || !r.metrics) continue;
      const double x = (*r.metrics).*m.member;
      if (std::isfinite(x)) v.push_back(x);
    }
    MetricSpread s{&m};
    s.runs = v.size();
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      // Linear interpolation between order statistics (type 7, as R and NumPy default).
      const auto q = [&](double p) {
        const double h = p * static_cast<double>(v.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(h));
        const std::size_t hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
      };
      double sum = 0.0;
      for (double x : v) sum += x;
      s.mean = sum / static_cast<double>(v.size());
      s.p05 = q(0.05);
      s.p50 = q(0.5);
      s.p95 = q(0.95);
    }
    out.push_back(s);
  }
  return out;
}

void check_grid_keys(const Scenario& base, const std::vector<GridAxis>& axes,
                     const std::vector<std::string>& specs) {
  const nlohmann::json full = scenario_to_json(base);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string& key = axes[i].key;
    const std::string where = "--grid " + (i < specs.size() ? specs[i] : key);
    for (std::size_t k = 0; k < i; ++k) {
      if (axes[k].key == key) throw ScenarioError(where, key, "is gridded twice");
    }
    const nlohmann::json* node = find_key(full, key);
    if (!node || !node->is_number()) {
      throw ScenarioError(where, key,
                          "is not a numeric key of the scenario (see docs/model.md §7)");
    }
  }
}

}  // namespace smarm
