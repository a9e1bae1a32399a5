#include "ui/session/simulation_thread.hpp"

namespace smarm::ui {

SimulationThread::SimulationThread(const Scenario& scenario) {
  worker_ = new SimulationWorker(scenario, &buffer_);
  std::vector<SampleBuffer*> companions;
  for (auto& b : companion_buffers_) {
    b = std::make_unique<SampleBuffer>(kBufferSamples);
    companions.push_back(b.get());
  }
  worker_->set_comparison_buffers(std::move(companions));
  worker_->moveToThread(&thread_);
  thread_.setObjectName("simulation");
}

SimulationThread::~SimulationThread() {
  // The worker and its timer belong to the simulation thread: delete them there.
  SimulationWorker* w = worker_;
  if (thread_.isRunning()) {
    QMetaObject::invokeMethod(
        w, [w] { delete w; }, Qt::BlockingQueuedConnection);
  } else {
    delete w;
  }
  worker_ = nullptr;
  thread_.quit();
  thread_.wait();
}

void SimulationThread::start() {
  thread_.start();
  post([](SimulationWorker& w) { w.start_timer(); });
}

void SimulationThread::run_until(double t_s) {
  SimulationWorker* w = worker_;
  QMetaObject::invokeMethod(
      w, [w, t_s] { w->run_until(t_s); }, Qt::BlockingQueuedConnection);
}

}  // namespace smarm::ui
