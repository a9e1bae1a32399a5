// `smarm rig` against `smarm rig-sim` over a pseudo-terminal (issue 29): a closed-loop step
// that tracks like the model alone, a log `smarm fit` fits, the watchdog, garbled lines, the
// loop's jitter, and S on Ctrl-C or SIGTERM. Real time: about 30 s in all (label rig).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/io/csv.hpp"
#include "tests/cli/cli_helpers.hpp"

namespace smarm::cli_testing {
namespace {

using namespace std::chrono_literals;

/// A smarm process in the background: its first line of standard output, and its end.
class Background {
 public:
  Background(const std::vector<std::string>& args, const std::string& err_file) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(err, 2);
      ::close(out[0]);
      std::vector<char*> argv{const_cast<char*>(SMARM_CLI)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(SMARM_CLI, argv.data());
      _exit(127);
    }
    ::close(out[1]);
    out_ = out[0];
  }
  ~Background() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  /// The first line it prints, within `timeout` ("" if none).
  std::string first_line(std::chrono::milliseconds timeout = 5000ms) {
    std::string line;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      char c;
      if (read(out_, &c, 1) != 1) break;
      if (c == '\n') return line;
      line += c;
    }
    return "";
  }
  void signal(int sig) const { kill(pid_, sig); }
  /// Its exit status (-1: killed by a signal).
  int wait() {
    int raw = 0;
    waitpid(pid_, &raw, 0);
    pid_ = -1;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> words;
  std::stringstream ss(text);
  for (std::string w; ss >> w;) words.push_back(w);
  return words;
}

/// The event lines of a rig-sim's --events file, as words.
std::vector<std::vector<std::string>> events_of(const std::string& file) {
  std::vector<std::vector<std::string>> lines;
  std::stringstream ss(read_file(file));
  for (std::string l; std::getline(ss, l);) lines.push_back(split(l));
  return lines;
}

double value_after(const std::string& word, const std::string& key) {
  return std::stod(word.substr(key.size()));
}

/// The rig scenario of the tests: a 20° step at 1 s under the adaptive law with gains that
/// keep the wire below the 150 °C safety limit (120 °C on the model).
const std::string kLaw =
    "--preset step --set controller.K=6.5 --set controller.Gamma=1.4 "
    "--set controller.anti_windup=false --set reference.amplitude_deg=20";

class RigCli : public CliTest {
 protected:
  /// A rig simulator on a new pty with the extra options; the device path in `device`.
  std::unique_ptr<Background> start_sim(const std::string& options, std::string& device) {
    std::vector<std::string> args =
        split("rig-sim --pty --preset step --events " + path("events.txt") + " " + options);
    auto sim = std::make_unique<Background>(args, path("sim.err"));
    device = sim->first_line();
    EXPECT_TRUE(device.starts_with("/dev/")) << device << read_file(path("sim.err"));
    return sim;
  }
};

// The test: a 20 s closed-loop step from the CLI against the simulator with a
// parameter offset and noise tracks within 1° RMS of the same controller on the model alone
// with the same offset (smarm run; measurement noise averages out of the comparison); the
// log reports the loop's jitter; `smarm fit` fits the log and recovers the offset.
TEST_F(RigCli, AClosedLoopStepTracksLikeTheModelAloneAndItsLogFits) {
  std::string dev;
  auto sim =
      start_sim("--offset plant.h0_W_per_m2K=30 --noise-deg 0.1 --noise-C 0.2 --seed 3", dev);
  const std::string log = path("rig.csv");
  const Result r =
      smarm("rig --port " + dev + " " + kLaw + " --duration 20 --csv " + log + " --json");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["end"], "finished");
  EXPECT_GE(j["samples"].get<long>(), 1995);
  EXPECT_EQ(j["garbled"].get<long>(), 0);
  EXPECT_TRUE(j["stop_sent"].get<bool>());
  // The loop runs at the rig's 100 Hz: its period's mean is 10 ms; the tail is what the
  // machine's load makes of it, reported, not bounded tightly here.
  EXPECT_NEAR(j["period_ms"]["mean"].get<double>(), 10.0, 0.5);
  EXPECT_GE(j["period_ms"]["p99"].get<double>(), 9.5);
  EXPECT_GE(j["period_ms"]["max"].get<double>(), j["period_ms"]["p99"].get<double>());
  EXPECT_NE(read_file(log).find("# period mean"), std::string::npos);

  // The same controller on the model alone with the same offset.
  const std::string alone = path("alone.csv");
  ASSERT_EQ(
      smarm("run " + kLaw + " --set plant.h0_W_per_m2K=30 --duration 20 --csv " + alone).status, 0);
  const CsvLog rig = read_csv_log_file(log);
  const CsvLog model = read_csv_log_file(alone);
  double sum = 0.0;
  std::size_t n = 0, m = 0;
  for (const Sample& s : rig.samples) {
    while (m + 1 < model.samples.size() && model.samples[m + 1].t_s <= s.t_s) ++m;
    if (m + 1 >= model.samples.size()) break;
    const Sample& a = model.samples[m];
    const Sample& b = model.samples[m + 1];
    const double theta =
        a.theta_deg + (b.theta_deg - a.theta_deg) * (s.t_s - a.t_s) / (b.t_s - a.t_s);
    sum += (s.theta_deg - theta) * (s.theta_deg - theta);
    ++n;
  }
  ASSERT_GT(n, 1900u);
  const double rms = std::sqrt(sum / static_cast<double>(n));
  EXPECT_LT(rms, 1.0) << "RMS of measured θ − model-alone θ over the run";
  std::printf("[ rig ] RMS(rig θ − model-alone θ) = %.3f deg over %zu samples\n", rms, n);
  // The twin (h0 = 20, the scenario's) differs from the rig (30): the difference is there.
  EXPECT_GT(j["rms_model_difference_deg"].get<double>(), 0.1);

