#include "core/scenario/lesson.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/file_io.hpp"
#include "core/scenario/json_text.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/strict_reader.hpp"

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
  StrictReader top(doc, "", source, "a lesson is a JSON object");
  const json* title = top.find("title");
  const json* summary = top.find("summary");
  const json* steps = top.find("steps");
  top.finish();
  Lesson lesson;
  if (!title || !title->is_string()) top.fail("title", "a string is required");
  lesson.title = title->get<std::string>();
  if (summary) {
    if (!summary->is_string()) top.fail("summary", "must be a string");
    lesson.summary = summary->get<std::string>();
  }
  if (!steps || !steps->is_array() || steps->empty()) {
    top.fail("steps", "a list of at least one step is required");
  }
  // What each step runs: the scenario of the last preset or scenario loaded, with the
  // assignments so far.
  std::optional<Scenario> running;
  double reached_s = 0.0;  // where the steps so far leave the run
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const std::string at = "steps[" + std::to_string(i) + "]";
    StrictReader r((*steps)[i], at, source, "a step is a JSON object");
    const json* text = r.find("text");
    const json* preset = r.find("preset");
    const json* scenario = r.find("scenario");
    const json* set = r.find("set");
    const json* run_to_s = r.find("run_to_s");
    const json* highlight = r.find("highlight");
    r.finish("unknown key (a step takes " + r.asked() + ")");
    LessonStep step;
    if (!text || !text->is_string()) r.fail("text", "a string is required");
    step.text = text->get<std::string>();
    if (preset && scenario) r.fail("", "a step loads a preset or a scenario, not both");
    if (preset) {
      if (!preset->is_string()) r.fail("preset", "must be a preset's name");
      step.preset = preset->get<std::string>();
      try {
        running = load_preset(*step.preset);
        reached_s = 0.0;
      } catch (const ScenarioError& e) {
        r.fail("preset", e.what());
      }
    }
    if (scenario) {
      step.scenario = scenario_from_json(*scenario, source + ": " + at + ".scenario", {});
      running = step.scenario;
      reached_s = 0.0;
    }
    if (!running) r.fail("", "the first step must load a preset or a scenario");
    if (set) {
      if (!set->is_array()) r.fail("set", "a list of \"KEY=VALUE\" strings is required");
      for (std::size_t k = 0; k < set->size(); ++k) {
        if (!(*set)[k].is_string()) {
          r.fail("set[" + std::to_string(k) + "]", "must be a \"KEY=VALUE\" string");
        }
        step.set.push_back((*set)[k].get<std::string>());
      }
      running = apply_assignments(*running, step.set, source + ": " + at + ".set");
    }
    if (run_to_s) {
      if (!run_to_s->is_number()) r.fail("run_to_s", "must be a time in seconds");
      step.run_to_s = run_to_s->get<double>();
      if (!(*step.run_to_s > reached_s) || *step.run_to_s > running->duration_s) {
        std::ostringstream why;
        why << "must be later than the step before leaves the run (" << reached_s
            << " s) and within it (" << running->duration_s << " s)";
        r.fail("run_to_s", why.str());
      }
      reached_s = *step.run_to_s;
    }
    if (highlight) {
      if (!highlight->is_string()) r.fail("highlight", "must be a scenario key");
      step.highlight = highlight->get<std::string>();
    }
    lesson.steps.push_back(std::move(step));
  }
  return lesson;
}

namespace {

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

// "key: value" with a key of letters, digits and _; nothing for another line.
std::optional<std::pair<std::string, std::string>> key_value(const std::string& line) {
  const auto colon = line.find(':');
  if (colon == std::string::npos || colon == 0) return std::nullopt;
  for (std::size_t i = 0; i < colon; ++i) {
    const char c = line[i];
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return std::nullopt;
  }
  return std::pair{line.substr(0, colon), trimmed(std::string_view(line).substr(colon + 1))};
}

}  // namespace

Lesson lesson_from_markdown(const std::string& text, const std::string& source,
                            const std::filesystem::path& folder) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
  }
  auto fail = [&](std::size_t index, const std::string& why) {
    throw ScenarioError(source + ":" + std::to_string(index + 1), "", why);
  };
  std::size_t i = 0;
  if (lines.empty() || trimmed(lines[0]) != "---") {
    fail(0, "a Markdown lesson opens with a front matter: a line ---, title: …, a line ---");
  }
  json doc = json::object();
  for (++i;; ++i) {
    if (i == lines.size()) fail(i - 1, "the front matter has no closing --- line");
    const std::string line = trimmed(lines[i]);
    if (line == "---") break;
    if (line.empty() || line.front() == '#') continue;
    const auto kv = key_value(line);
    if (!kv || (kv->first != "title" && kv->first != "summary")) {
      fail(i, "the front matter takes title: and summary: lines, not \"" + line + "\"");
    }
    doc[kv->first] = kv->second;
  }
  // The steps: separated by --- lines, each with its key lines first.
  json steps = json::array();
  const auto finish_step = [&](json& step, std::string& body, std::size_t started) {
    const std::string t = trimmed(body);
    if (t.empty() && step.empty()) return;  // nothing between two --- lines
    if (t.empty()) fail(started, "a step needs text after its key lines");
    step["text"] = t;
    steps.push_back(std::move(step));
    step = json::object();
    body.clear();
  };
  json step = json::object();
  std::string body;
  bool in_keys = true;
  std::size_t started = i + 1;
  for (++i; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (trimmed(line) == "---") {
      finish_step(step, body, started);
      in_keys = true;
      started = i + 1;
      continue;
    }
    if (in_keys) {
      if (trimmed(line).empty()) {
        if (!step.empty()) in_keys = false;  // the blank line after the keys
        continue;
      }
      const auto kv = key_value(trimmed(line));
      static const std::vector<std::string> keys = {"preset", "scenario", "set", "run_to_s",
                                                    "highlight"};
      if (kv && std::find(keys.begin(), keys.end(), kv->first) != keys.end()) {
        const auto& [key, value] = *kv;
        if (key == "set") {
          step["set"].push_back(value);
        } else if (step.contains(key)) {
          fail(i, key + ": given twice in the step");
        } else if (key == "run_to_s") {
          std::size_t used = 0;
          double t = 0.0;
          try {
            t = std::stod(value, &used);
          } catch (const std::exception&) {
            used = 0;
          }
          if (used == 0 || used != value.size())
            fail(i, "run_to_s: \"" + value + "\" is not seconds");
          step["run_to_s"] = t;
        } else if (key == "scenario") {
          const std::filesystem::path file = folder / value;
          try {
            step["scenario"] = scenario_to_json(load_scenario_file(file));
          } catch (const ScenarioError& e) {
            fail(i, std::string("scenario: ") + e.what());
          }
        } else {
          step[key] = value;
        }
        continue;
      }
      in_keys = false;  // the text starts
    }
    body.append(line).append("\n");
  }
  finish_step(step, body, started);
  doc["steps"] = std::move(steps);
  Lesson lesson = lesson_from_json(doc, source);
  lesson.markdown = true;
  return lesson;
}

Lesson load_lesson_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file(path, kMaxScenarioBytes);
  } catch (const FileError& e) {
    throw ScenarioError(path.string(), "", e.what());
  }
  if (path.extension() == ".md") {
    return lesson_from_markdown(text, path.string(), path.parent_path());
  }
  return lesson_from_json(parse_json_text(text, path.string()), path.string());
}

}  // namespace smarm
