#include "ui/panels/compare_dock.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringList>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"
#include "core/study/compare.hpp"
#include "core/study/verify.hpp"
#include "ui/plots/plot_specs.hpp"
#include "ui/widgets/controller_editor.hpp"
#include "ui/widgets/wheel_guard.hpp"

namespace smarm::ui {
namespace {

// The table's rows: the metrics of kMetrics that the Compare tab shows, in their order.
std::vector<const MetricInfo*> compared_metrics() {
  std::vector<const MetricInfo*> rows;
  for (const MetricInfo& m : kMetrics)
    if (m.compared) rows.push_back(&m);
  return rows;
}

QString text_of(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<int>(s.size()));
}

// "°" for degrees, as the rest of the window writes them.
QString unit_of(const MetricInfo& m) { return m.unit == "deg" ? QString("°") : text_of(m.unit); }

// A sensitive figure or run (docs/model.md §10): amber, as the plots' near-grazing marks.
const QColor kSensitiveBackground(255, 214, 120);
const QColor kRobustText(20, 110, 50);

// How far a figure's spread may go and still be robust, in its unit.
double allowed_spread(const FigureSpread& f) {
  return std::max(kRelativeSpread * std::abs(f.value), kAbsoluteSpread);
}

// A verified figure's tooltip: its range over the runs, and whether that is within what the
// verdict allows.
QString spread_tooltip(const FigureSpread& f, const MetricInfo& row) {
  const QString unit = unit_of(row);
  if (f.undefined_somewhere) {
    return QString("%1: defined in some of the perturbed runs only: sensitive (docs/model.md §10)")
        .arg(text_of(row.label));
  }
  return QString(
             "%1 %2, from %3 to %4 over the run and its perturbations: spread %5, %6 the "
             "%7 allowed (max of 1 % and 0.01): %8")
      .arg(QString::number(f.value, 'g', 8), unit, QString::number(f.low, 'g', 6),
           QString::number(f.high, 'g', 6), QString::number(f.spread(), 'g', 3),
           f.sensitive() ? QString("above") : QString("below"),
           QString::number(allowed_spread(f), 'g', 3),
           f.sensitive() ? QString("sensitive, the figure turns on a hair (docs/model.md §10)")
                         : QString("robust"))
      .simplified();
}

// The labels of a verdict's sensitive metrics, as the table's rows name them.
QStringList sensitive_labels(const Verdict& v) {
  QStringList out;
  for (const std::string& name : v.sensitive()) {
    const auto it = std::find_if(kMetrics.begin(), kMetrics.end(),
                                 [&](const MetricInfo& m) { return m.name == name; });
    out << (it == kMetrics.end() ? QString::fromStdString(name) : text_of(it->label));
  }
  return out;
}

}  // namespace

