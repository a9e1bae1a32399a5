#include "ui/window/lesson_runner.hpp"

#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/scenario/json_text.hpp"
#include "core/scenario/presets.hpp"
#include "ui/panels/lesson_panel.hpp"
#include "ui/session/simulation_thread.hpp"
#include "ui/window/bundled_resources.hpp"

namespace smarm::ui {

LessonRunner::LessonRunner(SimulationThread& sim, const Scenario& current, LessonPanel* panel,
                           QDockWidget* dock, QObject* parent)
    : QObject(parent), sim_(sim), current_(current), panel_(panel), dock_(dock) {
  connect(panel, &LessonPanel::next_requested, this, &LessonRunner::next);
  connect(panel, &LessonPanel::back_requested, this, &LessonRunner::back);
  connect(panel, &LessonPanel::close_requested, this, &LessonRunner::close);
}

std::vector<Lesson> LessonRunner::builtin() {
  register_bundled_resources();
  std::vector<Lesson> out;
  for (const QString& name :
       QDir(":/lessons").entryList({"*.json", "*.md"}, QDir::Files, QDir::Name)) {
    QFile f(":/lessons/" + name);
    if (!f.open(QIODevice::ReadOnly)) continue;
    const std::string text = f.readAll().toStdString();
    try {
      out.push_back(
          name.endsWith(".md")
              ? lesson_from_markdown(text, name.toStdString())
              : lesson_from_json(parse_json_text(text, name.toStdString()), name.toStdString()));
    } catch (const std::exception&) {  // a test reads every built-in lesson
    }
  }
  return out;
}

void LessonRunner::open(const Lesson& lesson) {
  lesson_ = lesson;
  dock_->show();
  dock_->raise();
  enter(0, true);
}

void LessonRunner::next() {
  if (lesson_ && step_ + 1 < lesson_->steps.size()) enter(step_ + 1, true);
}

void LessonRunner::back() {
  if (lesson_ && step_ > 0) enter(step_ - 1, false);
}

void LessonRunner::close() {
  lesson_.reset();
  step_ = 0;
  emit highlight_requested(std::nullopt);
  panel_->show_step(nullptr, 0);
  dock_->hide();
  sim_.post([](SimulationWorker& w) { w.set_stop_at(std::numeric_limits<double>::quiet_NaN()); });
}

void LessonRunner::enter(std::size_t i, bool live) {
  const auto& steps = lesson_->steps;
  step_ = i;
  panel_->show_step(&*lesson_, i);
  emit step_started();
  // The run a step belongs to starts at the last step at or before it that loads one.
  std::size_t first = i;
  while (!steps[first].preset && !steps[first].scenario) --first;
  try {
    auto base_of = [&](const LessonStep& st) {
      return st.preset ? smarm::load_preset(*st.preset) : *st.scenario;
    };
    if (live) {
      const LessonStep& st = steps[i];
      if (st.preset || st.scenario) {
        const Scenario s = apply_assignments(base_of(st), st.set, "lesson");
        sim_.post([s](SimulationWorker& w) { w.load_scenario(s); });
      } else if (!st.set.empty()) {
        const Scenario s = apply_assignments(current_, st.set, "lesson");
        sim_.post([s](SimulationWorker& w) { w.apply_settings(s); });
      }
    } else {
      // Back: the step's end rebuilt, as fast as it runs, from its run's start.
      Scenario s = apply_assignments(base_of(steps[first]), steps[first].set, "lesson");
      sim_.post([s](SimulationWorker& w) { w.load_scenario(s); });
      for (std::size_t k = first; k <= i; ++k) {
        if (k > first && !steps[k].set.empty()) {
          s = apply_assignments(s, steps[k].set, "lesson");
          sim_.post([s](SimulationWorker& w) { w.apply_settings(s); });
        }
        if (steps[k].run_to_s) {
          const double t = *steps[k].run_to_s;
          sim_.post([t](SimulationWorker& w) { w.run_until(t); });
        }
      }
    }
  } catch (const std::exception& e) {
    emit refused(QString::fromUtf8(e.what()));
    return;
  }
  emit highlight_requested(steps[i].highlight);
  if (live && steps[i].run_to_s) {
    const double t = *steps[i].run_to_s;
    sim_.post([t](SimulationWorker& w) { w.set_stop_at(t); });
    emit run_requested();
  }
}

}  // namespace smarm::ui
