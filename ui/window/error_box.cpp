#include "ui/window/error_box.hpp"

#include <QMainWindow>
#include <QMessageBox>

namespace smarm::ui {

void show_error(QMainWindow* window, const QString& title, const QString& message) {
  window->statusBar()->showMessage(message, 10000);
  show_warning(window, title, message, "Nothing was changed.");
}

void show_warning(QWidget* parent, const QString& title, const QString& message,
                  const QString& what_next) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, parent);
  box->setInformativeText(what_next);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace smarm::ui
