#include "core/fmu/fmu_state.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace smarm {
namespace {

constexpr std::array<std::pair<FmuMode, std::string_view>, 5> kModes{{
    {FmuMode::instantiated, "Instantiated"},
    {FmuMode::initialization, "InitializationMode"},
    {FmuMode::step_complete, "stepComplete"},
    {FmuMode::terminated, "terminated"},
    {FmuMode::error, "error"},
}};

nlohmann::json changes_json(const std::vector<FmuChange>& changes) {
  auto a = nlohmann::json::array();
  for (const FmuChange& c : changes) a.push_back({c.vr, c.value});
  return a;
}

std::vector<FmuChange> changes_of(const nlohmann::json& a) {
  std::vector<FmuChange> out;
  for (const auto& c : a.get_ref<const nlohmann::json::array_t&>()) {
    if (!c.is_array() || c.size() != 2) throw std::runtime_error("a change is not [vr, value]");
    out.push_back({c.at(0).get<unsigned>(), c.at(1).get<double>()});
  }
  return out;
}

double finite(const nlohmann::json& j, const char* what) {
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw std::runtime_error(std::string(what) + " is not finite");
  return v;
}

}  // namespace

std::string_view fmu_mode_name(FmuMode mode) {
  for (const auto& [m, name] : kModes)
    if (m == mode) return name;
  return "error";
}

std::string serialize(const FmuSnapshot& s) {
  nlohmann::json j;
  j["format"] = "smarm-fmu-state";
  j["version"] = 1;
  j["mode"] = std::string(fmu_mode_name(s.mode));
  j["start"] = scenario_to_json(s.start);
  j["start_time_s"] = s.start_time_s;
  j["t_s"] = s.t_s;
  auto journal = nlohmann::json::array();
  for (const FmuJournalEntry& e : s.journal) journal.push_back({e.t_s, changes_json(e.changes)});
  j["journal"] = std::move(journal);
  j["pending"] = changes_json(s.pending);
  j["reference_set"] = s.reference_set;
  return j.dump();
}

FmuSnapshot deserialize_snapshot(std::string_view bytes, const std::filesystem::path& base_dir) {
  try {
    const nlohmann::json j = nlohmann::json::parse(bytes);
    if (j.at("format") != "smarm-fmu-state" || j.at("version") != 1) {
      throw std::runtime_error("not a state of this FMU's version (format, version)");
    }
    FmuSnapshot s;
    const std::string mode = j.at("mode").get<std::string>();
    bool known = false;
    for (const auto& [m, name] : kModes) {
      if (name == mode) {
        s.mode = m;
        known = true;
      }
    }
    if (!known) throw std::runtime_error("unknown mode");
    s.start = scenario_from_json(j.at("start"), "FMU state", base_dir);
    s.start_time_s = finite(j.at("start_time_s"), "start_time_s");
    s.t_s = finite(j.at("t_s"), "t_s");
    for (const auto& e : j.at("journal").get_ref<const nlohmann::json::array_t&>()) {
      if (!e.is_array() || e.size() != 2)
        throw std::runtime_error("a journal entry is not [t, changes]");
      s.journal.push_back({finite(e.at(0), "a change's time"), changes_of(e.at(1))});
    }
    s.pending = changes_of(j.at("pending"));
    s.reference_set = j.at("reference_set").get<bool>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a serialized FMU state: ") + e.what());
  }
}

}  // namespace smarm
