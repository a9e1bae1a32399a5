// The Compare tab's Verify (docs/model.md §10): the comparison's runs made again headless,
// from t = 0 to the scenario's duration, and each under the perturbations of --verify
// (core/study/verify.hpp), as `smarm compare --verify` makes them, on a thread of its own so
// that the window goes on; cancelled when the comparison changes.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/study/compare.hpp"

namespace smarm::ui {

/// What is verified: the scenario with its compare list, and the metrics' start, s.
struct VerifyRequest {
  Scenario scenario;
  double metrics_from_s = 0.0;
  bool operator==(const VerifyRequest&) const = default;
};

class ComparisonVerifier : public QObject {
  Q_OBJECT

 public:
  explicit ComparisonVerifier(QObject* parent = nullptr);
  /// Cancels a verification in progress and waits for its threads.
  ~ComparisonVerifier() override;

  /// Verifies `request` (the one in progress, if any, is cancelled first): `progress`, then
  /// `finished` or `failed`. Invalid comparisons fail at once (with `failed`).
  void start(const VerifyRequest& request);
  /// Stops the verification in progress; nothing is reported of it.
  void cancel();
  /// Threads the runs share (at least 1).
  void set_threads(int threads) { threads_ = std::max(1, threads); }

 signals:
  /// `done` of `total` runs made (the comparison's runs, then each perturbation of each).
  void progress(int done, int total);
  /// The comparison's runs, each with its verdict unless it failed (samples dropped).
  void finished(const std::vector<smarm::ComparedRun>& runs);
  /// The verification could not be made: why, in a line.
  void failed(const QString& message);

 private:
  void poll();

  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  std::atomic<int> runs_done_{0};
  int total_ = 0;
  int threads_ = 2;
  QTimer poll_timer_;  ///< Reports progress and the result on the GUI thread.
  // Written by the thread before done_ is set, read after.
  std::vector<ComparedRun> result_;
  QString error_;
};

}  // namespace smarm::ui

Q_DECLARE_METATYPE(std::vector<smarm::ComparedRun>)
