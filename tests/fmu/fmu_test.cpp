// The FMU made by `smarm fmu`, through a dlopen host (tests/fmu/fmu_host.hpp) as an FMI tool
// uses it, against `smarm run --csv` of the same scenario: the CLI's own output is the
// independent reference, since the FMU must be that run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/fmu/fmu_resources.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "tests/fmu/fmu_host.hpp"

namespace smarm::test {
namespace {

namespace fs = std::filesystem;

// The scenario of every case: the paper's gains on a step (they limit-cycle: saturations,
// the end stop and the phase model's branch changes are events in every second of it).
constexpr const char* kScenario = "--preset step --duration 20";

struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

Csv run_csv(const fs::path& dir, const std::string& args) {
  const fs::path csv = dir / "run.csv";
  const Shell r = shell(std::string(SMARM_CLI) + " run " + args + " --csv " + quoted(csv));
  if (r.status != 0) throw std::runtime_error("smarm run failed: " + r.out);
  Csv out;
  std::istringstream in(read_text(csv));
  std::string line;
  std::getline(in, line);
  out.columns = cells(line);
  while (std::getline(in, line)) out.rows.push_back(cells(line));
  return out;
}

// As the CSV writes a value (core/io/csv.cpp: ten significant digits).
std::string csv_text(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

class FmuTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ =
        new fs::path(fs::temp_directory_path() / ("smarm-fmu-test-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    controller_ = new FmuHost(*dir_, "arm", kScenario);
    plant_ = new FmuHost(*dir_, "plant", std::string(kScenario) + " --plant-only");
    run_ = new Csv(run_csv(*dir_, kScenario));
  }
  static void TearDownTestSuite() {
    delete controller_;
    delete plant_;
    delete run_;
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
  static FmuHost* controller_;
  static FmuHost* plant_;
  static Csv* run_;
};
fs::path* FmuTest::dir_ = nullptr;
FmuHost* FmuTest::controller_ = nullptr;
FmuHost* FmuTest::plant_ = nullptr;
Csv* FmuTest::run_ = nullptr;

// The outputs compared with the run, by the CSV's column.
const std::pair<const char*, const char*> kCompared[] = {
    {"theta_deg", "theta_deg"},         {"omega_deg_s", "omega_deg_s"},
    {"temperature_C", "temperature_C"}, {"martensite", "martensite"},
    {"stress_MPa", "stress_MPa"},       {"applied_voltage_V", "voltage_V"},
    {"command_V", "command_V"},         {"controller.beta_hat", "beta_hat"},
};

// Checks the instance's outputs now against the run's row k, as the CSV writes them.
void expect_row(Instance& fmu, const Csv& run, std::size_t k) {
  for (const auto& [variable, column] : kCompared) {
    ASSERT_EQ(csv_text(fmu.real(variable)), run.rows[k][run.column(column)])
        << variable << " at t = " << run.rows[k][0] << " s";
  }
}

TEST_F(FmuTest, FixedStepsWithTheControllerInsideAreTheRunBitForBit) {
  const FmuHost& h = *controller_;
  Instance fmu(h);
  // The sequence of an importer that gives every input its start value: the reference input
  // at its start leaves the scenario's own reference.
  ASSERT_EQ(h.fn<decltype(fmi2SetupExperiment)>("fmi2SetupExperiment")(fmu.c(), fmi2False, 0, 0,
                                                                       fmi2True, 20.0),
            fmi2OK);
  ASSERT_EQ(fmu.set_real("reference_deg", 0.0), fmi2OK) << fmu.log().last();
  ASSERT_EQ(h.fn<decltype(fmi2EnterInitializationMode)>("fmi2EnterInitializationMode")(fmu.c()),
            fmi2OK);
  ASSERT_EQ(fmu.set_real("reference_deg", 0.0), fmi2OK) << fmu.log().last();
  ASSERT_EQ(h.fn<decltype(fmi2ExitInitializationMode)>("fmi2ExitInitializationMode")(fmu.c()),
            fmi2OK);
  expect_row(fmu, *run_, 0);
  // The in-process run of the same scenario: the doubles themselves, not only ten digits.
  Scenario s = load_preset("step");
  s.duration_s = 20;
  Simulator sim(s);
  const std::vector<Sample> samples = sim.run_to_end();
  double t = 0;
  for (std::size_t k = 1; k < run_->rows.size(); ++k) {
    ASSERT_EQ(fmu.step(t, 0.01), fmi2OK) << fmu.log().last();
    t += 0.01;
    expect_row(fmu, *run_, k);
    ASSERT_EQ(fmu.real("theta_deg"), samples[k].theta_deg) << "t = " << samples[k].t_s;
    ASSERT_EQ(fmu.real("temperature_C"), samples[k].temperature_C);
    ASSERT_EQ(fmu.real("controller.beta_hat"), samples[k].controller_state[0]);
  }
}

TEST_F(FmuTest, TheReferenceInputDrivesTheController) {
  Instance fmu(*controller_);
  fmu.initialize();
  // 15° held from t = 0 on instead of the scenario's step to 30° at 1 s: the run of the
  // scenario with a constant reference of 15°.
  const Csv run =
      run_csv(*dir_, std::string(kScenario) +
                         " --set reference.type=constant --set reference.offset_deg=15");
  double t = 0;
  for (std::size_t k = 1; k < run.rows.size(); ++k, t += 0.01) {
    ASSERT_EQ(fmu.set_real("reference_deg", 15.0), fmi2OK) << fmu.log().last();
    ASSERT_EQ(fmu.step(t, 0.01), fmi2OK) << fmu.log().last();
    expect_row(fmu, run, k);
  }
  EXPECT_NEAR(fmu.real("theta_ref_deg"), 15.0, 1e-12);
}

TEST_F(FmuTest, VariableStepsGiveTheSameRunAtTheOutputGrid) {
  Instance fmu(*controller_);
  fmu.initialize();
  // Steps of every size: on the grid, off it (two steps of 13 ms and 7 ms meet it again), and
  // long ones holding hundreds of events.
  const int pattern_ms[] = {10, 13, 7, 250, 1, 9, 40, 1000, 3, 17, 80, 2000, 500};
  int t_ms = 0;
  double t = 0;
  std::size_t i = 0, compared = 0;
  while (t_ms < 20000) {
    const int h = std::min(pattern_ms[i++ % std::size(pattern_ms)], 20000 - t_ms);
    ASSERT_EQ(fmu.step(t, h / 1000.0), fmi2OK) << fmu.log().last();
    t += h / 1000.0;
    t_ms += h;
    if (t_ms % 10 == 0) {
      expect_row(fmu, *run_, static_cast<std::size_t>(t_ms / 10));
      ++compared;
    }
  }
  EXPECT_GT(compared, 40u);
}

// The plant alone, fed the voltage of `smarm run ARGS` held over each step of `step_s` (the
// run's output interval): the RMS of θ's difference to the run's, degrees.
double plant_only_rms(const fs::path& dir, const std::string& name, const std::string& args,
                      double step_s) {
  FmuHost h(dir, name, args + " --plant-only");
  const Csv run = run_csv(dir, args);
  Instance fmu(h);
  fmu.initialize();
  const std::size_t V = run.column("voltage_V"), theta = run.column("theta_deg");
  double sum = 0, t = 0;
  for (std::size_t k = 0; k + 1 < run.rows.size(); ++k) {
    // The run's voltage at the step's start, held over it (zero-order hold).
    if (fmu.set_real("voltage_V", std::stod(run.rows[k][V])) != fmi2OK ||
        fmu.step(t, step_s) != fmi2OK) {
      throw std::runtime_error(fmu.log().last());
    }
    t += step_s;
    const double d = fmu.real("theta_deg") - std::stod(run.rows[k + 1][theta]);
    sum += d * d;
  }
  // And it moved: a plant that ignored its input would be far off anyway.
  EXPECT_GT(std::abs(fmu.real("stress_MPa")), 1.0);
  return std::sqrt(sum / static_cast<double>(run.rows.size() - 1));
}

TEST_F(FmuTest, ThePlantAloneFedTheRunsVoltageFollowsTheRun) {
  // The paper's open-loop hysteresis (Fig. 4), through both transformations twice, its
  // voltage held over 10 ms steps: 0.0072° RMS.
  EXPECT_LT(plant_only_rms(*dir_, "hysteresis", "--preset paper-hysteresis --duration 240", 0.01),
            0.01);
  // The closed loop's limit cycle switches between the voltage limits inside a step: a hold
  // must be as fine as the switching it reproduces. Sampled at 1 kHz, 1 ms steps: 0.0042° RMS
  // (10 ms steps of the 100 Hz run miss the switches inside them: 0.042°).
  EXPECT_LT(plant_only_rms(*dir_, "limit-cycle",
                           std::string(kScenario) + " --set output_rate_hz=1000", 0.001),
            0.01);
}

// Runs `fmu` in 10 ms steps from t0 to t1, returning θ, T and β̂ at each point.
std::vector<double> trace(Instance& fmu, double t0, double t1) {
  std::vector<double> out;
  for (double t = t0; t < t1 - 1e-9; t += 0.01) {
    if (fmu.step(t, 0.01) != fmi2OK) throw std::runtime_error(fmu.log().last());
    for (const char* v : {"theta_deg", "temperature_C", "controller.beta_hat", "stress_MPa"})
      out.push_back(fmu.real(v));
  }
  return out;
}

TEST_F(FmuTest, ASavedStateRestoredAndContinuedIsTheUninterruptedRun) {
  const FmuHost& h = *controller_;
  auto get_state = h.fn<decltype(fmi2GetFMUstate)>("fmi2GetFMUstate");
  auto set_state = h.fn<decltype(fmi2SetFMUstate)>("fmi2SetFMUstate");
  auto free_state = h.fn<decltype(fmi2FreeFMUstate)>("fmi2FreeFMUstate");
  auto size_of = h.fn<decltype(fmi2SerializedFMUstateSize)>("fmi2SerializedFMUstateSize");
  auto serialize = h.fn<decltype(fmi2SerializeFMUstate)>("fmi2SerializeFMUstate");
  auto deserialize = h.fn<decltype(fmi2DeSerializeFMUstate)>("fmi2DeSerializeFMUstate");
  Instance fmu(h);
  fmu.initialize();
  // Live changes before the snapshot, so that the state is more than the scenario and a time:
  // a gain at 2 s, the reference input from 4 s on.
  trace(fmu, 0, 2);
  ASSERT_EQ(fmu.set_real("controller.K", 4.0), fmi2OK) << fmu.log().last();
  trace(fmu, 2, 4);
  ASSERT_EQ(fmu.set_real("reference_deg", 20.0), fmi2OK) << fmu.log().last();
  trace(fmu, 4, 7);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(get_state(fmu.c(), &state), fmi2OK) << fmu.log().last();
  std::size_t size = 0;
  ASSERT_EQ(size_of(fmu.c(), state, &size), fmi2OK);
  std::vector<char> bytes(size);
  ASSERT_EQ(serialize(fmu.c(), state, bytes.data(), size), fmi2OK) << fmu.log().last();
  const std::vector<double> uninterrupted = trace(fmu, 7, 12);

  ASSERT_EQ(set_state(fmu.c(), state), fmi2OK) << fmu.log().last();
  EXPECT_EQ(fmu.real("controller.K"), 4.0);
  EXPECT_EQ(fmu.real("reference_deg"), 20.0);
  EXPECT_EQ(trace(fmu, 7, 12), uninterrupted) << "restored in the same instance";

  // Serialized, and put into another instance that never ran.
  Instance other(h, "other");
  fmi2FMUstate copy = nullptr;
  ASSERT_EQ(deserialize(other.c(), bytes.data(), bytes.size(), &copy), fmi2OK)
      << other.log().last();
  ASSERT_EQ(set_state(other.c(), copy), fmi2OK) << other.log().last();
  EXPECT_EQ(trace(other, 7, 12), uninterrupted) << "deserialized into another instance";
  // Without the live changes the run would be another: the check can tell.
  Instance plain(h, "plain");
  plain.initialize();
  trace(plain, 0, 7);
  EXPECT_NE(trace(plain, 7, 12), uninterrupted);

  EXPECT_EQ(free_state(fmu.c(), &state), fmi2OK);
  EXPECT_EQ(state, nullptr);
  EXPECT_EQ(free_state(other.c(), &copy), fmi2OK);
  // Bytes that are no state are refused with a message; so is a state whose journal holds
  // what no run could have made (a branch rule beyond the two there are, a change of an
  // output), which the replay would otherwise meet.
  fmi2FMUstate junk = nullptr;
  EXPECT_EQ(deserialize(other.c(), "{}", 2, &junk), fmi2Error);
  EXPECT_EQ(junk, nullptr);
  EXPECT_NE(other.log().last().find("fmi2DeSerializeFMUstate"), std::string::npos);
  const std::string text(bytes.begin(), bytes.end());
  const auto change = text.find("[2000,4.0]");
  ASSERT_NE(change, std::string::npos) << text.substr(0, 200);
  for (const char* forged : {"[1101,7.0]", "[1,4.0]", "[2000,-1]"}) {
    const std::string bad = text.substr(0, change) + forged + text.substr(change + 10);
    EXPECT_EQ(deserialize(other.c(), bad.data(), bad.size(), &junk), fmi2Error) << forged;
    EXPECT_EQ(junk, nullptr);
    EXPECT_NE(other.log().last().find("fmi2DeSerializeFMUstate"), std::string::npos);
  }
}

TEST_F(FmuTest, TwoInstancesInOneProcessAreIndependent) {
  Instance a(*controller_, "a"), b(*controller_, "b");
  a.initialize();
  b.initialize();
  ASSERT_EQ(a.set_real("controller.K", 2.0), fmi2OK);
  ASSERT_EQ(a.set_real("plant.T_amb_C", 35.0), fmi2OK);
  double t = 0;
  std::size_t k = 0;
  for (; k + 1 < 1001; ++k, t += 0.01) {
    ASSERT_EQ(a.step(t, 0.01), fmi2OK) << a.log().last();
    ASSERT_EQ(b.step(t, 0.01), fmi2OK) << b.log().last();
    expect_row(b, *run_, k + 1);  // b is the run, whatever a does between its steps
  }
  EXPECT_EQ(a.real("controller.K"), 2.0);
  EXPECT_EQ(b.real("controller.K"), 10.0);
  EXPECT_NE(a.real("theta_deg"), b.real("theta_deg"));
}

TEST_F(FmuTest, TheExperimentsStartIsTheScenariosStartAndItsToleranceTheSolvers) {
  const FmuHost& h = *controller_;
  auto setup = h.fn<decltype(fmi2SetupExperiment)>("fmi2SetupExperiment");
  auto enter = h.fn<decltype(fmi2EnterInitializationMode)>("fmi2EnterInitializationMode");
  auto exit = h.fn<decltype(fmi2ExitInitializationMode)>("fmi2ExitInitializationMode");
  auto status = h.fn<decltype(fmi2GetRealStatus)>("fmi2GetRealStatus");
  {
    // Started at t = 100 s: the scenario runs from its own t = 0 there.
    Instance fmu(h);
    ASSERT_EQ(setup(fmu.c(), fmi2False, 0, 100.0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(enter(fmu.c()), fmi2OK);
    ASSERT_EQ(exit(fmu.c()), fmi2OK);
    double t = 100.0;
    for (std::size_t k = 1; k <= 300; ++k, t += 0.01) {
      ASSERT_EQ(fmu.step(t, 0.01), fmi2OK) << fmu.log().last();
      expect_row(fmu, *run_, k);
    }
    double reached = 0;
    ASSERT_EQ(status(fmu.c(), fmi2LastSuccessfulTime, &reached), fmi2OK);
    EXPECT_NEAR(reached, 103.0, 1e-9);
  }
  {
    // A looser tolerance is another (close) run; one beyond the solver's range is refused.
    Instance fmu(h);
    EXPECT_EQ(setup(fmu.c(), fmi2True, 5.0, 0, fmi2False, 0), fmi2Error);
    EXPECT_NE(fmu.log().last().find("fmi2SetupExperiment"), std::string::npos);
    ASSERT_EQ(setup(fmu.c(), fmi2True, 1e-5, 0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(enter(fmu.c()), fmi2OK);
    ASSERT_EQ(exit(fmu.c()), fmi2OK);
    const std::size_t theta = run_->column("theta_deg");
    double t = 0, worst = 0;
    bool differs = false;
    for (std::size_t k = 1; k <= 300; ++k, t += 0.01) {
      ASSERT_EQ(fmu.step(t, 0.01), fmi2OK) << fmu.log().last();
      const double d = std::abs(fmu.real("theta_deg") - std::stod(run_->rows[k][theta]));
      worst = std::max(worst, d);
      differs = differs || csv_text(fmu.real("theta_deg")) != run_->rows[k][theta];
    }
    EXPECT_TRUE(differs);
    EXPECT_LT(worst, 0.1);
  }
}

TEST_F(FmuTest, ALiveParameterChangeTakesEffectFromTheNextCommunicationPoint) {
  // The plant alone at 0 V rests at the ambient temperature; a warmer ambient set between
  // steps draws the wire to it (the heat balance's time constant m c_p / (h A_w) is 14 s),
  // from the communication point on, not before.
  Instance fmu(*plant_);
  fmu.initialize();
  ASSERT_EQ(fmu.step(0, 5), fmi2OK) << fmu.log().last();
  EXPECT_NEAR(fmu.real("temperature_C"), 25.0, 1e-9);
  ASSERT_EQ(fmu.set_real("plant.T_amb_C", 35.0), fmi2OK) << fmu.log().last();
  EXPECT_EQ(fmu.real("plant.T_amb_C"), 35.0);
  EXPECT_NEAR(fmu.real("temperature_C"), 25.0, 1e-9);  // not yet: the change applies at the step
  ASSERT_EQ(fmu.step(5, 1), fmi2OK) << fmu.log().last();
  const double after_one = fmu.real("temperature_C");
  EXPECT_GT(after_one, 25.1);
  EXPECT_LT(after_one, 30.0);
  ASSERT_EQ(fmu.step(6, 300), fmi2OK) << fmu.log().last();
  EXPECT_NEAR(fmu.real("temperature_C"), 35.0, 0.05);
  // A value the scenario's rules refuse is refused whole: A_f below A_s.
  EXPECT_EQ(fmu.set_real("plant.A_f_C", 50.0), fmi2Error);
  EXPECT_NE(fmu.log().last().find("A_f_C"), std::string::npos) << fmu.log().last();
}

// Every call out of the standard's order (FMI 2.0 §4.2.4) and every bad argument: fmi2Error,
// a message naming the call through the logger, and the instance as it was.
TEST_F(FmuTest, OutOfOrderCallsAndBadArgumentsAreRefusedWithAMessage) {
  const FmuHost& h = *controller_;
  Instance fmu(h);
  auto& log = fmu.log();
  auto refused = [&](fmi2Status s, const std::string& call) {
    EXPECT_EQ(s, fmi2Error) << call;
    ASSERT_FALSE(log.messages.empty()) << call;
    EXPECT_EQ(log.messages.back().first, fmi2Error);
    EXPECT_NE(log.last().find(call), std::string::npos) << log.last();
    log.messages.clear();
  };
  const fmi2ValueReference theta = h.vr("theta_deg"), K = h.vr("controller.K");
  double v = 0;
  auto get_real = h.fn<decltype(fmi2GetReal)>("fmi2GetReal");
  auto set_real = h.fn<decltype(fmi2SetReal)>("fmi2SetReal");
  auto enter = h.fn<decltype(fmi2EnterInitializationMode)>("fmi2EnterInitializationMode");
  auto exit = h.fn<decltype(fmi2ExitInitializationMode)>("fmi2ExitInitializationMode");
  auto setup = h.fn<decltype(fmi2SetupExperiment)>("fmi2SetupExperiment");
  auto terminate = h.fn<decltype(fmi2Terminate)>("fmi2Terminate");
  // Instantiated.
  refused(fmu.step(0, 0.01), "fmi2DoStep");
  refused(exit(fmu.c()), "fmi2ExitInitializationMode");
  refused(terminate(fmu.c()), "fmi2Terminate");
  refused(get_real(fmu.c(), &theta, 1, &v), "fmi2GetReal");
  // Initialization mode.
  ASSERT_EQ(enter(fmu.c()), fmi2OK);
  refused(enter(fmu.c()), "fmi2EnterInitializationMode");
  refused(setup(fmu.c(), fmi2False, 0, 0, fmi2False, 0), "fmi2SetupExperiment");
  refused(fmu.step(0, 0.01), "fmi2DoStep");
  ASSERT_EQ(exit(fmu.c()), fmi2OK);
  // Step complete: bad arguments.
  const fmi2ValueReference unknown = 99999;
  refused(get_real(fmu.c(), &unknown, 1, &v), "fmi2GetReal");
  refused(set_real(fmu.c(), &unknown, 1, &v), "fmi2SetReal");
  const double nan = std::nan("");
  refused(set_real(fmu.c(), &K, 1, &nan), "fmi2SetReal");
  const double negative = -1;
  refused(set_real(fmu.c(), &K, 1, &negative), "fmi2SetReal");
  refused(set_real(fmu.c(), &theta, 1, &v), "fmi2SetReal");  // an output
  refused(get_real(fmu.c(), nullptr, 1, &v), "fmi2GetReal");
  auto get_integer = h.fn<decltype(fmi2GetInteger)>("fmi2GetInteger");
  int i = 0;
  refused(get_integer(fmu.c(), &theta, 1, &i), "fmi2GetInteger");  // a Real
  refused(fmu.step(0, 0), "fmi2DoStep");
  refused(fmu.step(0, -0.01), "fmi2DoStep");
  refused(fmu.step(0, nan), "fmi2DoStep");
  refused(fmu.step(5, 0.01), "fmi2DoStep");  // not the time reached
  refused(enter(fmu.c()), "fmi2EnterInitializationMode");
  refused(h.fn<decltype(fmi2CancelStep)>("fmi2CancelStep")(fmu.c()), "fmi2CancelStep");
  // None of it changed anything: the run goes on as the uninterrupted one.
  EXPECT_EQ(fmu.real("controller.K"), 10.0);
  ASSERT_EQ(fmu.step(0, 0.01), fmi2OK) << log.last();
  expect_row(fmu, *run_, 1);
  // Terminated.
  ASSERT_EQ(terminate(fmu.c()), fmi2OK);
  refused(fmu.step(0.01, 0.01), "fmi2DoStep");
  refused(set_real(fmu.c(), &K, 1, &v), "fmi2SetReal");
  EXPECT_EQ(get_real(fmu.c(), &theta, 1, &v), fmi2OK);
  // Reset: instantiated again, and the run is the run.
  ASSERT_EQ(h.fn<decltype(fmi2Reset)>("fmi2Reset")(fmu.c()), fmi2OK);
  fmu.initialize();
  ASSERT_EQ(fmu.step(0, 0.01), fmi2OK) << log.last();
  expect_row(fmu, *run_, 1);
}

TEST_F(FmuTest, InstantiationRefusesAWrongGuidTypeOrResourceLocation) {
  const FmuHost& h = *controller_;
  auto instantiate = h.fn<decltype(fmi2Instantiate)>("fmi2Instantiate");
  Log log;
  const fmi2CallbackFunctions cb{&logger, nullptr, nullptr, nullptr, &log};
  const std::string uri = h.resource_uri();
  auto refused = [&](fmi2Component c, const std::string& words) {
    EXPECT_EQ(c, nullptr);
    EXPECT_NE(log.last().find(words), std::string::npos) << log.last();
  };
  refused(instantiate("a", fmi2CoSimulation, "{0}", uri.c_str(), &cb, 0, 0), "GUID");
  refused(instantiate("a", fmi2ModelExchange, h.guid().c_str(), uri.c_str(), &cb, 0, 0),
          "co-simulation only");
  refused(instantiate("a", fmi2CoSimulation, h.guid().c_str(), "http://x/resources", &cb, 0, 0),
          "not a file: URI");
  refused(instantiate("a", fmi2CoSimulation, h.guid().c_str(), nullptr, &cb, 0, 0),
          "fmuResourceLocation");
  refused(
      instantiate("a", fmi2CoSimulation, h.guid().c_str(), "file:///no/such/resources", &cb, 0, 0),
      "/no/such/resources");
  // The other FMU's GUID is not this one's (the plant-only FMU of the same scenario).
  refused(instantiate("a", fmi2CoSimulation, plant_->guid().c_str(), uri.c_str(), &cb, 0, 0),
          "GUID");
  // A percent-encoded location is the same folder.
  const auto slash = uri.rfind('/');
  const std::string encoded = uri.substr(0, slash) + "%2F" + uri.substr(slash + 1);
  fmi2Component c =
      instantiate("a", fmi2CoSimulation, h.guid().c_str(), encoded.c_str(), &cb, 0, 0);
  EXPECT_NE(c, nullptr) << log.last();
  h.fn<decltype(fmi2FreeInstance)>("fmi2FreeInstance")(c);
}

TEST(FmuResourceUri, FileUrisArePercentDecodedAndOthersRefused) {
  EXPECT_EQ(path_of_file_uri("file:///tmp/a%20b/resources"), fs::path("/tmp/a b/resources"));
  EXPECT_EQ(path_of_file_uri("file:///tmp/%C3%A9t%c3%a9/"), fs::path("/tmp/\xC3\xA9t\xC3\xA9/"));
  EXPECT_EQ(path_of_file_uri("file:/tmp/x"), fs::path("/tmp/x"));
  EXPECT_EQ(path_of_file_uri("file://localhost/tmp/x"), fs::path("/tmp/x"));
  for (const char* bad : {"/tmp/x", "http://x/y", "file://server/share", "file:///a%2",
                          "file:///a%zz", "file:///a%00b", "file:relative/x", "file://"}) {
    EXPECT_THROW(path_of_file_uri(bad), std::invalid_argument) << bad;
  }
}

TEST_F(FmuTest, ASolverFailureIsAnErrorWithAMessageNotACrash) {
  FmuHost h(*dir_, "failing", std::string(kScenario) + " --set solver.max_steps=1");
  Instance fmu(h);
  fmu.initialize();
  fmi2Status s = fmi2OK;
  double t = 0;
  for (int k = 0; k < 2000 && s == fmi2OK; ++k, t += 0.01) s = fmu.step(t, 0.01);
  ASSERT_EQ(s, fmi2Error);
  EXPECT_NE(fmu.log().last().find("solver failed"), std::string::npos) << fmu.log().last();
  // In the error state only getting values, a saved state, reset and freeing are allowed.
  fmu.log().messages.clear();
  EXPECT_EQ(fmu.step(t, 0.01), fmi2Error);
  EXPECT_NE(fmu.log().last().find("error"), std::string::npos);
  double theta = 0;
  const fmi2ValueReference vr = h.vr("theta_deg");
  EXPECT_EQ(h.fn<decltype(fmi2GetReal)>("fmi2GetReal")(fmu.c(), &vr, 1, &theta), fmi2OK);
  EXPECT_EQ(h.fn<decltype(fmi2Reset)>("fmi2Reset")(fmu.c()), fmi2OK);
}

TEST_F(FmuTest, TheBinaryNeedsNothingBeyondGlibcAndExportsOnlyFmi2) {
  const Shell needed = shell("readelf -d " + quoted(controller_->binary()));
  ASSERT_EQ(needed.status, 0) << needed.out;
  std::istringstream lines(needed.out);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    if (line.find("(NEEDED)") == std::string::npos) continue;
    ++count;
    const bool glibc = line.find("[libc.so.6]") != std::string::npos ||
                       line.find("[libm.so.6]") != std::string::npos ||
                       line.find("[ld-linux-x86-64.so.2]") != std::string::npos;
    EXPECT_TRUE(glibc) << line;
  }
  EXPECT_GT(count, 0);
  const Shell symbols = shell("objdump -T " + quoted(controller_->binary()));
  std::istringstream syms(symbols.out);
  int exported = 0;
  while (std::getline(syms, line)) {
    if (line.find(" DF ") == std::string::npos && line.find(" DO ") == std::string::npos) continue;
    if (line.find("*UND*") != std::string::npos) continue;
    ++exported;
    EXPECT_NE(line.find(" fmi2"), std::string::npos) << line;
  }
  EXPECT_EQ(exported, 34);  // the common and the co-simulation functions of FMI 2.0

  // docs/fmu.md promises glibc 2.35 (Ubuntu 22.04): no symbol of a later version is needed.
  int newest_minor = 0;
  std::istringstream versions(symbols.out);
  while (std::getline(versions, line)) {
    const auto at = line.find("GLIBC_2.");
    if (at == std::string::npos) continue;
    const int minor = std::atoi(line.c_str() + at + 8);
    if (minor > 35) ADD_FAILURE() << "needs a glibc later than 2.35: " << line;
    newest_minor = std::max(newest_minor, minor);
  }
  EXPECT_GE(newest_minor, 2);  // objdump listed the versions
}

TEST_F(FmuTest, TheFmuCarriesItsScenarioAndTheValueReferencesAreTheDocumentedOnes) {
  // docs/fmu.md's table: these numbers are the FMU's interface and never change.
  EXPECT_EQ(controller_->vr("theta_deg"), 1u);
  EXPECT_EQ(controller_->vr("applied_voltage_V"), 6u);
  EXPECT_EQ(controller_->vr("controller.beta_hat"), 20u);
  EXPECT_EQ(controller_->vr("reference_deg"), 101u);
  EXPECT_EQ(plant_->vr("voltage_V"), 100u);
  EXPECT_EQ(controller_->vr("plant.E_M_Pa"), 1000u);
  EXPECT_EQ(controller_->vr("plant.A_s_C"), 1002u);
  EXPECT_EQ(controller_->vr("plant.latent_heat"), 1100u);
  EXPECT_EQ(controller_->vr("actuator.v_max_V"), 1201u);
  EXPECT_EQ(controller_->vr("controller.K"), 2000u);
  EXPECT_EQ(controller_->vr("controller.Gamma"), 2002u);
  EXPECT_TRUE(fs::exists(controller_->root() / "resources/scenario.json"));
  EXPECT_NE(read_text(controller_->root() / "resources/scenario.json").find("\"duration_s\": 20"),
            std::string::npos);
}

TEST_F(FmuTest, BadInputGivesOneLineAndNoFile) {
  const fs::path out = *dir_ / "bad.fmu";
  for (const std::string& args :
       {std::string("--preset no-such-preset"), std::string(quoted(*dir_ / "missing.json")),
        std::string("--preset step --fmi 3"), std::string("--preset step --set controller.K=-1")}) {
    const Shell r = shell(std::string(SMARM_CLI) + " fmu " + quoted(out) + " " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const Shell r = shell(std::string(SMARM_CLI) + " fmu /no/such/folder/x.fmu --preset step");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("/no/such/folder"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace smarm::test
