// Scenario presets shipped in resources/presets/ and embedded in the binary at build time.
#pragma once

#include <span>
#include <string_view>

#include "core/scenario/scenario.hpp"

namespace smarm {

struct Preset {
  std::string_view name;  ///< File name without ".json", e.g. "paper-tracking".
  std::string_view json;  ///< The file's text.
};

std::span<const Preset> presets();
/// Parses the named preset; ScenarioError("preset", name, …) if there is none.
Scenario load_preset(std::string_view name);

}  // namespace smarm
