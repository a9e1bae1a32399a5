// Random lesson files, valid and mutated, in both forms: a valid one reads back to the steps
// it was drawn from; a mutated one is either accepted (and then round-trips through JSON) or
// refused with one line naming the file; nothing crashes. The seeds are fixed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/lesson/lesson.hpp"
#include "core/scenario/presets.hpp"

namespace smarm {
namespace {

using nlohmann::json;

struct Drawn {
  std::string title;
  std::vector<LessonStep> steps;  // what was drawn (text, keys), to compare with
  std::vector<std::vector<std::string>> expect;
};

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  int pick(int n) { return std::uniform_int_distribution(0, n - 1)(rng_); }
  template <typename T>
  const T& one(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(pick(static_cast<int>(v.size())))];
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

const std::vector<std::string> kWords = {"The", "arm",        "rises", "M<sub>s</sub>", "θ",
                                         "β̂",   "<b>hot</b>", "wire,", "<i>cools</i>",  "&amp;",
                                         "10 V"};

std::string text_of(Draw& d) {
  std::string t = d.one(kWords);
  for (int n = d.pick(12); n > 0; --n) t += " " + d.one(kWords);
  return t;
}

Drawn draw_lesson(Draw& d) {
  Drawn l;
  l.title = "Lesson " + std::to_string(d.pick(1000));
  std::optional<Scenario> running;
  double reached = 0.0;
  const int n = 1 + d.pick(5);
  for (int i = 0; i < n; ++i) {
    LessonStep st;
    std::vector<std::string> expect;
    st.text = text_of(d);
    if (i == 0 || d.pick(4) == 0) {
      if (i > 0 && reached > 0.0 && d.pick(2) == 0) st.pin = true;
      st.preset = d.one(std::vector<std::string>{"step", "paper-tracking", "paper-hysteresis"});
      running = load_preset(*st.preset);
      reached = 0.0;
    }
    const bool closed_loop = running->controller.type != "open_loop";
    if (d.pick(2) == 0) {
      st.set.push_back("plant.T_amb_C=" + std::to_string(15 + d.pick(25)));
      if (closed_loop) st.set.push_back("controller.K=" + std::to_string(1 + d.pick(20)));
      *running = apply_assignments(*running, st.set, "draw");
    }
    if (d.pick(3) > 0 && reached + 1.0 < running->duration_s) {
      reached += 1.0 + d.pick(static_cast<int>(running->duration_s - reached - 1.0));
      st.run_to_s = reached;
      const std::vector<std::string> claims = {
          "theta_deg > -1000", "max(theta_deg) >= min(theta_deg)", "abs(voltage_V) <= 1000",
          closed_loop ? "theta_ref_deg == 30 ± 100" : "temperature_C < 1e4",
          closed_loop ? "beta_hat == beta_hat" : "martensite <= 1"};
      for (int k = d.pick(3); k > 0; --k) expect.push_back(d.one(claims));
    }
    if (d.pick(3) == 0) st.highlight = d.one(highlight_keys(*running));
    l.steps.push_back(st);
    l.expect.push_back(expect);
  }
  return l;
}

std::string as_json(const Drawn& l) {
  json steps = json::array();
  for (std::size_t i = 0; i < l.steps.size(); ++i) {
    const LessonStep& st = l.steps[i];
    json s = {{"text", st.text}};
    if (st.preset) s["preset"] = *st.preset;
    if (!st.set.empty()) s["set"] = st.set;
    if (st.run_to_s) s["run_to_s"] = *st.run_to_s;
    if (st.highlight) s["highlight"] = *st.highlight;
    if (st.pin) s["pin"] = true;
    if (!l.expect[i].empty()) s["expect"] = l.expect[i];
    steps.push_back(s);
  }
  return json{{"title", l.title}, {"steps", steps}}.dump(1);
}

std::string as_markdown(const Drawn& l) {
  std::ostringstream out;
  out << "---\ntitle: " << l.title << "\n---\n";
  for (std::size_t i = 0; i < l.steps.size(); ++i) {
    const LessonStep& st = l.steps[i];
    if (i > 0) out << "---\n";
    if (st.pin) out << "pin: true\n";
    if (st.preset) out << "preset: " << *st.preset << "\n";
    for (const std::string& a : st.set) out << "set: " << a << "\n";
    if (st.run_to_s) out << "run_to_s: " << *st.run_to_s << "\n";
    if (st.highlight) out << "highlight: " << *st.highlight << "\n";
    for (const std::string& e : l.expect[i]) out << "expect: " << e << "\n";
    out << "\n" << st.text << "\n";
  }
  return out.str();
}

Lesson read(const std::string& text, bool markdown) {
  return markdown ? lesson_from_markdown(text, "drawn.md")
                  : lesson_from_json(parse_json_text(text, "drawn.json"), "drawn.json");
}

std::string mutated(Draw& d, std::string s) {
  for (int n = 1 + d.pick(3); n > 0 && !s.empty(); --n) {
    const auto at = static_cast<std::size_t>(d.pick(static_cast<int>(s.size())));
    switch (d.pick(5)) {
      case 0:
        s[at] = static_cast<char>(d.pick(256));
        break;
      case 1:
        s.erase(at, 1 + static_cast<std::size_t>(d.pick(8)));
        break;
      case 2:
        s.insert(at, d.one(std::vector<std::string>{"\n---\n", ":", "<table>", "\xFF", "0x",
                                                    "expect: ", "\"", "}", "e999", "\n"}));
        break;
      case 3:
        s = s.substr(0, at);
        break;
      default: {  // a line twice
        const auto from = s.rfind('\n', at);
        const auto to = s.find('\n', at);
        const std::size_t b = from == std::string::npos ? 0 : from + 1;
        s.insert(b, s.substr(b, (to == std::string::npos ? s.size() : to + 1) - b));
      }
    }
  }
  return s;
}

TEST(LessonProperty, DrawnLessonsReadBackAsDrawn) {
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    Draw d(seed);
    const Drawn drawn = draw_lesson(d);
    for (const bool markdown : {false, true}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + (markdown ? " (Markdown)" : " (JSON)"));
      const std::string text = markdown ? as_markdown(drawn) : as_json(drawn);
      Lesson l;
      try {
        l = read(text, markdown);
      } catch (const ScenarioError& e) {
        FAIL() << e.what() << "\n" << text;
      }
      EXPECT_EQ(l.title, drawn.title);
      ASSERT_EQ(l.steps.size(), drawn.steps.size());
      for (std::size_t i = 0; i < l.steps.size(); ++i) {
        EXPECT_EQ(l.steps[i].text, drawn.steps[i].text);
        EXPECT_EQ(l.steps[i].preset, drawn.steps[i].preset);
        EXPECT_EQ(l.steps[i].set, drawn.steps[i].set);
        EXPECT_EQ(l.steps[i].run_to_s, drawn.steps[i].run_to_s);
        EXPECT_EQ(l.steps[i].highlight, drawn.steps[i].highlight);
        EXPECT_EQ(l.steps[i].pin, drawn.steps[i].pin);
        ASSERT_EQ(l.steps[i].expect.size(), drawn.expect[i].size());
        for (std::size_t k = 0; k < drawn.expect[i].size(); ++k) {
          EXPECT_EQ(l.steps[i].expect[k].text(), drawn.expect[i][k]);
        }
      }
    }
  }
}

