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
  if (text == "auto") {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    if (!id || !count) {
      throw BadInput(
          "--shard auto: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set (not in a "
          "Slurm job array; give --shard K/N)");
    }
    const std::size_t n =
        parse_count("--shard auto: SLURM_ARRAY_TASK_COUNT", count, 1, 1000000, "a number of tasks");
    const std::size_t first =
        min ? parse_count("--shard auto: SLURM_ARRAY_TASK_MIN", min, 0, 10000000, "a task id") : 0;
    const std::size_t k = parse_count("--shard auto: SLURM_ARRAY_TASK_ID", id, first, first + n - 1,
                                      "a task id within the array");
    return {k - first + 1, n};  // the array's tasks in order, whatever its first id
  }
  const auto slash = text.find('/');
  if (slash == std::string::npos) {
    throw BadInput("--shard " + text + ": expected K/N (the K-th of N shards, 1 ≤ K ≤ N) or auto");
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
