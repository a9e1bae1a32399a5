// The option values of smarm, read strictly, without the binary.
#include "app/smarm/option_values.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <string>
#include <thread>

#include "app/smarm/exit_status.hpp"

namespace smarm::cli {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const BadInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(OptionValues, SecondsAreOneFiniteNumberAndNothingElse) {
  EXPECT_EQ(parse_seconds("--duration", "2.5"), 2.5);
  EXPECT_EQ(parse_seconds("--duration", "1e3"), 1000.0);
  EXPECT_EQ(parse_seconds("--duration", "-1"), -1.0);  // the range is the scenario's to check
  for (const char* bad : {"", "0.1+0.2", "10s", "nan", "inf", " 1", "1 ", "+1", "0x10"}) {
    EXPECT_EQ(error_of([&] { parse_seconds("--duration", bad); }),
              "--duration " + std::string(bad) + ": expected a number of seconds")
        << bad;
  }
}

TEST(OptionValues, ACountIsAWholeNumberWithinItsBounds) {
  EXPECT_EQ(parse_count("--samples", "1", 1, 10, "1 … 10"), 1u);
  EXPECT_EQ(parse_count("--samples", "10", 1, 10, "1 … 10"), 10u);
  EXPECT_EQ(parse_count("--seed", "18446744073709551615", 0, 18446744073709551615ull, "any"),
            18446744073709551615ull);
  for (const char* bad : {"0", "11", "-1", "2.0", "", "1e1", "18446744073709551616"}) {
    EXPECT_EQ(error_of([&] { parse_count("--samples", bad, 1, 10, "1 … 10"); }),
              "--samples " + std::string(bad) + ": expected 1 … 10")
        << bad;
  }
}

TEST(OptionValues, JobsAreTheCoresWhenZeroAndCappedAtTheLimit) {
  EXPECT_EQ(parse_jobs("0"), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_EQ(parse_jobs("3"), 3);
  EXPECT_EQ(parse_jobs("256"), kMaxJobs);
  EXPECT_EQ(parse_jobs("100000"), kMaxJobs);  // with a warning on stderr
  for (const char* bad : {"-1", "", "2x", "1.5"}) {
    EXPECT_EQ(error_of([&] { parse_jobs(bad); }),
              "--jobs " + std::string(bad) + ": expected 0 (all cores) or a number of threads")
        << bad;
  }
}

TEST(OptionValues, AShardIsKOfN) {
  using Shard = std::pair<std::size_t, std::size_t>;
  EXPECT_EQ(parse_shard("2/5"), Shard(2, 5));
  EXPECT_EQ(parse_shard("1/1"), Shard(1, 1));
  EXPECT_EQ(parse_shard("1000000/1000000"), Shard(1000000, 1000000));
  for (const char* bad : {"0/3", "4/3", "1/0", "a/3", "1/1000001", "/3", "2/"}) {
    EXPECT_EQ(
        error_of([&] { parse_shard(bad); }),
        "--shard " + std::string(bad) + ": expected K/N, the K-th of N shards (1 ≤ K ≤ N ≤ 10^6)")
        << bad;
  }
  EXPECT_EQ(error_of([] { parse_shard("3"); }),
            "--shard 3: expected K/N (the K-th of N shards, 1 ≤ K ≤ N) or auto");
}

// A Slurm array's tasks in order, whatever its first id: ids 4, 5, 6 are shards 1, 2, 3.
TEST(OptionValues, AnAutomaticShardIsTheSlurmTasksPlaceInItsArray) {
  unsetenv("SLURM_ARRAY_TASK_MIN");
  unsetenv("SLURM_ARRAY_TASK_ID");
  setenv("SLURM_ARRAY_TASK_COUNT", "3", 1);
  EXPECT_EQ(error_of([] { parse_shard("auto"); }),
            "--shard auto: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set (not in a "
            "Slurm job array; give --shard K/N)");
  using Shard = std::pair<std::size_t, std::size_t>;
  setenv("SLURM_ARRAY_TASK_ID", "2", 1);  // no first id: the array starts at 0
  EXPECT_EQ(parse_shard("auto"), Shard(3, 3));
  setenv("SLURM_ARRAY_TASK_MIN", "4", 1);
  setenv("SLURM_ARRAY_TASK_ID", "5", 1);
  EXPECT_EQ(parse_shard("auto"), Shard(2, 3));
  setenv("SLURM_ARRAY_TASK_ID", "7", 1);
  EXPECT_EQ(error_of([] { parse_shard("auto"); }),
            "--shard auto: SLURM_ARRAY_TASK_ID 7: expected a task id within the array");
  unsetenv("SLURM_ARRAY_TASK_MIN");
  unsetenv("SLURM_ARRAY_TASK_ID");
  unsetenv("SLURM_ARRAY_TASK_COUNT");
}

}  // namespace
}  // namespace smarm::cli
