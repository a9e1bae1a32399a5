// What an FMU archive holds besides its binary (docs/fmu.md): the scenario it was made from
// and its settings under resources/, found at fmi2Instantiate through fmuResourceLocation (a
// file:// URI), and the GUID that ties the binary's instance to its modelDescription.xml.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/scenario/scenario.hpp"

namespace smarm {

/// The model identifier: binaries/linux64/smarm_arm.so, and the prefix FMI tools know it by.
inline constexpr std::string_view kFmuModelIdentifier = "smarm_arm";
/// Files under resources/: the scenario (a scenario file) and the FMU's own settings.
inline constexpr std::string_view kFmuScenarioFile = "scenario.json";
inline constexpr std::string_view kFmuSettingsFile = "smarm-fmu.json";

/// The folder of a file URI as FMI 2.0 §2.1.7 passes it ("file:///tmp/x%20y/resources",
/// "file:/tmp/x", "file://localhost/tmp/x"), percent-decoded. Throws std::invalid_argument
/// naming what is wrong (no file: scheme, another host, a bad %-escape, a NUL byte).
std::filesystem::path path_of_file_uri(std::string_view uri);

/// The settings file's text, which says whether the controller is inside.
std::string fmu_settings_json(bool plant_only);

/// The GUID of an FMU made from the scenario file text `scenario_json` in the given mode: a
/// hash of both and of the FMU's format version, so that another scenario's binary is told
/// apart ("{8-4-4-4-12 hex digits}").
std::string fmu_guid(std::string_view scenario_json, bool plant_only);

/// An FMU's resources, read and checked.
struct FmuResources {
  Scenario scenario;
  bool plant_only = false;
  std::string guid;
};
/// Reads resources/ (ScenarioError naming the file or std::runtime_error).
FmuResources read_fmu_resources(const std::filesystem::path& folder);

}  // namespace smarm
