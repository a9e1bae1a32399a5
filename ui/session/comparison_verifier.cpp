#include "ui/session/comparison_verifier.hpp"

#include <exception>

#include "core/solve/ode_system.hpp"
#include "core/study/verify.hpp"

namespace smarm::ui {
namespace {

constexpr int kPoll_ms = 100;

}  // namespace

ComparisonVerifier::ComparisonVerifier(QObject* parent) : QObject(parent) {
  static const bool registered = [] {
    qRegisterMetaType<std::vector<ComparedRun>>();
    return true;
  }();
  (void)registered;
  poll_timer_.setInterval(kPoll_ms);
  connect(&poll_timer_, &QTimer::timeout, this, &ComparisonVerifier::poll);
}

ComparisonVerifier::~ComparisonVerifier() { cancel(); }

void ComparisonVerifier::cancel() {
  poll_timer_.stop();
  stop_ = true;
  // The runs look at the flag at every solver step: this waits milliseconds, not a run.
  if (thread_.joinable()) thread_.join();
}

void ComparisonVerifier::start(const VerifyRequest& request) {
  cancel();
  const Scenario& s = request.scenario;
  try {
    check_comparison(s, s.compare);
  } catch (const std::exception& e) {
    emit failed(QString("Cannot verify this comparison: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  stop_ = false;
  done_ = false;
  runs_done_ = 0;
  result_.clear();
  error_.clear();
  const VerifySettings v;  // --verify's: kDefaultPerturbations, seed 1
  total_ = static_cast<int>(s.compare.size()) * (1 + v.perturbations);
  const int threads = threads_;
  thread_ = std::thread([this, request, v, threads] {
    const Scenario& base = request.scenario;
    try {
      // As `smarm compare --verify`: the runs, then every perturbation of each that ran.
      std::vector<ComparedRun> runs =
          run_comparison(base, base.compare, request.metrics_from_s, &stop_);
      if (stop_.load()) throw Interrupted(0.0);
      runs_done_ += static_cast<int>(runs.size());
      for (ComparedRun& r : runs) {
        if (!r.metrics) runs_done_ += v.perturbations;  // a failed run is not perturbed
      }
      verify_comparison(base, runs, request.metrics_from_s, v, threads, &stop_, &runs_done_);
      for (ComparedRun& r : runs) {
        r.samples.clear();  // the table needs the figures only
        r.samples.shrink_to_fit();
      }
      result_ = std::move(runs);
    } catch (const Interrupted&) {
      // cancelled: nothing to report
    } catch (const std::bad_alloc&) {
      error_ = "Verifying ran out of memory";
    } catch (const std::exception& e) {
      error_ = QString::fromUtf8(e.what());
    }
    done_ = true;
  });
  emit progress(0, total_);
  poll_timer_.start();
}

void ComparisonVerifier::poll() {
  if (!done_.load()) {
    emit progress(runs_done_.load(), total_);
    return;
  }
  poll_timer_.stop();
  thread_.join();
  if (stop_.load()) return;  // cancelled as it ended
  if (!error_.isEmpty()) {
    emit failed(QString("Verifying failed: %1").arg(error_));
    return;
  }
  emit progress(total_, total_);
  emit finished(result_);
}

}  // namespace smarm::ui
