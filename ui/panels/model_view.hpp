// Help ▸ Model (docs/model.md §3.7, §4.6): a window of its own beside the workbench that
// shows the equations the core integrates and the running controller's law, each symbol with
// its unit and its value at the latest sample, or at the time the history is scrubbed to,
// refreshed a few times a second while it is open. The text and the values are the core's
// (model_readout()); this only lays them out.
#pragma once

#include <QDialog>
#include <QMap>
#include <functional>
#include <optional>

#include "core/model/sampled_phase_memory.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/model_readout.hpp"
#include "core/sim/run_history.hpp"

class QTextBrowser;
class QTimer;

namespace smarm::ui {

class ModelView : public QDialog {
  Q_OBJECT

 public:
  /// What the view reads at each refresh, from the window that owns it.
  struct Source {
    std::function<const Scenario&()> scenario;  ///< The settings of the run shown.
    std::function<const RunHistory&()> history;
    std::function<std::optional<double>()> cursor;  ///< The time scrubbed to; none: live.
  };
  /// How often the values are refreshed while the view is open.
  static constexpr int kRefreshInterval_ms = 250;

  explicit ModelView(Source source, QWidget* parent = nullptr);

  /// Lays the view out again now if the run, its settings or the time shown changed.
  void refresh();

  // What is shown, for tests.
  /// The value text beside `symbol` ("134.7", "—" when not known), in the plant's equations
  /// or, with `law`, in the controller's; empty when no equation shown uses it.
  QString shown_value(const QString& symbol, bool law = false) const;
  /// The unit shown beside `symbol`'s value, as plain text ("W/(m² K)"; empty for a pure
  /// number or a symbol not shown).
  QString shown_unit(const QString& symbol, bool law = false) const;
  /// The title of the law shown ("PID controller").
  const QString& shown_law() const { return law_title_; }
  /// The sample's time the values are for (NaN before the first sample).
  double shown_time_s() const { return shown_t_s_; }
  QTextBrowser* browser() const { return text_; }

 protected:
  void showEvent(QShowEvent* e) override;
  void hideEvent(QHideEvent* e) override;

 private:
  /// The branch memory at sample i, read from the samples up to it (kept between refreshes).
  const PhaseMemory& memory_at(const RunHistory& h, std::size_t i);
  QString html_of(const ModelReadout& r, const Sample& s, bool scrubbed);

  Source source_;
  QTextBrowser* text_ = nullptr;
  QTimer* timer_ = nullptr;
  SampledPhaseMemory memory_;
  std::size_t memory_next_ = 0;  ///< The next sample memory_ reads.
  std::uint64_t memory_generation_ = 0;
  // What the view shows now, to skip a refresh that would show the same.
  std::optional<Scenario> shown_scenario_;
  std::uint64_t shown_generation_ = 0;
  std::size_t shown_size_ = 0;
  std::optional<double> shown_cursor_;
  bool sized_ = false;  ///< Sized to the text on its first showing.
  double shown_t_s_;
  QString law_title_;
  QMap<QString, QString> plant_values_;
  QMap<QString, QString> law_values_;
  QMap<QString, QString> plant_units_;  ///< As HTML (subscripts).
  QMap<QString, QString> law_units_;
};

/// A value as the view shows it: 4 significant digits, a power of ten as ×10ⁿ, the minus
/// sign −, "—" for NaN and ∞ for infinity.
QString model_value_text(double v);

}  // namespace smarm::ui
