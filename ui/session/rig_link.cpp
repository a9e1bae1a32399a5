#include "ui/session/rig_link.hpp"

#include <QMetaObject>
#include <limits>
#include <stdexcept>

namespace smarm::ui {

Sample measured_sample(const RigRecord& r) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Sample s;
  for (const SampleField& f : kSampleFields) s.*f.member = nan;
  s.t_s = r.t_s;
  s.theta_deg = r.theta_deg;
  s.temperature_C = r.temperature_C;
  s.voltage_V = r.voltage_V;
  s.theta_ref_deg = r.theta_ref_deg;
  s.omega_deg_s = r.omega_deg_s;
  s.command_V = r.command_V;
  s.error_deg = r.theta_ref_deg - r.theta_deg;
  return s;
}

RigLink::RigLink(QObject* parent) : QObject(parent) {}

RigLink::~RigLink() {
  stop_flag_ = true;
  if (session_) session_->stop();
  join();
}

void RigLink::join() {
  if (thread_.joinable()) thread_.join();
}

QString RigLink::start(const QString& device, RigSessionSettings settings) {
  if (running()) return "a run is driving the rig already";
  join();  // the last run's thread, ended
  settings.hello_timeout = kHelloTimeout;
  try {
    session_ =
        std::make_unique<RigSession>(SerialPort::open(device.toStdString()), std::move(settings));
  } catch (const std::exception& e) {
    session_.reset();
    return QString::fromUtf8(e.what());
  }
  {
    std::lock_guard lock(mutex_);
    hello_seen_ = false;
    failure_.reset();
  }
  device_ = device;
  hello_ = {};
  stop_flag_ = false;
  finished_ = false;
  last_t_s_ = 0.0;
  rate_samples_ = 1;  // the first record is at t = 0
  rate_t_s_ = 0.0;
  rate_hz_ = 0.0;
  measured_.start_run();
  model_.start_run();
  const std::uint64_t run = ++run_;

  RigSink sink;
  sink.record = [this](const RigRecord& r) {
    const Sample m = measured_sample(r);
    model_.push({&r.model, 1});
    measured_.push({&m, 1});
    last_t_s_ = r.t_s;
  };
  sink.event = [this](const RigEvent& e) {
    if (e.kind != RigEventKind::connected) return;
    std::lock_guard lock(mutex_);
    hello_ = e.hello;
    hello_seen_ = true;
    woken_.notify_all();
  };
  thread_ = std::thread([this, sink, run] {
    RigOutcome out;
    QString kind, why;
    bool stop_sent = false;
    try {
      out = session_->run(stop_flag_, sink);
      kind = QString::fromUtf8(to_string(out.end.kind));
      why = QString::fromStdString(out.end.message);
      stop_sent = out.stop_sent;
    } catch (const std::exception& e) {
      // The session has sent S before it let the exception go.
      kind = "error";
      why = QString("the rig's worker failed: %1").arg(QString::fromUtf8(e.what()));
      stop_sent = true;
    }
    {
      std::lock_guard lock(mutex_);
      if (!hello_seen_) failure_ = why.isEmpty() ? kind : why;
      finished_ = true;
      woken_.notify_all();
    }
    const bool asked = stop_flag_.load();
    QMetaObject::invokeMethod(
        this,
        [this, run, kind, why, stop_sent, asked] {
          if (run != refused_run_) emit ended(kind, why, stop_sent, asked);
        },
        Qt::QueuedConnection);
  });

  std::unique_lock lock(mutex_);
  const bool woke = woken_.wait_for(lock, kHelloTimeout + std::chrono::milliseconds(1000),
                                    [this] { return hello_seen_ || failure_.has_value(); });
  if (woke && hello_seen_) return {};
  const QString why = failure_.value_or(
      QString("%1: no HELLO within %2 s").arg(device).arg(kHelloTimeout.count() / 1000.0));
  lock.unlock();
  refused_run_ = run;
  stop_flag_ = true;
  session_->stop();
  join();
  return why;
}

void RigLink::stop() {
  if (!thread_.joinable()) return;
  stop_flag_ = true;
  if (session_) session_->stop();
  join();
}

QString RigLink::set_controller(const ControllerSettings& c) {
  if (!running()) return {};
  try {
    session_->set_controller(c);
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  return {};
}

RigLinkStatus RigLink::status() {
  RigLinkStatus s;
  s.device = device_;
  {
    std::lock_guard lock(mutex_);
    s.version = QString::fromStdString(hello_.version);
    s.v_max_V = hello_.v_max_V;
  }
  s.running = running();
  if (session_) {
    const RigCounts c = session_->counts();
    s.samples = c.samples;
    s.garbled = c.garbled;
    s.dropped = c.dropped;
    // D lines a second on the rig's clock, over a second or more.
    const double t = last_t_s_.load();
    if (t - rate_t_s_ >= 1.0 && c.samples > rate_samples_) {
      rate_hz_ = static_cast<double>(c.samples - rate_samples_) / (t - rate_t_s_);
      rate_samples_ = c.samples;
      rate_t_s_ = t;
    }
  }
  s.rate_hz = rate_hz_;
  return s;
}

}  // namespace smarm::ui