CompareDock::CompareDock(QWidget* parent) : QWidget(parent) {
  guard_wheel(this);  // scrolling the panel never changes a setting
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(6);

  intro_ = new QLabel;
  intro_->setWordWrap(true);
  layout->addWidget(intro_);
  start_ = new QPushButton("Compare controllers");
  start_->setToolTip(
      "Run a second controller beside this one, on an identical plant with the same "
      "reference, from t = 0 (Compare ▸ Compare controllers)");
  layout->addWidget(start_);
  connect(start_, &QPushButton::clicked, this, [this] {
    if (shown_.empty()) return;  // the window shows the scenario's controller first
    emit comparison_requested({next_controller(shown_)}, {0, 1});
  });

  // The metrics first: what a class watches while the runs go.
  auto* metrics_box = new QGroupBox("Metrics of each run");
  auto* ml = new QVBoxLayout(metrics_box);
  ml->setSpacing(3);
  auto* from_row = new QFormLayout;
  from_ = new QDoubleSpinBox;
  from_->setRange(0.0, 1e6);
  from_->setDecimals(1);
  from_->setSuffix(" s");
  from_->setKeyboardTracking(false);
  from_->setToolTip(
      "The metrics cover t ≥ this (the paper's tracking error: from 120 s, past the "
      "transient); step metrics are measured from the jump. A scenario opens with its "
      "metrics_from_s");
  from_row->addRow("From t =", from_);
  ml->addLayout(from_row);
  verify_ = new QCheckBox("Verify: each figure ± its spread");
  verify_->setToolTip(
      "Make each run again from t = 0 with these settings, and under 4 small perturbations "
      "(tighter tolerances, the other step rule, 10⁻⁶ jitters of every parameter and gain), on a "
      "thread of its own, as smarm compare --verify: each figure shows its spread, and amber "
      "marks a sensitive one, which turns on a hair (docs/model.md §10)");
  ml->addWidget(verify_);
  connect(verify_, &QCheckBox::toggled, this, [this](bool on) {
    show_table();
    emit verify_toggled(on);
  });
  connect(from_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &CompareDock::metrics_from_changed);
  const std::vector<const MetricInfo*> metrics = compared_metrics();
  table_ = new QTableWidget(static_cast<int>(metrics.size()), 0);
  QStringList rows;
  for (const MetricInfo* m : metrics) {
    const QString unit = unit_of(*m);
    rows << (unit.isEmpty() ? text_of(m->label) : QString("%1 (%2)").arg(text_of(m->label), unit));
  }
  table_->setVerticalHeaderLabels(rows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setFocusPolicy(Qt::NoFocus);
  // Each column as wide as its name or its widest number (the dock makes room for four), the
  // last taking what is left.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setToolTip(
      "A column per controller, headed by its name in its colour. Bold: the best of the row, "
      "the lowest. —: not defined for this run (no step reference, or not risen or settled "
      "yet)");
  // Verify's progress over the table, where it is seen as the tick is.
  verify_progress_ = new QProgressBar;
  verify_progress_->setTextVisible(true);
  verify_progress_->setFormat("verifying: %v of %m runs");
  verify_progress_->setVisible(false);
  ml->addWidget(verify_progress_);
  ml->addWidget(table_);
  verify_note_ = new QLabel;
  verify_note_->setWordWrap(true);
  verify_note_->setVisible(false);
  ml->addWidget(verify_note_);
  layout->addWidget(metrics_box);

  rows_ = new QWidget;
  rows_layout_ = new QVBoxLayout(rows_);
  rows_layout_->setContentsMargins(0, 0, 0, 0);
  rows_layout_->setSpacing(6);
  layout->addWidget(rows_);

  auto* buttons = new QHBoxLayout;
  add_ = new QPushButton("Add controller");
  add_->setToolTip(QString("Up to %1 controllers; adding one restarts every run at t = 0")
                       .arg(static_cast<int>(kMaxCompared)));
  stop_ = new QPushButton("Stop comparing");
  stop_->setToolTip("Back to the scenario's own controller alone, from t = 0");
  buttons->addWidget(add_);
  buttons->addWidget(stop_);
  layout->addLayout(buttons);
  connect(add_, &QPushButton::clicked, this, [this] {
    std::vector<ControllerSettings> others(shown_.begin() + 1, shown_.end());
    others.push_back(next_controller(shown_));
    emit comparison_requested(others, colours_with_one_more());
  });
  connect(stop_, &QPushButton::clicked, this, [this] { emit comparison_requested({}, {}); });
  layout->addStretch(1);

  // Show "off" until the window gives the scenario.
  rebuild({});
}

double CompareDock::metrics_from_s() const { return from_->value(); }

void CompareDock::set_metrics_from_silently(double t_s) {
  const QSignalBlocker block(from_);
  from_->setValue(t_s);
}

