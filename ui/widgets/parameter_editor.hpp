// The plant parameters as a table: name, value, unit, default, and a reset-to-default button.
// Every edit is validated by the core before it is applied; a refused value shows the
// core's message and the cell goes back to the value in force.
#pragma once

#include <QWidget>

#include "core/model/parameters.hpp"

class QTableWidget;
class QLabel;
class QCheckBox;

namespace smarm::ui {

class ParameterEditor : public QWidget {
  Q_OBJECT

 public:
  explicit ParameterEditor(QWidget* parent = nullptr);

  void set_parameters_silently(const PlantParameters& p);
  const PlantParameters& parameters() const { return params_; }
  QTableWidget* table() const { return table_; }
  /// The message under the table ("" when the last edit was accepted).
  QString message() const;
  /// Row of a scenario key, e.g. "A_f_C".
  int row_of(const QString& key) const;

 signals:
  void parameters_changed(const smarm::PlantParameters& p);

 private:
  void on_cell_changed(int row, int column);
  void reset_row(int row);
  void show_values();
  bool try_apply(const PlantParameters& candidate);
  void show_message(const QString& text);

  PlantParameters params_;
  QTableWidget* table_;
  QLabel* message_;
  QString message_text_;
  QCheckBox* latent_;
  bool updating_ = false;
};

}  // namespace smarm::ui
