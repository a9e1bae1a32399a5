// The strict reader of one JSON object, for scenarios and lessons (documents a stranger may
// have written): each key is asked for by name, a value of the wrong type is refused, and a
// key nobody asked for is an error. Every error is a one-line ScenarioError(source, dotted
// key, reason).
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario/scenario_error.hpp"

namespace smarm {

/// What a JSON value is, for messages: "a number", "an object", "null", …
std::string json_type_name(const nlohmann::json& v);

/// "prefix.key", or just "key" at the top (an empty prefix).
std::string join_key(const std::string& prefix, std::string_view key);

class StrictReader {
 public:
  /// Reads `obj`, whose keys errors name as "prefix.key". Throws when `obj` is not an object:
  /// `not_an_object` as the reason, or "must be an object, got …" when that is empty. The
  /// reader keeps references: `obj` and `source` must outlive it.
  StrictReader(const nlohmann::json& obj, std::string prefix, const std::string& source,
               const std::string& not_an_object = {});

  /// Throws ScenarioError(source, "prefix.key", reason); an empty key names the object.
  [[noreturn]] void fail(std::string_view key, const std::string& reason) const;

  /// The value of `key`, or nullptr; either way the key counts as known.
  const nlohmann::json* find(std::string_view key);
  /// Each reads `key` into `out` when the object has it, and leaves `out` alone otherwise.
  void number(std::string_view key, double& out);  ///< A finite JSON number.
  /// A whole number in [lo, hi] (1e5 counts; 1.5 and 2^64 do not).
  void integer(std::string_view key, long& out, long lo, long hi);
  void boolean(std::string_view key, bool& out);
  void string(std::string_view key, std::string& out);  ///< Well-formed UTF-8.

  /// The keys asked for so far, in that order: "text, preset, scenario" (for messages).
  std::string asked() const;
  /// Refuses the first key (in the object's order) nobody asked for, with `reason`.
  void finish(const std::string& reason = "unknown key") const;

 private:
  const nlohmann::json& obj_;
  std::string prefix_;
  const std::string& source_;
  std::set<std::string, std::less<>> seen_;
  std::vector<std::string> asked_;  ///< seen_ in the order asked
};

}  // namespace smarm
