// smarm's commands called as functions, without the binary: what each writes, what it
// returns, and what it refuses before any work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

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

// Issue 30 §4: the controller that fails keeps its samples up to the failure, in the CSV as
// in the table, and its message gives the simulated time as `smarm run`'s does.
TEST_F(Commands, CompareKeepsAFailedRunsSamplesUpToTheFailure) {
  CompareOptions opt;
  opt.scenario.preset = "compare-step";
  opt.scenario.duration = "5";
  opt.scenario.overrides = {"solver.max_steps=150"};
  opt.csv = path("c.csv");
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  EXPECT_EQ(compare_command(opt), kExitSolverFailed);
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(out.find("  pid failed: solver failed at t = "), std::string::npos) << out;
  EXPECT_TRUE(err.starts_with("smarm: pid failed: solver failed at t = ")) << err;
  std::istringstream csv(read(path("c.csv")));
  std::string header;
  std::getline(csv, header);
  std::size_t column = 0;  // of pid.theta_deg
  for (std::size_t at = 0; at < header.find("pid.theta_deg"); ++at) column += header[at] == ',';
  std::vector<std::string> pid_theta;
  for (std::string line; std::getline(csv, line);) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c <= column; ++c) std::getline(cells, cell, ',');
    pid_theta.push_back(cell);
  }
  ASSERT_EQ(pid_theta.size(), 501u);  // 5 s at 100 Hz, both ends
  const std::size_t kept = static_cast<std::size_t>(
      std::count_if(pid_theta.begin(), pid_theta.end(), [](const auto& c) { return !c.empty(); }));
  EXPECT_GT(kept, 100u) << "the first second at least ran";
  EXPECT_LT(kept, 501u);
  for (std::size_t i = 0; i < pid_theta.size(); ++i) {
    EXPECT_EQ(pid_theta[i].empty(), i >= kept) << "row " << i << ": filled up to the failure only";
  }
  // The time the message gives is the last row's that has the PID's samples.
  const std::string prefix = "smarm: pid failed: solver failed at t = ";
  const double failed_at = std::stod(err.substr(prefix.size()));
  EXPECT_NEAR(0.01 * static_cast<double>(kept - 1), failed_at, 0.01) << err;
}

// Issue 30 §8: a --controller names itself in its errors, and a key it gives twice is refused.
TEST_F(Commands, CompareRefusesAControllerSpecByItsOwnName) {
  CompareOptions opt;
  opt.scenario.preset = "compare-step";
  opt.controllers = {"pid:Kp=1e309", "adaptive"};
  EXPECT_EQ(error_of([&] { compare_command(opt); }),
            "--controller pid:Kp=1e309: controller.Kp: number out of range: 1e309 is beyond a "
            "double (about ±1.8e308)");
  opt.controllers = {"pid:Kp=1,Kp=2", "adaptive"};
  EXPECT_EQ(error_of([&] { compare_command(opt); }),
            "--controller pid:Kp=1,Kp=2: controller.Kp: given twice: which value is meant?");
}

// Issue 30 §8: what a scenario file says twice, a number beyond a double, a key with a NUL
// byte and a physically absurd value are each refused with the file, line and key.
TEST_F(Commands, RunRefusesWhatAFileCannotMean) {
  auto refused = [&](const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
    RunOptions opt;
    opt.scenario.file = path(name);
    return error_of([&] { run_command(opt); });
  };
  EXPECT_EQ(refused("twice.json", R"({"duration_s": 1, "duration_s": 2})"),
            path("twice.json") +
                ":1:19: duration_s: given twice in one object (first on line 1): only one of "
                "them could count");
  EXPECT_EQ(refused("huge.json", "{\n  \"plant\": {\n    \"T_amb_C\": 1e309\n  }\n}"),
            path("huge.json") +
                ":3:16: plant.T_amb_C: number out of range: 1e309 is beyond a double (about "
                "±1.8e308)");
  EXPECT_EQ(refused("nul.json", R"({"plant": {"T_amb_\u0000evil": 1}})"),
            path("nul.json") + ": plant.T_amb_\\x00evil: unknown key");
  EXPECT_EQ(refused("hot.json", R"({"plant": {"T_amb_C": 1e308}})"),
            path("hot.json") + ": plant.T_amb_C: must be at most 1500 °C (got 1e+308)");
  RunOptions opt;
  opt.scenario.preset = "step";
  opt.scenario.overrides = {"plant.T_amb_C=1e308"};
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--set plant.T_amb_C=1e308: plant.T_amb_C: must be at most 1500 °C (got 1e+308)");
  // A number beyond a double says so on the command line as in a file.
  opt.scenario.overrides = {"plant.T_amb_C=1e309"};
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--set plant.T_amb_C=1e309: plant.T_amb_C: number out of range: 1e309 is beyond a "
            "double (about ±1.8e308)");
  // The reference of 1e308° failed inside CVODE too; it is named by its key, with its unit.
  opt.scenario.overrides = {"reference.offset_deg=1e308"};
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--set reference.offset_deg=1e308: reference.offset_deg: must be within ±1e+06 (got "
            "1e+308)");
  EXPECT_EQ(
      refused("volts.json", R"({"controller": {"type": "open_loop", "voltage": {)"
                            R"("type": "sine", "amplitude_V": -1e9}}})"),
      path("volts.json") + ": controller.voltage.amplitude_V: must be within ±1e+06 (got -1e+09)");
}

// Issue 30 §8: a table of points 1 ms apart, as written, runs.
TEST_F(Commands, ATableOfPointsOneMillisecondApartRuns) {
  std::string points;
  for (int i = 0; i <= 20; ++i) {
    points += (i ? ", [" : "[") + std::string(i < 10 ? "0.00" : "0.0") + std::to_string(i) + ", " +
              std::to_string(i) + "]";
  }
  std::ofstream(path("table.json"))
      << R"({"duration_s": 0.1, "reference": {"type": "table", "points": [)" << points << "]}}";
  RunOptions opt;
  opt.scenario.file = path("table.json");
  testing::internal::CaptureStdout();
  EXPECT_EQ(error_of([&] { EXPECT_EQ(run_command(opt), 0); }), "no error");
  testing::internal::GetCapturedStdout();
}

// Issue 30 §8: ".png" is a name that is only the extension.
TEST_F(Commands, AFigureNameThatIsOnlyTheExtensionIsRefusedSayingSo) {
  RunOptions opt;
  opt.scenario.preset = "step";
  opt.figures.png = ".png";
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--png .png: a file name is needed before .png, e.g. figure.png");
  opt.figures.png.clear();
  opt.figures.svg = path(".svg");
  EXPECT_EQ(error_of([&] { run_command(opt); }),
            "--svg " + path(".svg") + ": a file name is needed before .svg, e.g. figure.svg");
  EXPECT_FALSE(fs::exists(path(".svg")));
}

TEST_F(Commands, ReplayNeedsAFigureToDraw) {
  ReplayOptions opt;
  opt.log = path("run.csv");
  EXPECT_EQ(error_of([&] { replay_command(opt); }),
            "replay: give --png, --svg or --pdf (what to render)");
}

}  // namespace
}  // namespace smarm::cli
