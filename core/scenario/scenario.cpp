#include "core/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"
#include "core/scenario/field_json.hpp"
#include "core/scenario/strict_reader.hpp"

namespace smarm {
namespace {

using nlohmann::json;

SignalSpec read_signal(const json& obj, const std::string& prefix, std::string_view unit,
                       const std::string& source, const std::filesystem::path& base_dir) {
  StrictReader r(obj, prefix, source);
  SignalSpec s;
  std::string type = "constant";
  r.string("type", type);
  const auto t = signal_type_from_string(type);
  if (!t) {
    r.fail("type", "unknown signal type '" + type +
                       "' (known: constant, step, sine, square, triangle, ramp, chirp, table)");
  }
  s.type = *t;
  const std::string u(unit);
  r.number("offset_" + u, s.offset);
  r.number("amplitude_" + u, s.amplitude);
  r.number("period_s", s.period_s);
  r.number("start_s", s.start_s);
  if (s.type == SignalType::ramp) r.number("rise_time_s", s.rise_time_s);
  if (s.type == SignalType::chirp) {
    r.number("start_frequency_Hz", s.start_frequency_Hz);
    r.number("end_frequency_Hz", s.end_frequency_Hz);
    r.number("sweep_time_s", s.sweep_time_s);
  }
  if (s.type == SignalType::table) {
    const json* points = r.find("points");
    r.string("file", s.file);
    if (points && !s.file.empty()) r.fail("file", "give either 'points' or 'file', not both");
    if (points) {
      if (!points->is_array()) r.fail("points", "must be an array of [time_s, value] pairs");
      for (std::size_t i = 0; i < points->size(); ++i) {
        const json& p = (*points)[i];
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
          r.fail("points[" + std::to_string(i) + "]", "must be a [time_s, value] pair of numbers");
        }
        s.points.emplace_back(p[0].get<double>(), p[1].get<double>());
      }
    } else if (!s.file.empty()) {
      // Relative to the scenario's folder; only a regular text file of bounded size.
      const std::filesystem::path path = base_dir / s.file;
      try {
        s.points = parse_table_csv(read_file(path, kMaxTableBytes));
      } catch (const FileError& e) {
        r.fail("file", e.what());
      } catch (const std::exception& e) {
        r.fail("file", path.string() + ": " + e.what());
      }
    } else {
      r.fail("points", "a table needs 'points' or 'file'");
    }
  }
  r.finish();
  if (auto err = check(s)) {
    const auto colon = err->find(':');
    r.fail(err->substr(0, colon), err->substr(colon + 2));
  }
  return s;
}

json signal_to_json(const SignalSpec& s, std::string_view unit) {
  const std::string u(unit);
  json j = {{"type", std::string(to_string(s.type))},
            {"offset_" + u, s.offset},
            {"amplitude_" + u, s.amplitude},
            {"period_s", s.period_s},
            {"start_s", s.start_s}};
  if (s.type == SignalType::ramp) j["rise_time_s"] = s.rise_time_s;
  if (s.type == SignalType::chirp) {
    j["start_frequency_Hz"] = s.start_frequency_Hz;
    j["end_frequency_Hz"] = s.end_frequency_Hz;
    j["sweep_time_s"] = s.sweep_time_s;
  }
  if (s.type == SignalType::table) {
    json pts = json::array();
    for (const auto& [t, v] : s.points) pts.push_back({t, v});
    j["points"] = pts;  // self-contained: the table travels with the scenario
  }
  return j;
}

// JSON's number grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
bool looks_like_json_number(std::string_view v) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < v.size() && v[i] >= '0' && v[i] <= '9') ++i;
    return i > start;
  };
  if (i < v.size() && v[i] == '-') ++i;
  if (i < v.size() && v[i] == '0') {
    ++i;
  } else if (!digits()) {
    return false;
  }
  if (i < v.size() && v[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < v.size() && (v[i] == 'e' || v[i] == 'E')) {
    ++i;
    if (i < v.size() && (v[i] == '+' || v[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == v.size();
}

// Where an old file's actuator keys under "controller" go (only the scenario's controller
// may have them).
struct LegacyLimits {
  std::optional<ActuatorSettings>* limits;
  std::string* first_key;
  ActuatorSettings defaults;
};

// One controller object: its type, that kind's parameters by the registry, and its voltage
// program; every other key is refused, naming the parameters the kind takes.
ControllerSettings read_controller(const json& obj, const std::string& prefix,
                                   const std::string& source, const std::filesystem::path& base_dir,
                                   const SignalSpec& voltage, bool* has_voltage,
                                   LegacyLimits* legacy) {
  StrictReader r(obj, prefix, source);
  std::string type{kDefaultControllerKind};
  r.string("type", type);
  const ControllerKind* kind = find_controller_kind(type);
  if (!kind) {
    r.fail("type",
           "unknown controller type '" + type + "' (known: " + controller_type_list() + ")");
  }
  ControllerSettings c = default_controller_settings(type);
  c.voltage = voltage;
  for (const ControllerParam& p : kind->params) {
    double& value = c.params[std::string(p.key)];
    switch (p.kind) {
      case ParamKind::number:
        r.number(p.key, value);
        break;
      case ParamKind::flag: {
        bool b = value != 0.0;
        r.boolean(p.key, b);
        value = b ? 1.0 : 0.0;
        break;
      }
      case ParamKind::choice: {
        std::string name(p.choices[static_cast<std::size_t>(value)]);
        r.string(p.key, name);
        const auto it = std::find(p.choices.begin(), p.choices.end(), name);
        if (it == p.choices.end()) {
          std::string known;
          for (auto choice : p.choices) known += (known.empty() ? "" : ", ") + std::string(choice);
          r.fail(p.key, "unknown choice '" + name + "' (known: " + known + ")");
        }
        value = static_cast<double>(it - p.choices.begin());
        break;
      }
    }
  }
  if (legacy) {
    Fields<ActuatorSettings>::visit([&](const auto& field) {
      if (r.find(field.key) && !*legacy->limits) {
        *legacy->limits = legacy->defaults;
        *legacy->first_key = field.key;
      }
    });
    if (*legacy->limits) read_fields(r, **legacy->limits);
  }
  if (const json* v = r.find("voltage")) {
    c.voltage = read_signal(*v, prefix + ".voltage", "V", source, base_dir);
    *has_voltage = true;
  }
  r.finish("unknown parameter of the " + type + " controller (it takes " + kind->param_list() +
           ")");
  return c;
}

json controller_to_json(const ControllerSettings& c) {
  json j = {{"type", c.type}};
  const ControllerKind* kind = find_controller_kind(c.type);
  for (const ControllerParam& p : kind->params) {
    const double v = c[p.key];
    switch (p.kind) {
      case ParamKind::number:
        j[std::string(p.key)] = v;
        break;
      case ParamKind::flag:
        j[std::string(p.key)] = v != 0.0;
        break;
      case ParamKind::choice:
        j[std::string(p.key)] = std::string(p.choices.at(static_cast<std::size_t>(v)));
        break;
    }
  }
  j["voltage"] = signal_to_json(c.voltage, "V");
  return j;
}

void throw_first(const std::vector<ParameterError>& errors, const std::string& source) {
  if (!errors.empty()) throw ScenarioError(source, errors.front().field, errors.front().message);
}

// Another type of controller does not take the old one's parameters: they go, and the new
// kind starts from its defaults. The rest (the voltage program, the actuator) stays.
void drop_other_kinds_parameters(json& controller, const json& new_type) {
  const std::string old_type = controller.contains("type") && controller["type"].is_string()
                                   ? controller["type"].get<std::string>()
                                   : std::string(kDefaultControllerKind);
  if (!new_type.is_string() || new_type.get<std::string>() == old_type) return;
  const ControllerKind* old_kind = find_controller_kind(old_type);
  const ControllerKind* new_kind = find_controller_kind(new_type.get<std::string>());
  if (!old_kind || !new_kind) return;  // reading will name the unknown type
  for (const ControllerParam& p : old_kind->params) controller.erase(std::string(p.key));
}

}  // namespace

json parse_json_text(std::string_view text, const std::string& source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // Turn the byte offset into line and column.
    std::size_t line = 1;
    std::size_t column = 1;
    const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2:
    // syntax error while parsing value - invalid literal; last read: 'x'"; keep the reason.
    if (const auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw ScenarioError(source + ":" + std::to_string(line) + ":" + std::to_string(column), "",
                        "malformed JSON: " + printable(what));
  } catch (const json::exception& e) {
    // E.g. a number beyond the range of a double (1e400).
    std::string what = e.what();
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw ScenarioError(source, "", "malformed JSON: " + what);
  }
}

std::vector<int> compare_colours_of(const Scenario& s) {
  if (s.compare_colours.size() == s.compare.size()) return s.compare_colours;
  std::vector<int> in_order(s.compare.size());
  for (std::size_t i = 0; i < in_order.size(); ++i) in_order[i] = static_cast<int>(i);
  return in_order;
}

int free_compare_colour(const std::vector<int>& colours) {
  int c = 0;
  while (std::find(colours.begin(), colours.end(), c) != colours.end()) ++c;
  return c;
}

void validate(const Scenario& s, const std::string& source) {
  check_fields(s, source);
  if (s.duration_s * s.output_rate_hz > 2e7) {
    throw ScenarioError(
        source, "output_rate_hz",
        "duration_s × output_rate_hz is over 20 million samples; lower one of them");
  }
  throw_first(smarm::validate(s.plant), source);
  if (const auto err = check(s.controller)) {
    throw ScenarioError(source, "controller." + err->key, err->message);
  }
  if (const auto err = check(s.actuator)) {
    throw ScenarioError(source, "actuator." + err->key, err->message);
  }
  check_fields(s.solver, source);
  if (find_controller_kind(s.controller.type)->needs_reference && !s.reference) {
    throw ScenarioError(source, "reference",
                        "the " + s.controller.type + " controller needs a reference");
  }
  auto check_signal = [&](const SignalSpec& sig, const std::string& key) {
    if (auto err = check(sig)) {
      const auto colon = err->find(':');
      throw ScenarioError(source, key + "." + err->substr(0, colon), err->substr(colon + 2));
    }
  };
  if (!s.compare.empty() && (s.compare.size() < 2 || s.compare.size() > 4)) {
    throw ScenarioError(
        source, "compare",
        "lists 2 to 4 controllers to compare (got " + std::to_string(s.compare.size()) + ")");
  }
  for (std::size_t i = 0; i < s.compare.size(); ++i) {
    const std::string key = "compare[" + std::to_string(i) + "]";
    if (const auto err = check(s.compare[i])) {
      throw ScenarioError(source, key + "." + err->key, err->message);
    }
    if (find_controller_kind(s.compare[i].type)->needs_reference && !s.reference) {
      throw ScenarioError(source, key,
                          "the " + s.compare[i].type + " controller needs a reference");
    }
  }
  if (!s.compare_colours.empty()) {
    if (s.compare_colours.size() != s.compare.size()) {
      throw ScenarioError(source, "compare",
                          std::to_string(s.compare_colours.size()) + " colours for " +
                              std::to_string(s.compare.size()) + " controllers");
    }
    for (std::size_t i = 0; i < s.compare_colours.size(); ++i) {
      const std::string key = "compare[" + std::to_string(i) + "].colour";
      const int c = s.compare_colours[i];
      if (c < 0 || c >= kCompareColours) {
        throw ScenarioError(
            source, key,
            "must be 0 … " + std::to_string(kCompareColours - 1) + ", got " + std::to_string(c));
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (s.compare_colours[j] == c) {
          throw ScenarioError(source, key,
                              "colour " + std::to_string(c) + " is compare[" + std::to_string(j) +
                                  "]'s already: each entry has a colour of its own");
        }
      }
    }
  }
  if (s.reference) check_signal(*s.reference, "reference");
  check_signal(s.controller.voltage, "controller.voltage");
}

Scenario scenario_from_json(const json& doc, const std::string& source,
                            const std::filesystem::path& base_dir) {
  Scenario s;
  StrictReader top(doc, "", source);
  read_fields(top, s);
  read_section(top, s.plant, source);

  bool has_voltage = false;
  const ControllerKind* kind = find_controller_kind(s.controller.type);
  // Old files kept the actuator's limits under "controller"; they are read from there too.
  std::optional<ActuatorSettings> legacy_actuator;
  std::string legacy_key;
  if (const json* ctrl = top.find("controller")) {
    LegacyLimits legacy{&legacy_actuator, &legacy_key, s.actuator};
    s.controller = read_controller(*ctrl, "controller", source, base_dir, s.controller.voltage,
                                   &has_voltage, &legacy);
    kind = find_controller_kind(s.controller.type);
  }
  if (kind->has_program && !has_voltage) {
    throw ScenarioError(
        source, "controller.voltage",
        "required when controller.type is " + std::string(kind->type) + " (the voltage program)");
  }
  if (legacy_actuator) {
    if (top.find("actuator")) {
      throw ScenarioError(source, "controller." + legacy_key,
                          "belongs to the actuator: set actuator." + legacy_key +
                              " (this scenario has an actuator object)");
    }
    s.actuator = *legacy_actuator;
  }
  read_section(top, s.actuator, source);

  if (const json* ref = top.find("reference")) {
    if (ref->is_null()) {
      s.reference.reset();
    } else {
      s.reference = read_signal(*ref, "reference", "deg", source, base_dir);
    }
  } else if (!kind->needs_reference) {
    s.reference.reset();  // an open-loop run has no target unless one is given
  }

  if (const json* list = top.find("compare")) {
    if (!list->is_array()) {
      throw ScenarioError(source, "compare",
                          "must be an array of controllers, got " + json_type_name(*list));
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string prefix = "compare[" + std::to_string(i) + "]";
      // The entry's colour is the list's, not the controller's: read apart, then the rest.
      json entry = (*list)[i];
      if (entry.is_object() && entry.contains("colour")) {
        const json only_colour = {{"colour", entry["colour"]}};
        StrictReader colour(only_colour, prefix, source);
        long c = 0;
        colour.integer("colour", c, 0, kCompareColours - 1);
        if (s.compare_colours.size() != i) {
          throw ScenarioError(source, prefix + ".colour",
                              "give every compare entry a colour, or none (compare[0] has none)");
        }
        s.compare_colours.push_back(static_cast<int>(c));
        entry.erase("colour");
      } else if (!s.compare_colours.empty()) {
        throw ScenarioError(source, prefix + ".colour",
                            "missing: give every compare entry a colour, or none (compare[0] "
                            "has one)");
      }
      bool program = false;
      ControllerSettings c =
          read_controller(entry, prefix, source, base_dir, s.controller.voltage, &program, nullptr);
      s.compare.push_back(std::move(c));
    }
  }

  read_section(top, s.solver, source);
  top.finish();
  validate(s, source);
  return s;
}

std::string read_scenario_text(const std::filesystem::path& path) {
  try {
    return read_file(path, kMaxScenarioBytes);
  } catch (const FileError& e) {
    // "PATH: reason" → ScenarioError(PATH, "", reason), like every other scenario error.
    const std::string what = e.what();
    const std::string prefix = path.string() + ": ";
    throw ScenarioError(path.string(), "",
                        what.starts_with(prefix) ? what.substr(prefix.size()) : what);
  }
}

Scenario load_scenario_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  return scenario_from_json(parse_json_text(read_scenario_text(path), source), source,
                            path.parent_path());
}

json scenario_to_json(const Scenario& s) {
  json compare = json::array();
  for (std::size_t i = 0; i < s.compare.size(); ++i) {
    const ControllerSettings& c = s.compare[i];
    json j = controller_to_json(c);
    if (!find_controller_kind(c.type)->has_program) j.erase("voltage");
    if (i < s.compare_colours.size()) j["colour"] = s.compare_colours[i];
    compare.push_back(j);
  }
  json doc = write_fields(s);
  doc["plant"] = write_fields(s.plant);
  doc["controller"] = controller_to_json(s.controller);
  doc["actuator"] = write_fields(s.actuator);
  doc["reference"] = s.reference ? signal_to_json(*s.reference, "deg") : json(nullptr);
  doc["solver"] = write_fields(s.solver);
  if (!s.compare.empty()) doc["compare"] = compare;
  return doc;
}

const json* find_key(const json& doc, const std::string& dotted) {
  const json* node = &doc;
  for (std::size_t begin = 0; node;) {
    const auto dot = dotted.find('.', begin);
    const std::string part = dotted.substr(begin, dot == std::string::npos ? dot : dot - begin);
    node = node->is_object() && node->contains(part) ? &(*node)[part] : nullptr;
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return node;
}

void apply_override(json& doc, std::string_view assignment) {
  const std::string text(assignment);
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ScenarioError("--set " + text, "", "expected KEY=VALUE, e.g. controller.K=5");
  }
  const std::string path(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  json* node = &doc;
  std::size_t begin = 0;
  while (true) {
    const auto dot = path.find('.', begin);
    const std::string part = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    if (part.empty()) throw ScenarioError("--set " + text, path, "empty part in the key path");
    if (!node->is_object()) {
      throw ScenarioError("--set " + text, path.substr(0, begin ? begin - 1 : 0),
                          "is not an object, cannot set '" + part + "' in it");
    }
    if (dot == std::string::npos) {
      // A JSON number too large for a double (1e400) is an error, not the string "1e400";
      // words that strtod() would read as numbers (nan, inf, 0x10) are strings.
      if (looks_like_json_number(value)) {
        const double numeric = std::strtod(value.c_str(), nullptr);
        if (!std::isfinite(numeric)) {
          throw ScenarioError("--set " + text, path, "number out of range");
        }
      }
      json parsed = json::parse(value, nullptr, /*allow_exceptions=*/false);
      if (parsed.is_discarded()) parsed = json(value);
      if (path == "controller.type") drop_other_kinds_parameters(*node, parsed);
      (*node)[part] = parsed;
      return;
    }
    node = &(*node)[part];
    if (node->is_null()) *node = json::object();
    begin = dot + 1;
  }
}

}  // namespace smarm