ControllerSettings CompareDock::next_controller(const std::vector<ControllerSettings>& all) {
  for (const ControllerKind& k : controller_kinds()) {
    if (k.has_program || !k.needs_reference) continue;
    const bool used = std::any_of(all.begin(), all.end(),
                                  [&](const ControllerSettings& c) { return c.type == k.type; });
    if (!used) return default_controller_settings(k.type);
  }
  return all.empty() ? default_controller_settings(kDefaultControllerKind) : all.back();
}

std::vector<ControllerSettings> CompareDock::others_without(std::size_t index) const {
  std::vector<ControllerSettings> others;
  for (std::size_t i = 1; i < shown_.size(); ++i) {
    if (i != index) others.push_back(shown_[i]);
  }
  return others;
}

std::vector<int> CompareDock::colours_without(std::size_t index) const {
  std::vector<int> colours;
  for (std::size_t i = 0; i < colours_.size(); ++i) {
    if (i != index) colours.push_back(colours_[i]);
  }
  return colours;
}

std::vector<int> CompareDock::colours_with_one_more() const {
  std::vector<int> colours = colours_;
  colours.push_back(free_compare_colour(colours));
  return colours;
}

void CompareDock::set_comparison_silently(const std::vector<ControllerSettings>& all,
                                          const std::vector<int>& colours) {
  std::vector<int> assigned = colours;
  if (assigned.size() != all.size()) {
    assigned.resize(all.size());
    for (std::size_t i = 0; i < assigned.size(); ++i) assigned[i] = static_cast<int>(i);
  }
  const bool same_rows = all.size() == shown_.size() && assigned == colours_ &&
                         editors_.size() == (all.size() < 2 ? 0 : all.size()) &&
                         std::equal(all.begin(), all.end(), shown_.begin(),
                                    [](const ControllerSettings& a, const ControllerSettings& b) {
                                      return a.type == b.type;
                                    });
  colours_ = assigned;
  if (!same_rows) {
    rebuild(all);
    return;
  }
  shown_ = all;
  for (std::size_t i = 0; i < editors_.size(); ++i) editors_[i]->set_settings_silently(all[i]);
}

void CompareDock::rebuild(const std::vector<ControllerSettings>& all) {
  shown_ = all;
  for (ControllerEditor* e : editors_) e->parentWidget()->deleteLater();
  editors_.clear();
  removes_.clear();
  const bool comparing = all.size() >= kMinCompared;
  intro_->setText(
      comparing ? QString("%1 controllers run side by side on identical plants with the same "
                          "reference, each in its colour on the plots and as a translucent arm. "
                          "Changing gains applies live; adding or removing a controller restarts "
                          "every run at t = 0.")
                      .arg(all.size())
                : QString("Compare mode runs two to four controllers side by side on identical "
                          "plants with the same reference, in lock step, and tabulates their "
                          "error, energy, temperature and chattering. The first is the scenario's "
                          "own."));
  start_->setVisible(!comparing);
  rows_->setVisible(comparing);
  add_->setVisible(comparing);
  add_->setEnabled(all.size() < kMaxCompared);
  stop_->setVisible(comparing);
  table_->parentWidget()->setVisible(comparing);
  verified_.reset();  // of other columns: the window verifies the new comparison
  if (!comparing) {
    table_->setColumnCount(0);
    return;
  }
  const std::vector<std::string> names = comparison_names(all);
  table_->setColumnCount(static_cast<int>(all.size()));
  for (std::size_t i = 0; i < all.size(); ++i) {
    const QColor colour = comparison_colour(colours_[i]);
    const QString name = QString::fromStdString(names[i]);
    const QString colour_name = comparison_colour_name(colours_[i]);
    auto* box = new QGroupBox(i == 0 ? QString("%1 (%2), the scenario's own").arg(name, colour_name)
                                     : QString("%1 (%2)").arg(name, colour_name));
    box->setStyleSheet(QString("QGroupBox { border: 2px solid %1; border-radius: 4px; "
                               "margin-top: 1.2em; padding-top: 2px; } "
                               "QGroupBox::title { subcontrol-origin: margin; left: 8px; "
                               "color: %1; font-weight: bold; }")
                           .arg(colour.name()));
    auto* bl = new QVBoxLayout(box);
    bl->setSpacing(3);
    // Controller 1 may run a voltage program; the others track the reference.
    auto* editor = new ControllerEditor(i == 0);
    editor->set_settings_silently(all[i]);
    bl->addWidget(editor);
    const int index = static_cast<int>(i);
    connect(editor, &ControllerEditor::changed, this,
            [this, index](const ControllerSettings& c) { emit controller_changed(index, c); });
    connect(editor, &ControllerEditor::refused, this, &CompareDock::refused);
    QPushButton* remove = nullptr;
    if (i > 0) {
      remove = new QPushButton("Remove");
      remove->setToolTip(all.size() == kMinCompared
                             ? QString("Stop comparing: the scenario's controller runs alone")
                             : QString("Take this controller out; every run restarts at t = 0, "
                                       "the others in their colours"));
      bl->addWidget(remove, 0, Qt::AlignRight);
      connect(remove, &QPushButton::clicked, this,
              [this, i] { emit comparison_requested(others_without(i), colours_without(i)); });
    }
    editors_.push_back(editor);
    removes_.push_back(remove);
    rows_layout_->addWidget(box);

    // The name in the run's colour, as the plots' legends and the 3D view write it; a long
    // name takes two lines, so that four columns fit the dock.
    QString heading = name;
    if (const int space = static_cast<int>(heading.indexOf(' ')); heading.size() > 7 && space > 0) {
      heading[space] = '\n';
    }
    auto* header = new QTableWidgetItem(heading);
    header->setForeground(colour);
    QFont bold = header->font();
    bold.setBold(true);
    header->setFont(bold);
    header->setToolTip(
        QString("%1, %2: %3").arg(name, colour_name, QString::fromStdString(summary(all[i]))));
    table_->setHorizontalHeaderItem(static_cast<int>(i), header);
  }
  set_metrics({});
}

