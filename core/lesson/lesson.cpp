#include "core/lesson/lesson.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"
#include "core/lesson/lesson_text.hpp"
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

std::vector<std::string> highlight_keys(const Scenario& running) {
  std::vector<std::string> keys;
  if (const ControllerKind* kind = find_controller_kind(running.controller.type)) {
    for (const ControllerParam& p : kind->params)
      keys.push_back("controller." + std::string(p.key));
  }
  for (const char* k : {"actuator.v_max_V", "actuator.v_min_V", "plant.T_amb_C",
                        "plant.latent_heat", "reference"}) {
    keys.emplace_back(k);
  }
  return keys;
}

std::pair<double, double> step_span(const Lesson& lesson, std::size_t i) {
  double from = 0.0;
  for (std::size_t k = 0; k <= i && k < lesson.steps.size(); ++k) {
    const LessonStep& st = lesson.steps[k];
    if (st.loads()) from = 0.0;
    if (k == i) return {from, st.run_to_s.value_or(from)};
    if (st.run_to_s) from = *st.run_to_s;
  }
  return {from, from};
}

namespace {

// A live change reaches the run only through these parts of the scenario (the window's
// apply_settings); the others take effect only when a step loads a run.
bool same_but_live_parts(Scenario a, const Scenario& b) {
  a.actuator = b.actuator;
  a.controller = b.controller;
  a.plant = b.plant;
  a.reference = b.reference;
  return a == b;
}

std::string text_of(StrictReader& r, const json* v, std::string_view key, std::size_t max_bytes) {
  if (!v || !v->is_string()) r.fail(key, "a string is required");
  std::string s = v->get<std::string>();
  if (const auto bad = invalid_utf8_at(s)) {
    r.fail(key, "is not valid UTF-8 text (byte " + std::to_string(*bad + 1) + ")");
  }
  if (s.size() > max_bytes) {
    r.fail(key, "longer than " + std::to_string(max_bytes) + " bytes, the most a lesson takes");
  }
  return s;
}

Lesson read_lesson(const json& doc, const std::string& source, bool markdown);

}  // namespace

Lesson lesson_from_json(const json& doc, const std::string& source, bool markdown) {
  try {
    return read_lesson(doc, source, markdown);
  } catch (const ScenarioError& e) {
    // The strict reader names an unknown key as written, and a scenario's messages quote
    // its values: a key of a megabyte would make a message (and a dialog) of a megabyte.
    if (e.key().size() <= 80 && e.reason().size() <= 400) throw;
    throw ScenarioError(e.where(), excerpt(e.key(), 60), excerpt(e.reason(), 300));
  }
}

