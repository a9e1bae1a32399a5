// The Markdown form of a lesson (docs/lessons.md, "The same in Markdown"): read line by line
// into the JSON form, which lesson_from_json() then checks.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/lesson/lesson.hpp"

namespace smarm {

using nlohmann::json;

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

// "key: value" with a key of letters, digits and _; nothing for another line.
std::optional<std::pair<std::string, std::string>> key_value(const std::string& line) {
  const auto colon = line.find(':');
  if (colon == std::string::npos || colon == 0 || colon > 32) return std::nullopt;
  for (std::size_t i = 0; i < colon; ++i) {
    const char c = line[i];
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return std::nullopt;
  }
  return std::pair{line.substr(0, colon), trimmed(std::string_view(line).substr(colon + 1))};
}

// Seconds as JSON writes a number: digits, a fraction, an exponent; no hex, inf or nan.
std::optional<double> seconds(const std::string& v) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < v.size() && std::isdigit(static_cast<unsigned char>(v[i]))) ++i;
    return i > from;
  };
  if (!digits()) return std::nullopt;
  if (i < v.size() && v[i] == '.') {
    ++i;
    if (!digits()) return std::nullopt;
  }
  if (i < v.size() && (v[i] == 'e' || v[i] == 'E')) {
    ++i;
    if (i < v.size() && (v[i] == '+' || v[i] == '-')) ++i;
    if (!digits()) return std::nullopt;
  }
  if (i != v.size()) return std::nullopt;
  const double t = std::strtod(v.c_str(), nullptr);
  if (!std::isfinite(t)) return std::nullopt;
  return t;
}

}  // namespace

Lesson lesson_from_markdown(const std::string& text, const std::string& source,
                            const std::filesystem::path& folder) {
  std::string_view all = text;
  if (all.starts_with(kByteOrderMark)) all.remove_prefix(kByteOrderMark.size());
  std::vector<std::string> lines;
  for (std::size_t from = 0; from < all.size();) {
    const std::size_t nl = std::min(all.find('\n', from), all.size());
    std::string line(all.substr(from, nl - from));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    from = nl + 1;
  }
  auto fail = [&](std::size_t index, const std::string& why) {
    throw ScenarioError(source + ":" + std::to_string(index + 1), "", why);
  };
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (const auto bad = invalid_utf8_at(lines[k])) {
      fail(k, "not valid UTF-8 text (byte " + std::to_string(*bad + 1) + " of the line)");
    }
  }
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
      fail(i, "the front matter takes title: and summary: lines, not \"" + excerpt(line) + "\"");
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
  std::size_t scenario_budget = kMaxLessonScenarioBytes;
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
      static const std::vector<std::string> keys = {"preset",    "scenario", "set",    "run_to_s",
                                                    "highlight", "pin",      "expect", "open"};
      if (kv && std::find(keys.begin(), keys.end(), kv->first) != keys.end()) {
        const auto& [key, value] = *kv;
        if (key == "set" || key == "expect") {
          step[key].push_back(value);
        } else if (step.contains(key)) {
          fail(i, key + ": given twice in the step");
        } else if (key == "run_to_s") {
          const auto t = seconds(value);
          if (!t) fail(i, "run_to_s: \"" + excerpt(value) + "\" is not seconds");
          step["run_to_s"] = *t;
        } else if (key == "pin") {
          if (value != "true" && value != "false") {
            fail(i, "pin: \"" + excerpt(value) + "\" is not true or false");
          }
          step["pin"] = value == "true";
        } else if (key == "scenario") {
          const std::filesystem::path file = folder / value;
          try {
            // The scenario files of a lesson, all together, are bounded too.
            std::string scenario_text;
            try {
              scenario_text = read_file(file, scenario_budget);
            } catch (const FileError& e) {
              std::string what = e.what();
              if (what.starts_with(file.string() + ": ")) what.erase(0, file.string().size() + 2);
              throw ScenarioError(file.string(), "",
                                  what + " (a lesson's scenario files: at most " +
                                      std::to_string(kMaxLessonScenarioBytes >> 20) +
                                      " MiB in all)");
            }
            scenario_budget -= scenario_text.size();
            step["scenario"] = scenario_to_json(scenario_from_json(
                parse_json_text(scenario_text, file.string()), file.string(), file.parent_path()));
          } catch (const ScenarioError& e) {
            fail(i, "scenario: " + excerpt(e.what(), 160));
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
  return lesson_from_json(doc, source, true);
}

}  // namespace smarm
