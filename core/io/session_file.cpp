#include "core/io/session_file.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/file_io.hpp"
#include "core/io/csv.hpp"
#include "core/scenario/strict_reader.hpp"
#include "core/sim/run_history.hpp"

namespace smarm {
namespace {

using json = nlohmann::json;

constexpr std::string_view kFormat = "smarm-session";

// The scenario sections a change of each kind writes. Every kind writes the compare list
// too: a change of the run's own controller is the list's first entry as well.
std::vector<std::string_view> sections_of(LiveChangeKind kind) {
  switch (kind) {
    case LiveChangeKind::plant:
      return {"plant"};
    case LiveChangeKind::controller:
      return {"controller"};
    case LiveChangeKind::actuator:
      return {"actuator"};
    case LiveChangeKind::reference:
      return {"reference"};
    case LiveChangeKind::compared_controller:
      return {};
    case LiveChangeKind::settings:
      break;
  }
  return {"plant", "controller", "actuator", "reference"};
}

// A scenario read from inside the session: its errors name the key from the file's top.
Scenario scenario_at(const json& doc, const std::string& key, const std::string& source) {
  try {
    return scenario_from_json(doc, source);
  } catch (const ScenarioError& e) {
    throw ScenarioError(source, e.key().empty() ? key : key + "." + e.key(), e.reason());
  }
}

const json& array_at(StrictReader& r, std::string_view key, std::size_t max_items,
                     const std::string& what) {
  static const json empty = json::array();
  const json* v = r.find(key);
  if (!v) return empty;
  if (!v->is_array()) r.fail(key, "must be an array, got " + json_type_name(*v));
  if (v->size() > max_items) {
    r.fail(key, "has " + std::to_string(v->size()) + " " + what + ", more than the " +
                    std::to_string(max_items) + " a session keeps");
  }
  return *v;
}

std::string label_at(StrictReader& r, std::string_view key) {
  std::string label;
  if (!r.find(key)) r.fail(key, "is missing");
  r.string(key, label);
  if (label.size() > kMaxSessionLabelBytes) {
    r.fail(key, "is longer than " + std::to_string(kMaxSessionLabelBytes) + " bytes");
  }
  return label;
}

double required_number(StrictReader& r, std::string_view key) {
  double v = 0.0;
  if (!r.find(key)) r.fail(key, "is missing");
  r.number(key, v);
  return v;
}

json view_to_json(const SessionView& v) {
  json j;
  j["shown"] = v.shown;
  j["text_scale"] = v.text_scale;
  j["plot_window_s"] = v.plot_window_s;
  j["speed"] = v.speed;
  j["run_past_end"] = v.run_past_end;
  j["cursor_s"] = v.cursor_s ? json(*v.cursor_s) : json(nullptr);
  j["enlarged_plot"] = v.enlarged_plot ? json(*v.enlarged_plot) : json(nullptr);
  j["metrics_from_s"] = v.metrics_from_s;
  return j;
}

SessionView view_from_json(const json& j, const std::string& source, double time_s) {
  StrictReader r(j, "view", source);
  SessionView v;
  r.string("shown", v.shown);
  if (v.shown != "both" && v.shown != "plots" && v.shown != "scene") {
    r.fail("shown", "must be \"both\", \"plots\" or \"scene\"");
  }
  auto in_range = [&](std::string_view key, double& out, double lo, double hi) {
    r.number(key, out);
    if (out < lo || out > hi) {
      std::ostringstream o;
      o << "must be within " << lo << " … " << hi;
      r.fail(key, o.str());
    }
  };
  in_range("text_scale", v.text_scale, 1.0, 2.5);
  in_range("plot_window_s", v.plot_window_s, 5.0, 3600.0);
  in_range("speed", v.speed, 0.1, 100.0);
  in_range("metrics_from_s", v.metrics_from_s, 0.0, 1e9);
  r.boolean("run_past_end", v.run_past_end);
  if (const json* c = r.find("cursor_s"); c && !c->is_null()) {
    double t = 0.0;
    in_range("cursor_s", t, 0.0, time_s);
    v.cursor_s = t;
  }
  if (const json* e = r.find("enlarged_plot"); e && !e->is_null()) {
    long i = 0;
    r.integer("enlarged_plot", i, 0, 63);
    v.enlarged_plot = static_cast<std::size_t>(i);
  }
  r.finish();
  return v;
}

json change_to_json(const LiveChange& c) {
  const json after = scenario_to_json(c.after);
  json j;
  j["t_s"] = c.t_s;
  j["change"] = std::string(live_change_name(c.kind));
  for (std::string_view key : sections_of(c.kind)) j[std::string(key)] = after.at(key);
  if (after.contains("compare")) j["compare"] = after["compare"];
  if (c.kind == LiveChangeKind::compared_controller) j["compared"] = c.compared;
  return j;
}

// The settings after change `i`: those before it with its sections in their place.
LiveChange change_from_json(const json& j, std::size_t i, const json& before, double earliest_s,
                            const std::string& source) {
  const std::string where = "changes[" + std::to_string(i) + "]";
  StrictReader r(j, where, source);
  LiveChange c;
  c.t_s = required_number(r, "t_s");
  if (c.t_s < earliest_s) r.fail("t_s", "is before the change before it");
  std::string name;
  if (!r.find("change")) r.fail("change", "is missing");
  r.string("change", name);
  const auto kind = live_change_kind(name);
  if (!kind) {
    r.fail("change",
           "must be plant, controller, actuator, reference, settings or compared_controller");
  }
  c.kind = *kind;
  json doc = before;
  for (std::string_view key : sections_of(c.kind)) {
    const json* part = r.find(key);
    if (!part) r.fail(key, "is missing (a change of " + name + " gives it)");
    doc[std::string(key)] = *part;
  }
  if (const json* compare = r.find("compare")) {
    doc["compare"] = *compare;
  } else {
    doc.erase("compare");
  }
  if (c.kind == LiveChangeKind::compared_controller) {
    long index = 0;
    if (!r.find("compared")) r.fail("compared", "is missing");
    r.integer("compared", index, 0, 2);
    c.compared = static_cast<std::size_t>(index);
  }
  r.finish();
  c.after = scenario_at(doc, where, source);
  if (c.kind == LiveChangeKind::compared_controller && c.compared + 1 >= c.after.compare.size()) {
    r.fail("compared", "names no controller of the compare list");
  }
  return c;
}

}  // namespace

std::vector<Sample> bounded_pinned_samples(std::span<const Sample> samples) {
  if (samples.size() <= kMaxPinnedSamples) return {samples.begin(), samples.end()};
  // Blocks few enough that each keeps at most kMaxKeptPerBlock samples within the bound.
  const std::size_t blocks = kMaxPinnedSamples / kMaxKeptPerBlock;
  const std::size_t block = (samples.size() + blocks - 1) / blocks;
  return keep_block_extremes(samples, block);
}

std::string session_to_text(const Session& s) {
  json doc;
  doc["format"] = std::string(kFormat);
  doc["version"] = kSessionVersion;
  doc["scenario"] = scenario_to_json(s.journal.start);
  json changes = json::array();
  for (const LiveChange& c : s.journal.changes) changes.push_back(change_to_json(c));
  doc["changes"] = changes;
  doc["time_s"] = s.time_s;
  json markers = json::array();
  for (const ChangeMarker& m : s.markers) markers.push_back({{"t_s", m.t_s}, {"label", m.label}});
  doc["markers"] = markers;
  json pinned = json::array();
  for (const PinnedRunRecord& p : s.pinned) {
    std::ostringstream csv;
    write_csv(csv, bounded_pinned_samples(p.samples));
    pinned.push_back({{"label", p.label}, {"samples_csv", csv.str()}});
  }
  doc["pinned"] = pinned;
  doc["pins_made"] = s.pins_made;
  doc["view"] = view_to_json(s.view);
  doc["scenario_file"] = s.scenario_file;
  doc["saved_scenario"] = scenario_to_json(s.saved_scenario);
  return doc.dump(1) + "\n";
}

Session session_from_text(std::string_view text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // The parser ran out of text: a save or a copy that stopped half-way.
    if (e.byte >= text.size()) {
      throw ScenarioError(source, "",
                          "is cut short: the file ends inside its JSON (a copy or a save that "
                          "stopped half-way)");
    }
    doc = parse_json_text(text, source);  // throws, naming the line and column
  }
  StrictReader top(doc, "", source, "is not a session file (its text is not a JSON object)");
  std::string format;
  top.string("format", format);
  if (format != kFormat) {
    top.fail("format", "must be \"smarm-session\": this is not a session file");
  }
  long version = 0;
  if (!top.find("version")) top.fail("version", "is missing");
  top.integer("version", version, 0, 1000000);
  if (version != kSessionVersion) {
    top.fail("version", std::to_string(version) + " is not the version this workbench reads (" +
                            std::to_string(kSessionVersion) + ")");
  }
  Session s;
  const json* start = top.find("scenario");
  if (!start) top.fail("scenario", "is missing");
  s.journal.start = scenario_at(*start, "scenario", source);
  const json& changes = array_at(top, "changes", kMaxLiveChanges, "changes");
  json before = *start;
  double earliest = 0.0;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    LiveChange c = change_from_json(changes[i], i, before, earliest, source);
    before = scenario_to_json(c.after);
    earliest = c.t_s;
    s.journal.changes.push_back(std::move(c));
  }
  s.time_s = required_number(top, "time_s");
  if (s.time_s < earliest) top.fail("time_s", "is before the last change");
  const json& markers = array_at(top, "markers", kMaxLiveChanges, "markers");
  for (std::size_t i = 0; i < markers.size(); ++i) {
    StrictReader r(markers[i], "markers[" + std::to_string(i) + "]", source);
    ChangeMarker m;
    m.t_s = required_number(r, "t_s");
    m.label = label_at(r, "label");
    r.finish();
    s.markers.push_back(std::move(m));
  }
  const json& pinned = array_at(top, "pinned", kMaxSessionPinned, "pinned runs");
  for (std::size_t i = 0; i < pinned.size(); ++i) {
    const std::string where = "pinned[" + std::to_string(i) + "]";
    StrictReader r(pinned[i], where, source);
    PinnedRunRecord p;
    p.label = label_at(r, "label");
    std::string csv;
    if (!r.find("samples_csv")) r.fail("samples_csv", "is missing");
    r.string("samples_csv", csv);
    r.finish();
    std::istringstream in(csv);
    try {
      p.samples = read_csv_log(in).samples;
    } catch (const std::exception& e) {
      r.fail("samples_csv", e.what());
    }
    if (p.samples.empty()) r.fail("samples_csv", "has no samples");
    if (p.samples.size() > kMaxPinnedSamples + kMaxKeptPerBlock) {
      r.fail("samples_csv", "has more than the " + std::to_string(kMaxPinnedSamples) +
                                " samples a session keeps of a pinned run");
    }
    s.pinned.push_back(std::move(p));
  }
  top.integer("pins_made", s.pins_made, 0, 1000000000);
  if (const json* v = top.find("view")) s.view = view_from_json(*v, source, s.time_s);
  top.string("scenario_file", s.scenario_file);
  if (const json* saved = top.find("saved_scenario")) {
    s.saved_scenario = scenario_at(*saved, "saved_scenario", source);
  } else {
    s.saved_scenario = s.journal.start;
  }
  top.finish();
  return s;
}

void save_session_file(const std::filesystem::path& path, const Session& s) {
  const std::string text = session_to_text(s);
  AtomicFile out(path);
  out.write(text);
  out.commit();
}

Session load_session_file(const std::filesystem::path& path) {
  return session_from_text(read_file(path, kMaxSessionBytes), path.string());
}

}  // namespace smarm
