#include "core/rig/rig_session.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/base/text.hpp"
#include "core/rig/sampled_controller.hpp"
#include "core/rig/voltage_driven_plant.hpp"
#include "core/solve/ode_system.hpp"

namespace smarm {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The longest wait for input in one turn of the loop: how soon stop() is seen.
constexpr milliseconds kLoopTurn{10};

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// A run's end, as an event.
struct Ending {
  RigEventKind kind;
  std::string message;
};

}  // namespace

const char* to_string(RigEventKind k) {
  switch (k) {
    case RigEventKind::connected:
      return "connected";
    case RigEventKind::garbled:
      return "garbled";
    case RigEventKind::fault:
      return "fault";
    case RigEventKind::stale:
      return "stale";
    case RigEventKind::safety:
      return "safety";
    case RigEventKind::disconnected:
      return "disconnected";
    case RigEventKind::stopped:
      return "stopped";
    case RigEventKind::finished:
      return "finished";
    case RigEventKind::error:
      return "error";
  }
  return "?";
}

RigSession::RigSession(SerialPort port, RigSessionSettings settings)
    : port_(std::move(port)), settings_(std::move(settings)) {
  validate(settings_.scenario, settings_.scenario.name);
  // The law's settings as the rig will run them (a program is refused here, not mid-run).
  SampledController probe(settings_.scenario.controller, settings_.scenario.actuator,
                          settings_.scenario.reference, std::numeric_limits<double>::max(),
                          settings_.omega_filter_s);
  if (settings_.watchdog.count() <= 0) throw std::invalid_argument("the watchdog must be > 0 ms");
}

RigSession::~RigSession() {
  if (!port_.is_open() || stop_sent_) return;
  try {
    port_.write_line(format_stop_command(), milliseconds(50));
  } catch (const SerialError&) {
    // The rig is gone: its own watchdog (no V for 500 ms) sets 0 V.
  }
}

void RigSession::set_controller(const ControllerSettings& c) {
  // Checked now against the actuator alone (the rig's limit only narrows it).
  SampledController probe(c, settings_.scenario.actuator, std::nullopt,
                          std::numeric_limits<double>::max(), settings_.omega_filter_s);
  const std::lock_guard lock(mutex_);
  pending_controller_ = c;
}

RigCounts RigSession::counts() const { return {samples_.load(), garbled_.load(), dropped_.load()}; }

