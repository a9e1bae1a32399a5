// smarm against a careless or hostile user: outputs are never destroyed or left half-written,
// nothing is left behind, special and huge files are refused at once, and every bad value
// gets one line naming it (docs/model.md §8).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include <cstdlib>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/cli_helpers.hpp"

namespace {

using namespace smarm::cli_testing;

class CliRobustness : public CliTest {
 protected:
  // Nothing but the files the test itself names may be in the scratch folder.
  void expect_only(const std::vector<std::string>& names) const {
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        ADD_FAILURE() << "left behind: " << name;
      }
    }
  }
  static std::string slurp(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
};

// A full disk: every output fails loudly (status 2), keeps the old file and leaves no
// temporary. /dev/full as standard output stands for the disk; a folder with a tiny quota
// would need root mounts.
TEST_F(CliRobustness, AFullStandardOutputIsAFailureNotASuccess) {
  for (const std::string& args :
       {std::string("sweep --preset step --set duration_s=1 --grid controller.K=1:2:2"),
        std::string("run --preset step --duration 1 --json"),
        std::string("run --preset step --duration 1"), std::string("presets"),
        std::string("run --preset step --duration 1 --csv -")}) {
    const Result r = smarm(args + " > /dev/full");
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << args << ": " << r.err;
  }
}

// A real full disk: a 64 KiB tmpfs, where mounting is allowed (root); skipped elsewhere.
TEST_F(CliRobustness, AFullDiskKeepsTheOldFilesAndLeavesNoTemporary) {
  const std::string disk = path("disk");
  fs::create_directory(disk);
  const std::string mount = "mount -t tmpfs -o size=64k tmpfs " + disk + " 2>/dev/null";
  if (geteuid() != 0 || std::system(mount.c_str()) != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): no full disk to test on";
  }
  struct Unmount {
    std::string dir;
    ~Unmount() { (void)!std::system(("umount " + dir).c_str()); }
  } unmount{disk};
  std::vector<std::string> outputs = {"--csv " + disk + "/log.csv"};
  if (kHasFigures) {
    outputs.push_back("--svg " + disk + "/f.svg");
    outputs.push_back("--pdf " + disk + "/f.pdf");
    outputs.push_back("--png " + disk + "/f.png --size 4000x4000");
  }
  for (const std::string& out : outputs) {
    const std::string file = out.substr(out.find(' ') + 1, out.find(' ', 6) - out.find(' ') - 1);
    write("disk/" + fs::path(file).filename().string(), "good\n");
    const Result r = smarm("run --preset paper-tracking --duration 120 " + out);
    expect_one_line(r, 2, "No space left on device");
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
    EXPECT_EQ(slurp(file), "good\n") << out;
    for (const auto& entry : fs::directory_iterator(disk)) {
      EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
          << out << " left " << entry.path();
    }
  }
}

TEST_F(CliRobustness, AFailedFigureOrCsvKeepsTheOldFileAndLeavesNoTemporary) {
  write("good.csv", "precious\n");
  chmod(path("good.csv").c_str(), 0600);
  // A solver failure after the outputs were opened.
  const Result r = smarm("run --preset paper-tracking --set solver.max_steps=3 --csv " +
                         path("good.csv") + (kHasFigures ? " --svg " + path("f.svg") : ""));
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(slurp(path("good.csv")), "precious\n");
  expect_only({"good.csv"});
  // A bad value found after the outputs were opened (a metrics window past the end).
  EXPECT_EQ(
      smarm("run --preset step --duration 5 --metrics-from 9 --csv " + path("good.csv")).status, 2);
  expect_only({"good.csv"});
  if (kHasFigures) {
    // A figure path that is a folder is found before the run, not after it.
    fs::create_directory(path("dir.png"));
    const Result f = smarm("run --preset paper-tracking --csv " + path("good.csv") + " --png " +
                           path("dir.png"));
    expect_one_line(f, 2, "is a folder");
    EXPECT_EQ(slurp(path("good.csv")), "precious\n");
    expect_only({"good.csv", "dir.png"});
  }
}

