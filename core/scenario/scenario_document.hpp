// A scenario as the command line assembles it: the JSON of a file or a preset with --set
// overrides applied, parsed so that an error is blamed on the override it is about. The
// testable part of `smarm`'s commands.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario/scenario.hpp"

namespace smarm {

struct ScenarioDocument {
  nlohmann::json doc;
  std::string source;              ///< What errors name: the file, or "preset NAME".
  std::filesystem::path base_dir;  ///< Where relative table files are found.
};

/// The document of `file` or of `preset` (exactly one), with `overrides` ("a.b=VALUE")
/// applied. Throws ScenarioError naming the file, preset or override.
ScenarioDocument load_scenario_document(const std::string& file, const std::string& preset,
                                        const std::vector<std::string>& overrides);

/// Parses and validates the document. An error about a key an override set (or a key beside
/// one: v_min_V set too high is reported on v_max_V) is blamed on that override.
Scenario parse_scenario_document(const ScenarioDocument& d,
                                 const std::vector<std::string>& overrides);

/// The override an error on `key` is about, if any: one on the key, else one the reason
/// names, else one on a key beside it.
const std::string* override_for(const std::vector<std::string>& overrides, const std::string& key,
                                const std::string& reason = {});

}  // namespace smarm
