// --verify on the command line (issue 24): run, sweep, compare and paper print each figure
// with its spread and a verdict; the same seed gives the same spreads; a sweep's robust
// column is the verdict of each row's run alone.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_helpers.hpp"

namespace smarm::cli_testing {
namespace {

using Verify = CliTest;

// The gain plane of the issue: controller.K=2:20:20, controller.Gamma=0.1:1:20.
const std::string kCell =
    "--preset paper-tracking --metrics-from 120 --set controller.K=16.210526315789473 "
    "--set controller.Gamma=0.1";

TEST_F(Verify, RunPrintsEachMetricWithItsSpreadAndTheVerdict) {
  const Result r = smarm("run --preset paper-tracking-stress-rule --metrics-from 120 --verify");
  ASSERT_EQ(r.status, 0) << r.err;
  // RMS 4.14° (docs/model.md §7), to the place of its spread.
  EXPECT_NE(r.out.find("rms_error_deg        4.13"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" ± "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: robust (4 perturbations, seed 1)"), std::string::npos) << r.out;
  // Without --verify, nothing changes.
  const Result plain = smarm("run --preset step --duration 2");
  EXPECT_EQ(plain.out.find("±"), std::string::npos) << plain.out;
  EXPECT_EQ(plain.out.find("verdict"), std::string::npos) << plain.out;
}

TEST_F(Verify, TheIssuesCellIsSensitiveAndTheJsonSaysWhy) {
  const Result r = smarm("run " + kCell + " --verify --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("verify")) << r.out;
  EXPECT_EQ(j["verify"]["robust"], false);
  EXPECT_EQ(j["verify"]["perturbations"], 4);
  const auto& sensitive = j["verify"]["sensitive"];
  EXPECT_NE(std::find(sensitive.begin(), sensitive.end(), "rms_error_deg"), sensitive.end())
      << r.out;
  // The issue measured 2.57° against 1.69° at tight tolerances: far beyond 0.01°.
  EXPECT_GT(j["verify"]["spreads"]["rms_error_deg"].get<double>(), 0.3);
}

TEST_F(Verify, TheSameSeedGivesTheSameSpreads) {
  const std::string args = "run " + kCell + " --duration 150 --verify=3 --verify-seed 5 --json";
  const Result a = smarm(args);
  const Result b = smarm(args);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out);
  EXPECT_EQ(ja["verify"], nlohmann::json::parse(b.out)["verify"]);
  EXPECT_EQ(ja["verify"]["seed"], 5);
  EXPECT_EQ(ja["verify"]["perturbations"], 3);
}

TEST_F(Verify, ASweepsRobustColumnIsEachRunsVerdict) {
  const std::string csv = path("sweep.csv");
  const Result r = smarm(
      "sweep --preset paper-tracking --set duration_s=150 --metrics-from 120 --grid "
      "controller.K=10:16.21052632:2 --grid controller.Gamma=0.1:0.2:2 --verify --jobs 2 "
      "--csv " +
      csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 5u);
  const auto& header = rows[0];
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(column("rms_error_deg_spread"), header.size());
  ASSERT_LT(column("voltage_reversals_spread"), header.size());
  EXPECT_EQ(column("solver_steps_spread"), header.size());  // the solver's work is not judged
  ASSERT_LT(column("robust"), header.size());
  EXPECT_EQ(header.back(), "error");
  int sensitive = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string K = rows[i][column("controller.K")];
    const std::string Gamma = rows[i][column("controller.Gamma")];
    const Result alone = smarm(
        "run --preset paper-tracking --duration 150 --metrics-from 120 --set controller.K=" + K +
        " --set controller.Gamma=" + Gamma + " --verify --json");
    ASSERT_EQ(alone.status, 0) << alone.err;
    const auto j = nlohmann::json::parse(alone.out);
    const bool robust = j["verify"]["robust"].get<bool>();
    EXPECT_EQ(rows[i][column("robust")], robust ? "1" : "0") << "K " << K << ", Gamma " << Gamma;
    sensitive += !robust;
  }
  EXPECT_NE(r.err.find(std::to_string(sensitive) + " sensitive"), std::string::npos) << r.err;
}

TEST_F(Verify, CompareGivesEachControllerItsVerdict) {
  const Result r = smarm("compare --preset compare-step --duration 20 --verify=2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["controllers"].size(), 3u);
  for (const auto& c : j["controllers"]) {
    ASSERT_TRUE(c.contains("verify")) << c.dump();
    EXPECT_EQ(c["verify"]["perturbations"], 2);
    EXPECT_TRUE(c["verify"]["spreads"].contains("settling_time_s"));
  }
  const Result text = smarm("compare --preset compare-step --duration 20 --verify=2");
  EXPECT_NE(text.out.find("  verdict "), std::string::npos) << text.out;
}

TEST_F(Verify, PaperGivesEveryNumberOfItsSummaryASpread) {
  if (!kHasFigures) GTEST_SKIP() << "built without the figure plug-in";
  const Result r = smarm("paper " + path("paper") + " --verify=2");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(path("paper/summary.json"));
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("verify"));
  const auto& spreads = j["verify"]["spreads"];
  EXPECT_TRUE(spreads.contains("fig5-tracking.rms_error_deg")) << spreads.dump();
  EXPECT_TRUE(spreads.contains("fig4-hysteresis.loop_width_deg")) << spreads.dump();
  EXPECT_NE(r.out.find("verdict: "), std::string::npos) << r.out;
}

// The paper's rule grazes (docs/model.md §10: the outcome decided after t = 135 s), the
// stress-shifted rule, which needs no jump, does not; the JSON lists when.
TEST_F(Verify, RunListsTheGrazingsTimes) {
  const Result r = smarm("run --preset paper-tracking --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto g = nlohmann::json::parse(r.out)["grazings"];
  ASSERT_TRUE(g.is_object()) << r.out;
  EXPECT_GE(g["count"].get<long>(), 1);
  const auto& times = g["times_s"];
  EXPECT_LE(times.size(), 100u);
  EXPECT_EQ(times.size(), std::min<std::size_t>(100, g["count"].get<std::size_t>()));
  bool around_135 = false;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(times[i - 1].get<double>(), times[i].get<double>());
    }
    around_135 |= times[i].get<double>() > 125.0 && times[i].get<double>() < 140.0;
    EXPECT_EQ(g["listed"][i]["t_s"], times[i]);
  }
  EXPECT_TRUE(around_135) << g.dump();
  const Result text = smarm("run --preset paper-tracking");
  EXPECT_NE(text.out.find("  grazings "), std::string::npos) << text.out;

  const Result stress = smarm("run --preset paper-tracking-stress-rule --json");
  ASSERT_EQ(stress.status, 0) << stress.err;
  EXPECT_EQ(nlohmann::json::parse(stress.out)["grazings"]["count"], 0);
  EXPECT_EQ(smarm("run --preset paper-tracking-stress-rule").out.find("grazings"),
            std::string::npos);
}

// A PNG's width and height, from its IHDR chunk (big-endian, at bytes 16 and 20).
std::pair<int, int> png_size(const std::string& bytes) {
  const auto word = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v * 256 + static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {word(16), word(20)};
}

TEST_F(Verify, ASweepDrawsItsMapWithTheSensitiveCellsCounted) {
  if (!kHasFigures) GTEST_SKIP() << "built without the figure plug-in";
  const std::string png = path("map.png");
  const Result r = smarm(
      "sweep --preset paper-tracking --set duration_s=150 --metrics-from 120 --grid "
      "controller.K=10:16.21052632:2 --grid controller.Gamma=0.1:0.2:2 --verify --jobs 2 "
      "--map rms_error_deg " +
      png + " --csv " + path("rows.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string bytes = head(png, 64);
  ASSERT_GE(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(png_size(bytes), (std::pair<int, int>{1400, 1100}));
  EXPECT_NE(r.err.find("wrote the map " + png), std::string::npos) << r.err;
  // SVG by the extension, and without --verify.
  const Result svg = smarm(
      "sweep --preset step --set duration_s=2 --grid controller.K=2:4:2 --grid "
      "controller.Gamma=1:2:2 --map max_error_deg " +
      path("map.svg") + " --csv " + path("rows2.csv"));
  ASSERT_EQ(svg.status, 0) << svg.err;
  EXPECT_NE(head(path("map.svg"), 200).find("<svg"), std::string::npos);
}

TEST_F(Verify, AMapIsRefusedBeforeAnythingRunsWhenItCannotBeDrawn) {
  const std::string grid = "sweep --preset step --grid controller.K=2:4:2 ";
  expect_one_line(smarm(grid + "--map rms_error_deg " + path("m.png")), 2,
                  "needs exactly two --grid axes");
  expect_one_line(smarm(grid + "--grid controller.Gamma=1:2:2 --map rms " + path("m.png")), 2,
                  "--map rms: not a metric");
  expect_one_line(
      smarm(grid + "--grid controller.Gamma=1:2:2 --map rms_error_deg " + path("m.txt")), 2,
      "expected a .png, .svg or .pdf file");
  expect_one_line(smarm(grid + "--grid controller.Gamma=1:2:2 --map rms_error_deg " +
                        path("m.png") + " --shard 1/2"),
                  2, "--map with --shard");
  EXPECT_FALSE(fs::exists(path("m.png")));
}

TEST_F(Verify, BadVerifyOptionsGetOneLine) {
  expect_one_line(smarm("run --preset step --verify=65"), 2, "--verify 65: expected 0 … 64");
  expect_one_line(smarm("run --preset step --verify=x"), 2, "--verify x");
  expect_one_line(smarm("run --preset step --verify-seed 3"), 2, "--verify-seed 3: needs --verify");
  expect_one_line(smarm("run --preset step --verify --verify-seed -1"), 2, "--verify-seed -1");
}

// A verified sweep on a cluster: its shards carry the spreads and verdicts, merge into the
// very file the whole verified sweep writes, and do not merge with an unverified shard.
TEST_F(Verify, AVerifiedSweepsShardsMergeIntoTheWholeVerifiedSweep) {
  const std::string sweep =
      "sweep --preset step --set duration_s=2 --grid controller.K=2:8:3 --jobs 1 --verify ";
  ASSERT_EQ(smarm(sweep + "--shard 1/2 --csv " + path("v1.csv")).status, 0);
  ASSERT_EQ(smarm(sweep + "--shard 2/2 --csv " + path("v2.csv")).status, 0);
  const Result merged =
      smarm("merge " + path("m.csv") + " " + path("v2.csv") + " " + path("v1.csv"));
  ASSERT_EQ(merged.status, 0) << merged.err;
  const Result whole = smarm(sweep + "--csv " + path("whole.csv"));
  ASSERT_EQ(whole.status, 0) << whole.err;
  const std::string text = read_file(path("m.csv"));
  EXPECT_EQ(text, read_file(path("whole.csv")));
  EXPECT_NE(text.find(",rms_error_deg_spread,"), std::string::npos) << text;
  EXPECT_NE(text.find(",robust,error\n"), std::string::npos) << text;
  // The same grid unverified is another sweep.
  ASSERT_EQ(smarm("sweep --preset step --set duration_s=2 --grid controller.K=2:8:3 --jobs 1 "
                  "--shard 2/2 --csv " +
                  path("u2.csv"))
                .status,
            0);
  expect_one_line(smarm("merge " + path("n.csv") + " " + path("v1.csv") + " " + path("u2.csv")), 2,
                  path("u2.csv") + ":2: from another sweep than " + path("v1.csv"));
  EXPECT_FALSE(fs::exists(path("n.csv")));
}

}  // namespace
}  // namespace smarm::cli_testing
