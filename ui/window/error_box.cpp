#include "ui/window/error_box.hpp"

#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

namespace smarm::ui {

void show_error(QMainWindow* window, const QString& title, const QString& message) {
  window->statusBar()->showMessage(message, 10000);
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, window);
  box->setInformativeText("Nothing was changed.");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace smarm::ui
