#include "ui/session/simulation_worker.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/text.hpp"
#include "core/solve/ode_system.hpp"
#include "core/study/compare.hpp"

namespace smarm::ui {
namespace {

// One chunk of integration may take at most this long, so queued changes and the stop
// request are served promptly even at 100×.
constexpr double kMaxChunkWall_s = 0.03;
constexpr int kTickInterval_ms = 10;

}  // namespace

SimulationWorker::SimulationWorker(const Scenario& scenario, SampleBuffer* buffer, QObject* parent)
    : QObject(parent), sim_(std::make_unique<Simulator>(scenario)), buffer_(buffer) {
  static const bool registered = [] {
    qRegisterMetaType<WorkerStatus>();
    qRegisterMetaType<Scenario>();
    qRegisterMetaType<ActuatorSettings>();
    qRegisterMetaType<PlantParameters>();
    qRegisterMetaType<SignalSpec>();
    qRegisterMetaType<ControllerSettings>();
    qRegisterMetaType<std::vector<ControllerSettings>>();
    qRegisterMetaType<std::vector<double>>();
    return true;
  }();
  (void)registered;
  start_journal();
}

SimulationWorker::~SimulationWorker() = default;

const Scenario& SimulationWorker::scenario() const { return sim_->scenario(); }

void SimulationWorker::set_comparison_buffers(std::vector<SampleBuffer*> buffers) {
  compare_buffers_ = std::move(buffers);
}

Scenario SimulationWorker::current() const {
  Scenario s = sim_->scenario();
  s.compare.clear();
  s.compare_colours.clear();
  if (!companions_.empty()) {
    s.compare.push_back(s.controller);
    for (const auto& c : companions_) s.compare.push_back(c->scenario().controller);
    s.compare_colours = colours_;
  }
  return s;
}

bool SimulationWorker::comparison_accepts(const Scenario& candidate) {
  if (companions_.empty()) return true;
  try {
    check_comparison(candidate, candidate.compare);
  } catch (const ScenarioError& e) {
    emit rejected(QString::fromUtf8(e.what()));
    return false;
  }
  return true;
}

bool SimulationWorker::build_companions(const Scenario& base,
                                        const std::vector<ControllerSettings>& others,
                                        const std::vector<int>& colours, QString* refusal) {
  auto refuse = [&](const QString& why) {
    if (refusal) *refusal = why;
    emit rejected(why);
    return false;
  };
  if (others.size() > compare_buffers_.size()) {
    return refuse(
        QString("A comparison runs at most %1 controllers").arg(compare_buffers_.size() + 1));
  }
  std::vector<std::unique_ptr<Simulator>> companions;
  std::vector<int> assigned;
  try {
    if (!others.empty()) {
      Scenario listed = base;
      listed.compare = {base.controller};
      listed.compare.insert(listed.compare.end(), others.begin(), others.end());
      check_comparison(base, listed.compare);  // names the controller that cannot run
      listed.compare_colours = colours;
      assigned = compare_colours_of(listed);
      listed.compare_colours = assigned;
      validate(listed, "compare");  // what is left to check: the colours
    }
    for (const ControllerSettings& c : others) {
      companions.push_back(std::make_unique<Simulator>(compared_scenario(base, c)));
    }
  } catch (const std::exception& e) {
    return refuse(QString::fromUtf8(e.what()));
  }
  companions_ = std::move(companions);
  colours_ = std::move(assigned);
  return true;
}

void SimulationWorker::set_comparison(const std::vector<ControllerSettings>& others,
                                      const std::vector<int>& colours) {
  if (!build_companions(sim_->scenario(), others, colours)) return;
  // A comparison starts together: the scenario's own run restarts with the others.
  reset();
}

void SimulationWorker::set_compared_controller(int index, const ControllerSettings& c) {
  if (index < 0 || index >= static_cast<int>(companions_.size())) return;
  Scenario candidate = current();
  candidate.compare[static_cast<std::size_t>(index) + 1] = c;
  if (!comparison_accepts(candidate)) return;
  apply(LiveChange{LiveChangeKind::compared_controller, 0.0, candidate,
                   static_cast<std::size_t>(index)});
}

void SimulationWorker::advance_companions() {
  for (std::size_t i = 0; i < companions_.size(); ++i) {
    Simulator& c = *companions_[i];
    if (c.time_s() >= sim_->time_s()) continue;
    scratch_.clear();
    try {
      c.advance_to(sim_->time_s(), scratch_);
    } catch (const SolverError& e) {
      compare_buffers_[i]->push(scratch_);
      throw SolverError(e.t_s(), "compared controller " + std::to_string(i + 2) + " (" +
                                     c.scenario().controller.type + "): " + e.what());
    }
    compare_buffers_[i]->push(scratch_);
  }
}

void SimulationWorker::restart_companions() {
  for (std::size_t i = 0; i < companions_.size(); ++i) {
    companions_[i]->reset();
    compare_buffers_[i]->start_run();
  }
}

void SimulationWorker::start_timer() {
  if (timer_) return;
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &SimulationWorker::tick);
  wall_.start();
  last_wall_s_ = 0.0;
  timer_->start(kTickInterval_ms);
}

