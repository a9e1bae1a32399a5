// smarm's commands called as functions, without the binary: what each writes, what it
// returns, and what it refuses before any work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "app/smarm/compare_command.hpp"
#include "app/smarm/exit_status.hpp"
#include "app/smarm/merge_command.hpp"
#include "app/smarm/replay_command.hpp"
#include "app/smarm/run_command.hpp"
#include "app/smarm/signals.hpp"
#include "app/smarm/sweep_command.hpp"
#include "core/scenario/scenario.hpp"

namespace smarm::cli {
namespace {

namespace fs = std::filesystem;

class Commands : public ::testing::Test {
 protected:
  void SetUp() override {
    // Named by the process too: another build's tests may run at once on this machine.
    dir_ = fs::temp_directory_path() /
           ("smarm_commands_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  static std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {  // BadInput or ScenarioError: what main() prints
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(Commands, RunWritesItsSamplesAndPrintsItsSummary) {
  RunOptions opt;
  opt.scenario.preset = "step";
  opt.scenario.duration = "1";
  opt.csv = path("run.csv");
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_command(opt), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  // 1 s at 100 Hz, both ends, and the header.
  const std::string csv = read(path("run.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 102);
  EXPECT_TRUE(csv.starts_with("t_s,theta_deg,")) << csv.substr(0, 80);
  EXPECT_TRUE(
      out.starts_with("step: adaptive controller, 1 s, 101 samples (metrics over t >= 0 s)\n"))
      << out;
  EXPECT_NE(out.find("  wrote " + path("run.csv") + "\n"), std::string::npos) << out;
}

TEST_F(Commands, RunRefusesBadValuesByNameAndWritesNothing) {
  RunOptions opt;
  opt.scenario.preset = "step";
  opt.csv = path("run.csv");
  opt.scenario.duration = "0.1+0.2";
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--duration 0.1+0.2: expected a number of seconds");
  opt.scenario.duration = "-1";
  EXPECT_EQ(error_of([&] { run_command(opt); }), "--duration -1: must be in (0, 1e6] s (got -1)");
  opt.scenario.duration = "2";
  opt.scenario.metrics_from = "5";
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--metrics-from 5: must be within the run (0 … 2 s)");
  opt.scenario.metrics_from.clear();
  opt.figures.png = path("f.jpg");
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--png " + path("f.jpg") + ": the file name must end in .png");
  EXPECT_FALSE(fs::exists(path("run.csv")));
}

// The shards of a sweep, merged, are the whole sweep's CSV byte for byte.
TEST_F(Commands, SweepShardsMergeIntoTheWholeSweep) {
  SweepOptions opt;
  opt.scenario.preset = "step";
  opt.scenario.overrides = {"duration_s=1"};
  opt.grids = {"controller.K=2:8:4"};
  opt.sampled = {"controller.alpha=uniform:1:3"};
  opt.samples = "2";
  opt.seed = "5";
  opt.jobs = "2";
  opt.csv = path("whole.csv");
  testing::internal::CaptureStdout();  // the quantile table
  ASSERT_EQ(sweep_command(opt), 0);
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    opt.shard = shard;
    opt.csv = path("shard" + std::string(1, shard[0]) + ".csv");
    ASSERT_EQ(sweep_command(opt), 0);
  }
  testing::internal::GetCapturedStdout();
  const std::string whole = read(path("whole.csv"));
  EXPECT_EQ(std::count(whole.begin(), whole.end(), '\n'), 9);  // header, 4 points × 2 draws
  EXPECT_TRUE(read(path("shard2.csv")).starts_with("# smarm sweep shard 2/3: runs [2, 5) of 8\n"));
  MergeOptions merge;
  merge.out = path("merged.csv");
  merge.shards = {path("shard3.csv"), path("shard1.csv"), path("shard2.csv")};
  ASSERT_EQ(merge_command(merge), 0);
  EXPECT_EQ(read(path("merged.csv")), whole);
  merge.shards = {path("shard3.csv"), path("shard1.csv")};
  EXPECT_EQ(error_of([&] { merge_command(merge); }), "merge: shard 2/3 is missing");
}

// Issue 30, case 8: an interrupted shard said "kept 3 of 8" for a shard of 4 runs: the
// count is the shard's. Its file holds the runs that finished, which merge refuses.
TEST_F(Commands, AnInterruptedShardCountsTheShardsRuns) {
  SweepOptions opt;
  opt.scenario.preset = "step";
  opt.scenario.overrides = {"duration_s=1"};
  opt.grids = {"controller.K=2:8:8"};
  opt.shard = "2/2";
  opt.csv = path("shard2.csv");
  stop_flag().store(true);  // as a Ctrl-C before the first run ends
  testing::internal::CaptureStderr();
  const int status = sweep_command(opt);
  const std::string err = testing::internal::GetCapturedStderr();
  stop_flag().store(false);
  EXPECT_EQ(status, kExitInterrupted);
  EXPECT_NE(err.find("sweep: interrupted; kept the 0 of 4 runs that finished\n"), std::string::npos)
      << err;
  MergeOptions merge;
  merge.out = path("merged.csv");
  merge.shards = {path("shard2.csv")};
  EXPECT_EQ(error_of([&] { merge_command(merge); }),
            "merge: " + path("shard2.csv") +
                ":4: shard 2/2 has 0 of its 4 runs (was it interrupted? run it again)");
}

// Issue 30, case 8: `--shard ""` ran the whole sweep without a word.
TEST_F(Commands, AnEmptyShardIsRefusedBeforeAnythingRuns) {
  SweepOptions opt;
  opt.scenario.preset = "step";
  opt.grids = {"controller.K=1:2:2"};
  opt.shard = "";
  opt.csv = path("s.csv");
  EXPECT_EQ(error_of([&] { sweep_command(opt); }),
            "--shard \"\": expected K/N (the K-th of N shards) or auto/N, not nothing");
  EXPECT_FALSE(fs::exists(path("s.csv")));
}

TEST_F(Commands, SweepRefusesAPlanBeforeAnythingRuns) {
  SweepOptions opt;
  opt.scenario.preset = "step";
  opt.csv = path("s.csv");
  EXPECT_EQ(error_of([&] { sweep_command(opt); }),
            "give at least one --grid KEY=FROM:TO:N or --sample KEY=LAW:…");
  opt.sampled = {"controller.K=uniform:1:2"};
  EXPECT_EQ(error_of([&] { sweep_command(opt); }), "--sample needs --samples N (how many draws)");
  opt.grids = {"controller.K=1:2:2"};
  opt.samples = "2";
  EXPECT_EQ(error_of([&] { sweep_command(opt); }),
            "--sample controller.K=uniform:1:2: controller.K is also gridded");
  opt.sampled.clear();
  EXPECT_EQ(error_of([&] { sweep_command(opt); }),
            "--samples 2: nothing to sample (give --sample KEY=LAW:…)");
  opt.samples.clear();
  opt.scenario.metrics_from = "-1";
  EXPECT_EQ(error_of([&] { sweep_command(opt); }), "--metrics-from: must not be negative");
  EXPECT_FALSE(fs::exists(path("s.csv")));
}

TEST_F(Commands, CompareReportsAFailedRunWithItsStatus) {
  CompareOptions opt;
  opt.scenario.preset = "compare-step";
  opt.scenario.overrides = {"solver.max_steps=3"};
  opt.csv = path("c.csv");
  testing::internal::CaptureStdout();
  EXPECT_EQ(compare_command(opt), kExitSolverFailed);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_TRUE(out.starts_with("compare-step: 3 controllers, 60 s (metrics over t >= 0 s)\n"))
      << out;
  EXPECT_NE(out.find("  adaptive failed: "), std::string::npos) << out;
  opt.controllers = {"pid"};
  EXPECT_NE(error_of([&] { compare_command(opt); }).find("a comparison runs 2 to 4 controllers"),
            std::string::npos);
}

TEST_F(Commands, ReplayNeedsAFigureToDraw) {
  ReplayOptions opt;
  opt.log = path("run.csv");
  EXPECT_EQ(error_of([&] { replay_command(opt); }),
            "replay: give --png, --svg or --pdf (what to render)");
}

}  // namespace
}  // namespace smarm::cli
