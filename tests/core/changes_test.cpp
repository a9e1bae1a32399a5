// The changes sidecar (docs/model.md §8): what the workbench writes beside an exported log
// reads back as it was, quotes and all, and a damaged file names its line.
#include "core/io/changes.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace smarm {
namespace {

TEST(Changes, TheSidecarReadsBackAsWritten) {
  const std::vector<ChangeMarker> markers = {{12.34, "K 10 → 5"},
                                             {0.1 + 0.2, "θ_d offset 30 → 45°, period 60 → 20 s"},
                                             {100.0, "a \"quoted\" label, with a comma"}};
  std::stringstream io;
  write_changes_csv(io, markers);
  EXPECT_EQ(io.str().substr(0, 11), "t_s,change\n");
  EXPECT_NE(io.str().find("\"a \"\"quoted\"\" label, with a comma\""), std::string::npos);
  EXPECT_EQ(read_changes_csv(io, "x.changes.csv"), markers);  // times exactly, too
}

TEST(Changes, TheSidecarIsNamedAfterTheLog) {
  EXPECT_EQ(changes_sidecar_path("out/run.csv"), "out/run.changes.csv");
  EXPECT_EQ(changes_sidecar_path("log"), "log.changes.csv");
}

TEST(Changes, ADamagedSidecarNamesItsLine) {
  auto error_of = [](const std::string& text) {
    std::istringstream in(text);
    try {
      read_changes_csv(in, "run.changes.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(""), "run.changes.csv:0: empty file");
  EXPECT_EQ(error_of("time,what\n"), "run.changes.csv:1: expected the header t_s,change");
  EXPECT_EQ(error_of("t_s,change\nabc,\"K\"\n"), "run.changes.csv:2: t_s is not a number");
  EXPECT_EQ(error_of("t_s,change\n1,K\n"), "run.changes.csv:2: the change must be quoted");
  EXPECT_EQ(error_of("t_s,change\n1,\"a\"b\"\n"),
            "run.changes.csv:2: a quote inside the change must be doubled");
}

}  // namespace
}  // namespace smarm
