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
            "--shard 3: expected K/N (the K-th of N shards, 1 ≤ K ≤ N) or auto/N (K from Slurm)");
}

// Issue 30, case 3: the shard was the task's place in its array (from _COUNT and _MIN), so
// the README's rerun of task 17 alone (an array of one: ID 17, COUNT 1, MIN 17) ran the
// whole sweep as shard 1/1, and a stepped array mapped task 3 to shard 2. The task's id is
// the shard's number, of the split in N the job script declares, whatever part of the array
// runs.
TEST(OptionValues, AnAutomaticShardIsTheTaskIdOfTheDeclaredSplit) {
  using Shard = std::pair<std::size_t, std::size_t>;
  const auto array = [](const char* id, const char* count, const char* min, const char* step) {
    setenv("SLURM_ARRAY_TASK_ID", id, 1);
    setenv("SLURM_ARRAY_TASK_COUNT", count, 1);
    setenv("SLURM_ARRAY_TASK_MIN", min, 1);
    if (step) {
      setenv("SLURM_ARRAY_TASK_STEP", step, 1);
    } else {
      unsetenv("SLURM_ARRAY_TASK_STEP");
    }
  };
  array("17", "1", "17", nullptr);  // sbatch --array=17
  EXPECT_EQ(parse_shard("auto/20"), Shard(17, 20));
  array("3", "4", "1", "2");  // sbatch --array=1-7:2
  EXPECT_EQ(parse_shard("auto/7"), Shard(3, 7));
  array("9", "2", "3", nullptr);  // sbatch --array=3,9
  EXPECT_EQ(parse_shard("auto/10"), Shard(9, 10));
  array("1", "4", "1", nullptr);  // the whole array, --array=1-4
  EXPECT_EQ(parse_shard("auto/4"), Shard(1, 4));
  array("5", "5", "1", nullptr);  // a task beyond the declared split
  EXPECT_EQ(error_of([] { parse_shard("auto/4"); }),
            "--shard auto/4: SLURM_ARRAY_TASK_ID 5: expected the shard's number, 1 … 4 (submit "
            "--array=1-4, or a part of it)");
  array("0", "4", "0", nullptr);  // an array from 0
  EXPECT_NE(error_of([] { parse_shard("auto/4"); }).find("SLURM_ARRAY_TASK_ID 0: expected"),
            std::string::npos);
  // Without the split's size, a task cannot tell its shard.
  EXPECT_EQ(error_of([] { parse_shard("auto"); }),
            "--shard auto: give the number of shards, auto/N (a rerun of some of an array's "
            "tasks is an array of its own: it cannot tell N)");
  for (const char* bad : {"auto/0", "auto/x", "auto/", "auto/1000001"}) {
    EXPECT_EQ(
        error_of([&] { parse_shard(bad); }),
        "--shard " + std::string(bad) + ": expected auto/N, N the number of shards (1 … 10^6)")
        << bad;
  }
  unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(error_of([] { parse_shard("auto/4"); }),
            "--shard auto/4: SLURM_ARRAY_TASK_ID is not set (not in a Slurm job array; give "
            "--shard K/N)");
  unsetenv("SLURM_ARRAY_TASK_COUNT");
  unsetenv("SLURM_ARRAY_TASK_MIN");
  unsetenv("SLURM_ARRAY_TASK_STEP");
}

// Issue 30, case 8: `--shard ""` ran the whole sweep without a word.
TEST(OptionValues, AnEmptyShardIsRefused) {
  EXPECT_EQ(error_of([] { parse_shard(""); }),
            "--shard \"\": expected K/N (the K-th of N shards) or auto/N, not nothing");
}

}  // namespace
}  // namespace smarm::cli
