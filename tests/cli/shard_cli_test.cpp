// smarm sweep's shards and smarm merge through the binary (issue 30): the shard a Slurm task
// runs, merge's refusals with their exit status, and the sweep's messages and small refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_helpers.hpp"

namespace smarm::cli_testing {
namespace {

std::string read(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kSweep =
    "sweep --preset step --set duration_s=0.5 --grid controller.K=1:20:20 --jobs 1 ";

// Case 3: the README's rerun of task 17 alone is an array of one (ID 17, COUNT 1, MIN 17):
// it ran the whole sweep as shard 1/1. It runs shard 17 of the declared 20.
TEST_F(CliTest, AnAutomaticShardIsTheTaskIdOfTheDeclaredSplit) {
  const Result rerun = run_smarm_with_prefix(
      "env SLURM_ARRAY_TASK_ID=17 SLURM_ARRAY_TASK_COUNT=1 SLURM_ARRAY_TASK_MIN=17 "
      "SLURM_ARRAY_TASK_MAX=17 ",
      kSweep + "--shard auto/20 --csv " + path("rerun.csv"), dir_);
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  const Result direct = smarm(kSweep + "--shard 17/20 --csv " + path("direct.csv"));
  ASSERT_EQ(direct.status, 0) << direct.err;
  EXPECT_TRUE(
      read(path("rerun.csv")).starts_with("# smarm sweep shard 17/20: runs [16, 17) of 20\n"))
      << read(path("rerun.csv"));
  EXPECT_EQ(read(path("rerun.csv")), read(path("direct.csv")));
  // A stepped array, --array=1-20:3: task 4 (the second) is shard 4.
  const Result stepped = run_smarm_with_prefix(
      "env SLURM_ARRAY_TASK_ID=4 SLURM_ARRAY_TASK_COUNT=7 SLURM_ARRAY_TASK_MIN=1 "
      "SLURM_ARRAY_TASK_MAX=19 SLURM_ARRAY_TASK_STEP=3 ",
      kSweep + "--shard auto/20 --csv " + path("stepped.csv"), dir_);
  ASSERT_EQ(stepped.status, 0) << stepped.err;
  EXPECT_TRUE(
      read(path("stepped.csv")).starts_with("# smarm sweep shard 4/20: runs [3, 4) of 20\n"));
  expect_one_line(
      run_smarm_with_prefix("env SLURM_ARRAY_TASK_ID=3 ", kSweep + "--shard auto", dir_), 2,
      "--shard auto: give the number of shards, auto/N");
  expect_one_line(
      run_smarm_with_prefix("env SLURM_ARRAY_TASK_ID=21 ", kSweep + "--shard auto/20", dir_), 2,
      "--shard auto/20: SLURM_ARRAY_TASK_ID 21: expected the shard's number");
}

// Case 2: a shard of another --seed merged with exit 0.
TEST_F(CliTest, MergeRefusesAShardOfAnotherSweepWithOneLine) {
  const std::string mc =
      "sweep --preset step --set duration_s=0.5 --grid controller.K=5:10:2 --samples 2 "
      "--sample controller.alpha=uniform:0.5:2 ";
  ASSERT_EQ(smarm(mc + "--seed 5 --shard 1/2 --csv " + path("a.csv")).status, 0);
  ASSERT_EQ(smarm(mc + "--seed 6 --shard 2/2 --csv " + path("b.csv")).status, 0);
  ASSERT_EQ(smarm(mc + "--seed 5 --shard 2/2 --csv " + path("c.csv")).status, 0);
  const Result other = smarm("merge " + path("m.csv") + " " + path("a.csv") + " " + path("b.csv"));
  expect_one_line(other, 2,
                  "merge: " + path("b.csv") + ":2: from another sweep than " + path("a.csv"));
  EXPECT_FALSE(fs::exists(path("m.csv")));
  // Cut mid-row, as `head -c -25`.
  const std::string a = read(path("a.csv"));
  write("cut.csv", a.substr(0, a.size() - 25));
  expect_one_line(smarm("merge " + path("m.csv") + " " + path("cut.csv") + " " + path("c.csv")), 2,
                  path("cut.csv") + ":5: the last row is cut short");
  EXPECT_FALSE(fs::exists(path("m.csv")));
  // Another --set, another --metrics-from.
  ASSERT_EQ(smarm(mc + "--seed 5 --set plant.T_amb_C=30 --shard 2/2 --csv " + path("d.csv")).status,
            0);
  ASSERT_EQ(smarm(mc + "--seed 5 --metrics-from 0.2 --shard 2/2 --csv " + path("e.csv")).status, 0);
  for (const char* other : {"d.csv", "e.csv"}) {
    expect_one_line(smarm("merge " + path("m.csv") + " " + path("a.csv") + " " + path(other)), 2,
                    path(other) + ":2: from another sweep than " + path("a.csv"));
  }
  // Rows swapped.
  std::istringstream in(a);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), 5u);
  std::swap(lines[3], lines[4]);
  std::string swapped;
  for (const auto& l : lines) swapped += l + "\n";
  write("swapped.csv", swapped);
  expect_one_line(smarm("merge " + path("m.csv") + " " + path("swapped.csv") + " " + path("c.csv")),
                  2, path("swapped.csv") + ":5: run 0 after run 1 (rows out of order or repeated)");
  EXPECT_FALSE(fs::exists(path("m.csv")));
  ASSERT_EQ(smarm("merge " + path("m.csv") + " " + path("c.csv") + " " + path("a.csv")).status, 0);
  const Result whole = smarm(mc + "--seed 5 --csv " + path("whole.csv"));
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_EQ(read(path("m.csv")), read(path("whole.csv")));
}

// Case 8: merge called a shard with a blank line appended "interrupted" and a CRLF copy "not
// a shard"; both hold every row, whole, and merge into the same file.
TEST_F(CliTest, MergeReadsCrlfLineEndsAndBlankLinesAfterTheRows) {
  ASSERT_EQ(smarm(kSweep + "--shard 1/2 --csv " + path("a.csv")).status, 0);
  ASSERT_EQ(smarm(kSweep + "--shard 2/2 --csv " + path("b.csv")).status, 0);
  ASSERT_EQ(smarm(kSweep + "--csv " + path("whole.csv")).status, 0);
  write("blank.csv", read(path("a.csv")) + "\n");
  std::string crlf;
  std::istringstream in(read(path("b.csv")));
  for (std::string line; std::getline(in, line);) crlf += line + "\r\n";
  write("crlf.csv", crlf);
  const Result r =
      smarm("merge " + path("m.csv") + " " + path("blank.csv") + " " + path("crlf.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read(path("m.csv")), read(path("whole.csv")));
}

// Case 8: messages and small refusals of the sweep.
TEST_F(CliTest, SweepValuesBeyondTheNumbersAreRefusedOrWrittenExactly) {
  // A grid between huge values of both signs: three finite values, written exactly.
  const Result huge =
      smarm("sweep --preset step --set duration_s=0.2 --grid controller.K=1e308:-1e308:3 --csv " +
            path("huge.csv"));
  ASSERT_EQ(huge.status, 0) << huge.err;
  const std::string text = read(path("huge.csv"));
  EXPECT_EQ(text.find("got a string"), std::string::npos) << text;
  const auto rows = read_csv(path("huge.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1][0], "1e+308");
  EXPECT_EQ(rows[2][0], "0");
  EXPECT_EQ(rows[3][0], "-1e+308");
  // Draws that would overflow.
  expect_one_line(smarm("sweep --preset step --samples 2 --sample controller.K=normal:0:1e308"), 2,
                  "--sample controller.K=normal:0:1e308: controller.K: the draws would reach "
                  "infinity");
  // An empty --shard is not the whole sweep.
  expect_one_line(smarm(kSweep + "--shard '' --csv " + path("empty.csv")), 2, "--shard \"\"");
  EXPECT_FALSE(fs::exists(path("empty.csv")));
}

// Case 8: a --csv name of 234 characters or more failed: the temporary beside it added 22.
TEST_F(CliTest, ACsvNameAsLongAsTheFolderTakesIsWritten) {
  for (const std::size_t length : {234u, 255u}) {
    const std::string name = std::string(length - 4, 'n') + ".csv";
    const Result r = smarm(
        "sweep --preset step --set duration_s=0.2 --grid controller.K=1:2:2 --csv " + path(name));
    ASSERT_EQ(r.status, 0) << length << ": " << r.err;
    EXPECT_EQ(read_csv(path(name)).size(), 3u);
    // Nothing else beside it: no temporary left.
    std::size_t files = 0;
    for (const auto& f : fs::directory_iterator(dir_)) files += f.path().filename() != "stderr.txt";
    EXPECT_EQ(files, 1u);
    fs::remove(path(name));
  }
}

}  // namespace
}  // namespace smarm::cli_testing