void CompareDock::set_metrics(const std::vector<std::optional<RunMetrics>>& metrics) {
  live_ = metrics;
  show_table();
}

bool CompareDock::verifying() const { return verify_->isChecked(); }

void CompareDock::show_verify_progress(int done, int total) {
  verified_.reset();
  verify_busy_ = true;
  // No total yet (the settings are settling): a busy bar.
  verify_progress_->setRange(0, std::max(0, total));
  verify_progress_->setValue(std::clamp(done, 0, std::max(0, total)));
  verify_progress_->setVisible(verifying());
  verify_note_->setText(
      QString("Verifying: each run again from t = 0 with these settings, then under %1 "
              "perturbations, on a thread of its own. The table shows the live figures until "
              "then; a change of the comparison starts it again.")
          .arg(VerifySettings{}.perturbations));
  verify_note_->setStyleSheet(QString());
  verify_note_->setVisible(verifying());
  show_table();
}

void CompareDock::set_verified(const std::vector<ComparedRun>& runs, double duration_s) {
  verified_ = runs;
  verify_busy_ = false;
  verify_progress_->setVisible(false);
  const VerifySettings v;
  // What a teacher reads first: which runs a hair decides; then how it was found.
  QStringList verdicts;
  const std::vector<std::string> names = comparison_names(shown_);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const QString name =
        i < names.size() ? QString::fromStdString(names[i]) : QString::fromStdString(runs[i].name);
    if (!runs[i].metrics) {
      verdicts
          << QString("%1: the run failed: %2").arg(name, QString::fromStdString(runs[i].error));
    } else if (runs[i].verdict && !runs[i].verdict->robust()) {
      QStringList why = sensitive_labels(*runs[i].verdict);
      for (const std::string& f : runs[i].verdict->failures) why << QString::fromStdString(f);
      verdicts << QString("%1 is sensitive: %2.").arg(name, why.join(", "));
    }
  }
  if (verdicts.isEmpty()) verdicts << "Every run is robust.";
  const QString note =
      verdicts.join("\n") +
      QString(
          "\nEach run made again from t = 0 to %1 s with the settings now (without the live "
          "run's changes), and under %2 perturbations (tolerances ten times tighter, the other "
          "step rule, 10⁻⁶ jitters of every parameter and gain; seed %3): each figure ± its "
          "spread, on amber where the spread is above max(1 %, 0.01) and the figure turns on "
          "a hair (docs/model.md §10).")
          .arg(duration_s, 0, 'g', 6)
          .arg(v.perturbations)
          .arg(static_cast<qulonglong>(v.seed));
  verify_note_->setText(note);
  verify_note_->setStyleSheet(QString());
  verify_note_->setVisible(verifying());
  show_table();
}