TEST(LessonProperty, MutatedLessonsAreReadOrRefusedInOneLine) {
  int accepted = 0;
  int refused = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    Draw d(seed);
    const Drawn drawn = draw_lesson(d);
    for (const bool markdown : {false, true}) {
      for (int m = 0; m < 6; ++m) {
        const std::string text = mutated(d, markdown ? as_markdown(drawn) : as_json(drawn));
        SCOPED_TRACE("seed " + std::to_string(seed) + ": " + text);
        Lesson l;
        try {
          l = read(text, markdown);
        } catch (const ScenarioError& e) {
          const std::string what = e.what();
          EXPECT_EQ(what.rfind(markdown ? "drawn.md" : "drawn.json", 0), 0u) << what;
          EXPECT_EQ(what.find('\n'), std::string::npos) << what;
          EXPECT_LT(what.size(), 600u) << what;
          ++refused;
          continue;
        }
        ++accepted;
        const Lesson again = lesson_from_json(lesson_to_json(l), "again", markdown);
        EXPECT_TRUE(again.steps == l.steps);
        EXPECT_EQ(again.title, l.title);
      }
    }
  }
  // Both outcomes come up: the mutations are neither all harmless nor all fatal.
  EXPECT_GT(accepted, 50);
  EXPECT_GT(refused, 50);
}

}  // namespace
}  // namespace smarm
