#include "core/scenario/scenario_error.hpp"

namespace smarm {

ScenarioError::ScenarioError(std::string where, std::string key, std::string reason)
    : std::runtime_error(where + ": " + (key.empty() ? "" : key + ": ") + reason),
      where_(std::move(where)),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

}  // namespace smarm
