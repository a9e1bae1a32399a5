#include "app/smarm/fmu_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <system_error>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/zip_archive.hpp"
#include "core/base/file_io.hpp"
#include "core/fmu/fmu_model.hpp"
#include "core/fmu/fmu_resources.hpp"
#include "core/fmu/model_description.hpp"
#include "smarm_version.hpp"

namespace smarm::cli {
namespace {

// The binary's file name: the model identifier, as FMI 2.0 §2.3 wants it.
std::string binary_file() { return std::string(kFmuModelIdentifier) + ".so"; }

// An FMU carries its scenario whole: a table signal read from a CSV keeps its points and
// drops the file's name, which would mean nothing where the FMU goes.
void inline_tables(Scenario& s) {
  if (s.reference && s.reference->type == SignalType::table) s.reference->file.clear();
  if (s.controller.voltage.type == SignalType::table) s.controller.voltage.file.clear();
}

}  // namespace

CLI::App* add_fmu_command(CLI::App& app, FmuOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "fmu", "Make an FMI 2.0 co-simulation FMU of the arm for Simulink, OpenModelica, FMPy…");
  cmd->add_option("out", opt.out, "The .fmu file to write")->required();
  add_scenario_source(*cmd, opt.scenario, "Make the FMU of a built-in preset (smarm presets)");
  add_scenario_changes(*cmd, opt.scenario, "Override a scenario key (repeatable), as for run",
                       "The default experiment's stop time, s (default: the scenario's duration)");
  cmd->add_flag("--plant-only", opt.plant_only,
                "The plant alone: the input is the wire voltage voltage_V, not the reference");
  cmd->add_option("--fmi", opt.fmi, "FMI version (2)");
  return cmd;
}

std::filesystem::path fmu_binary_path() {
  if (const char* env = std::getenv("SMARM_FMU_BINARY"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string looked;
  if (!ec) {
    for (const auto& p :
         {exe.parent_path() / binary_file(),
          (exe.parent_path() / SMARM_PLUGIN_RELDIR / binary_file()).lexically_normal()}) {
      if (std::filesystem::is_regular_file(p, ec)) return p;
      looked += (looked.empty() ? "" : ", ") + p.string();
    }
  }
  throw BadInput("fmu: the FMU binary " + binary_file() + " is not installed (looked at " + looked +
                 "; a build with -DSMARM_FMU=ON makes it, or set SMARM_FMU_BINARY)");
}

int fmu_command(const FmuOptions& opt) {
  if (opt.fmi != "2" && opt.fmi != "2.0") {
    throw BadInput("fmu: --fmi " + opt.fmi + ": only FMI 2.0 is made (--fmi 2)");
  }
  Scenario scenario = build_scenario(opt.scenario);
  inline_tables(scenario);
  // The FMU's own checks, before anything is written: an instance must be made of it.
  FmuModel check(scenario, opt.plant_only, {}, {});
  const std::string text = scenario_to_json(scenario).dump(1) + "\n";
  const std::string guid = fmu_guid(text, opt.plant_only);
  const std::filesystem::path binary = fmu_binary_path();
  ZipArchive zip;
  zip.add("modelDescription.xml", model_description_xml(scenario, opt.plant_only, guid,
                                                        std::string("smarm ") + kVersionString));
  zip.add("binaries/linux64/" + binary_file(), read_file(binary, 256u << 20));
  zip.add("resources/" + std::string(kFmuScenarioFile), text);
  zip.add("resources/" + std::string(kFmuSettingsFile), fmu_settings_json(opt.plant_only));
  AtomicFile out(opt.out);
  out.write(zip.bytes());
  out.commit();
  std::printf(
      "wrote %s (FMI 2.0 co-simulation, %s, %zu variables)\n", opt.out.c_str(),
      opt.plant_only ? "plant only: input voltage_V" : "with its controller: input reference_deg",
      check.variables().size());
  return 0;
}

}  // namespace smarm::cli
