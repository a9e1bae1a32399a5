// Opening the worst lessons the reader accepts (issue 30: a lesson is untrusted input):
// reading and checking a lesson file at the size limit, and showing the worst step texts
// in the Lesson panel (checked HTML, laid out with its images loaded or refused). Each must
// take well under a second (docs/lessons.md, "Limits").
// Run: ./build/bench/smarm_lesson_bench  (Release build; no display needed)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <QApplication>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/lesson/lesson.hpp"
#include "core/lesson/lesson_text.hpp"
#include "ui/panels/lesson_panel.hpp"

namespace {

namespace fs = std::filesystem;

std::string repeat(const std::string& unit, std::size_t bytes) {
  std::string s;
  while (s.size() + unit.size() <= bytes) s += unit;
  return s;
}

// Step texts at the limit, each a construct the text viewer is slowest at.
std::string worst_text(int kind) {
  const std::size_t n = smarm::kMaxStepTextBytes;
  switch (kind) {
    case 0:  // one Markdown paragraph of spans (Qt's own importer: quadratic)
      return repeat("*a* b ", n);
    case 1:  // inline HTML in Markdown
      return repeat("M<sub>s</sub> ", n);
    case 2: {  // a table full of cells (tables inside tables are refused)
      const std::string row("<tr><td>x</td><td>y</td></tr>");
      std::string html("<table>");
      html.append(repeat(row, n - 20)).append("</table>");
      return html;
    }
    case 3:  // elements nested to the limit, again and again
      return repeat(repeat("<b>", 3 * 23) + "x" + repeat("</b>", 4 * 23), n);
    case 4:  // the most images, each refused (placeholders), and text
      return repeat("![](/dev/zero) ", 16 * 15) + repeat("*a* b ", n - 16 * 15);
    default:  // one long word
      return std::string(n, 'x');
  }
}

bool is_markdown(int kind) { return kind == 0 || kind == 1 || kind == 4; }

void BM_ShowWorstStep(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  const std::string md = "---\ntitle: worst\n---\npreset: step\n\n" + worst_text(kind) + "\n";
  const fs::path dir =
      fs::temp_directory_path() / ("smarm-lesson-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / (is_markdown(kind) ? "l.md" : "l.json");
  if (is_markdown(kind)) {
    std::ofstream(file) << md;
  } else {
    nlohmann::json doc = {{"title", "worst"},
                          {"steps", {{{"preset", "step"}, {"text", worst_text(kind)}}}}};
    std::ofstream(file) << doc.dump();
  }
  smarm::ui::LessonPanel panel;
  panel.resize(400, 600);
  panel.show();
  for (auto _ : state) {
    const smarm::Lesson lesson = smarm::load_lesson_file(file);  // read, check, to HTML
    panel.show_step(&lesson, 0);                                 // laid out, images resolved
    QApplication::processEvents();
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_ShowWorstStep)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

// A file at the size limit: the most steps, each with assignments and claims, and text.
void BM_ReadLargestLesson(benchmark::State& state) {
  std::string md = "---\ntitle: largest\n---\n";
  for (std::size_t i = 0; i < smarm::kMaxLessonSteps; ++i) {
    md += i == 0 ? "preset: paper-tracking\n" : "---\n";
    for (int k = 0; k < 8; ++k) md += "set: controller.K=" + std::to_string(1 + k) + "\n";
    md += "run_to_s: " + std::to_string(i + 1) + "\n";
    for (std::size_t k = 0; k < smarm::kMaxStepExpectations; ++k) {
      md += "expect: abs(theta_deg - theta_ref_deg) * 2 + max(voltage_V) < 1000\n";
    }
    md.append("\n")
        .append(repeat("*a* b ", (smarm::kMaxLessonBytes - 4096) / smarm::kMaxLessonSteps - 1024))
        .append("\n");
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(smarm::lesson_from_markdown(md, "largest.md"));
  }
  state.counters["bytes"] = static_cast<double>(md.size());
}
BENCHMARK(BM_ReadLargestLesson)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
