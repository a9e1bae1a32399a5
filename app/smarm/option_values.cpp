#include "app/smarm/option_values.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <thread>

#include "app/smarm/exit_status.hpp"

namespace smarm::cli {

double parse_seconds(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw BadInput(option + " " + text + ": expected a number of seconds");
  }
  return v;
}

std::size_t parse_count(const std::string& option, const std::string& text, std::size_t lo,
                        std::size_t hi, const std::string& expected) {
  unsigned long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v < lo || v > hi) {
    throw BadInput(option + " " + text + ": expected " + expected);
  }
  return static_cast<std::size_t>(v);
}

int parse_jobs(const std::string& text) {
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v < 0) {
    throw BadInput("--jobs " + text + ": expected 0 (all cores) or a number of threads");
  }
  if (v == 0) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (v > kMaxJobs) {
    std::fprintf(stderr, "sweep: --jobs %s is more threads than can help; using %d\n", text.c_str(),
                 kMaxJobs);
    return kMaxJobs;
  }
  return static_cast<int>(v);
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  if (text.empty()) {
    throw BadInput("--shard \"\": expected K/N (the K-th of N shards) or auto/N, not nothing");
  }
  if (text == "auto") {
    throw BadInput(
        "--shard auto: give the number of shards, auto/N (a rerun of some of an array's tasks "
        "is an array of its own: it cannot tell N)");
  }
  if (text.starts_with("auto/")) {
    std::size_t n = 0;
    try {
      n = parse_count("", text.substr(5), 1, 1000000, "");
    } catch (const BadInput&) {
      throw BadInput("--shard " + text + ": expected auto/N, N the number of shards (1 … 10^6)");
    }
    // The task's id is the shard's number: whatever part of the array runs (one task rerun,
    // a stepped array, a list), each task runs the shard it names.
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    if (!id) {
      throw BadInput("--shard " + text +
                     ": SLURM_ARRAY_TASK_ID is not set (not in a Slurm job array; give --shard "
                     "K/N)");
    }
    const std::string count = std::to_string(n);
    const std::size_t k = parse_count(
        "--shard " + text + ": SLURM_ARRAY_TASK_ID", id, 1, n,
        "the shard's number, 1 … " + count + " (submit --array=1-" + count + ", or a part of it)");
    return {k, n};
  }
  const auto slash = text.find('/');
  if (slash == std::string::npos) {
    throw BadInput("--shard " + text +
                   ": expected K/N (the K-th of N shards, 1 ≤ K ≤ N) or auto/N (K from Slurm)");
  }
  try {
    const std::size_t n = parse_count("", text.substr(slash + 1), 1, 1000000, "");
    const std::size_t k = parse_count("", text.substr(0, slash), 1, n, "");
    return {k, n};
  } catch (const BadInput&) {
    throw BadInput("--shard " + text + ": expected K/N, the K-th of N shards (1 ≤ K ≤ N ≤ 10^6)");
  }
}

}  // namespace smarm::cli
