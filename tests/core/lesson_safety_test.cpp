// A lesson is untrusted input (issue 30, case 1): what is beyond the limits is refused with
// a message naming the limit, the checks refuse what they let through before, every error
// quotes at most a few dozen characters, and the text shown is checked HTML.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/lesson/lesson.hpp"
#include "core/lesson/lesson_text.hpp"

namespace smarm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string markdown_error_of(const std::string& text) {
  try {
    lesson_from_markdown(text, "l.md");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

std::string json_error_of(const json& doc) {
  try {
    lesson_from_json(doc, "l.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

std::string file_error_of(const fs::path& path) {
  try {
    load_lesson_file(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

std::string html_error_of(const std::string& text, bool markdown = false) {
  try {
    lesson_html(text, markdown);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

fs::path temp_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("smarm-lesson-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

const std::string kHead = "---\ntitle: t\n---\n";

TEST(LessonSafety, AHugeMalformedFrontMatterLineIsQuotedShort) {
  const std::string line(5u << 20, 'x');
  const std::string e = markdown_error_of("---\n" + line + "\n---\n");
  EXPECT_LT(e.size(), 200u) << e.substr(0, 200);
  EXPECT_EQ(e, "l.md:2: the front matter takes title: and summary: lines, not \"" +
                   std::string(40, 'x') + "…\"");
}

TEST(LessonSafety, ErrorsQuoteAFewDozenCharacters) {
  const std::string long_value(100000, '7');
  for (const std::string& e :
       {markdown_error_of(kHead + "preset: step\nrun_to_s: 1x" + long_value + "\n\nx\n"),
        markdown_error_of(kHead + "preset: step\nhighlight: " + long_value + "\n\nx\n"),
        markdown_error_of(kHead + "preset: step\npin: " + long_value + "\n\nx\n"),
        json_error_of({{"title", "t"},
                       {"steps",
                        {{{"text", "x"},
                          {"preset", "step"},
                          {"run_to_s", 1},
                          {"expect", "theta_deg > " + long_value}}}}})}) {
    EXPECT_LT(e.size(), 300u) << e.substr(0, 300);
  }
}

TEST(LessonSafety, AHugeUnknownKeyIsQuotedShort) {
  const std::string key(1u << 20, 'k');
  const std::string e =
      json_error_of({{"title", "t"}, {"steps", {{{"text", "x"}, {"preset", "step"}, {key, 1}}}}});
  EXPECT_LT(e.size(), 200u) << e.substr(0, 200);
  EXPECT_EQ(e.rfind("l.json: steps[0].kkkk", 0), 0u) << e.substr(0, 200);
}

TEST(LessonSafety, AFileBeyondTheLimitIsRefusedNamingIt) {
  const fs::path dir = temp_dir();
  const fs::path big = dir / "big.md";
  {
    std::ofstream out(big);
    out << kHead << "preset: step\n\n";
    for (std::size_t n = 0; n < (15u << 20); n += 6) out << "*a* b ";
  }
  EXPECT_EQ(file_error_of(big), big.string() + ": is larger than 1 MiB, the most read");
  fs::remove_all(dir);
}

TEST(LessonSafety, APipeOrADeviceIsRefusedWithoutBlocking) {
  const fs::path dir = temp_dir();
  const fs::path fifo = dir / "fifo.md";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(file_error_of(fifo).find("not a regular file"), std::string::npos);
  EXPECT_NE(file_error_of("/dev/zero").find("not a regular file"), std::string::npos);
  fs::remove_all(dir);
}

TEST(LessonSafety, StepTextIsBounded) {
  std::string text;
  while (text.size() <= kMaxStepTextBytes) text += "*a* b ";
  EXPECT_EQ(markdown_error_of(kHead + "preset: step\n\n" + text + "\n"),
            "l.md: steps[0].text: longer than 16384 bytes, the most a lesson takes");
  json steps = json::array();
  for (std::size_t i = 0; i <= kMaxLessonSteps; ++i) {
    steps.push_back({{"text", "x"}, {"preset", "step"}});
  }
  EXPECT_EQ(json_error_of({{"title", "t"}, {"steps", steps}}),
            "l.json: steps: more than 100 steps, the most a lesson takes (split it in two)");
}

TEST(LessonSafety, AnUnknownHighlightIsRefusedNamingTheKnownOnes) {
  EXPECT_EQ(markdown_error_of(kHead + "preset: step\nhighlight: plant.colour\n\nx\n"),
            "l.md: steps[0].highlight: \"plant.colour\" is not a control a lesson can mark (it "
            "can mark controller.K, controller.alpha, controller.Gamma, controller.anti_windup, "
            "controller.projection, actuator.v_max_V, actuator.v_min_V, plant.T_amb_C, "
            "plant.latent_heat, reference)");
}

TEST(LessonSafety, SecondsAreDecimalNumbers) {
  for (const char* bad : {"0x10", "1e999", "nan", "inf", "-inf", "+5", "5s", "", " 0x1p4"}) {
    EXPECT_EQ(markdown_error_of(kHead + "preset: step\nrun_to_s: " + bad + "\n\nx\n"),
              "l.md:5: run_to_s: \"" + std::string(bad).substr(bad[0] == ' ' ? 1 : 0) +
                  "\" is not seconds")
        << bad;
  }
  const Lesson l = lesson_from_markdown(kHead + "preset: step\nrun_to_s: 2.5e1\n\nx\n", "l.md");
  EXPECT_EQ(l.steps[0].run_to_s, 25.0);
  EXPECT_EQ(json_error_of(json::parse(R"({"title": "t", "steps": [{"text": "x", "preset":
      "step", "run_to_s": "16"}]})")),
            "l.json: steps[0].run_to_s: must be a time in seconds");
}

TEST(LessonSafety, InvalidUtf8IsRefusedNamingTheLine) {
  EXPECT_EQ(markdown_error_of("---\ntitle: bad \xC3\x28 title\n---\npreset: step\n\nx\n"),
            "l.md:2: not valid UTF-8 text (byte 12 of the line)");
  EXPECT_EQ(markdown_error_of(kHead + "preset: step\n\ntext \xFF\n"),
            "l.md:6: not valid UTF-8 text (byte 6 of the line)");
  json doc = {{"title", "t"}, {"steps", {{{"text", "x"}, {"preset", "step"}}}}};
  doc["title"] = std::string("bad \xED\xA0\x80");  // a surrogate
  EXPECT_EQ(json_error_of(doc), "l.json: title: is not valid UTF-8 text (byte 5)");
}

TEST(LessonSafety, AByteOrderMarkIsSkipped) {
  const Lesson md =
      lesson_from_markdown("\xEF\xBB\xBF" + kHead + "preset: step\n\nThe text.\n", "l.md");
  EXPECT_EQ(md.title, "t");
  EXPECT_EQ(md.steps.at(0).text, "The text.");
  const fs::path dir = temp_dir();
  const fs::path file = dir / "bom.json";
  std::ofstream(file) << "\xEF\xBB\xBF"
                      << R"({"title": "t", "steps": [{"text": "x", "preset": "step"}]})";
  EXPECT_EQ(load_lesson_file(file).title, "t");
  EXPECT_EQ(load_lesson_file(file).folder, dir.string());
  fs::remove_all(dir);
}

TEST(LessonSafety, ALiveChangeOfWhatOnlyALoadSetsIsRefused) {
  EXPECT_EQ(
      markdown_error_of(kHead + "preset: step\n\nx\n---\nset: duration_s=90\nrun_to_s: 80\n\ny\n"),
      "l.md: steps[1].set[0]: \"duration_s=90\" takes effect only with preset or "
      "scenario (a live change sets controller., actuator., plant. and reference keys)");
}

TEST(LessonSafety, PinNeedsARunSoFar) {
  EXPECT_EQ(markdown_error_of(kHead + "preset: step\npin: true\n\nx\n"),
            "l.md: steps[0].pin: nothing has run yet to pin (pin the run a step before has run)");
  const Lesson l = lesson_from_markdown(
      kHead + "preset: step\nrun_to_s: 5\n\nx\n---\npin: true\npreset: step\n\ny\n", "l.md");
  EXPECT_TRUE(l.steps[1].pin);
  EXPECT_FALSE(l.steps[0].pin);
}

// The text shown: tags of the list, well nested, text escaped; what Qt's text viewer takes
// seconds over (tables nested a dozen deep, huge spans) is refused.
TEST(LessonText, TheHtmlShownIsCheckedAndWellNested) {
  EXPECT_EQ(lesson_html("<p style='margin-left:2em'>M<sub>s</sub> &amp; 3 < 4 & 5", false),
            "<p style=\"margin-left: 2em\">M<sub>s</sub> &amp; 3 &lt; 4 &amp; 5</p>");
  EXPECT_EQ(lesson_html("<p>one<p>two<ul><li>a<li>b</ul>", false),
            "<p>one</p><p>two</p><ul><li>a</li><li>b</li></ul>");
  EXPECT_EQ(lesson_html("A **step**, M<sub>s</sub>.", true),
            "<p>A <strong>step</strong>, M<sub>s</sub>.</p>\n");
  EXPECT_EQ(lesson_html("![a](pic.png)", true), "<p><img src=\"pic.png\" alt=\"a\"></p>\n");
  EXPECT_EQ(lesson_html("<!-- a note --><b>x</b></i>", false), "<b>x</b>");
}

TEST(LessonText, WhatTheViewerCannotShowQuicklyIsRefused) {
  std::string tables;
  for (int i = 0; i < 2; ++i) tables += "<table><tr><td>";
  EXPECT_EQ(html_error_of(tables), "tables nested deeper than 1");
  std::string bold;
  for (int i = 0; i < 30; ++i) bold += "<b>";
  EXPECT_EQ(html_error_of(bold), "elements nested deeper than 24");
  EXPECT_EQ(html_error_of("<table><tr><td rowspan=1000000>x"),
            "rowspan=\"1000000\": a whole number from 1 to 16 is required");
  EXPECT_EQ(html_error_of("<img src=a.png width=100000>"),
            "width=\"100000\": a whole number from 1 to 2000 is required");
  EXPECT_EQ(html_error_of("<p style='font-size:9000pt'>x"),
            "style: \"font-size\" is not a property a lesson may set (margin-left, margin-right, "
            "text-align, color, background-color, font-weight, font-style, text-decoration, "
            "vertical-align)");
  EXPECT_EQ(html_error_of("<p style='margin-left:9000em'>x"),
            "style: margin-left: \"9000em\": a length from 0 to 20 em, ex, px, pt or % is "
            "required");
  EXPECT_NE(html_error_of("<script>alert(1)</script>").find("<script>: not a tag a lesson may use"),
            std::string::npos);
  EXPECT_NE(html_error_of("<link rel=stylesheet href=/dev/zero>").find("<link>: not a tag"),
            std::string::npos);
  EXPECT_EQ(html_error_of("<p onclick=x>y"),
            "<p onclick>: not an attribute a lesson may use there (style, align, class, title)");
  std::string images;
  for (int i = 0; i <= kMaxStepImages; ++i) images += "![](a.png) ";
  EXPECT_EQ(html_error_of(images, true), "more than 16 images");
  // Markdown's inline HTML is checked the same way.
  EXPECT_EQ(html_error_of("a " + tables, true), "tables nested deeper than 1");
}

}  // namespace
}  // namespace smarm