RigOutcome RigSession::run(const std::atomic<bool>& stop_flag, const RigSink& sink) {
  RigOutcome out;
  stop_sent_ = false;
  long parse_errors = 0;
  const auto garbled_now = [&] { return parse_errors + port_.overlong_lines(); };
  double t_now_s = 0.0;
  const auto emit = [&](RigEventKind kind, std::string message) {
    RigEvent e{kind, t_now_s, std::move(message), out.hello};
    if (sink.event) sink.event(e);
    return e;
  };
  const auto count_garbled = [&](const RigLineError& e) {
    ++parse_errors;
    garbled_.store(garbled_now());
    emit(RigEventKind::garbled, e.reason);
  };

  std::optional<Ending> ending;
  std::exception_ptr sink_failure;
  std::vector<std::string> lines, carried;
  try {
    // --- Handshake: H, then HELLO; D lines of a rig already streaming are passed over.
    port_.write_line(format_hello_command());
    const auto hello_deadline = Clock::now() + settings_.hello_timeout;
    bool connected = false;
    while (!connected && !ending) {
      if (stop_flag.load() || stop_requested_.load()) {
        ending = Ending{RigEventKind::stopped, "stopped before the rig answered"};
        break;
      }
      const auto left = std::chrono::duration_cast<milliseconds>(hello_deadline - Clock::now());
      if (left.count() <= 0) {
        ending = Ending{RigEventKind::error,
                        port_.name() + ": no HELLO within " +
                            num(static_cast<double>(settings_.hello_timeout.count()) / 1000.0) +
                            " s (is it a smarm rig at 115200 baud?)"};
        break;
      }
      lines.clear();
      const auto status = port_.read_lines(std::min(left, milliseconds(50)), lines);
      if (status == SerialPort::ReadStatus::closed) {
        ending = Ending{RigEventKind::disconnected, port_.name() + ": hung up"};
        break;
      }
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (connected) {  // what came after HELLO in the same read is the run's
          carried.push_back(std::move(lines[i]));
          continue;
        }
        const RigLine m = parse_rig_line(lines[i]);
        if (const auto* h = std::get_if<RigHello>(&m)) {
          out.hello = *h;
          connected = true;
        } else if (const auto* f = std::get_if<RigFault>(&m)) {
          ending = Ending{RigEventKind::fault, "the rig reports a fault: " + f->message};
          break;
        } else if (const auto* e = std::get_if<RigLineError>(&m)) {
          count_garbled(*e);
        }
        // D lines before HELLO belong to no run.
      }
    }

    if (connected) {
      emit(RigEventKind::connected, "connected to " + port_.name() + ": smarm-rig " +
                                        out.hello.version + ", v_max " + num(out.hello.v_max_V) +
                                        " V");
      const Scenario& sc = settings_.scenario;
      SampledController law(sc.controller, sc.actuator, sc.reference, out.hello.v_max_V,
                            settings_.omega_filter_s);
      VoltageDrivenPlant twin(sc);
      PeriodStats periods;
      std::optional<double> t0_ms, last_ms;
      double min_step_ms = std::numeric_limits<double>::infinity();
      long dropped = 0, received = 0;
      Clock::time_point last_data = Clock::now();
      std::optional<Clock::time_point> last_sent;

      while (!ending) {
        if (stop_flag.load() || stop_requested_.load()) {
          ending = Ending{RigEventKind::stopped, "stopped"};
          break;
        }
        // What is waiting is read before the silence is judged: a PC that was not scheduled
        // for a while finds the rig's lines queued, and the rig has not gone quiet.
        const auto silent = Clock::now() - last_data;
        const auto left = std::max(
            milliseconds(0), std::chrono::duration_cast<milliseconds>(settings_.watchdog - silent));
        lines.clear();
        lines.swap(carried);
        const auto status =
            lines.empty() ? port_.read_lines(std::min(left + milliseconds(1), kLoopTurn), lines)
                          : SerialPort::ReadStatus::data;
        if (status == SerialPort::ReadStatus::closed) {
          ending = Ending{RigEventKind::disconnected, port_.name() + ": hung up"};
          break;
        }
        garbled_.store(garbled_now());
        for (const std::string& line : lines) {
          const RigLine m = parse_rig_line(line);
          if (const auto* e = std::get_if<RigLineError>(&m)) {
            count_garbled(*e);
            continue;
          }
          if (const auto* f = std::get_if<RigFault>(&m)) {
            ending = Ending{RigEventKind::fault, "the rig reports a fault: " + f->message};
            break;
          }
          if (std::get_if<RigHello>(&m)) {
            ending = Ending{RigEventKind::error, "the rig restarted in the middle of the run"};
            break;
          }
          const RigData& d = std::get<RigData>(m);
          if (last_ms && !(d.t_ms > *last_ms)) {
            count_garbled({"D: t_ms " + num(d.t_ms) + " does not follow " + num(*last_ms)});
            continue;
          }
          const auto now = Clock::now();
          last_data = now;
          if (!t0_ms) t0_ms = d.t_ms;
          if (last_ms) min_step_ms = std::min(min_step_ms, d.t_ms - *last_ms);
          last_ms = d.t_ms;
          ++received;
          // The rig's period is its smallest step so far: the samples it sent since the first
          // are the span over that, and those not received are lost (a gap before the period
          // was seen is counted once it is).
          if (std::isfinite(min_step_ms)) {
            dropped = std::max(0L, std::lround((*last_ms - *t0_ms) / min_step_ms) + 1 - received);
          }
          dropped_.store(dropped);
          t_now_s = (d.t_ms - *t0_ms) / 1000.0;

          RigRecord r;
          r.t_s = t_now_s;
          r.theta_deg = d.theta_deg;
          r.temperature_C = d.temperature_C;
          r.voltage_V = d.voltage_V;
          // The twin to this sample on the voltage held since the last one, then the voltage
          // the rig applies from now on (docs/rig.md, "The model twin").
          r.model = twin.advance_to(t_now_s);
          twin.set_voltage(d.voltage_V);
          {  // settings posted by another thread: from this sample on
            std::optional<ControllerSettings> pending;
            {
              const std::lock_guard lock(mutex_);
              pending.swap(pending_controller_);
            }
            if (pending) law.set_controller(*pending);
          }
          const SampledController::Step step = law.sample(t_now_s, d.theta_deg);
          r.theta_ref_deg = step.theta_ref_deg;
          r.omega_deg_s = step.omega_deg_s;
          r.command_V = step.command_V;
          ++out.samples;  // counted before its command goes, so counts() is never behind it
          samples_.store(out.samples);
          const bool too_hot = std::isfinite(d.temperature_C) &&
                               d.temperature_C > settings_.safety.max_temperature_C;
          r.sent_V = too_hot ? 0.0 : step.applied_V;
          if (too_hot) {
            ending = Ending{RigEventKind::safety,
                            "the wire is at " + fixed(d.temperature_C, 1) + " °C, over the safe " +
                                num(settings_.safety.max_temperature_C) + " °C: stopped it"};
          } else {
            port_.write_line(format_voltage_command(r.sent_V));
          }
          const auto sent = Clock::now();
          r.period_ms = last_sent ? ms_between(*last_sent, sent) : kNaN;
          if (last_sent) periods.add(r.period_ms);
          last_sent = sent;
          r.garbled = garbled_now();
          r.dropped = dropped;
          if (sink.record) sink.record(r);
          if (!ending && t_now_s >= sc.duration_s - 1e-9) {
            ending = Ending{RigEventKind::finished, "finished: " + num(sc.duration_s) + " s"};
          }
          if (ending) break;
        }
        // Garbled lines are no data: a rig that sends only junk goes stale too.
        if (!ending && Clock::now() - last_data >= settings_.watchdog) {
          ending =
              Ending{RigEventKind::stale, "no data from the rig for " +
                                              num(std::round(ms_between(last_data, Clock::now()))) +
                                              " ms: stopped it"};
        }
      }
      out.period = periods.summary();
      out.dropped = dropped;
    }
  } catch (const SerialError& e) {
    ending = Ending{RigEventKind::disconnected, e.what()};
  } catch (const SolverError& e) {
    ending = Ending{RigEventKind::error,
                    "the model twin failed at t = " + num(e.t_s()) + " s: " + e.what()};
  } catch (const std::invalid_argument& e) {
    ending = Ending{RigEventKind::error, e.what()};
  } catch (...) {
    sink_failure = std::current_exception();
    ending = Ending{RigEventKind::error, "the run's consumer failed"};
  }

  // Whatever ended the run, the rig goes to 0 V.
  if (port_.is_open()) {
    try {
      port_.write_line(format_stop_command(), milliseconds(50));
      out.stop_sent = true;
      stop_sent_ = true;
    } catch (const SerialError&) {
      out.stop_sent = false;
    }
  }
  out.garbled = garbled_now();
  garbled_.store(out.garbled);
  if (!ending) ending = Ending{RigEventKind::error, "ended"};
  out.end = RigEvent{ending->kind, t_now_s, ending->message, out.hello};
  if (sink_failure) std::rethrow_exception(sink_failure);
  if (sink.event) sink.event(out.end);
  return out;
}

}  // namespace smarm
