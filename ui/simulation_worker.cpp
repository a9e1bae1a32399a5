#include "ui/simulation_worker.hpp"

#include <algorithm>
#include <cmath>

#include "core/ode_system.hpp"
#include "core/text.hpp"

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
    return true;
  }();
  (void)registered;
}

SimulationWorker::~SimulationWorker() = default;

const Scenario& SimulationWorker::scenario() const { return sim_->scenario(); }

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
  // Never try to catch up more than a few ticks: a stalled machine slows the run, it does
  // not make it jump.
  advance(t0 + speed_ * std::min(dt_wall, 0.1));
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

void SimulationWorker::run_until(double t_s) {
  running_ = false;
  try {
    scratch_.clear();
    sim_->advance_to(t_s, scratch_);
    buffer_->push(scratch_);
  } catch (const std::exception& e) {
    pause_on(e);
  }
  emit_status();
}

void SimulationWorker::reset() {
  try {
    sim_->reset();
  } catch (const std::exception& e) {
    running_ = false;
    emit failed(QString("Reset failed: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  buffer_->start_run();
  achieved_ = 0.0;
  emit restarted(sim_->scenario());
  emit_status();
}

void SimulationWorker::load_scenario(const Scenario& scenario) {
  try {
    auto sim = std::make_unique<Simulator>(scenario);
    sim_ = std::move(sim);
  } catch (const std::exception& e) {  // ScenarioError, or the first restart failing
    emit rejected(QString::fromUtf8(e.what()));
    return;
  }
  buffer_->start_run();
  achieved_ = 0.0;
  emit restarted(sim_->scenario());
  emit_status();
}

template <typename F>
void SimulationWorker::apply(F&& change) {
  try {
    change(*sim_);
  } catch (const ScenarioError& e) {
    emit rejected(QString::fromUtf8(e.what()));
    return;
  } catch (const std::exception& e) {
    pause_on(e);  // the restart at the change failed; the settings did change
  }
  emit applied(sim_->scenario());
}

void SimulationWorker::set_actuator(const ActuatorSettings& a) {
  apply([&](Simulator& s) { s.set_actuator(a); });
}

void SimulationWorker::set_plant_parameters(const PlantParameters& p) {
  apply([&](Simulator& s) { s.set_plant_parameters(p); });
}

void SimulationWorker::set_reference(const SignalSpec& reference) {
  apply([&](Simulator& s) { s.set_reference(reference); });
}

void SimulationWorker::set_controller(const ControllerSettings& c) {
  apply([&](Simulator& s) { s.set_controller(c); });
}

void SimulationWorker::apply_settings(const Scenario& p) {
  apply([&](Simulator& sim) {
    // Gains alone keep the controller's state; a different type is switched bumplessly.
    if (!(sim.scenario().actuator == p.actuator)) sim.set_actuator(p.actuator);
    if (!(sim.scenario().controller == p.controller)) sim.set_controller(p.controller);
    sim.set_plant_parameters(p.plant);
    sim.set_reference(p.reference);
  });
}

void SimulationWorker::emit_status() {
  WorkerStatus st;
  st.sim_time_s = sim_->time_s();
  st.achieved_factor = running_ ? achieved_ : 0.0;
  st.requested_factor = speed_;
  st.solver_steps = sim_->stats().steps;
  st.running = running_;
  emit status(st);
}

}  // namespace smarm::ui
