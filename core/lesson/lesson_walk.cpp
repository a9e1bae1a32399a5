#include "core/lesson/lesson_walk.hpp"

#include <memory>

#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {

std::vector<LessonStepRun> walk_lesson(const Lesson& lesson) {
  std::vector<LessonStepRun> out;
  std::unique_ptr<Simulator> sim;
  std::vector<Sample> run;  // the samples of the run so far
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const LessonStep& st = lesson.steps[i];
    if (st.loads()) {
      const Scenario base = st.preset ? load_preset(*st.preset) : *st.scenario;
      sim = std::make_unique<Simulator>(apply_assignments(base, st.set, "lesson"));
      run.clear();
    } else if (!st.set.empty()) {
      // As the window's worker applies settings live (SimulationWorker::apply_settings).
      const Scenario s = apply_assignments(sim->scenario(), st.set, "lesson");
      if (!(sim->scenario().actuator == s.actuator)) sim->set_actuator(s.actuator);
      if (!(sim->scenario().controller == s.controller)) sim->set_controller(s.controller);
      sim->set_plant_parameters(s.plant);
      sim->set_reference(s.reference);
    }
    if (st.run_to_s) sim->advance_to(*st.run_to_s, run);
    LessonStepRun r;
    std::tie(r.from_s, r.to_s) = step_span(lesson, i);
    for (const Sample& s : run) {
      if (s.t_s >= r.from_s - 1e-9 && s.t_s <= r.to_s + 1e-9) r.samples.push_back(s);
    }
    for (const Expectation& e : st.expect) r.outcomes.push_back(e.evaluate(r.samples));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace smarm