void CompareDock::show_verify_failure(const QString& message) {
  verified_.reset();
  verify_busy_ = false;
  verify_progress_->setVisible(false);
  verify_note_->setText(message + " (the table shows the live figures)");
  verify_note_->setStyleSheet("color: #a00;");
  verify_note_->setVisible(verifying());
  show_table();
}

void CompareDock::clear_verified() {
  verified_.reset();
  verify_busy_ = false;
  verify_progress_->setVisible(false);
  verify_note_->clear();
  verify_note_->setVisible(false);
  show_table();
}

void CompareDock::show_table() {
  const int columns = table_->columnCount();
  const std::vector<const MetricInfo*> rows = compared_metrics();
  const bool verified =
      verifying() && verified_ && static_cast<int>(verified_->size()) == columns && columns > 0;
  verify_progress_->setVisible(verifying() && verify_busy_);
  verify_note_->setVisible(verifying() && !verify_note_->text().isEmpty());
  // Verify's verdict row under the metrics' rows.
  table_->setRowCount(static_cast<int>(rows.size()) + (verified ? 1 : 0));
  std::vector<std::optional<RunMetrics>> metrics = live_;
  if (verified) {
    metrics.clear();
    for (const ComparedRun& r : *verified_) metrics.push_back(r.metrics);
  }
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const MetricInfo& row = *rows[static_cast<std::size_t>(r)];
    double RunMetrics::*member = row.member;
    // The best (lowest) finite value of the row, when two runs or more have one.
    std::vector<double> values(static_cast<std::size_t>(columns),
                               std::numeric_limits<double>::quiet_NaN());
    for (int c = 0; c < columns && c < static_cast<int>(metrics.size()); ++c) {
      if (metrics[static_cast<std::size_t>(c)]) {
        values[static_cast<std::size_t>(c)] = (*metrics[static_cast<std::size_t>(c)]).*member;
      }
    }
    const long finite =
        std::count_if(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
    double best = std::numeric_limits<double>::infinity();
    double worst = -best;
    for (double v : values) {
      if (std::isfinite(v)) {
        best = std::min(best, v);
        worst = std::max(worst, v);
      }
    }
    // At most three significant digits beyond the row's decimals: four runs' columns share a
    // narrow dock, and a bold 307.7 no longer fits (the tooltip has the full value).
    const auto shown = [&](double v) {
      const int before = v == 0.0 ? 1 : static_cast<int>(std::floor(std::log10(std::abs(v)))) + 1;
      const int decimals = std::clamp(3 - before, 0, row.decimals);
      // What rounds to zero is 0, not "-0.00" (which would differ from "0.00").
      if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
      return QString::number(v, 'f', decimals);
    };
    // A row where every run shows the same has no best.
    const bool has_best = finite >= 2 && shown(best) != shown(worst);
    for (int c = 0; c < columns; ++c) {
      const double v = values[static_cast<std::size_t>(c)];
      auto* item = table_->item(r, c);
      if (!item) {
        item = new QTableWidgetItem;
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(r, c, item);
      }
      item->setText(std::isfinite(v) ? shown(v) : QString("—"));
      item->setToolTip(
          std::isfinite(v)
              ? QString("%1 %2").arg(QString::number(v, 'g', 8), unit_of(row)).trimmed()
              : QString("not defined for this run"));
      item->setBackground(QBrush());
      // Verified: the value ± its spread, as smarm compare --verify prints it.
      const ComparedRun* run = verified ? &(*verified_)[static_cast<std::size_t>(c)] : nullptr;
      if (run && !run->metrics) {
        item->setText("failed");
        item->setToolTip(QString::fromStdString(run->error));
      } else if (const FigureSpread* f =
                     run && run->verdict ? run->verdict->find(row.name) : nullptr;
                 f && std::isfinite(v)) {
        // On two lines, so that four columns still share the dock.
        item->setText(QString::fromStdString(value_with_spread(*f)).replace(" ± ", "\n± "));
        item->setToolTip(spread_tooltip(*f, row));
        if (f->sensitive()) item->setBackground(kSensitiveBackground);
      }
      QFont f = item->font();
      // Equal to the best as shown: ties for the best are all bold.
      f.setBold(has_best && std::isfinite(v) && shown(v) == shown(best));
      item->setFont(f);
    }
  }
  if (verified) show_verdicts(*verified_);
  fit_table();
}

