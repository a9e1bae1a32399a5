#include "app/smarm/presets_command.hpp"

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "core/scenario/presets.hpp"

namespace smarm::cli {

CLI::App* add_presets_command(CLI::App& app) {
  return app.add_subcommand("presets", "List the built-in presets");
}

int presets_command() {
  for (const auto& p : presets()) {
    const Scenario s = load_preset(p.name);
    std::printf("%-18s %s\n", std::string(p.name).c_str(), s.description.c_str());
  }
  return 0;
}

}  // namespace smarm::cli
