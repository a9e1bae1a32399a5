#include "core/scenario/presets.hpp"

#include <string>

#include <nlohmann/json.hpp>

namespace smarm {

Scenario load_preset(std::string_view name) {
  std::string known;
  for (const Preset& p : presets()) {
    if (p.name == name) {
      const std::string source = "preset " + std::string(name);
      return scenario_from_json(parse_json_text(p.json, source), source);
    }
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw ScenarioError("--preset", std::string(name), "unknown preset (known: " + known + ")");
}

}  // namespace smarm
