// Running the smarm binary from a test: its output, status and files in a scratch folder.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace smarm::cli_testing {

namespace fs = std::filesystem;

#ifdef SMARM_CLI_HAS_FIGURES
constexpr bool kHasFigures = true;
#else
constexpr bool kHasFigures = false;  // built with SMARM_BUILD_GUI=OFF
#endif

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs smarm with the arguments (a shell-quoted string) and captures both streams; stderr
// goes through a file in `scratch`. `prefix` goes before the command (e.g. "timeout ...").
inline Result run_smarm_with_prefix(const std::string& prefix, const std::string& args,
                                    const fs::path& scratch) {
  const fs::path err_file = scratch / "stderr.txt";
  const std::string cmd = prefix + std::string(SMARM_CLI) + " " + args + " 2>" + err_file.string();
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  in.close();
  fs::remove(err_file);
  return r;
}

inline Result run_smarm(const std::string& args, const fs::path& scratch) {
  return run_smarm_with_prefix("", args, scratch);
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // Named by the process too: another build's tests may run at once on this machine.
    dir_ = fs::temp_directory_path() / ("smarm_" + std::string(info->test_suite_name()) + "_" +
                                        info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  Result smarm(const std::string& args) const { return run_smarm(args, dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  // A failure prints exactly one line naming what was wrong.
  static void expect_one_line(const Result& r, int status, const std::string& needle) {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "'" << needle << "' not in: " << r.err;
  }
  fs::path dir_;
};

inline std::vector<std::vector<std::string>> read_csv(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

inline std::string head(const std::string& file, std::size_t n) {
  std::ifstream in(file, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

/// The whole of a file's bytes.
inline std::string read_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace smarm::cli_testing
