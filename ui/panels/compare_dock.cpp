#include "ui/panels/compare_dock.hpp"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"
#include "core/study/compare.hpp"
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
  ml->addWidget(table_);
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
  const int columns = table_->columnCount();
  const std::vector<const MetricInfo*> rows = compared_metrics();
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
      QFont f = item->font();
      // Equal to the best as shown: ties for the best are all bold.
      f.setBold(has_best && std::isfinite(v) && shown(v) == shown(best));
      item->setFont(f);
    }
  }
  fit_table();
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
  table_->setMinimumWidth(w);
}

}  // namespace smarm::ui
