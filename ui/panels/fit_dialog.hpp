// File ▸ Fit to a log… (docs/identification.md): choose a measured log and the plant
// parameters to fit (their ranges prefilled from the parameter table), fit on a thread of
// its own with a progress bar and Cancel, read the values, intervals and warnings, and apply
// the fitted values to the scenario as one change.
#pragma once

#include <QDialog>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "core/fit/fit_result.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace smarm::ui {

/// A fit's outcome on the log's times (from 0): the plant at the fitted values driven by the
/// log's voltage, and the log itself, for the window's plots to draw one over the other.
struct FittedRun {
  QString log_path;
  Scenario scenario;             ///< The fitted plant, the log's voltage as its program.
  std::vector<Sample> model;     ///< Every quantity at every sample of the log.
  std::vector<Sample> measured;  ///< The log's rows (what it lacks is NaN).
};

class FitDialog : public QDialog {
  Q_OBJECT
 public:
  /// Fits the plant of `scenario` (every parameter not ticked keeps its value there).
  explicit FitDialog(const Scenario& scenario, QWidget* parent = nullptr);
  /// Stops a fit still running and waits for its thread.
  ~FitDialog() override;

  /// The log to fit (what Browse… sets).
  void set_log(const QString& path);
  /// Ticks the parameter `key` ("plant.h0_W_per_m2K") and sets its range.
  void choose(const QString& key, double lo, double hi);
  /// Starts the fit (the Fit button); nothing while one runs.
  void start();
  /// Stops the fit running (the Cancel button).
  void cancel();
  bool running() const { return worker_.joinable() && !done_; }
  /// The results: a row per fitted parameter (key, value ± interval, range, note).
  QTableWidget* results() const { return results_; }
  /// The warnings and the residual RMS, as shown.
  QString summary_text() const;

 signals:
  /// A fit ended: `ok` when its result is shown (false: refused, failed or cancelled).
  void finished(bool ok);
  /// Apply: the scenario's plant with the fitted values (only identified ones changed).
  void apply_requested(const smarm::PlantParameters& plant);
  /// A fit's result is shown: its run and the log, to draw over each other.
  void fitted_run_ready(const smarm::ui::FittedRun& run);

 private:
  void browse();
  void show_result(const FitResult& r, const std::shared_ptr<const FittedRun>& run);
  void show_failure(const QString& why);
  void apply();
  void join();

  Scenario scenario_;
  QLineEdit* log_ = nullptr;
  QTableWidget* params_ = nullptr;
  QTableWidget* results_ = nullptr;
  QLabel* summary_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* fit_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* apply_ = nullptr;
  std::thread worker_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{true};
  std::optional<FitResult> result_;
};

}  // namespace smarm::ui
