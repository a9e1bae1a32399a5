// `smarm fit` (issue 26): the binary fits a log smarm made, writes a scenario `smarm run`
// reproduces the fit with, and refuses bad logs and options with one line naming what.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/csv.hpp"
#include "tests/cli/cli_helpers.hpp"

namespace smarm::cli_testing {
namespace {

class FitCli : public CliTest {
 protected:
  // The paper's hysteresis run with h0 = 24 W/(m² K) (Table 1: 20), logged at 5 Hz.
  std::string make_log() const {
    const std::string log = (dir_ / "rig.csv").string();
    const Result r = smarm(
        "run --preset paper-hysteresis --set plant.h0_W_per_m2K=24 "
        "--set output_rate_hz=5 --csv " +
        log);
    EXPECT_EQ(r.status, 0) << r.err;
    return log;
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

CsvLog read_log(const std::string& path) { return read_csv_log_file(path); }

std::vector<double> column(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  const auto at = std::find(names.begin(), names.end(), name) - names.begin();
  std::vector<double> values;
  for (std::string line; std::getline(in, line);) {
    std::stringstream ls(line);
    std::string cell;
    for (long i = 0; i <= at; ++i) std::getline(ls, cell, ',');
    values.push_back(std::stod(cell));
  }
  return values;
}

TEST_F(FitCli, FitsALogAndWritesAScenarioThatRunReproducesTheFitWith) {
  const std::string log = make_log();
  const std::string out = (dir_ / "fitted.json").string(), csv = (dir_ / "fit.csv").string();
  const Result r = smarm("fit " + log + " --preset paper-hysteresis --param plant.h0_W_per_m2K " +
                         "--fit-to theta_deg:0.2,temperature_C:1 --out " + out + " --csv " + csv +
                         " --json --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& h0 = j["parameters"][0];
  EXPECT_EQ(h0["key"], "plant.h0_W_per_m2K");
  EXPECT_NEAR(h0["value"].get<double>(), 24.0, 1e-4);  // a log without noise: exactly
  EXPECT_TRUE(h0["identified"].get<bool>());
  EXPECT_EQ(j["outputs"][1]["column"], "temperature_C");
  EXPECT_TRUE(j["outputs"][1]["sigma_given"].get<bool>());

  // `smarm run` of the fitted scenario gives the fitted outputs at the log's times.
  const std::string again = (dir_ / "again.csv").string();
  ASSERT_EQ(smarm("run " + out + " --csv " + again).status, 0);
  const CsvLog rerun = read_log(again);
  const auto fitted = column(csv, "theta_deg_fit"), times = column(csv, "t_s");
  ASSERT_EQ(rerun.samples.size(), fitted.size());
  for (std::size_t i = 0; i < fitted.size(); i += 97) {
    EXPECT_NEAR(rerun.samples[i].t_s, times[i], 1e-9);
    EXPECT_NEAR(rerun.samples[i].theta_deg, fitted[i], 1e-6) << "at " << times[i] << " s";
  }
}

TEST_F(FitCli, TheTextNamesEachValueItsIntervalAndTheResidual) {
  const std::string log = make_log();
  const Result r = smarm("fit " + log + " --param plant.h0_W_per_m2K=10:40 --jobs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("plant.h0_W_per_m2K"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" ± "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("range 10 … 40"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("theta_deg"), std::string::npos) << r.out;
}

TEST_F(FitCli, ALogWithoutVoltageIsRefusedInOneLine) {
  std::string text = "t_s,theta_deg\n";
  for (int i = 0; i < 20; ++i) text += std::to_string(0.1 * i) + ",1\n";
  const Result r = smarm("fit " + write("novolt.csv", text) + " --param plant.h0_W_per_m2K");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("novolt.csv: no 'voltage_V' column"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(FitCli, ANaNIsRefusedNamingItsLine) {
  std::string text = "t_s,voltage_V,theta_deg\n";
  for (int i = 0; i < 20; ++i) text += std::to_string(0.1 * i) + (i == 3 ? ",nan" : ",1") + ",2\n";
  const Result r = smarm("fit " + write("nan.csv", text) + " --param plant.h0_W_per_m2K");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nan.csv: line 5: voltage_V is not a number"), std::string::npos) << r.err;
}

TEST_F(FitCli, AKeyThatIsNoPlantParameterIsRefused) {
  const std::string log = make_log();
  const Result r = smarm("fit " + log + " --param controller.K");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--param controller.K: not a plant parameter"), std::string::npos) << r.err;
}

TEST_F(FitCli, DrawsMeasuredOverFittedAndTheResiduals) {
  if (!kHasFigures) GTEST_SKIP() << "built without the figure plug-in";
  const std::string log = make_log();
  const std::string png = (dir_ / "fit.png").string();
  const Result r = smarm("fit " + log + " --param plant.h0_W_per_m2K --png " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

}  // namespace
}  // namespace smarm::cli_testing
