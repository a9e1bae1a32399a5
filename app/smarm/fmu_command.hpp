// `smarm fmu`: the arm as an FMI 2.0 co-simulation FMU (docs/fmu.md), made from a scenario:
// modelDescription.xml, the binary (the one the build made, which needs only glibc) and the
// scenario under resources/.
#pragma once

#include <filesystem>
#include <string>

#include "app/smarm/scenario_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm fmu`, as given.
struct FmuOptions {
  std::string out;  ///< The .fmu to write.
  ScenarioOptions scenario;
  bool plant_only = false;  ///< The plant alone, its input the wire voltage.
  std::string fmi = "2";    ///< The FMI version: only 2.0 is made.
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_fmu_command(CLI::App& app, FmuOptions& opt);

/// Where the FMU's binary is: $SMARM_FMU_BINARY, else beside the running program (the build
/// tree) or in its installed folder. Throws BadInput naming where it looked.
std::filesystem::path fmu_binary_path();

/// Writes the FMU whole or not at all and says so on stdout. Returns 0; throws BadInput,
/// ScenarioError or FileError.
int fmu_command(const FmuOptions& opt);

}  // namespace smarm::cli
