// The one reader of JSON text the project takes from files and strangers: scenarios, presets,
// lessons, the values of --set. Stricter than JSON's grammar alone, so that what a file says
// is what runs: a key given twice in one object (which nlohmann, like most parsers, would
// resolve silently, the last one winning) and a number beyond a double are errors naming the
// line, the column and the key.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace smarm {

/// Parses JSON text. A syntax error, a key given twice in one object or a number beyond a
/// double (1e309) becomes ScenarioError("source:line:column", dotted key where there is one
/// ("plant.T_amb_C", "reference.points[2]"), reason).
nlohmann::json parse_json_text(std::string_view text, const std::string& source);

/// "source:line:column" of the byte at `offset` of `text` (lines and columns from 1, columns
/// in bytes).
std::string text_position(std::string_view text, std::size_t offset, const std::string& source);

}  // namespace smarm