  // The log fits: h0 back to about 30 from the scenario's 20.
  const Result f = smarm("fit " + log +
                         " --preset step --param plant.h0_W_per_m2K --fit-to "
                         "theta_deg:0.1,temperature_C:0.2 --json --jobs 1");
  ASSERT_EQ(f.status, 0) << f.err;
  const auto fit = nlohmann::json::parse(f.out);
  EXPECT_NEAR(fit["parameters"][0]["value"].get<double>(), 30.0, 3.0) << f.out;
  sim->signal(SIGTERM);
  EXPECT_EQ(sim->wait(), 0);
}

// The test: when the simulator stops streaming mid-run, the PC sends S within 200 ms
// of the last data line, measured by the simulator's clock.
TEST_F(RigCli, WhenTheRigStallsThePcSendsStopWithin200ms) {
  std::string dev;
  auto sim = start_sim("--stall-at 1.5", dev);
  const std::string log = path("rig.csv");
  const Result r = smarm("rig --port " + dev + " " + kLaw + " --duration 10 --csv " + log);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("no data from the rig"), std::string::npos) << r.err;
  EXPECT_NE(read_file(log).find("# end: stale"), std::string::npos);
  sim->signal(SIGTERM);
  EXPECT_EQ(sim->wait(), 0);
  bool stalled = false, stopped = false;
  for (const auto& e : events_of(path("events.txt"))) {
    if (e.size() >= 3 && e[2] == "stall") stalled = true;
    if (e.size() >= 4 && e[2] == "S" && stalled && !stopped) {
      stopped = true;
      const double at = std::stod(e[0]);
      const double last = value_after(e[3], "last_D=");
      EXPECT_GE(at - last, 0.11);
      EXPECT_LE(at - last, 0.200) << "S " << at << " s, last D " << last << " s";
    }
  }
  EXPECT_TRUE(stalled);
  EXPECT_TRUE(stopped) << read_file(path("events.txt"));
}

// The test: garbled lines are counted and ignored; each garbled or dropped line
// the simulator made before the run's last sample is one the run counts.
TEST_F(RigCli, GarbledAndDroppedLinesAreCountedAndIgnored) {
  std::string dev;
  auto sim = start_sim("--garble 0.08 --drop 0.04 --seed 11", dev);
  const std::string log = path("rig.csv");
  const Result r =
      smarm("rig --port " + dev + " " + kLaw + " --duration 3 --csv " + log + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  sim->signal(SIGTERM);
  EXPECT_EQ(sim->wait(), 0);
  const auto j = nlohmann::json::parse(r.out);
  const double last_ms = std::round(j["t_end_s"].get<double>() * 1000.0);
  long garbled = 0, dropped = 0;
  for (const auto& e : events_of(path("events.txt"))) {
    if (e.size() < 4 || (e[2] != "garble" && e[2] != "drop")) continue;
    if (value_after(e[3], "t_ms=") >= last_ms) continue;
    if (e[2] == "garble") ++garbled;
    if (e[2] == "drop") ++dropped;
  }
  ASSERT_GT(garbled, 5);
  ASSERT_GT(dropped, 2);
  EXPECT_EQ(j["garbled"].get<long>(), garbled);
  EXPECT_EQ(j["dropped"].get<long>(), garbled + dropped);  // a garbled sample is lost too
  EXPECT_EQ(j["end"], "finished");
  const CsvLog rows = read_csv_log_file(log);
  EXPECT_EQ(static_cast<long>(rows.samples.size()), j["samples"].get<long>());
}

// Ctrl-C and SIGTERM stop the rig with S and keep the log (exit 130).
TEST_F(RigCli, CtrlCAndSigtermSendStopAndKeepTheLog) {
  for (const int sig : {SIGINT, SIGTERM}) {
    std::string dev;
    auto sim = start_sim("", dev);
    const std::string log = path("rig.csv");
    Background rig(split("rig --port " + dev + " " + kLaw + " --duration 30 --csv " + log),
                   path("rig.err"));
    std::this_thread::sleep_for(1500ms);
    rig.signal(sig);
    EXPECT_EQ(rig.wait(), 130) << read_file(path("rig.err"));
    sim->signal(SIGTERM);
    EXPECT_EQ(sim->wait(), 0);
    const std::string text = read_file(log);
    EXPECT_NE(text.find("# end: stopped"), std::string::npos) << sig;
    EXPECT_GT(read_csv_log_file(log).samples.size(), 50u) << sig;
    int stops = 0;
    for (const auto& e : events_of(path("events.txt")))
      if (e.size() >= 3 && e[2] == "S") ++stops;
    EXPECT_EQ(stops, 1) << sig;
  }
}

TEST_F(RigCli, BadOptionsAreOneLineNamingThem) {
  expect_one_line(smarm("rig --port /nonexistent/tty " + kLaw + " --csv " + path("x.csv")), 2,
                  "/nonexistent/tty: cannot open");
  expect_one_line(smarm("rig --port /dev/null --csv " + path("x.csv")), 2, "--preset");
  expect_one_line(smarm("rig-sim --pty --drop 2"), 2, "--drop");
  expect_one_line(smarm("rig-sim --pty --noise-deg x"), 2, "--noise-deg x");
  expect_one_line(smarm("rig-sim"), 2, "--pty or --port");
  expect_one_line(smarm("rig --port /dev/null " + kLaw + " --watchdog-ms 5 --csv " + path("x.csv")),
                  2, "--watchdog-ms");
  EXPECT_FALSE(std::filesystem::exists(path("x.csv")));
}

}  // namespace
}  // namespace smarm::cli_testing
