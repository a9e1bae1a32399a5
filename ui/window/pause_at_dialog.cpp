#include "ui/window/pause_at_dialog.hpp"

#include <QInputDialog>
#include <cmath>

namespace smarm::ui {

std::optional<double> ask_pause_time(QWidget* parent, double now_s) {
  QInputDialog dialog(parent);
  dialog.setObjectName("pause_at");
  dialog.setWindowTitle("Pause at");
  dialog.setInputMode(QInputDialog::DoubleInput);
  dialog.setLabelText(QString("Pause the run at t = (s; it is at %1 s now)").arg(now_s, 0, 'f', 2));
  dialog.setDoubleDecimals(3);
  dialog.setDoubleRange(0.0, 1e7);
  dialog.setDoubleValue(std::floor(now_s) + 10.0);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  return dialog.doubleValue();
}

}  // namespace smarm::ui
