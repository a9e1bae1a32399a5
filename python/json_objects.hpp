// Scenario JSON and summaries between nlohmann::json and Python objects, and a Python value as
// the text of a --set override: through Python's json module and repr(), so that a number
// reads back as the same double.
#pragma once

#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json_fwd.hpp>

namespace smarm::python {

/// The JSON value as Python's json.loads() makes it (dict, list, float, int, str, bool, None).
pybind11::object to_python(const nlohmann::json& j);
/// A Python value json.dumps() accepts, as JSON; TypeError (from json) for one it does not.
nlohmann::json from_python(pybind11::handle value);
/// VALUE of "KEY=VALUE" as the command line would spell it: true/false for a bool, repr()
/// for a number (the shortest text of the same double), a str as it is, and JSON for a list
/// or dict.
std::string override_text(pybind11::handle value);

}  // namespace smarm::python