TEST_F(CliRobustness, ReplacingAFileKeepsItsPermissionBits) {
  write("log.csv", "old\n");
  ASSERT_EQ(chmod(path("log.csv").c_str(), 0600), 0);
  ASSERT_EQ(smarm("run --preset step --duration 1 --csv " + path("log.csv")).status, 0);
  struct stat st {};
  ASSERT_EQ(stat(path("log.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(read_csv(path("log.csv")).size(), 102u);
  // A new file gets the usual 0666 less the umask, not a temporary's 0600.
  const mode_t mask = umask(022);
  umask(mask);
  ASSERT_EQ(smarm("run --preset step --duration 1 --csv " + path("new.csv")).status, 0);
  ASSERT_EQ(stat(path("new.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0666u & ~mask);
}

TEST_F(CliRobustness, APlantedLinkAtATemporaryNameIsNeverFollowed) {
  // Whatever names an attacker plants beside the target, the write goes to the target only.
  write("victim.txt", "do not touch\n");
  for (int i = 0; i < 50; ++i) {
    fs::create_symlink(path("victim.txt"), path(".out.csv.tmp" + std::to_string(i)));
    fs::create_symlink(path("victim.txt"), path(".out.csv.tmp-" + std::to_string(i)));
  }
  ASSERT_EQ(smarm("run --preset step --duration 1 --csv " + path("out.csv")).status, 0);
  EXPECT_EQ(slurp(path("victim.txt")), "do not touch\n");
  EXPECT_EQ(read_csv(path("out.csv")).size(), 102u);
}

TEST_F(CliRobustness, ConcurrentRunsWritingOneFileDoNotFailEachOther) {
  const std::string target = path(kHasFigures ? "same.svg" : "same.csv");
  const std::string option = kHasFigures ? " --svg " : " --csv ";
  std::vector<std::thread> runs;
  std::vector<int> status(6, -1);
  for (std::size_t i = 0; i < status.size(); ++i) {
    fs::create_directory(dir_ / ("err" + std::to_string(i)));
    runs.emplace_back([&, i] {
      status[i] = run_smarm("run --preset step --duration 5" + option + target + " > /dev/null",
                            dir_ / ("err" + std::to_string(i)))
                      .status;
    });
  }
  for (auto& t : runs) t.join();
  for (int s : status) EXPECT_EQ(s, 0);
  EXPECT_GT(fs::file_size(target), 1000u);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "left behind: " << name;
  }
}

TEST_F(CliRobustness, SignalsLeaveNoTemporary) {
  for (const char* sig : {"INT", "TERM", "HUP"}) {
    const Result r = run_smarm_with_prefix(
        std::string("timeout -s ") + sig + " 1 ",
        "run --preset paper-tracking --duration 200000 --csv " + path("big.csv"), dir_);
    EXPECT_NE(r.status, 0) << sig;
    expect_only({});
  }
}

TEST_F(CliRobustness, StandardOutputAndEmptyNames) {
  const Result r = smarm("run --preset step --duration 1 --csv - --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("t_s,theta_deg", 0), 0u) << "the samples go to standard output";
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 102);
  EXPECT_EQ(nlohmann::json::parse(r.err)["samples"], 101) << "and the summary to stderr";
  EXPECT_FALSE(fs::exists("-"));
  expect_one_line(smarm("run --preset step --csv ''"), 2, "empty file name");
}

TEST_F(CliRobustness, SpecialAndHugeFilesAreRefusedAtOnce) {
  expect_one_line(smarm("run /dev/zero"), 2, "not a regular file");
  if (kHasFigures) {  // replay renders figures only
    expect_one_line(smarm("replay /dev/zero --svg " + path("x.svg")), 2, "not a regular file");
  }
  expect_one_line(
      smarm("run --preset step --set reference.type=table --set reference.file=/dev/zero"), 2,
      "not a regular file");
  // Sparse files: no disk used, but gigabytes long.
  auto sparse = [&](const std::string& name, off_t size) {
    write(name, "");
    EXPECT_EQ(truncate(path(name).c_str(), size), 0);
  };
  sparse("huge.json", off_t{1} << 30);
  expect_one_line(smarm("run " + path("huge.json")), 2, "larger than 16 MiB");
  sparse("huge.csv", off_t{1} << 30);
  if (kHasFigures) {
    const Result log = run_smarm_with_prefix(
        "timeout 20 ", "replay " + path("huge.csv") + " --svg " + path("x.svg"), dir_);
    expect_one_line(log, 2, "not a CSV");
  }
  write("s.json", R"({"reference": {"type": "table", "file": "big.csv"}})");
  sparse("big.csv", off_t{1} << 30);
  expect_one_line(smarm("run " + path("s.json")), 2, "larger than 64 MiB");
  expect_only({"huge.json", "huge.csv", "s.json", "big.csv"});
}

TEST_F(CliRobustness, ATableFileResolvesBesideItsScenarioAndIsNeverQuoted) {
  fs::create_directory(path("sub"));
  write("sub/points.csv", "time_s,deg\n0,0\n5,20\n");
  write("sub/s.json", R"({"duration_s": 6, "reference": {"type": "table", "file": "points.csv"}})");
  // From another working folder: the table is found beside the scenario, not in the cwd.
  const Result ok = smarm("run " + path("sub/s.json") + " --json");
  ASSERT_EQ(ok.status, 0) << ok.err;
  write("secret.txt", "password=hunter2\nmore secrets\n");
  write("evil.json", R"({"reference": {"type": "table", "file": "secret.txt"}})");
  const Result r = smarm("run " + path("evil.json"));
  expect_one_line(r, 2, "line 2: expected 'time_s,value'");  // line 1 passes for a header
  EXPECT_EQ(r.err.find("hunter2"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("secrets"), std::string::npos) << r.err;
}

TEST_F(CliRobustness, AbsurdlyFastSignalsAreRefusedUpFront) {
  expect_one_line(
      smarm("run --preset step --set reference.type=square --set reference.period_s=1e-9"), 2,
      "reference.period_s: must be at least 0.001 s");
  expect_one_line(
      smarm("run --preset step --set reference.type=ramp --set reference.rise_time_s=0"), 2,
      "rise_time_s");
  expect_one_line(smarm("run --preset paper-hysteresis --set controller.voltage.period_s=1e-5"), 2,
                  "controller.voltage.period_s");
}

TEST_F(CliRobustness, TensOfThousandsOfJobsAreCapped) {
  const Result r = smarm(
      "sweep --preset step --set duration_s=1 --grid controller.K=1:2:2 "
      "--jobs 50000 --csv " +
      path("s.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("using 256"), std::string::npos) << r.err;
  EXPECT_EQ(read_csv(path("s.csv")).size(), 3u);
  expect_one_line(smarm("sweep --preset step --grid controller.K=1:2:2 --jobs -3"), 2, "--jobs -3");
}

TEST_F(CliRobustness, ALowerStopAboveZeroStartsTheArmOnTheStop) {
  const Result r =
      smarm("run --preset step --duration 5 --set plant.theta_min_deg=20 --csv " + path("s.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(path("s.csv"));
  double fastest = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double theta = std::stod(rows[i][1]);
    EXPECT_GT(theta, 19.5) << "through the stop at t = " << rows[i][0];
    fastest = std::max(fastest, std::abs(std::stod(rows[i][7])));
  }
  EXPECT_LT(fastest, 100.0) << "deg/s: flung out of the stop";
}

TEST_F(CliRobustness, ALogWrittenAlwaysReplays) {
  // 0.1 + 0.2 = 0.30000000000000004: the end of the run is the grid sample at 0.3.
  ASSERT_EQ(smarm("run --preset step --duration 0.30000000000000004 --csv " + path("a.csv")).status,
            0);
  const auto rows = read_csv(path("a.csv"));
  ASSERT_EQ(rows.size(), 32u);
  EXPECT_NE(rows[30][0], rows[31][0]);
  // An end off the grid by less than the CSV's 10 digits of values still gets its own time.
  ASSERT_EQ(smarm("run --preset step --duration 0.30000001 --csv " + path("b.csv")).status, 0);
  if (kHasFigures) {
    for (const char* log : {"a.csv", "b.csv"}) {
      const Result r = smarm("replay " + path(log) + " --svg " + path("r.svg"));
      EXPECT_EQ(r.status, 0) << log << ": " << r.err;
    }
  }
}

TEST_F(CliRobustness, EveryBadValueIsNamed) {
  expect_one_line(smarm("run --preset step --duration nan"), 2, "--duration nan");
  expect_one_line(smarm("run --preset step --duration 0.1+0.2"), 2, "--duration 0.1+0.2");
  expect_one_line(smarm("run --preset step --metrics-from 1e"), 2, "--metrics-from 1e");
  expect_one_line(smarm("run --preset step --set solver.max_steps=18446744073709551615"), 2,
                  "got 18446744073709551615");
  expect_one_line(smarm("run --preset step --set solver.max_steps=2.5"), 2, "whole number");
  EXPECT_EQ(smarm("run --preset step --duration 1 --set solver.max_steps=1e5").status, 0);
  // A string key takes "nan" as the string it is; a number key names the type it wanted.
  const Result named = smarm("run --preset step --duration 1 --json --set name=nan");
  ASSERT_EQ(named.status, 0) << named.err;
  EXPECT_EQ(nlohmann::json::parse(named.out)["scenario"], "nan");
  expect_one_line(smarm("run --preset step --set controller.K=nan"), 2, "must be a number");
  expect_one_line(smarm("run --preset step --set controller.K=1e999"), 2, "out of range");
  // Invalid UTF-8 in a name is refused before anything is written.
  const Result utf8 =
      smarm("run --preset step --json --set \"name=$(printf 'a\\377')\" --csv " + path("u.csv"));
  expect_one_line(utf8, 2, "name: is not valid UTF-8");
  write("bad.json", "{\"name\": \"a\xff\"}");
  const Result file = smarm("run " + path("bad.json") + " --json --csv " + path("u.csv"));
  expect_one_line(file, 2, "bad.json:1:");
  EXPECT_NE(file.err.find("\\xFF"), std::string::npos) << "the byte is shown, escaped";
  expect_only({"bad.json"});
}

}  // namespace

namespace {

using namespace smarm::cli_testing;

// smarm links no Qt, no OpenSceneGraph and no OpenGL: it runs where they are not installed,
// and loads the plotting plug-in only when a figure is asked for (core/io/figure_plugin.hpp).
TEST_F(CliTest, TheHeadlessToolLoadsNoGraphicsLibraries) {
  FILE* pipe = popen(("ldd " + std::string(SMARM_CLI)).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string libs;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) libs += buf.data();
  pclose(pipe);
  ASSERT_FALSE(libs.empty());
  for (const char* lib : {"libosg", "libGL", "libOpenGL", "libQt5", "libqwt"}) {
    EXPECT_EQ(libs.find(lib), std::string::npos) << lib << " in:\n" << libs;
  }
  // Without the plug-in, a figure is refused before the run, with the reason.
  const Result r = run_smarm_with_prefix("SMARM_FIGURE_PLUGIN=" + path("none.so") + " ",
                                         "run --preset step --png " + path("f.png"), dir_);
  expect_one_line(r, 2, "plotting plug-in");
  EXPECT_FALSE(fs::exists(path("f.png")));
}

}  // namespace