namespace {

Lesson read_lesson(const json& doc, const std::string& source, bool markdown) {
  StrictReader top(doc, "", source, "a lesson is a JSON object");
  const json* title = top.find("title");
  const json* summary = top.find("summary");
  const json* steps = top.find("steps");
  top.finish();
  Lesson lesson;
  lesson.markdown = markdown;
  lesson.title = text_of(top, title, "title", kMaxLessonTitleBytes);
  if (summary) lesson.summary = text_of(top, summary, "summary", kMaxLessonSummaryBytes);
  if (!steps || !steps->is_array() || steps->empty()) {
    top.fail("steps", "a list of at least one step is required");
  }
  if (steps->size() > kMaxLessonSteps) {
    top.fail("steps", "more than " + std::to_string(kMaxLessonSteps) +
                          " steps, the most a lesson takes (split it in two)");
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
    const json* pin = r.find("pin");
    const json* expect = r.find("expect");
    const json* open = r.find("open");
    r.finish("unknown key (a step takes " + r.asked() + ")");
    LessonStep step;
    step.text = text_of(r, text, "text", kMaxStepTextBytes);
    try {
      step.html = lesson_html(step.text, markdown);
    } catch (const std::invalid_argument& e) {
      r.fail("text", e.what());
    }
    if (pin) {
      if (!pin->is_boolean()) r.fail("pin", "must be true or false");
      step.pin = pin->get<bool>();
      if (step.pin && reached_s == 0.0) {
        r.fail("pin", "nothing has run yet to pin (pin the run a step before has run)");
      }
    }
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
      if (set->size() > kMaxStepAssignments) {
        r.fail("set", "more than " + std::to_string(kMaxStepAssignments) + " assignments");
      }
      for (std::size_t k = 0; k < set->size(); ++k) {
        const std::string key = "set[" + std::to_string(k) + "]";
        if (!(*set)[k].is_string()) r.fail(key, "must be a \"KEY=VALUE\" string");
        step.set.push_back((*set)[k].get<std::string>());
        Scenario after;
        try {
          after = apply_assignments(*running, step.set, source + ": " + at + ".set");
        } catch (const ScenarioError& e) {
          r.fail(key, "\"" + excerpt(step.set.back()) + "\": " + excerpt(e.reason(), 160));
        }
        if (!step.loads()) {
          if (!same_but_live_parts(*running, after)) {
            r.fail(key, "\"" + excerpt(step.set.back()) +
                            "\" takes effect only with preset or scenario (a live change "
                            "sets controller., actuator., plant. and reference keys)");
          }
        }
      }
      running = apply_assignments(*running, step.set, source + ": " + at + ".set");
    }
    if (run_to_s) {
      if (!run_to_s->is_number() || !std::isfinite(run_to_s->get<double>())) {
        r.fail("run_to_s", "must be a time in seconds");
      }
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
      const std::vector<std::string> keys = highlight_keys(*running);
      if (std::find(keys.begin(), keys.end(), *step.highlight) == keys.end()) {
        std::string list;
        for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
        r.fail("highlight", "\"" + excerpt(*step.highlight) +
                                "\" is not a control a lesson can mark (it can mark " + list + ")");
      }
    }
    if (expect) {
      if (!step.run_to_s) {
        r.fail("expect", "needs run_to_s: a claim is about the run where the step stops it");
      }
      const json list = expect->is_array() ? *expect : json::array({*expect});
      if (list.size() > kMaxStepExpectations) {
        r.fail("expect", "more than " + std::to_string(kMaxStepExpectations) + " expectations");
      }
      const ControllerKind& kind = *find_controller_kind(running->controller.type);
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string key =
            "expect" + (expect->is_array() ? "[" + std::to_string(k) + "]" : "");
        if (!list[k].is_string()) r.fail(key, "must be a claim such as \"theta_deg > 20\"");
        const std::string claim = list[k].get<std::string>();
        try {
          step.expect.push_back(Expectation::parse(claim, kind, running->reference.has_value()));
        } catch (const std::invalid_argument& e) {
          r.fail(key, "\"" + excerpt(claim) + "\": " + e.what());
        }
      }
    }
    if (open) {
      if (!open->is_string() || *open != "model") {
        r.fail("open", "must be \"model\" (Help ▸ Model)");
      }
      step.open = open->get<std::string>();
    }
    lesson.steps.push_back(std::move(step));
  }
  return lesson;
}

}  // namespace

json lesson_to_json(const Lesson& lesson) {
  json steps = json::array();
  for (const LessonStep& st : lesson.steps) {
    json s = {{"text", st.text}};
    if (st.preset) s["preset"] = *st.preset;
    if (st.scenario) s["scenario"] = scenario_to_json(*st.scenario);
    if (!st.set.empty()) s["set"] = st.set;
    if (st.run_to_s) s["run_to_s"] = *st.run_to_s;
    if (st.highlight) s["highlight"] = *st.highlight;
    if (st.pin) s["pin"] = true;
    if (st.open) s["open"] = *st.open;
    if (!st.expect.empty()) {
      json e = json::array();
      for (const Expectation& x : st.expect) e.push_back(x.text());
      s["expect"] = e;
    }
    steps.push_back(std::move(s));
  }
  json doc = {{"title", lesson.title}, {"steps", steps}};
  if (!lesson.summary.empty()) doc["summary"] = lesson.summary;
  return doc;
}

Lesson load_lesson_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file(path, kMaxLessonBytes);  // a regular file: a pipe or device fails at once
  } catch (const FileError& e) {
    const std::string what = e.what();
    const std::string prefix = path.string() + ": ";
    throw ScenarioError(path.string(), "",
                        what.starts_with(prefix) ? what.substr(prefix.size()) : what);
  }
  Lesson lesson;
  if (path.extension() == ".md") {
    lesson = lesson_from_markdown(text, path.string(), path.parent_path());
  } else {
    json doc;
    try {
      doc = parse_json_text(text, path.string());
    } catch (const ScenarioError& e) {
      // The parser's message quotes the token it stopped in, which may be megabytes long.
      throw ScenarioError(e.where(), e.key(), excerpt(e.reason(), 120));
    }
    lesson = lesson_from_json(doc, path.string());
  }
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::absolute(path, ec).parent_path();
  lesson.folder = (ec ? path.parent_path() : folder).string();
  return lesson;
}

}  // namespace smarm
