#include "core/lesson.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/presets.hpp"

namespace smarm {

using nlohmann::json;

Scenario apply_assignments(const Scenario& base, const std::vector<std::string>& set,
                           const std::string& where) {
  if (set.empty()) return base;
  json doc = scenario_to_json(base);
  for (const std::string& a : set) apply_override(doc, a);
  return scenario_from_json(doc, where, {});
}

Lesson lesson_from_json(const json& doc, const std::string& source) {
  auto fail = [&](const std::string& key, const std::string& why) -> void {
    throw ScenarioError(source, key, why);
  };
  if (!doc.is_object()) fail("", "a lesson is a JSON object");
  for (const auto& [key, value] : doc.items()) {
    if (key != "title" && key != "summary" && key != "steps") fail(key, "unknown key");
  }
  Lesson lesson;
  if (!doc.contains("title") || !doc["title"].is_string()) fail("title", "a string is required");
  lesson.title = doc["title"].get<std::string>();
  if (doc.contains("summary")) {
    if (!doc["summary"].is_string()) fail("summary", "must be a string");
    lesson.summary = doc["summary"].get<std::string>();
  }
  if (!doc.contains("steps") || !doc["steps"].is_array() || doc["steps"].empty()) {
    fail("steps", "a list of at least one step is required");
  }
  // What each step runs: the scenario of the last preset or scenario loaded, with the
  // assignments so far.
  std::optional<Scenario> running;
  double reached_s = 0.0;  // where the steps so far leave the run
  for (std::size_t i = 0; i < doc["steps"].size(); ++i) {
    const json& s = doc["steps"][i];
    const std::string at = "steps[" + std::to_string(i) + "]";
    if (!s.is_object()) fail(at, "a step is a JSON object");
    for (const auto& [key, value] : s.items()) {
      if (key != "text" && key != "preset" && key != "scenario" && key != "set" &&
          key != "run_to_s" && key != "highlight") {
        fail(at + "." + key,
             "unknown key (a step takes text, preset, scenario, set, run_to_s, "
             "highlight)");
      }
    }
    LessonStep step;
    if (!s.contains("text") || !s["text"].is_string()) fail(at + ".text", "a string is required");
    step.text = s["text"].get<std::string>();
    if (s.contains("preset") && s.contains("scenario")) {
      fail(at, "a step loads a preset or a scenario, not both");
    }
    if (s.contains("preset")) {
      if (!s["preset"].is_string()) fail(at + ".preset", "must be a preset's name");
      step.preset = s["preset"].get<std::string>();
      try {
        running = load_preset(*step.preset);
        reached_s = 0.0;
      } catch (const ScenarioError& e) {
        fail(at + ".preset", e.what());
      }
    }
    if (s.contains("scenario")) {
      step.scenario = scenario_from_json(s["scenario"], source + ": " + at + ".scenario", {});
      running = step.scenario;
      reached_s = 0.0;
    }
    if (!running) fail(at, "the first step must load a preset or a scenario");
    if (s.contains("set")) {
      if (!s["set"].is_array()) fail(at + ".set", "a list of \"KEY=VALUE\" strings is required");
      for (std::size_t k = 0; k < s["set"].size(); ++k) {
        if (!s["set"][k].is_string()) {
          fail(at + ".set[" + std::to_string(k) + "]", "must be a \"KEY=VALUE\" string");
        }
        step.set.push_back(s["set"][k].get<std::string>());
      }
      running = apply_assignments(*running, step.set, source + ": " + at + ".set");
    }
    if (s.contains("run_to_s")) {
      if (!s["run_to_s"].is_number()) fail(at + ".run_to_s", "must be a time in seconds");
      step.run_to_s = s["run_to_s"].get<double>();
      if (!(*step.run_to_s > reached_s) || *step.run_to_s > running->duration_s) {
        std::ostringstream why;
        why << "must be later than the step before leaves the run (" << reached_s
            << " s) and within it (" << running->duration_s << " s)";
        fail(at + ".run_to_s", why.str());
      }
      reached_s = *step.run_to_s;
    }
    if (s.contains("highlight")) {
      if (!s["highlight"].is_string()) fail(at + ".highlight", "must be a scenario key");
      step.highlight = s["highlight"].get<std::string>();
    }
    lesson.steps.push_back(std::move(step));
  }
  return lesson;
}

Lesson load_lesson_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path.string(), "", "cannot be read");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ScenarioError(path.string(), "", std::string("malformed JSON: ") + e.what());
  }
  return lesson_from_json(doc, path.string());
}

}  // namespace smarm
