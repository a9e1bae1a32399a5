// What a sweep runs, before it runs: the product of grids over scenario keys, each point run
// once or for N Monte Carlo samples of other keys (drawn from normal, uniform or lognormal
// laws with a seed), and the contiguous slice of those runs a shard takes. A run's values
// depend on its index alone, so a shard, a thread or a rerun makes the same run, and a
// sampled key's draws on the seed, the sample and the key alone (not the order of --sample).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario/scenario.hpp"

namespace smarm {

/// One --grid KEY=FROM:TO:N: N evenly spaced values from FROM to TO inclusive (finite, even
/// where TO − FROM overflows).
struct GridAxis {
  std::string key;  ///< Dotted scenario path, e.g. "controller.K".
  std::vector<double> values;
};

/// Parses "KEY=FROM:TO:N"; ScenarioError("--grid …", key, reason) when malformed.
GridAxis parse_grid(std::string_view spec);

/// One --sample KEY=LAW:…: a key drawn for each Monte Carlo sample.
struct SampleAxis {
  enum class Law { normal, uniform, lognormal };
  std::string key;
  Law law = Law::normal;
  /// normal: mean, standard deviation; uniform: low, high; lognormal: median, σ of the log.
  double a = 0.0;
  double b = 0.0;
};

/// Parses "KEY=normal:MEAN:SD", "KEY=uniform:LO:HI", "KEY=lognormal:MEDIAN:SIGMA", or the
/// relative forms about the key's value in `base` (the whole scenario as JSON, defaults
/// included; the key must be a number there): "KEY=normal:10%"
/// (SD 10 % of it), "KEY=uniform:10%" (±10 %), "KEY=lognormal:10%" (σ = ln 1.1).
/// ScenarioError("--sample …", key, reason) when malformed, not a numeric key, a key of
/// whole numbers (solver.max_steps), a percentage of 0, a lognormal percentage of a
/// negative value, or a law whose draws could reach infinity (or 0, for a lognormal).
SampleAxis parse_sample(std::string_view spec, const nlohmann::json& base);

/// The stream of a sampled key's draws: a hash of the key (FNV-1a), so that a key draws
/// the same numbers wherever its --sample stands among the others.
std::uint64_t draw_stream(std::string_view key);

/// Draw `sample` of stream `stream` (draw_stream(law.key) in a sweep) under `seed`: a
/// function of the three alone (a shard, a thread or a rerun draws the same number).
double draw(const SampleAxis& law, std::uint64_t seed, std::size_t sample, std::uint64_t stream);

/// The most runs a sweep takes.
inline constexpr double kMaxSweepRuns = 1e6;

/// What a sweep runs: the product of the grid's points (the last axis fastest), each for
/// `samples` Monte Carlo draws of the sampled keys (0 without sampled keys: once).
struct SweepPlan {
  std::vector<GridAxis> grid;
  std::vector<SampleAxis> sampled;
  std::size_t samples = 0;
  std::uint64_t seed = 1;
  /// The number of runs (0 without any axis).
  std::size_t size() const;
  /// The values of run `run` (< size()), one per key: the grid's point, then the draws.
  /// The last grid axis varies fastest, as nested loops in the order given; the samples of
  /// one point follow each other, and sample k draws the same values at every point.
  std::vector<double> values(std::size_t run) const;
  /// Whether `key` is gridded or sampled (then each run has its own value of it).
  bool varies(std::string_view key) const;
};

/// The axes of a sweep from its --grid and --sample specs, checked against the scenario
/// `base` before anything runs: every key a numeric key of the scenario, none gridded or
/// sampled twice, none both. The grid's axes stay in their order; the sampled keys are put
/// in the order of their names (ignoring case), so that the order of the --sample options
/// changes nothing. The number of draws and the seed are left at 0 and 1 for the caller to
/// set. Throws ScenarioError naming the spec.
SweepPlan plan_sweep(const Scenario& base, const std::vector<std::string>& grid_specs,
                     const std::vector<std::string>& sample_specs);

/// Throws ScenarioError("--grid/--samples", …) when the plan has more than kMaxSweepRuns
/// runs (counted in floating point: a product of grids cannot overflow).
void check_sweep_size(const SweepPlan& plan);

/// Checks every --grid axis names a numeric key of the scenario, once, and gives a key of
/// whole numbers whole values: a typo is bad input, not N failed rows. Throws
/// ScenarioError("--grid SPEC", key, reason).
void check_grid_keys(const Scenario& base, const std::vector<GridAxis>& axes,
                     const std::vector<std::string>& specs);

/// The runs [begin, end) of shard `index` of `count` (1-based) of a sweep of `total` runs:
/// contiguous, disjoint, covering them all, as even as can be.
std::pair<std::size_t, std::size_t> shard_range(std::size_t index, std::size_t count,
                                                std::size_t total);

}  // namespace smarm
