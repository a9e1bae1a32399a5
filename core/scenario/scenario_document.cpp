#include "core/scenario/scenario_document.hpp"

#include "core/scenario/presets.hpp"

namespace smarm {

const std::string* override_for(const std::vector<std::string>& overrides, const std::string& key,
                                const std::string& reason) {
  for (const auto& o : overrides) {
    const std::string path = o.substr(0, o.find('='));
    if (key == path || key.starts_with(path + ".") || path.starts_with(key + ".")) return &o;
  }
  // A key the reason names ("must be greater than controller.v_min_V").
  for (const auto& o : overrides) {
    const std::string path = o.substr(0, o.find('='));
    if (!reason.empty() && reason.find(path) != std::string::npos) return &o;
  }
  const std::string parent =
      key.substr(0, key.rfind('.') == std::string::npos ? 0 : key.rfind('.'));
  if (parent.empty()) return nullptr;
  for (const auto& o : overrides) {
    const std::string path = o.substr(0, o.find('='));
    if (path.rfind('.') != std::string::npos && path.substr(0, path.rfind('.')) == parent)
      return &o;
  }
  return nullptr;
}

ScenarioDocument load_scenario_document(const std::string& file, const std::string& preset,
                                        const std::vector<std::string>& overrides) {
  ScenarioDocument d;
  std::string text;
  if (!file.empty() && !preset.empty()) {
    throw ScenarioError("command line", "", "give a scenario FILE or --preset NAME, not both");
  }
  if (!preset.empty()) {
    bool found = false;
    for (const auto& p : presets()) {
      if (p.name == preset) {
        text = p.json;
        found = true;
      }
    }
    if (!found) load_preset(preset);  // throws the "unknown preset" error
    d.source = "preset " + preset;
  } else if (!file.empty()) {
    text = read_scenario_text(file);
    d.source = file;
    d.base_dir = std::filesystem::path(file).parent_path();
  } else {
    throw ScenarioError("command line", "",
                        "give a scenario FILE or --preset NAME (see 'smarm presets')");
  }
  d.doc = parse_json_text(text, d.source);
  if (!d.doc.is_object()) throw ScenarioError(d.source, "", "a scenario must be a JSON object");
  for (const auto& o : overrides) apply_override(d.doc, o);
  return d;
}

Scenario parse_scenario_document(const ScenarioDocument& d,
                                 const std::vector<std::string>& overrides) {
  try {
    return scenario_from_json(d.doc, d.source, d.base_dir);
  } catch (const ScenarioError& e) {
    if (const std::string* o = override_for(overrides, e.key(), e.reason())) {
      throw ScenarioError("--set " + *o, e.key(), e.reason());
    }
    throw;
  }
}

}  // namespace smarm
