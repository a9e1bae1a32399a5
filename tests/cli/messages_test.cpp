// What smarm's main() prints for input it cannot use (issue 30 §8): a word that is no
// command, a key with a NUL byte (printed whole, escaped), a log a spreadsheet saved with a
// byte order mark.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_helpers.hpp"

namespace {

using namespace smarm::cli_testing;

TEST_F(CliTest, AnUnknownCommandIsNamedWithTheCommandsThereAre) {
  expect_one_line(smarm("bogus"), 2,
                  "smarm: unknown command 'bogus' (commands: run, presets, paper, compare, "
                  "replay, sweep, merge, fit, rig, rig-sim; smarm --help)");
  // A stranger's word is quoted short.
  const Result long_word = smarm(std::string(5000, 'x'));
  expect_one_line(long_word, 2, "smarm: unknown command 'xxxx");
  EXPECT_LT(long_word.err.size(), 200u);
  // The commands and options still parse as before.
  EXPECT_EQ(smarm("presets").status, 0);
  // With no command at all, the same list.
  expect_one_line(smarm(""), 2,
                  "subcommand is required (commands: run, presets, paper, compare, replay, "
                  "sweep, merge, fit, rig, rig-sim; smarm --help)");
  expect_one_line(smarm("run --bogus"), 2, "--bogus (see smarm --help)");
}

TEST_F(CliTest, AKeyWithANulByteIsPrintedWholeAndEscaped) {
  write("nul.json", R"({"plant": {"T_amb_\u0000evil": 1}})");
  const Result r = smarm("run " + path("nul.json"));
  expect_one_line(r, 2, "plant.T_amb_\\x00evil: unknown key");
  EXPECT_EQ(r.err.find('\0'), std::string::npos);
}

TEST_F(CliTest, ReplayReadsALogWithAByteOrderMark) {
  if (!kHasFigures) GTEST_SKIP() << "smarm was built without the workbench (no figures)";
  ASSERT_EQ(smarm("run --preset step --duration 2 --csv " + path("run.csv")).status, 0);
  std::ifstream in(path("run.csv"), std::ios::binary);
  std::stringstream log;
  log << in.rdbuf();
  write("bom.csv", "\xEF\xBB\xBF" + log.str());
  const Result r = smarm("replay " + path("bom.csv") + " --svg " + path("bom.svg"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(head(path("bom.svg"), 200).find("<svg"), std::string::npos);
}

}  // namespace