void SimulationWorker::set_running(bool running) {
  running_ = running;
  ++running_requests_;
  last_wall_s_ = wall_.isValid() ? wall_.nsecsElapsed() * 1e-9 : 0.0;
  emit_status();
}

void SimulationWorker::set_speed(double factor) {
  speed_ = std::clamp(factor, 0.1, 100.0);
  emit_status();
}

void SimulationWorker::tick() {
  const double now = wall_.nsecsElapsed() * 1e-9;
  const double dt_wall = now - last_wall_s_;
  last_wall_s_ = now;
  if (!running_) return;
  const double t0 = sim_->time_s();
  if (std::isfinite(stop_at_s_) && t0 >= stop_at_s_ * (1.0 - 1e-12)) {
    running_ = false;
    stop_at_s_ = std::numeric_limits<double>::quiet_NaN();
    emit stopped_at(t0, running_requests_);
    emit_status();
    return;
  }
  const double end = sim_->scenario().duration_s;
  if (!run_past_end_ && t0 >= end * (1.0 - 1e-12)) {
    running_ = false;
    emit reached_end(t0, running_requests_);
    emit_status();
    return;
  }
  // Never try to catch up more than a few ticks: a stalled machine slows the run, it does
  // not make it jump.
  double target = t0 + speed_ * std::min(dt_wall, 0.1);
  if (!run_past_end_) target = std::min(target, end);
  if (std::isfinite(stop_at_s_)) target = std::min(target, stop_at_s_);
  advance(target);
  const double done = sim_->time_s() - t0;
  const double factor = dt_wall > 0.0 ? done / dt_wall : 0.0;
  achieved_ = achieved_ == 0.0 ? factor : 0.9 * achieved_ + 0.1 * factor;
  emit_status();
}

void SimulationWorker::advance(double target_s) {
  QElapsedTimer chunk;
  chunk.start();
  try {
    // Small slices, so the wall-time budget can cut a chunk short.
    const double slice = std::max(0.05, 0.02 * speed_);
    while (sim_->time_s() < target_s) {
      scratch_.clear();
      sim_->advance_to(std::min(target_s, sim_->time_s() + slice), scratch_);
      buffer_->push(scratch_);
      advance_companions();
      if (chunk.nsecsElapsed() * 1e-9 > kMaxChunkWall_s) break;
    }
  } catch (const std::exception& e) {
    pause_on(e);
  }
}

void SimulationWorker::pause_on(const std::exception& e) {
  running_ = false;
  if (dynamic_cast<const std::bad_alloc*>(&e)) {
    emit failed(QString("Out of memory at t = %1 s: the run is paused (export it, or Reset)")
                    .arg(QString::fromStdString(num(sim_->time_s()))));
  } else if (const auto* solver = dynamic_cast<const SolverError*>(&e)) {
    emit failed(QString("The solver failed at t = %1 s: %2")
                    .arg(QString::fromStdString(num(solver->t_s())), QString::fromUtf8(e.what())));
  } else {
    emit failed(QString::fromUtf8(e.what()));
  }
}

void SimulationWorker::step_once(double dt_s) {
  if (running_) return;
  advance(sim_->time_s() + dt_s);
  emit_status();
}

namespace {
constexpr double kRunBlock = 20000.0;  ///< Samples run_until() makes at a time.
}  // namespace

void SimulationWorker::run_until(double t_s) {
  running_ = false;
  try {
    // In blocks of kRunBlock samples, each handed to the buffer (which keeps the latest
    // ones): memory does not grow with the time run to. The blocks end on the output grid,
    // where the solver stops anyway, so the run is the same bits as in one call.
    const double rate = sim_->scenario().output_rate_hz;
    do {
      const double grid = std::floor(sim_->time_s() * rate + 1e-9);
      scratch_.clear();
      sim_->advance_to(std::min(t_s, (grid + kRunBlock) / rate), scratch_);
      buffer_->push(scratch_);
      advance_companions();
    } while (sim_->time_s() < t_s);
  } catch (const std::exception& e) {
    pause_on(e);
  }
  emit_status();
}

