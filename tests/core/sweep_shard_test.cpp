// A sweep's shards (issue 30, case 2): merge joins only the whole shards of one sweep, in
// any order, into the whole sweep's CSV, and refuses a shard of another sweep of the same
// shape, one cut short, one with rows swapped or missing, naming the file and the line.
#include "core/study/sweep_shard.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/study/sweep_identity.hpp"

namespace smarm {
namespace {

namespace fs = std::filesystem;

// A sweep as the command line describes it: the scenario after --set, the plan, --metrics-from.
struct Study {
  nlohmann::json doc;
  SweepPlan plan;
  double metrics_from_s = 0.0;
};

nlohmann::json preset_doc(const std::string& name, double duration_s) {
  nlohmann::json doc = scenario_to_json(load_preset(name));
  doc["duration_s"] = duration_s;
  return doc;
}

// 2 grid points × 4 draws of step runs of 1 s.
Study monte_carlo() {
  Study s{preset_doc("step", 1.0), {}, 0.0};
  s.plan.grid = {parse_grid("controller.K=5:10:2")};
  s.plan.sampled = {parse_sample("controller.alpha=uniform:0.5:2", s.doc)};
  s.plan.samples = 4;
  s.plan.seed = 9;
  return s;
}

std::string whole_csv(const Study& s) {
  Sweep sw(s.doc, "step", {}, s.plan, s.metrics_from_s);
  std::atomic<bool> stop{false};
  std::ostringstream out;
  write_sweep_csv(out, sw, sw.run(2, stop));
  return out.str();
}

// Shard k of n, run alone as a job array's task runs it.
std::string shard_csv(const Study& s, std::size_t k, std::size_t n) {
  Sweep sw(s.doc, "step", {}, s.plan, s.metrics_from_s);
  const ShardHead head = shard_head(sw, k, n);
  std::atomic<bool> stop{false};
  const auto& rows = sw.run(1, stop, {}, head.begin, head.end);
  std::ostringstream out;
  write_shard_csv(out, shard_file(sw, rows, head));
  return out.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

class SweepShards : public ::testing::Test {
 protected:
  void SetUp() override {
    // Named by the process too: another build's tests may run at once on this machine.
    dir_ = fs::temp_directory_path() /
           ("smarm_shards_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  // The merged CSV, or the error merge refuses with.
  static std::string merge(const std::vector<std::string>& files) {
    std::ostringstream out;
    try {
      merge_sweep_shards(std::vector<fs::path>(files.begin(), files.end()), out);
    } catch (const std::runtime_error& e) {
      return std::string("error: ") + e.what();
    }
    return out.str();
  }
  fs::path dir_;
};

TEST_F(SweepShards, AShardHoldsItsPlaceTheSweepsIdentityAndNumberedRows) {
  const Study s = monte_carlo();
  const auto lines = lines_of(shard_csv(s, 2, 3));
  ASSERT_EQ(lines.size(), 3u + 3u);  // runs [2, 5) of 8, after three lines
  EXPECT_EQ(lines[0], "# smarm sweep shard 2/3: runs [2, 5) of 8");
  Sweep sw(s.doc, "step", {}, s.plan, 0.0);
  EXPECT_EQ(lines[1], "# sweep identity " + identity_text(sw.identity()) + ", format 2");
  EXPECT_EQ(lines[1].size(), std::string("# sweep identity , format 2").size() + 16);
  // The whole sweep's header and rows, each row after its run's number.
  const auto whole = lines_of(whole_csv(s));
  EXPECT_EQ(lines[2], "run," + whole[0]);
  for (std::size_t run = 2; run < 5; ++run) {
    EXPECT_EQ(lines[run + 1], std::to_string(run) + "," + whole[run + 1]);
  }
}

TEST_F(SweepShards, ShardsMergeInAnyOrderIntoTheWholeSweep) {
  const Study s = monte_carlo();
  const std::string a = file("a.csv", shard_csv(s, 1, 3));
  const std::string b = file("b.csv", shard_csv(s, 2, 3));
  const std::string c = file("c.csv", shard_csv(s, 3, 3));
  EXPECT_EQ(merge({c, a, b}), whole_csv(s));
  EXPECT_EQ(merge({b, c, a}), whole_csv(s));
}

// The issue: a shard of another --seed, --set, --metrics-from, preset or grid of the same
// shape merged with exit 0 (same count, total and header).
TEST_F(SweepShards, AShardOfAnotherSweepOfTheSameShapeIsRefused) {
  const Study s = monte_carlo();
  const std::string first = file("first.csv", shard_csv(s, 1, 2));
  std::vector<std::pair<std::string, Study>> others;
  Study seed = s;
  seed.plan.seed = 10;
  others.emplace_back("--seed", seed);
  Study set = s;
  set.doc["plant"]["T_amb_C"] = 30.0;  // the preset has 25
  others.emplace_back("--set", set);
  Study from = s;
  from.metrics_from_s = 0.5;
  others.emplace_back("--metrics-from", from);
  Study grid = s;
  grid.plan.grid = {parse_grid("controller.K=6:10:2")};
  others.emplace_back("--grid", grid);
  Study preset = s;
  preset.doc = preset_doc("paper-tracking", 1.0);
  others.emplace_back("preset", preset);
  Study law = s;
  law.plan.sampled = {parse_sample("controller.alpha=uniform:0.5:3", s.doc)};
  others.emplace_back("--sample", law);
  for (const auto& [what, other] : others) {
    SCOPED_TRACE(what);
    const std::string second = file("second.csv", shard_csv(other, 2, 2));
    const std::string error = merge({first, second});
    EXPECT_TRUE(error.starts_with("error: " + second + ":2: from another sweep than " + first +
                                  " (sweep identity "))
        << error;
    EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 0);
  }
  // The same sweep split in another number of shards.
  const std::string third = file("third.csv", shard_csv(s, 2, 3));
  EXPECT_EQ(merge({first, third}),
            "error: " + third + ":1: shard 2/3 is of a split in 3, " + first + " of a split in 2");
}

// The issue: `head -c -25 s1.csv` merged, with a truncated last row.
TEST_F(SweepShards, AShardCutMidRowIsRefusedAtTheCutLine) {
  const Study s = monte_carlo();
  const std::string text = shard_csv(s, 1, 2);
  const std::string cut = file("cut.csv", text.substr(0, text.size() - 25));
  const std::string rest = file("rest.csv", shard_csv(s, 2, 2));
  EXPECT_EQ(merge({cut, rest}), "error: " + cut +
                                    ":7: the last row is cut short (no line end): the shard was "
                                    "interrupted or truncated; run it again");
  // Cut at a line's end: a run missing.
  const auto lines = lines_of(text);
  const std::string short_one = file("short.csv", joined({lines.begin(), lines.end() - 1}));
  EXPECT_EQ(merge({short_one, rest}),
            "error: " + short_one +
                ":7: shard 1/2 has 3 of its 4 runs (was it interrupted? run "
                "it again)");
  // A row cut by a cell, line end and all.
  auto damaged = lines;
  damaged[4] = damaged[4].substr(0, damaged[4].rfind(',', damaged[4].size() - 2));
  const std::string damaged_file = file("damaged.csv", joined(damaged));
  const std::string error = merge({damaged_file, rest});
  EXPECT_TRUE(error.starts_with("error: " + damaged_file + ":5: ")) << error;
  EXPECT_NE(error.find("cells where the header has"), std::string::npos) << error;
}

// The issue: swapped rows merged.
TEST_F(SweepShards, RowsOutOfOrderOrRepeatedAreRefused) {
  const Study s = monte_carlo();
  const std::string rest = file("rest.csv", shard_csv(s, 2, 2));
  auto lines = lines_of(shard_csv(s, 1, 2));
  std::swap(lines[4], lines[5]);  // runs 1 and 2
  const std::string swapped = file("swapped.csv", joined(lines));
  EXPECT_EQ(merge({swapped, rest}),
            "error: " + swapped + ":6: run 1 after run 2 (rows out of order or repeated)");
  lines = lines_of(shard_csv(s, 1, 2));
  lines[5] = lines[4];
  const std::string twice = file("twice.csv", joined(lines));
  EXPECT_EQ(merge({twice, rest}),
            "error: " + twice + ":6: run 1 after run 1 (rows out of order or repeated)");
  // A row of the other shard, with its number.
  lines = lines_of(shard_csv(s, 1, 2));
  lines[6] = lines_of(shard_csv(s, 2, 2))[3];
  const std::string foreign = file("foreign.csv", joined(lines));
  EXPECT_EQ(merge({foreign, rest}),
            "error: " + foreign + ":7: run 4 is not one of shard 1/2's runs [0, 4)");
}

// Issue 30, case 8: a blank line appended was "interrupted", a CRLF copy "not a shard". Both
// hold every row whole: they merge into the same file.
TEST_F(SweepShards, BlankLinesAfterTheRowsAndCrlfLineEndsMergeTheSame) {
  const Study s = monte_carlo();
  const std::string blank = file("blank.csv", shard_csv(s, 1, 2) + "\n\n");
  std::string crlf_text;
  for (const auto& l : lines_of(shard_csv(s, 2, 2))) crlf_text += l + "\r\n";
  const std::string crlf = file("crlf.csv", crlf_text);
  EXPECT_EQ(merge({crlf, blank}), whole_csv(s));
  // A blank line among the rows is not the sweep's.
  auto lines = lines_of(shard_csv(s, 1, 2));
  lines.insert(lines.begin() + 5, "");
  const std::string gap = file("gap.csv", joined(lines));
  EXPECT_EQ(merge({gap, crlf}), "error: " + gap + ":6: a blank line among the rows");
}

TEST_F(SweepShards, AShardOfAnOlderSmarmOrWithAForgedPlaceIsRefused) {
  const Study s = monte_carlo();
  const std::string rest = file("rest.csv", shard_csv(s, 2, 2));
  // Format 1: the place line, then the header without the run numbers.
  auto lines = lines_of(shard_csv(s, 1, 2));
  std::vector<std::string> old = {lines[0], lines[2].substr(4)};
  for (std::size_t i = 3; i < lines.size(); ++i) old.push_back(lines[i].substr(2));
  const std::string old_file = file("old.csv", joined(old));
  EXPECT_EQ(merge({old_file, rest}),
            "error: " + old_file +
                ":2: no sweep identity (a shard of a smarm older than shard format 2, or not a "
                "shard): run the shard again with this smarm");
  lines[1].back() = '3';
  const std::string newer = file("newer.csv", joined(lines));
  EXPECT_EQ(merge({newer, rest}), "error: " + newer +
                                      ":2: shard format 3; this smarm reads format 2 (run the "
                                      "shard again with this smarm)");
  lines = lines_of(shard_csv(s, 1, 2));
  lines[0] = "# smarm sweep shard 1/2: runs [0, 3) of 8";
  const std::string forged = file("forged.csv", joined(lines));
  EXPECT_EQ(merge({forged, rest}),
            "error: " + forged + ":1: shard 1/2 of 8 runs holds runs [0, 4), not [0, 3)");
  lines[0] = "# smarm sweep shard +1/2: runs [0, 4) of 8";  // not as the sweep writes it
  const std::string signed_file = file("signed.csv", joined(lines));
  EXPECT_TRUE(merge({signed_file, rest})
                  .starts_with("error: " + signed_file +
                               ":1: not a shard of a sweep (its first line should read"));
  const std::string plain = file("plain.csv", "a,b\n1,2\n");
  EXPECT_TRUE(merge({plain}).starts_with("error: " + plain + ":1: not a shard of a sweep"));
}

// The identity depends on what decides the rows, and on nothing else.
TEST(SweepIdentity, ChangesWithWhatDecidesTheRowsOnly) {
  const Study s = monte_carlo();
  const Scenario base = scenario_from_json(s.doc, "step");
  const std::uint64_t id = sweep_identity(base, s.plan, 0.0);
  EXPECT_EQ(sweep_identity(base, s.plan, 0.0), id);
  EXPECT_EQ(Sweep(s.doc, "step", {}, s.plan, 0.0).identity(), id);
  // A grid without draws: the seed and the number of draws decide nothing.
  SweepPlan grid_only;
  grid_only.grid = s.plan.grid;
  SweepPlan other_seed = grid_only;
  other_seed.seed = 77;
  other_seed.samples = 5;
  EXPECT_EQ(sweep_identity(base, grid_only, 0.0), sweep_identity(base, other_seed, 0.0));
  SweepPlan p = s.plan;
  p.seed = 10;
  EXPECT_NE(sweep_identity(base, p, 0.0), id);
  p = s.plan;
  p.samples = 5;
  EXPECT_NE(sweep_identity(base, p, 0.0), id);
  p = s.plan;
  p.grid[0].values[1] = std::nextafter(10.0, 11.0);  // one ulp
  EXPECT_NE(sweep_identity(base, p, 0.0), id);
  p = s.plan;
  p.sampled[0].law = SampleAxis::Law::normal;
  EXPECT_NE(sweep_identity(base, p, 0.0), id);
  EXPECT_NE(sweep_identity(base, s.plan, 1e-300), id);
  Scenario warmer = base;
  warmer.plant.T_amb_C += 1e-9;
  EXPECT_NE(sweep_identity(warmer, s.plan, 0.0), id);
  // A verified sweep's rows carry spreads: another identity, and another for each N and seed.
  const std::uint64_t verified = sweep_identity(base, s.plan, 0.0, VerifySettings{4, 1});
  EXPECT_NE(verified, id);
  EXPECT_NE(sweep_identity(base, s.plan, 0.0, VerifySettings{2, 1}), verified);
  EXPECT_NE(sweep_identity(base, s.plan, 0.0, VerifySettings{4, 2}), verified);
  Sweep checked(s.doc, "step", {}, s.plan, 0.0);
  checked.set_verify(VerifySettings{4, 1});
  EXPECT_EQ(checked.identity(), verified);
  EXPECT_EQ(identity_text(0x0123456789abcdefULL), "0123456789abcdef");
  EXPECT_EQ(identity_text(1), "0000000000000001");
}

// What read_shard() accepts, write_shard_csv() writes back the same, byte for byte.
TEST_F(SweepShards, AShardReadIsWrittenBackTheSame) {
  const Study s = monte_carlo();
  const std::string text = shard_csv(s, 2, 3);
  const ShardFile f = read_shard(text, "s.csv");
  EXPECT_EQ(f.head.index, 2u);
  EXPECT_EQ(f.head.count, 3u);
  EXPECT_EQ(f.head.begin, 2u);
  EXPECT_EQ(f.head.end, 5u);
  EXPECT_EQ(f.head.total, 8u);
  ASSERT_EQ(f.rows.size(), 3u);
  EXPECT_EQ(f.rows[0].run, 2u);
  std::ostringstream out;
  write_shard_csv(out, f);
  EXPECT_EQ(out.str(), text);
  // An empty shard (more shards than runs) is whole with no rows.
  const std::string empty = shard_csv(s, 1, 9);
  EXPECT_EQ(read_shard(empty, "e.csv").rows.size(), 0u);
  EXPECT_EQ(lines_of(empty).size(), 3u);
}

}  // namespace
}  // namespace smarm