void CompareDock::show_verdicts(const std::vector<ComparedRun>& runs) {
  const int r = table_->rowCount() - 1;
  table_->setVerticalHeaderItem(r, new QTableWidgetItem("Verdict"));
  for (int c = 0; c < static_cast<int>(runs.size()); ++c) {
    const ComparedRun& run = runs[static_cast<std::size_t>(c)];
    auto* item = new QTableWidgetItem;
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    QFont f = item->font();
    f.setBold(true);
    item->setFont(f);
    if (!run.metrics || !run.verdict) {
      item->setText("failed");
      item->setToolTip(QString::fromStdString(run.error));
    } else if (run.verdict->robust()) {
      item->setText("robust");
      item->setForeground(kRobustText);
      item->setToolTip(
          QString("Robust: every figure's spread over %1 perturbations is below max(1 %, 0.01)")
              .arg(run.verdict->perturbations));
    } else {
      item->setText("sensitive");
      item->setBackground(kSensitiveBackground);
      QStringList why = sensitive_labels(*run.verdict);
      for (const std::string& failure : run.verdict->failures)
        why << QString::fromStdString(failure);
      item->setToolTip(QString("Sensitive: %1. A 10⁻⁶ change moves these by more than max(1 %, "
                               "0.01): the outcome turns on a hair (docs/model.md §10)")
                           .arg(why.join(", ")));
    }
    table_->setItem(r, c, item);
  }
}

void CompareDock::changeEvent(QEvent* e) {
  QWidget::changeEvent(e);
  if (e->type() == QEvent::FontChange) fit_table();  // a text size of its own: back to 100 % too
}

void CompareDock::fit_table() {
  const int columns = table_->columnCount();
  // The table as tall as its rows (the tab scrolls, not the table) and as wide as its columns
  // (the window widens the dock to it).
  int h = table_->horizontalHeader()->height() + 2 * table_->frameWidth();
  for (int r = 0; r < table_->rowCount(); ++r) h += table_->rowHeight(r);
  table_->setFixedHeight(h);
  int w = table_->verticalHeader()->sizeHint().width() + 2 * table_->frameWidth();
  for (int c = 0; c < columns; ++c) {
    int column_w = table_->horizontalHeader()->sectionSizeHint(c);
    for (int r = 0; r < table_->rowCount(); ++r) {
      column_w = std::max(column_w, table_->sizeHintForIndex(table_->model()->index(r, c)).width());
    }
    w += column_w;
  }
  if (w == table_->minimumWidth()) return;
  table_->setMinimumWidth(w);
  emit width_changed();  // Verify's wider figures: the window widens the tab
}

}  // namespace smarm::ui