void SimulationWorker::reset() {
  try {
    sim_->reset();
    restart_companions();
  } catch (const std::exception& e) {
    running_ = false;
    emit failed(QString("Reset failed: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  buffer_->start_run();
  achieved_ = 0.0;
  start_journal();
  emit restarted(current());
  emit_status();
}

void SimulationWorker::start_journal() {
  journal_ = {current(), {}};
  journal_full_ = false;
  to_replay_.clear();
  replayed_ = 0;
}

void SimulationWorker::load_scenario(const Scenario& scenario) { load(scenario); }

bool SimulationWorker::load(const Scenario& scenario, QString* refusal) {
  // A compare list makes its first controller the scenario's own and runs the others beside
  // it; a scenario without one ends a comparison.
  Scenario own =
      scenario.compare.empty() ? scenario : compared_scenario(scenario, scenario.compare.front());
  own.compare.clear();
  own.compare_colours.clear();
  std::unique_ptr<Simulator> sim;
  try {
    sim = std::make_unique<Simulator>(own);
  } catch (const std::exception& e) {  // ScenarioError, or the first restart failing
    if (refusal) *refusal = QString::fromUtf8(e.what());
    emit rejected(QString::fromUtf8(e.what()));
    return false;
  }
  const std::vector<ControllerSettings> others =
      scenario.compare.empty()
          ? std::vector<ControllerSettings>{}
          : std::vector<ControllerSettings>(scenario.compare.begin() + 1, scenario.compare.end());
  if (!build_companions(own, others, compare_colours_of(scenario), refusal)) return false;
  sim_ = std::move(sim);
  restart_companions();
  buffer_->start_run();
  achieved_ = 0.0;
  start_journal();
  emit restarted(current());
  emit_status();
  return true;
}

bool SimulationWorker::apply(LiveChange change, bool announce) {
  try {
    apply_change(*sim_, companions_, change);
  } catch (const ScenarioError& e) {
    emit rejected(QString::fromUtf8(e.what()));
    return false;
  } catch (const std::exception& e) {
    pause_on(e);  // the restart at the change failed; the settings did change
  }
  // What the run has now, at the time it changed: what a replay applies there.
  change.t_s = sim_->time_s();
  change.after = current();
  if (journal_.changes.size() < kMaxLiveChanges) {
    journal_.changes.push_back(std::move(change));
  } else {
    journal_full_ = true;
  }
  if (announce) emit applied(current(), sim_->time_s());
  return true;
}

bool SimulationWorker::begin_replay(const RunJournal& journal, QString* refusal) {
  running_ = false;
  if (!load(journal.start, refusal)) return false;
  to_replay_ = journal.changes;
  replayed_ = 0;
  return true;
}

void SimulationWorker::replay_until(double t_s) {
  while (replayed_ < to_replay_.size() && to_replay_[replayed_].t_s <= t_s) {
    const LiveChange& c = to_replay_[replayed_++];
    run_until(c.t_s);
    if (!apply(c, false)) return;
  }
  run_until(t_s);
}

void SimulationWorker::set_actuator(const ActuatorSettings& a) {
  Scenario candidate = current();
  candidate.actuator = a;
  if (!comparison_accepts(candidate)) return;
  apply(LiveChange{LiveChangeKind::actuator, 0.0, candidate, 0});
}

void SimulationWorker::set_plant_parameters(const PlantParameters& p) {
  Scenario candidate = current();
  candidate.plant = p;
  apply(LiveChange{LiveChangeKind::plant, 0.0, candidate, 0});
}

void SimulationWorker::set_reference(const SignalSpec& reference) {
  Scenario candidate = current();
  candidate.reference = reference;
  if (!comparison_accepts(candidate)) return;
  apply(LiveChange{LiveChangeKind::reference, 0.0, candidate, 0});
}

void SimulationWorker::set_controller(const ControllerSettings& c) {
  Scenario candidate = current();
  candidate.controller = c;
  if (!candidate.compare.empty()) candidate.compare.front() = c;
  if (!comparison_accepts(candidate)) return;
  apply(LiveChange{LiveChangeKind::controller, 0.0, candidate, 0});
}

void SimulationWorker::apply_settings(const Scenario& p) {
  // The compared controllers' gains come back with an undo when the comparison is the same
  // one (a comparison started or ended is a restart, not a live change).
  Scenario candidate = current();
  const bool same_comparison = p.compare.size() == candidate.compare.size();
  candidate.actuator = p.actuator;
  candidate.controller = p.controller;
  candidate.plant = p.plant;
  candidate.reference = p.reference;
  if (same_comparison) {
    candidate.compare = p.compare;
  } else if (!candidate.compare.empty()) {
    candidate.compare.front() = p.controller;
  }
  if (!comparison_accepts(candidate)) return;
  // Gains alone keep the controller's state; a different type is switched bumplessly
  // (apply_change sets only what differs).
  apply(LiveChange{LiveChangeKind::settings, 0.0, candidate, 0});
}

void SimulationWorker::emit_grazings() {
  const std::vector<Grazing>& listed = sim_->grazings().listed;
  // A new run's list starts again: one as long as the last one sent is a different list.
  const bool same = listed.size() == grazings_sent_.size() &&
                    std::equal(listed.begin(), listed.end(), grazings_sent_.begin(),
                               [](const Grazing& g, double t_s) { return g.t_s == t_s; });
  if (same) return;
  grazings_sent_.clear();
  for (const Grazing& g : listed) grazings_sent_.push_back(g.t_s);
  emit grazed(grazings_sent_);
}

void SimulationWorker::emit_status() {
  emit_grazings();
  WorkerStatus st;
  st.sim_time_s = sim_->time_s();
  st.achieved_factor = running_ ? achieved_ : 0.0;
  st.requested_factor = speed_;
  st.solver_steps = sim_->stats().steps;
  st.running = running_;
  st.running_requests = running_requests_;
  emit status(st);
}

}  // namespace smarm::ui
