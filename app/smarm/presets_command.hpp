// `smarm presets`: the built-in presets, each with its description.
#pragma once

namespace CLI {
class App;
}

namespace smarm::cli {

/// Declares the command on `app`.
CLI::App* add_presets_command(CLI::App& app);

/// Lists the presets, a line each: name and description. Returns 0.
int presets_command();

}  // namespace smarm::cli
