#include "ui/widgets/parameter_editor.hpp"

#include <QCheckBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

namespace smarm::ui {
namespace {

enum Column { kName = 0, kValue, kUnit, kDefault, kReset, kColumns };

QString format(double v) { return QString::number(v, 'g', 6); }

}  // namespace

ParameterEditor::ParameterEditor(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  const auto table = plant_parameter_table();
  table_ = new QTableWidget(static_cast<int>(table.size()), kColumns, this);
  table_->setHorizontalHeaderLabels({"Parameter", "Value", "Unit", "Default", ""});
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(kName, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(kValue, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kUnit, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kDefault, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kReset, QHeaderView::ResizeToContents);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setAlternatingRowColors(true);
  const PlantParameters defaults;
  for (int row = 0; row < static_cast<int>(table.size()); ++row) {
    const auto& info = table[static_cast<std::size_t>(row)];
    auto* name = new QTableWidgetItem(
        QString::fromUtf8(info.symbol.data(), static_cast<int>(info.symbol.size())));
    name->setToolTip(
        QString::fromUtf8(info.description.data(), static_cast<int>(info.description.size())) +
        "\nscenario key: plant." +
        QString::fromUtf8(info.key.data(), static_cast<int>(info.key.size())));
    name->setData(Qt::UserRole,
                  QString::fromUtf8(info.key.data(), static_cast<int>(info.key.size())));
    name->setFlags(Qt::ItemIsEnabled);
    auto* unit = new QTableWidgetItem(
        QString::fromUtf8(info.unit.data(), static_cast<int>(info.unit.size())));
    unit->setFlags(Qt::ItemIsEnabled);
    auto* def = new QTableWidgetItem(format(defaults.*info.member / info.to_si));
    def->setFlags(Qt::ItemIsEnabled);
    def->setForeground(QColor(110, 110, 110));
    table_->setItem(row, kName, name);
    table_->setItem(row, kValue, new QTableWidgetItem);
    table_->setItem(row, kUnit, unit);
    table_->setItem(row, kDefault, def);
    auto* reset = new QPushButton("↺");
    reset->setToolTip("Back to the default");
    reset->setFlat(true);
    reset->setMaximumWidth(28);
    connect(reset, &QPushButton::clicked, this, [this, row] { reset_row(row); });
    table_->setCellWidget(row, kReset, reset);
  }
  layout->addWidget(table_, 1);
  latent_ = new QCheckBox("Latent heat of transformation (eq. 3–6)");
  layout->addWidget(latent_);
  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00000; font-weight: bold;");
  message_->setVisible(false);
  layout->addWidget(message_);
  auto* all = new QPushButton("Reset all to defaults");
  layout->addWidget(all);

  connect(table_, &QTableWidget::cellChanged, this, &ParameterEditor::on_cell_changed);
  connect(latent_, &QCheckBox::toggled, this, [this](bool on) {
    if (updating_) return;
    PlantParameters p = params_;
    p.latent_heat = on;
    try_apply(p);
  });
  connect(all, &QPushButton::clicked, this, [this] {
    PlantParameters p;
    p.latent_heat = params_.latent_heat;  // the switches of the Controls tab stay as they are
    p.branch_rule = params_.branch_rule;
    try_apply(p);
  });
  show_values();
}

QString ParameterEditor::message() const { return message_text_; }

void ParameterEditor::show_message(const QString& text) {
  message_text_ = text;
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

int ParameterEditor::row_of(const QString& key) const {
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (table_->item(row, kName)->data(Qt::UserRole).toString() == key) return row;
  }
  return -1;
}

void ParameterEditor::set_parameters_silently(const PlantParameters& p) {
  params_ = p;
  show_values();
}

void ParameterEditor::show_values() {
  updating_ = true;
  const auto table = plant_parameter_table();
  const PlantParameters defaults;
  for (int row = 0; row < static_cast<int>(table.size()); ++row) {
    const auto& info = table[static_cast<std::size_t>(row)];
    const double v = params_.*info.member / info.to_si;
    QTableWidgetItem* item = table_->item(row, kValue);
    item->setText(format(v));
    QFont f = item->font();
    f.setBold(params_.*info.member != defaults.*info.member);  // changed from the default
    item->setFont(f);
  }
  latent_->setChecked(params_.latent_heat);
  updating_ = false;
}

bool ParameterEditor::try_apply(const PlantParameters& candidate) {
  const auto errors = validate(candidate);
  if (!errors.empty()) {
    show_message(QString::fromStdString(errors.front().field + ": " + errors.front().message));
    show_values();  // the value in force comes back
    return false;
  }
  show_message({});
  params_ = candidate;
  show_values();
  emit parameters_changed(params_);
  return true;
}

void ParameterEditor::on_cell_changed(int row, int column) {
  if (updating_ || column != kValue) return;
  const auto& info = plant_parameter_table()[static_cast<std::size_t>(row)];
  bool ok = false;
  const double v = table_->item(row, kValue)->text().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) {
    show_message(QString("plant.%1: '%2' is not a number")
                     .arg(QString::fromUtf8(info.key.data(), static_cast<int>(info.key.size())),
                          table_->item(row, kValue)->text()));
    show_values();
    return;
  }
  PlantParameters p = params_;
  p.*info.member = v * info.to_si;
  try_apply(p);
}

void ParameterEditor::reset_row(int row) {
  const auto& info = plant_parameter_table()[static_cast<std::size_t>(row)];
  PlantParameters p = params_;
  p.*info.member = PlantParameters{}.*info.member;
  try_apply(p);
}

}  // namespace smarm::ui
