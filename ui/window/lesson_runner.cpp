#include "ui/window/lesson_runner.hpp"

#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QMainWindow>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/scenario/presets.hpp"
#include "ui/panels/lesson_panel.hpp"
#include "ui/session/scenario_file.hpp"
#include "ui/session/simulation_thread.hpp"
#include "ui/window/bundled_resources.hpp"

namespace smarm::ui {

LessonRunner::LessonRunner(SimulationThread& sim, const Scenario& current, ScenarioFile& file,
                           std::function<const RunHistory&()> history, LessonPanel* panel,
                           QDockWidget* dock, QObject* parent)
    : QObject(parent),
      sim_(sim),
      current_(current),
      file_(file),
      history_(std::move(history)),
      panel_(panel),
      dock_(dock) {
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
      Lesson l = name.endsWith(".md") ? lesson_from_markdown(text, name.toStdString())
                                      : lesson_from_json(parse_json_text(text, name.toStdString()),
                                                         name.toStdString());
      l.folder = ":/lessons";
      out.push_back(std::move(l));
    } catch (const std::exception&) {  // a test reads every built-in lesson
    }
  }
  return out;
}

void LessonRunner::open(const Lesson& lesson) {
  lesson_ = lesson;
  dock_->show();
  dock_->raise();
  // The text gets most of the height the dock shares with the settings (a few lines would
  // not show a step's text at 720p).
  if (auto* window = qobject_cast<QMainWindow*>(dock_->parentWidget())) {
    window->resizeDocks({dock_}, {window->height() * 3 / 5}, Qt::Vertical);
  }
  enter(0, true);
}

void LessonRunner::next() {
  if (lesson_ && step_ + 1 < lesson_->steps.size()) enter(step_ + 1, true);
}

void LessonRunner::back() {
  if (!lesson_ || step_ == 0) return;
  if (lesson_->steps[step_].pin) emit unpin_requested();  // its overlay is of a later step
  enter(step_ - 1, false);
}

void LessonRunner::close() {
  lesson_.reset();
  step_ = 0;
  ++entered_;
  outcomes_.clear();
  emit highlight_requested(std::nullopt);
  panel_->show_step(nullptr, 0);
  dock_->hide();
  sim_.post([](SimulationWorker& w) { w.set_stop_at(std::numeric_limits<double>::quiet_NaN()); });
}

void LessonRunner::reached(double t_s) {
  if (!lesson_) return;
  const auto& run_to = lesson_->steps[step_].run_to_s;
  if (run_to && std::abs(t_s - *run_to) <= 1e-9 * std::max(1.0, *run_to)) check();
}

void LessonRunner::check() {
  const LessonStep& st = lesson_->steps[step_];
  if (st.expect.empty()) return;
  const RunHistory& h = history_();
  const auto [from, to] = step_span(*lesson_, step_);
  const auto& all = h.samples();
  std::size_t first = h.empty() ? 0 : h.lower_index(from - 1e-9);
  std::size_t last = first;
  while (last < all.size() && all[last].t_s <= to + 1e-9) ++last;
  const std::span<const Sample> samples(all.data() + first, last - first);
  outcomes_.clear();
  for (const Expectation& e : st.expect) outcomes_.push_back(e.evaluate(samples));
  panel_->show_checks(outcomes_);
}

void LessonRunner::load(const Scenario& s) {
  file_.opened_lesson(s);  // a lesson's run, not the user's edit
  sim_.post([s](SimulationWorker& w) { w.load_scenario(s); });
}

void LessonRunner::apply(const Scenario& s, const std::vector<std::string>& set) {
  file_.lesson_applied(set);
  sim_.post([s](SimulationWorker& w) { w.apply_settings(s); });
}

void LessonRunner::enter(std::size_t i, bool live) {
  const auto& steps = lesson_->steps;
  step_ = i;
  ++entered_;
  outcomes_.clear();
  panel_->show_step(&*lesson_, i);
  emit step_started();
  // The run a step belongs to starts at the last step at or before it that loads one.
  std::size_t first = i;
  while (!steps[first].loads()) --first;
  try {
    auto base_of = [&](const LessonStep& st) {
      return st.preset ? smarm::load_preset(*st.preset) : *st.scenario;
    };
    if (live) {
      const LessonStep& st = steps[i];
      if (st.pin) emit pin_requested();  // the run so far, before this step changes it
      if (st.loads()) {
        load(apply_assignments(base_of(st), st.set, "lesson"));
      } else if (!st.set.empty()) {
        apply(apply_assignments(current_, st.set, "lesson"), st.set);
      }
    } else {
      // Back: the step's end rebuilt, as fast as it runs, from its run's start.
      Scenario s = apply_assignments(base_of(steps[first]), steps[first].set, "lesson");
      load(s);
      for (std::size_t k = first; k <= i; ++k) {
        if (k > first && !steps[k].set.empty()) {
          s = apply_assignments(s, steps[k].set, "lesson");
          apply(s, steps[k].set);
        }
        if (steps[k].run_to_s) {
          const double t = *steps[k].run_to_s;
          sim_.post([t](SimulationWorker& w) { w.run_until(t); });
        }
      }
      // Checked once the worker is there: its reports come back in order, before this.
      sim_.post([this, token = entered_](SimulationWorker&) {
        QMetaObject::invokeMethod(
            this,
            [this, token] {
              if (token == entered_ && lesson_) check();
            },
            Qt::QueuedConnection);
      });
    }
  } catch (const std::exception& e) {
    emit refused(QString::fromUtf8(e.what()));
    return;
  }
  emit highlight_requested(steps[i].highlight);
  if (steps[i].open) emit open_requested(*steps[i].open);
  if (live && steps[i].run_to_s) {
    const double t = *steps[i].run_to_s;
    sim_.post([t](SimulationWorker& w) { w.set_stop_at(t); });
    emit run_requested();
  }
}

}  // namespace smarm::ui
