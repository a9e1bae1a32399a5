#include "core/study/sweep_plan.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <system_error>

#include "core/base/text.hpp"
#include "core/study/fnv1a.hpp"

namespace smarm {
namespace {

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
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
  const double span = to - from;
  for (int i = 0; i < count; ++i) {
    if (count == 1) {
      axis.values.push_back(from);
    } else if (std::isfinite(span)) {
      axis.values.push_back(from + span * i / (count - 1));
    } else {  // TO − FROM overflows (1e308:-1e308:3): std::lerp does not
      axis.values.push_back(std::lerp(from, to, static_cast<double>(i) / (count - 1)));
    }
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

std::vector<double> SweepPlan::values(std::size_t run) const {
  const std::size_t per_point = sampled.empty() ? 1 : samples;
  std::size_t rest = run / per_point;
  const std::size_t sample = run % per_point;
  std::vector<double> out(grid.size() + sampled.size());
  for (std::size_t k = grid.size(); k-- > 0;) {
    out[k] = grid[k].values[rest % grid[k].values.size()];
    rest /= grid[k].values.size();
  }
  for (std::size_t k = 0; k < sampled.size(); ++k) {
    out[grid.size() + k] = draw(sampled[k], seed, sample, draw_stream(sampled[k].key));
  }
  return out;
}

bool SweepPlan::varies(std::string_view key) const {
  for (const auto& a : grid)
    if (a.key == key) return true;
  for (const auto& a : sampled)
    if (a.key == key) return true;
  return false;
}

namespace {

// SplitMix64: a counter-based generator, so a draw depends on its indices alone.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform number in (0, 1) for (seed, sample, stream, which): at least 2⁻⁵⁴ from either end.
double uniform01(std::uint64_t seed, std::size_t sample, std::uint64_t stream, unsigned which) {
  const std::uint64_t h =
      mix(mix(mix(mix(seed) ^ static_cast<std::uint64_t>(sample)) ^ stream) ^ which);
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

// The largest |z| Box–Muller gives from uniforms at least 2⁻⁵⁴ from 0: √(−2 ln 2⁻⁵⁴) = 8.652.
constexpr double kMaxAbsZ = 8.66;

}  // namespace

std::uint64_t draw_stream(std::string_view key) { return fnv1a64(key); }

double draw(const SampleAxis& law, std::uint64_t seed, std::size_t sample, std::uint64_t stream) {
  const double u1 = uniform01(seed, sample, stream, 0);
  // std::lerp: no overflow where HI − LO would (uniform:-1e308:1e308).
  if (law.law == SampleAxis::Law::uniform) return std::lerp(law.a, law.b, u1);
  // Box–Muller: a standard normal from two uniforms.
  const double u2 = uniform01(seed, sample, stream, 1);
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  if (law.law == SampleAxis::Law::normal) return law.a + law.b * z;
  return law.a * std::exp(law.b * z);  // lognormal: median · e^(σz)
}

namespace {

// Every draw of the law is a finite number (and a lognormal one positive): Box–Muller's z
// reaches ±kMaxAbsZ, a uniform draw its ends.
void check_reach(const SampleAxis& axis, const std::string& where) {
  switch (axis.law) {
    case SampleAxis::Law::uniform:
      if (!std::isfinite(axis.a) || !std::isfinite(axis.b)) {
        throw ScenarioError(where, axis.key,
                            "the draws would reach infinity (LO and HI must be finite numbers)");
      }
      break;
    case SampleAxis::Law::normal:
      if (!std::isfinite(std::abs(axis.a) + kMaxAbsZ * axis.b)) {
        throw ScenarioError(where, axis.key,
                            "the draws would reach infinity (MEAN ± 8.66 SD must be finite "
                            "numbers)");
      }
      break;
    case SampleAxis::Law::lognormal:
      if (!std::isfinite(axis.a * std::exp(kMaxAbsZ * axis.b)) ||
          !(axis.a * std::exp(-kMaxAbsZ * axis.b) > 0.0)) {
        throw ScenarioError(where, axis.key,
                            "the draws would reach 0 or infinity (MEDIAN·e^(±8.66 SIGMA) must "
                            "be positive finite numbers)");
      }
      break;
  }
}

}  // namespace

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
  if (node->is_number_integer() || node->is_number_unsigned()) {
    throw ScenarioError(where, axis.key,
                        "takes whole numbers, and a draw is not one (give it a --grid instead)");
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
    if (v == 0.0) {
      throw ScenarioError(where, axis.key,
                          "is 0 in the scenario, and " + num(percent) +
                              "% of 0 is no spread (give the law's numbers: normal:MEAN:SD, "
                              "uniform:LO:HI or lognormal:MEDIAN:SIGMA)");
    }
    if (axis.law == SampleAxis::Law::lognormal && v < 0.0) {
      throw ScenarioError(where, axis.key,
                          "is " + num(v) +
                              " in the scenario, and a lognormal draw is positive (give "
                              "normal:" +
                              num(percent) + "% or uniform:" + num(percent) + "%)");
    }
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
  check_reach(axis, where);
  return axis;
}

SweepPlan plan_sweep(const Scenario& base, const std::vector<std::string>& grid_specs,
                     const std::vector<std::string>& sample_specs) {
  SweepPlan plan;
  for (const auto& g : grid_specs) plan.grid.push_back(parse_grid(g));
  check_grid_keys(base, plan.grid, grid_specs);
  const nlohmann::json full = scenario_to_json(base);
  for (const auto& spec : sample_specs) {
    const SampleAxis axis = parse_sample(spec, full);
    const std::string where = "--sample " + spec;
    for (const auto& a : plan.grid) {
      if (a.key == axis.key) throw ScenarioError(where, "", axis.key + " is also gridded");
    }
    for (const auto& a : plan.sampled) {
      if (a.key == axis.key) throw ScenarioError(where, "", axis.key + " is sampled twice");
    }
    plan.sampled.push_back(axis);
  }
  // The sampled keys by name (ignoring case), whatever the order of their --sample: each
  // key draws its own stream, so the sweep, its columns and its identity are those of the
  // set of laws.
  std::sort(plan.sampled.begin(), plan.sampled.end(), [](const SampleAxis& x, const SampleAxis& y) {
    const auto lower = [](unsigned char c) { return std::tolower(c); };
    return std::lexicographical_compare(x.key.begin(), x.key.end(), y.key.begin(), y.key.end(),
                                        [&](char p, char q) { return lower(p) < lower(q); });
  });
  return plan;
}

void check_sweep_size(const SweepPlan& plan) {
  double total = 1.0;
  for (const auto& a : plan.grid) total *= static_cast<double>(a.values.size());
  if (!plan.sampled.empty()) total *= static_cast<double>(plan.samples);
  if (total > kMaxSweepRuns) {
    throw ScenarioError("--grid/--samples", "",
                        num(total) + " runs; a sweep takes at most a million");
  }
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
    if (node->is_number_integer() || node->is_number_unsigned()) {
      for (const double v : axes[i].values) {
        if (v != std::floor(v)) {
          throw ScenarioError(where, key,
                              "takes whole numbers, and the grid's " + num(v) + " is not one");
        }
      }
    }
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

}  // namespace smarm
