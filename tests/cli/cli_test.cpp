// The smarm binary end to end: runs, CSV read back, exit codes and error messages.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/control/controller_registry.hpp"
#include "core/sim/sample.hpp"
#include "tests/cli/cli_helpers.hpp"

namespace {

using namespace smarm::cli_testing;

TEST_F(CliTest, RunsAPresetAndTheCsvMatchesTheSummary) {
  const Result r =
      smarm("run --preset step --csv " + path("out.csv") + " --json --metrics-from 20");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  const auto rows = read_csv(path("out.csv"));
  ASSERT_EQ(rows.size(), 6002u);  // header + 60 s at 100 Hz, both ends
  const std::vector<std::string> first = {"t_s",        "theta_deg",     "theta_ref_deg",
                                          "voltage_V",  "temperature_C", "martensite",
                                          "stress_MPa", "omega_deg_s",   "error_deg"};
  ASSERT_GE(rows[0].size(), first.size());
  EXPECT_TRUE(std::equal(first.begin(), first.end(), rows[0].begin()));
  // The adaptive law's one state closes the row; no other controller's columns.
  EXPECT_EQ(rows[0].back(), "beta_hat");
  for (const auto& kind : smarm::controller_kinds()) {
    if (kind.type == "adaptive") continue;
    for (const auto state : kind.states) {
      EXPECT_EQ(std::count(rows[0].begin(), rows[0].end(), std::string(state)), 0) << state;
    }
  }
  // Recompute the metrics from the CSV columns.
  double sum_sq = 0.0;
  double max_err = 0.0;
  double peak_T = 0.0;
  int n = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double t = std::stod(rows[i][0]);
    EXPECT_NEAR(t, (i - 1) * 0.01, 1e-9);
    if (t < 20.0) continue;
    const double theta = std::stod(rows[i][1]);
    const double ref = std::stod(rows[i][2]);
    const double err = std::stod(rows[i][8]);
    EXPECT_NEAR(err, ref - theta, 1e-6);
    sum_sq += err * err;
    max_err = std::max(max_err, std::abs(err));
    peak_T = std::max(peak_T, std::stod(rows[i][4]));
    ++n;
  }
  EXPECT_NEAR(summary["rms_error_deg"].get<double>(), std::sqrt(sum_sq / n), 1e-6);
  EXPECT_NEAR(summary["max_error_deg"].get<double>(), max_err, 1e-6);
  EXPECT_NEAR(summary["peak_temperature_C"].get<double>(), peak_T, 1e-6);
  for (const char* key : {"energy_J", "saturated_fraction", "solver_steps", "wall_time_ms"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_GT(summary["solver_steps"].get<long>(), 100);
}

// --json reports CVODE's work, and the counts hang together as BDF with Newton iteration and
// a Jacobian by differences make them: every step takes at least one Newton iteration, each
// iteration one right-hand side; a Jacobian costs one right-hand side per state (seven of the
// plant's and the adaptive law's one); the switching functions are evaluated at least at the
// end of every step; every event restarts the solver, and so does the start.
TEST_F(CliTest, JsonReportsTheSolversWork) {
  const Result r = smarm("run --preset step --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto solver = nlohmann::json::parse(r.out).at("solver");
  for (const char* key : {"steps", "rhs_evals", "jacobian_evals", "jacobian_rhs_evals",
                          "newton_iters", "newton_failures", "error_test_failures", "linear_setups",
                          "switching_evals", "events", "restarts", "warnings"}) {
    ASSERT_TRUE(solver.contains(key)) << key;
    EXPECT_GE(solver[key].get<long>(), 0) << key;
  }
  const auto n = [&](const char* key) { return solver[key].get<long>(); };
  EXPECT_GT(n("steps"), 100);
  EXPECT_GE(n("newton_iters"), n("steps"));
  EXPECT_GE(n("rhs_evals"), n("newton_iters"));
  EXPECT_GT(n("jacobian_evals"), 0);
  EXPECT_EQ(n("jacobian_rhs_evals"), 8 * n("jacobian_evals"));
  EXPECT_GE(n("linear_setups"), n("jacobian_evals"));
  EXPECT_GE(n("switching_evals"), n("steps"));
  EXPECT_GT(n("events"), 0);
  EXPECT_GE(n("restarts"), n("events") + 1);
  EXPECT_EQ(n("warnings"), 0);
}

// A run of 1000 s at 1 kHz (t = 0 included), and what the constant-memory tests allow: less
// than keeping its samples would take.
constexpr long kLongRunSamples = 1'000'001;
constexpr long kMemoryLimitKiB = 100 * 1024;
static_assert(static_cast<long>(sizeof(smarm::Sample)) * kLongRunSamples / 1024 > kMemoryLimitKiB);

// The most resident memory any child (smarm) has had so far, KiB (the most a long can hold,
// so that a check fails, if it cannot be read).
long children_peak_kib() {
  rusage usage{};
  return getrusage(RUSAGE_CHILDREN, &usage) == 0 ? usage.ru_maxrss
                                                 : std::numeric_limits<long>::max();
}

// Issue 11: a long run streams to its CSV and its metrics in constant memory. A million
// samples kept would take sizeof(Sample) × 10⁶ bytes, over the 100 MB this allows.
TEST_F(CliTest, ALongRunStreamsToItsCsvInConstantMemory) {
  const Result r = smarm(
      "run --preset paper-tracking --duration 1000 --set output_rate_hz=1000 --csv /dev/null "
      "--json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["samples"], kLongRunSamples);
  EXPECT_LT(children_peak_kib(), kMemoryLimitKiB) << "peak resident set of smarm, KiB";
}

// Issue 11: a sweep streams each run through its metrics, so its memory does not grow with
// jobs × samples: two long runs at once stay under what one of them kept would take.
TEST_F(CliTest, ASweepOfLongRunsRunsInConstantMemory) {
  const Result r = smarm(
      "sweep --preset paper-tracking --set duration_s=1000 --set output_rate_hz=1000 "
      "--grid controller.K=8:10:2 --jobs 2 --csv " +
      path("long.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("2 runs, 0 failed"), std::string::npos) << r.err;
  EXPECT_LT(children_peak_kib(), kMemoryLimitKiB) << "peak resident set of smarm, KiB";
}

// Issue 11: a Monte Carlo sweep in shards, merged, is the whole sweep's file byte for byte;
// the quantile table is printed; bad shard or sample options get one line.
TEST_F(CliTest, AShardedMonteCarloSweepMergesIntoTheWholeSweep) {
  const std::string sweep =
      "sweep --preset step --set duration_s=4 --grid controller.K=5:10:2 --samples 3 --seed 5 "
      "--sample controller.alpha=uniform:0.5:2 --sample plant.h0_W_per_m2K=lognormal:10% ";
  const Result whole = smarm(sweep + "--csv " + path("whole.csv"));
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_NE(whole.out.find("rms_error_deg"), std::string::npos) << whole.out;  // the quantiles
  EXPECT_NE(whole.out.find("p95"), std::string::npos);
  for (const char* k : {"1/2", "2/2"}) {
    const Result part =
        smarm(sweep + "--shard " + k + " --csv " + path(std::string("part") + k[0] + ".csv"));
    ASSERT_EQ(part.status, 0) << part.err;
  }
  const Result merged =
      smarm("merge " + path("merged.csv") + " " + path("part2.csv") + " " + path("part1.csv"));
  ASSERT_EQ(merged.status, 0) << merged.err;
  auto read = [this](const std::string& name) {
    std::ifstream in(path(name));
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string whole_csv = read("whole.csv");
  EXPECT_EQ(read("merged.csv"), whole_csv);
  EXPECT_EQ(std::count(whole_csv.begin(), whole_csv.end(), '\n'), 7);  // 2 × 3 runs + header
  expect_one_line(smarm("merge " + path("m.csv") + " " + path("part1.csv")), 2,
                  "shard 2/2 is missing");
  expect_one_line(smarm(sweep + "--shard 3/2"), 2, "--shard 3/2");
  expect_one_line(smarm("sweep --preset step --sample controller.K=normal:1:2"), 2, "--samples");
  expect_one_line(smarm("sweep --preset step --samples 3 --sample controller.K=cauchy:1:2"), 2,
                  "unknown law");
  EXPECT_FALSE(fs::exists(path("m.csv")));
}

TEST_F(CliTest, OverridesAndDurationChangeTheRun) {
  const Result a = smarm("run --preset step --json --duration 20");
  const Result b = smarm("run --preset step --json --duration 20 --set controller.K=2");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out);
  const auto jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["duration_s"].get<double>(), 20.0);
  EXPECT_NE(ja["rms_error_deg"].get<double>(), jb["rms_error_deg"].get<double>());
}

TEST_F(CliTest, TextSummaryAndListings) {
  const Result r = smarm("run --preset paper-hysteresis --duration 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("peak_temperature_C"), std::string::npos);
  const Result p = smarm("presets");
  EXPECT_EQ(p.status, 0);
  for (const char* name : {"paper-tracking", "paper-hysteresis", "step"}) {
    EXPECT_NE(p.out.find(name), std::string::npos) << name;
  }
  EXPECT_EQ(smarm("--version").status, 0);
  const Result h = smarm("run --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--metrics-from"), std::string::npos);
  EXPECT_NE(smarm("--help").out.find("Examples"), std::string::npos);
}

// --version names the CVODE linked (docs/performance.md, "CVODE"), and says the truth: a
// bundled one is in the binary, so the dynamic loader finds no libsundials in it; Debian's
// is a shared library it loads.
TEST_F(CliTest, VersionSaysWhichCvodeIsLinked) {
  const Result v = smarm("--version");
  ASSERT_EQ(v.status, 0);
  const auto line = v.out.find("\nCVODE 6.4.");
  ASSERT_NE(line, std::string::npos) << v.out;
  const bool bundled =
      v.out.find("(bundled: CVODE of Debian's sundials 6.4.", line) != std::string::npos;
  const bool system =
      v.out.find("(system: Debian's libsundials-dev 6.4.", line) != std::string::npos;
  ASSERT_NE(bundled, system) << v.out;
  EXPECT_NE(v.out.find("Eigen 3.4", line), std::string::npos) << v.out;
  const Result ldd = run_smarm_with_prefix("ldd ", "", dir_);
  ASSERT_EQ(ldd.status, 0) << ldd.err;
  EXPECT_EQ(ldd.out.find("libsundials_cvode") != std::string::npos, system) << ldd.out;
}

TEST_F(CliTest, ScenarioFileRuns) {
  write(
      "s.json",
      R"({"name": "mine", "duration_s": 5, "reference": {"type": "constant", "offset_deg": 20}})");
  const Result r = smarm("run " + path("s.json") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["scenario"], "mine");
}

TEST_F(CliTest, BadInputGetsOneLineAndStatusTwo) {
  write("bad.json", "{\n  \"duration_s\": 10,\n  oops\n}");
  expect_one_line(smarm("run " + path("bad.json")), 2, "bad.json:3:3");
  write("unknown.json", R"({"plant": {"A_s": 80}})");
  expect_one_line(smarm("run " + path("unknown.json")), 2, "plant.A_s: unknown key");
  write("type.json", R"({"controller": {"K": "ten"}})");
  expect_one_line(smarm("run " + path("type.json")), 2, "controller.K: must be a number");
  write("range.json", R"({"plant": {"A_f_C": 50}})");
  expect_one_line(smarm("run " + path("range.json")), 2, "plant.A_f_C");
  expect_one_line(smarm("run " + path("absent.json")), 2, "absent.json");
  expect_one_line(smarm("run --preset nope"), 2, "unknown preset");
  expect_one_line(smarm("run --preset step --set controller.KK=1"), 2,
                  "--set controller.KK=1: controller.KK: unknown parameter of the adaptive "
                  "controller (it takes K, alpha, Gamma, anti_windup, projection)");
  expect_one_line(smarm("run --preset step --set reference.period_s=-3 --set reference.type=sine"),
                  2, "reference.period_s");
  expect_one_line(smarm("run --preset step --set nonsense"), 2, "KEY=VALUE");
  expect_one_line(smarm("run --preset step --metrics-from 100"), 2, "--metrics-from");
  expect_one_line(smarm("run"), 2, "--preset");
  expect_one_line(smarm("run --bogus"), 2, "bogus");
  expect_one_line(smarm("run " + dir_.string()), 2, "is a folder");
  write("huge.json", R"({"duration_s": 1e400})");
  expect_one_line(smarm("run " + path("huge.json")), 2, "huge.json");
  expect_one_line(smarm("run --preset step --set controller.K=1e999"), 2, "out of range");
  expect_one_line(smarm("run --preset step --duration -1"), 2, "--duration -1");
  expect_one_line(smarm("run --preset step --set controller.v_min_V=10"), 2,
                  "--set controller.v_min_V=10");
  expect_one_line(smarm(""), 2, "subcommand");
}

TEST_F(CliTest, UnwritableOutputIsRefusedBeforeRunningAndLeavesNothing) {
  const std::string target = path("no/such/dir/out.csv");
  expect_one_line(smarm("run --preset step --csv " + target), 2, "--csv");
  EXPECT_FALSE(fs::exists(target));
  expect_one_line(smarm("run --preset step --csv " + dir_.string()), 2, "is a folder");
}

TEST_F(CliTest, SolverFailureReportsTheTimeWithStatusThreeAndWritesNoCsv) {
  const Result r =
      smarm("run --preset paper-tracking --set solver.max_steps=3 --csv " + path("x.csv"));
  expect_one_line(r, 3, "solver failed at t = ");
  EXPECT_FALSE(fs::exists(path("x.csv")));
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ADD_FAILURE() << "left behind: " << entry.path();
  }
}

TEST_F(CliTest, InterruptedRunLeavesNoHalfWrittenFile) {
  const Result r = run_smarm_with_prefix(
      "timeout --preserve-status -s INT 1 ",
      "run --preset paper-tracking --duration 200000 --csv " + path("big.csv"), dir_);
  EXPECT_EQ(r.status, 130) << r.err;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ADD_FAILURE() << "left behind: " << entry.path();
  }
}

TEST_F(CliTest, CsvToALinkWritesTheFileItPointsTo) {
  fs::create_symlink(path("real.csv"), path("link.csv"));
  ASSERT_EQ(smarm("run --preset step --duration 1 --csv " + path("link.csv")).status, 0);
  EXPECT_TRUE(fs::is_symlink(path("link.csv")));
  EXPECT_EQ(read_csv(path("real.csv")).size(), 102u);
}

TEST_F(CliTest, ExistingCsvIsReplacedWhole) {
  write("out.csv", "old contents\n");
  ASSERT_EQ(smarm("run --preset step --duration 1 --csv " + path("out.csv")).status, 0);
  const auto rows = read_csv(path("out.csv"));
  EXPECT_EQ(rows.size(), 102u);
  EXPECT_EQ(rows[0][0], "t_s");
}

TEST_F(CliTest, SweepWritesOneRowPerRunWithTheGridColumns) {
  const Result r = smarm(
      "sweep --preset step --set duration_s=10 --grid controller.K=2:10:2 "
      "--grid controller.Gamma=0.2:2:3 --jobs 2 --csv " +
      path("sweep.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(path("sweep.csv"));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0][0], "controller.K");
  EXPECT_EQ(rows[0][1], "controller.Gamma");
  EXPECT_EQ(rows[0][2], "rms_error_deg");
  EXPECT_EQ(rows[3][0], "2");
  EXPECT_EQ(rows[3][1], "2");
  EXPECT_EQ(rows[4][0], "10");
  EXPECT_EQ(rows[4][1], "0.2");
  EXPECT_NE(r.err.find("6 runs, 0 failed"), std::string::npos) << r.err;
  // Without --csv the rows go to standard output.
  const Result out = smarm("sweep --preset step --set duration_s=2 --grid controller.K=1:2:2");
  ASSERT_EQ(out.status, 0) << out.err;
  EXPECT_EQ(std::count(out.out.begin(), out.out.end(), '\n'), 3);
}

TEST_F(CliTest, SweepBadGridIsBadInput) {
  expect_one_line(smarm("sweep --preset step --grid controller.K=1:2"), 2,
                  "--grid controller.K=1:2");
  expect_one_line(smarm("sweep --preset step"), 2, "--grid");
  expect_one_line(smarm("sweep --preset step --grid controller.K=1:2:2 --grid controller.K=3:4:2"),
                  2, "twice");
}

TEST_F(CliTest, SweepInterruptedKeepsTheFinishedRows) {
  // Long runs, interrupted after a second: the sweep stops and writes what finished.
  const Result r = run_smarm_with_prefix("timeout --preserve-status -s INT 1 ",
                                         "sweep --preset paper-tracking --set duration_s=50000 "
                                         "--grid controller.K=1:10:4 --jobs 2 --csv " +
                                             path("s.csv"),
                                         dir_);
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  const auto rows = read_csv(path("s.csv"));
  ASSERT_GE(rows.size(), 1u);
  EXPECT_EQ(rows[0][0], "controller.K");
}

TEST_F(CliTest, RunRendersPngSvgAndPdfFigures) {
  if (!kHasFigures) GTEST_SKIP() << "smarm was built without the workbench (no figures)";
  const Result r = smarm("run --preset step --duration 20 --png " + path("f.png") + " --svg " +
                         path("f.svg") + " --pdf " + path("f.pdf") + " --size 900x1100");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(head(path("f.png"), 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(head(path("f.pdf"), 5), "%PDF-");
  EXPECT_NE(head(path("f.svg"), 200).find("<svg"), std::string::npos);
  for (const char* f : {"f.png", "f.svg", "f.pdf"}) EXPECT_GT(fs::file_size(path(f)), 20000u) << f;
  // The PNG has the size asked for (IHDR: width and height, big-endian, at bytes 16–23).
  const std::string ihdr = head(path("f.png"), 24);
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(ihdr[at]) << 24) |
           (static_cast<unsigned char>(ihdr[at + 1]) << 16) |
           (static_cast<unsigned char>(ihdr[at + 2]) << 8) |
           static_cast<unsigned char>(ihdr[at + 3]);
  };
  EXPECT_EQ(be32(16), 900u);
  EXPECT_EQ(be32(20), 1100u);
}

TEST_F(CliTest, FigureOptionsAreCheckedBeforeRunning) {
  if (!kHasFigures) GTEST_SKIP() << "smarm was built without the workbench (no figures)";
  expect_one_line(smarm("run --preset step --png " + path("f.jpg")), 2, "must end in .png");
  expect_one_line(smarm("run --preset step --png " + path("no/dir/f.png")), 2, "no folder");
  expect_one_line(smarm("run --preset step --png " + path("f.png") + " --size 12"), 2, "--size 12");
  EXPECT_FALSE(fs::exists(path("f.png")));
}

TEST_F(CliTest, ReplayRendersAFigureFromASavedLog) {
  if (!kHasFigures) GTEST_SKIP() << "smarm was built without the workbench (no figures)";
  ASSERT_EQ(smarm("run --preset step --duration 15 --csv " + path("run.csv")).status, 0);
  const Result r = smarm("replay " + path("run.csv") + " --png " + path("replay.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(head(path("replay.png"), 4), "\x89PNG");
  // Any CSV with t_s and theta_deg will do.
  write("mine.csv", "# measured\nt_s,theta_deg,temperature_C\n0,0,25\n1,10,60\n2,20,90\n");
  EXPECT_EQ(smarm("replay " + path("mine.csv") + " --svg " + path("mine.svg")).status, 0);
  EXPECT_TRUE(fs::exists(path("mine.svg")));
  write("bad.csv", "t_s,voltage_V\n0,1\n");
  expect_one_line(smarm("replay " + path("bad.csv") + " --png " + path("x.png")), 2, "theta_deg");
  write("worse.csv", "t_s,theta_deg\n0,1\n1,oops\n");
  expect_one_line(smarm("replay " + path("worse.csv") + " --png " + path("x.png")), 2, "line 3");
  expect_one_line(smarm("replay " + path("run.csv")), 2, "--png");
}

}  // namespace

namespace {

using namespace smarm::cli_testing;

// The PNG's width and height from its IHDR chunk.
std::pair<unsigned, unsigned> png_size(const std::string& file) {
  const std::string h = head(file, 24);
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(h[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(h[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(h[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(h[at + 3]));
  };
  return {be32(16), be32(20)};
}

TEST_F(CliTest, PaperWritesEveryFigureOfThePaperAndASummaryThatMatchesTheRuns) {
  if (!kHasFigures) GTEST_SKIP() << "smarm was built without the workbench (no figures)";
  const Result r = smarm("paper " + path("figs") + " --format png,svg,pdf --size 900x600");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* fig : {"fig4-hysteresis", "fig5-tracking", "fig6-voltage"}) {
    const std::string base = path("figs/") + fig;
    EXPECT_EQ(png_size(base + ".png"), (std::pair<unsigned, unsigned>{900, 600})) << fig;
    EXPECT_NE(head(base + ".svg", 400).find("<svg"), std::string::npos) << fig;
    EXPECT_EQ(head(base + ".pdf", 5), "%PDF-") << fig;
  }
  std::ifstream in(path("figs/summary.json"));
  const auto summary = nlohmann::json::parse(in);
  // The tracking figures are `smarm run`'s over the second half, to the last digit.
  const auto run =
      nlohmann::json::parse(smarm("run --preset paper-tracking --metrics-from 120 --json").out);
  EXPECT_EQ(summary["fig5-tracking"]["rms_error_deg"], run["rms_error_deg"]);
  EXPECT_EQ(summary["fig5-tracking"]["max_error_deg"], run["max_error_deg"]);
  // The loop spans the run's voltage range …
  ASSERT_EQ(smarm("run --preset paper-hysteresis --csv " + path("h.csv")).status, 0);
  double v_lo = 1e9;
  double v_hi = -1e9;
  const auto rows = read_csv(path("h.csv"));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    v_lo = std::min(v_lo, std::stod(rows[i][3]));
    v_hi = std::max(v_hi, std::stod(rows[i][3]));
  }
  const auto& h = summary["fig4-hysteresis"];
  EXPECT_DOUBLE_EQ(h["voltage_min_V"].get<double>(), v_lo);
  EXPECT_DOUBLE_EQ(h["voltage_max_V"].get<double>(), v_hi);
  // … and closes as the model predicts: the first cycle is left about 7° up by the rate
  // form of eq. (9) (docs/model.md §3.4); the later ones repeat a closed loop.
  EXPECT_NEAR(h["first_cycle_offset_deg"].get<double>(), 7.0, 1.5);
  EXPECT_LT(h["last_cycle_closure_deg"].get<double>(), 0.1);
  EXPECT_GT(h["loop_width_deg"].get<double>(), 20.0);  // a loop, not a line
  expect_one_line(smarm("paper " + path("x") + " --format gif"), 2, "--format gif");
}

// Each figure's entry of summary.json holds that figure's numbers (Fig. 6's are not Fig. 5's
// again), and Fig. 6's time at each voltage limit in the first minute is what the CSV of the
// same run shows, counted row by row.
TEST_F(CliTest, PaperSummaryGivesEachFigureItsOwnNumbersAsTheCsvCountsThem) {
  if (!kHasFigures) GTEST_SKIP() << "smarm was built without the workbench (no figures)";
  const Result r = smarm("paper " + path("figs") + " --size 300x200");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(path("figs/summary.json"));
  const auto summary = nlohmann::json::parse(in);
  const auto& fig5 = summary["fig5-tracking"];
  const auto& fig6 = summary["fig6-voltage"];
  EXPECT_NE(fig5, fig6);
  EXPECT_TRUE(fig5.contains("rms_error_deg"));
  EXPECT_FALSE(fig6.contains("rms_error_deg")) << fig6.dump();
  EXPECT_FALSE(fig5.contains("voltage_max_V")) << fig5.dump();
  ASSERT_EQ(smarm("run --preset paper-tracking --csv " + path("t.csv")).status, 0);
  const auto rows = read_csv(path("t.csv"));
  const auto& header = rows.front();
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t t = column("t_s");
  const std::size_t v = column("voltage_V");
  ASSERT_LT(v, header.size());
  double at_max = 0.0;
  double at_min = 0.0;
  const double dt = std::stod(rows[2][t]) - std::stod(rows[1][t]);
  for (std::size_t i = 1; i < rows.size() && std::stod(rows[i][t]) < 60.0 - 1e-9; ++i) {
    if (std::stod(rows[i][v]) == 10.0) at_max += dt;
    if (std::stod(rows[i][v]) == 0.0) at_min += dt;
  }
  EXPECT_EQ(fig6["startup_s"], 60.0);
  ASSERT_TRUE(fig6["startup_at_max_s"].is_number()) << fig6.dump();
  ASSERT_TRUE(fig6["startup_at_min_s"].is_number()) << fig6.dump();
  EXPECT_NEAR(fig6["startup_at_max_s"].get<double>(), at_max, 3 * dt);
  EXPECT_NEAR(fig6["startup_at_min_s"].get<double>(), at_min, 3 * dt);
  EXPECT_GT(at_max, 15.0);  // not the 0.81 s of the first span alone
}

TEST_F(CliTest, FiguresTakeALayout) {
  if (!kHasFigures) GTEST_SKIP() << "smarm was built without the workbench (no figures)";
  for (const char* layout : {"stacked", "xy", "both"}) {
    const std::string file = path(std::string(layout) + ".png");
    const Result r = smarm("run --preset paper-hysteresis --duration 240 --layout " +
                           std::string(layout) + " --png " + file + " --size 800x900");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(png_size(file), (std::pair<unsigned, unsigned>{800, 900}));
  }
  EXPECT_NE(fs::file_size(path("xy.png")), fs::file_size(path("stacked.png")));
  expect_one_line(smarm("run --preset step --layout diagonal --png " + path("d.png")), 2,
                  "--layout diagonal");
}

}  // namespace

namespace smarm::cli_testing {
namespace {

TEST_F(CliTest, CompareRunsThePresetsControllersAndPrintsATable) {
  const Result r = smarm("compare --preset compare-step");
  ASSERT_EQ(r.status, 0) << r.err;
  // A column per controller, a row per metric.
  EXPECT_NE(r.out.find("adaptive            pid   sliding_mode"), std::string::npos) << r.out;
  for (const char* row :
       {"rms_error_deg", "overshoot_deg", "settling_time_s", "rise_time_s", "energy_J",
        "peak_temperature_C", "peak_stress_MPa", "saturated_time_s", "voltage_reversals"}) {
    EXPECT_NE(r.out.find(row), std::string::npos) << row;
  }
}

TEST_F(CliTest, CompareJsonCsvAndInlineGains) {
  const Result r = smarm(
      "compare --preset step --controller adaptive --controller pid:Kp=2,Ki=0.5 "
      "--controller pid --json --csv " +
      path("c.csv") + " --duration 10");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["controllers"].size(), 3u);
  EXPECT_EQ(j["controllers"][0]["label"], "adaptive");
  EXPECT_EQ(j["controllers"][1]["label"], "pid_1");
  EXPECT_EQ(j["controllers"][1]["controller"]["Kp"], 2.0);
  EXPECT_EQ(j["controllers"][1]["controller"]["Ki"], 0.5);
  EXPECT_EQ(j["controllers"][2]["controller"]["Kp"], 20.0);  // the default
  // The weak PI overshoots less and rises slower than the default PID: they differ.
  EXPECT_NE(j["controllers"][1]["rms_error_deg"], j["controllers"][2]["rms_error_deg"]);
  const auto rows = read_csv(path("c.csv"));
  ASSERT_EQ(rows.size(), 1002u);  // header + 10 s at 100 Hz, both ends
  const auto& h = rows[0];
  EXPECT_EQ(h[0], "t_s");
  EXPECT_EQ(h[1], "theta_ref_deg");
  for (const char* c : {"adaptive.theta_deg", "adaptive.beta_hat", "pid_1.theta_deg",
                        "pid_1.integral_V", "pid_2.voltage_V", "pid_2.filter_rad"}) {
    EXPECT_EQ(std::count(h.begin(), h.end(), c), 1) << c;
  }
  // The same run alone gives the same angles (as written, 10 digits).
  const Result alone = smarm(
      "run --preset step --set controller.type=pid --set controller.Kp=2 "
      "--set controller.Ki=0.5 --duration 10 --csv " +
      path("alone.csv"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  const auto solo = read_csv(path("alone.csv"));
  const auto col = std::find(h.begin(), h.end(), "pid_1.theta_deg") - h.begin();
  for (std::size_t i = 1; i < rows.size(); i += 97) {
    EXPECT_EQ(rows[i][static_cast<std::size_t>(col)], solo[i][1]) << i;
  }
}

// The scenario's metrics_from_s is where the metrics start unless --metrics-from says.
TEST_F(CliTest, TheScenarioSaysWhereTheMetricsStart) {
  const Result r = smarm("compare --preset compare-tracking --duration 130 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["metrics_from_s"], 120.0);
  const Result given =
      smarm("compare --preset compare-tracking --duration 130 --json --metrics-from 0");
  ASSERT_EQ(given.status, 0) << given.err;
  EXPECT_EQ(nlohmann::json::parse(given.out)["metrics_from_s"], 0.0);
  // Over the start-up transient, the error is far larger than over the paper's window.
  EXPECT_GT(nlohmann::json::parse(given.out)["controllers"][0]["rms_error_deg"].get<double>(),
            3.0 * nlohmann::json::parse(r.out)["controllers"][0]["rms_error_deg"].get<double>());
  expect_one_line(smarm("compare --preset compare-tracking --duration 60"), 2,
                  "metrics_from_s: 120 s is beyond the run (0 … 60 s); give --metrics-from");
  expect_one_line(smarm("run --preset step --set metrics_from_s=-1"), 2,
                  "metrics_from_s: must be 0 or more seconds (got -1)");
}

TEST_F(CliTest, CompareRefusesBadControllersWithOneLine) {
  expect_one_line(smarm("compare --preset step --controller pid"), 2, "2 to 4 controllers");
  expect_one_line(smarm("compare --preset step"), 2, "--preset compare-step");
  expect_one_line(smarm("compare --preset step --controller pif --controller pid"), 2,
                  "--controller pif: controller.type: unknown controller type 'pif'");
  expect_one_line(smarm("compare --preset step --controller pid:Kq=1 --controller adaptive"), 2,
                  "--controller pid:Kq=1: controller.Kq: unknown parameter of the pid controller");
  expect_one_line(smarm("compare --preset compare-step --controller open_loop --controller pid"), 2,
                  "controller.voltage");
}

#ifdef SMARM_CLI_HAS_FIGURES
TEST_F(CliTest, CompareDrawsTheOverlaidFigure) {
  const Result r = smarm("compare --preset compare-step --duration 20 --png " + path("c.png") +
                         " --size 800x1000");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(head(path("c.png"), 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(fs::file_size(path("c.png")), 20000u);
  expect_one_line(smarm("compare --preset compare-step --png " + path("c.jpg")), 2, ".png");
}
#endif

}  // namespace
}  // namespace smarm::cli_testing
