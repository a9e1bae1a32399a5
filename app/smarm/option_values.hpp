// The values of smarm's options, read strictly: a value that is not exactly what the option
// takes is BadInput naming the option and what it expected, never a guess.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

namespace smarm::cli {

/// More threads than this only share the same cores; thousands would exhaust the process.
inline constexpr int kMaxJobs = 256;

/// A number of seconds for `option` ("--duration"): "0.1+0.2", "nan" or "10s" are refused.
double parse_seconds(const std::string& option, const std::string& text);

/// A whole number in [lo, hi] for `option`, else BadInput "OPTION TEXT: expected EXPECTED".
std::size_t parse_count(const std::string& option, const std::string& text, std::size_t lo,
                        std::size_t hi, const std::string& expected);

/// --jobs: 0 is every core; more than kMaxJobs is capped, with a warning on stderr.
int parse_jobs(const std::string& text);

/// --shard K/N (the K-th of N, 1 ≤ K ≤ N ≤ 10⁶) as {K, N}, or "auto/N": K is the Slurm
/// array task's id (SLURM_ARRAY_TASK_ID, 1 … N), whatever part of the array runs (the
/// array's count, first id and step say nothing of the split: a rerun of task 17 alone is
/// an array of one).
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

}  // namespace smarm::cli
