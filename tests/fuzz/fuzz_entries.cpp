#include "tests/fuzz/fuzz_entries.hpp"

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/io/csv.hpp"
#include "core/lesson/lesson.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/study/sweep_shard.hpp"

namespace smarm::fuzz {
namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A scenario written and read back must be the same scenario (a table read from a file is
// written with its points inline, so the file's name is what may differ).
void check_round_trip(Scenario s) {
  const std::string text = scenario_to_json(s).dump();
  const Scenario again = scenario_from_json(parse_json_text(text, "round trip"), "round trip");
  if (s.reference) s.reference->file.clear();
  s.controller.voltage.file.clear();
  if (!(again == s)) finding("scenario_to_json / scenario_from_json do not round-trip");
}

// Every refusal is one line naming the source; an accepted lesson written as JSON and read
// back has the same steps.
void check_lesson(const std::function<Lesson()>& read, bool markdown) {
  Lesson l;
  try {
    l = read();
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz", 0) != 0 || what.find('\n') != std::string::npos) {
      finding("a lesson's refusal is not one line naming the file");
    }
    if (what.size() > 2000) finding("a lesson's refusal quotes too much");
    return;
  }
  Lesson again;
  try {
    again = lesson_from_json(lesson_to_json(l), "round trip", markdown);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    finding("an accepted lesson, written as JSON, is refused");
  }
  if (!(again.steps == l.steps) || again.title != l.title || again.summary != l.summary) {
    finding("lesson_to_json / lesson_from_json do not round-trip");
  }
}

}  // namespace

void lesson_json(const std::uint8_t* data, std::size_t size) {
  check_lesson(
      [&] { return lesson_from_json(parse_json_text(as_text(data, size), "fuzz"), "fuzz"); },
      false);
}

void lesson_markdown(const std::uint8_t* data, std::size_t size) {
  // No folder: a scenario: line names a file of the working folder.
  check_lesson([&] { return lesson_from_markdown(std::string(as_text(data, size)), "fuzz"); },
               true);
}

void scenario_text(const std::uint8_t* data, std::size_t size) {
  Scenario s;
  try {
    // No base folder: a table "file" resolves against the working folder, as for a file
    // named on the command line from there.
    s = scenario_from_json(parse_json_text(as_text(data, size), "fuzz"), "fuzz");
  } catch (const ScenarioError&) {
    return;  // refused with a message: the expected outcome for most inputs
  }
  check_round_trip(s);
}

void overrides(const std::uint8_t* data, std::size_t size) {
  std::string_view text = as_text(data, size);
  nlohmann::json doc = parse_json_text(presets().front().json, "preset");
  int count = 0;
  try {
    while (!text.empty() && count++ < 16) {
      const auto nl = text.find('\n');
      apply_override(doc, text.substr(0, nl));
      text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    }
  } catch (const ScenarioError&) {
    return;
  }
  Scenario s;
  try {
    s = scenario_from_json(doc, "fuzz");
  } catch (const ScenarioError&) {
    return;
  }
  check_round_trip(s);
}

void csv_log(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(as_text(data, size))};
  CsvLog log;
  try {
    log = read_csv_log(in);
  } catch (const std::runtime_error&) {
    return;
  }
  // What the reader accepted, the writer writes and the reader reads back, same times.
  std::ostringstream out;
  write_csv(out, log.samples);
  std::istringstream back(out.str());
  CsvLog again;
  try {
    again = read_csv_log(back);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    finding("a log read and written cannot be read back");
  }
  if (again.samples.size() != log.samples.size()) finding("round trip changed the row count");
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    if (again.samples[i].t_s != log.samples[i].t_s) finding("round trip changed a time");
  }
}

void shard(const std::uint8_t* data, std::size_t size) {
  ShardFile f;
  try {
    f = read_shard(as_text(data, size), "fuzz");
  } catch (const std::runtime_error&) {
    return;
  }
  // What the reader accepted is a whole shard: written, it reads back as the same shard,
  // and written again it is the same bytes.
  std::ostringstream out;
  write_shard_csv(out, f);
  ShardFile again;
  try {
    again = read_shard(out.str(), "round trip");
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    finding("a shard read and written cannot be read back");
  }
  if (!(again == f)) finding("a shard read and written reads back as another");
  if (f.rows.size() != f.head.end - f.head.begin) finding("a shard with runs missing was read");
  std::ostringstream twice;
  write_shard_csv(twice, again);
  if (twice.str() != out.str()) finding("a shard written twice is not the same bytes");
}

}  // namespace smarm::fuzz
