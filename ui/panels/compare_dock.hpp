// The Compare tab (docs/model.md §4.5): two to four controllers on identical plants with the
// same reference, run in lock step. A row per controller (its name and colour, its kind and
// gains, Remove), Add, and a table of the run metrics, a column per controller headed by its
// name in its colour, with the best of each row in bold. Controller 1 is the scenario's own
// (the Controls tab edits it too). Each controller keeps its colour while it is in the list
// (Scenario::compare_colours): removing one recolours no other. Verify (off by default) shows
// instead the figures of the runs made again headless with each figure's spread under
// --verify's perturbations (docs/model.md §10), sensitive ones in amber, and a verdict row.
// The tab only shows and asks: the window applies what it asks and shows the result back.
#pragma once

#include <QWidget>
#include <optional>
#include <vector>

#include "core/control/controller_settings.hpp"
#include "core/sim/metrics.hpp"
#include "core/study/compare.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QVBoxLayout;

namespace smarm::ui {

class ControllerEditor;

class CompareDock : public QWidget {
  Q_OBJECT

 public:
  explicit CompareDock(QWidget* parent = nullptr);

  /// Shows the compare list (one entry: Compare mode is off) with each entry's colour slot
  /// (empty: 0, 1, 2, … in order), without emitting anything.
  void set_comparison_silently(const std::vector<ControllerSettings>& all,
                               const std::vector<int>& colours = {});
  /// The metrics of each controller's run so far (nullopt: no sample in the window yet).
  void set_metrics(const std::vector<std::optional<RunMetrics>>& metrics);
  double metrics_from_s() const;
  /// Starts the metrics at t_s (a scenario's metrics_from_s) without emitting anything.
  void set_metrics_from_silently(double t_s);

  /// Whether Verify is ticked: the table then shows the verified figures once they are
  /// there (set_verified()), the live ones until then.
  bool verifying() const;
  /// Verification in progress: `done` of `total` runs made; the verified figures shown
  /// before are dropped.
  void show_verify_progress(int done, int total);
  /// The verified runs (core's run_comparison() and verify_comparison(), in the table's
  /// order) of `duration_s`-long runs, each figure with its spread.
  void set_verified(const std::vector<ComparedRun>& runs, double duration_s);
  /// Verifying failed: the message under the table, the live figures in it.
  void show_verify_failure(const QString& message);
  /// No verification (Verify off, or no comparison): its progress and figures go.
  void clear_verified();

  // For tests.
  std::size_t entries() const { return editors_.size(); }
  ControllerEditor* editor(std::size_t i) const { return editors_.at(i); }
  QPushButton* add_button() const { return add_; }
  QPushButton* remove_button(std::size_t i) const { return removes_.at(i); }
  QPushButton* start_button() const { return start_; }
  QPushButton* stop_button() const { return stop_; }
  QTableWidget* metrics_table() const { return table_; }
  QCheckBox* verify_box() const { return verify_; }
  QProgressBar* verify_progress() const { return verify_progress_; }
  QLabel* verify_note() const { return verify_note_; }
  /// The colour slot of each entry shown.
  const std::vector<int>& colours() const { return colours_; }

  /// The controller a new row starts with: the first kind that is not compared yet (with its
  /// defaults), else the last row's settings again (to compare gains).
  static ControllerSettings next_controller(const std::vector<ControllerSettings>& all);

 signals:
  /// Controller `index` of the list (0: the scenario's own) changed.
  void controller_changed(int index, const smarm::ControllerSettings& c);
  /// A different comparison: the controllers beside the scenario's own (empty: stop), and the
  /// colour slot of every entry, the scenario's own first (those that stay keep theirs; one
  /// added takes the lowest free).
  void comparison_requested(const std::vector<smarm::ControllerSettings>& others,
                            const std::vector<int>& colours);
  void metrics_from_changed(double t_s);
  /// Verify was ticked or unticked.
  void verify_toggled(bool on);
  /// The table's columns took another width (Verify's figures are wider).
  void width_changed();
  void refused(const QString& message);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void rebuild(const std::vector<ControllerSettings>& all);
  /// The table from the live metrics, or the verified runs when Verify shows them.
  void show_table();
  /// The verdict row (Verify's last): each verified run robust or sensitive.
  void show_verdicts(const std::vector<ComparedRun>& runs);
  /// The table as tall as its rows and as wide as its columns, at the font it has now.
  void fit_table();
  std::vector<ControllerSettings> others_without(std::size_t index) const;
  std::vector<int> colours_without(std::size_t index) const;
  /// The colours with one more, for a controller added.
  std::vector<int> colours_with_one_more() const;

  std::vector<ControllerSettings> shown_;
  std::vector<int> colours_;  ///< One per entry of shown_.
  std::vector<ControllerEditor*> editors_;
  std::vector<QPushButton*> removes_;
  QLabel* intro_;
  QPushButton* start_;
  QWidget* rows_;
  QVBoxLayout* rows_layout_;
  QPushButton* add_;
  QPushButton* stop_;
  QDoubleSpinBox* from_;
  QTableWidget* table_;
  QCheckBox* verify_;
  QProgressBar* verify_progress_;
  QLabel* verify_note_;
  std::vector<std::optional<RunMetrics>> live_;  ///< The live runs' metrics, last given.
  std::optional<std::vector<ComparedRun>> verified_;
  bool verify_busy_ = false;  ///< A verification is in progress.
};

}  // namespace smarm::ui
