#include "ui/widgets/relative_font.hpp"

#include <QApplication>
#include <QFont>
#include <QWidget>

namespace smarm::ui {
namespace {

void apply(QWidget* widget, const QFont& application, double factor, bool bold) {
  QFont f = application;
  f.setPointSizeF(application.pointSizeF() * factor);
  f.setBold(bold);
  widget->setFont(f);
}

}  // namespace

void keep_font_relative(QWidget* widget, double factor, bool bold) {
  apply(widget, QApplication::font(), factor, bold);
  QObject::connect(qApp, &QGuiApplication::fontChanged, widget,
                   [widget, factor, bold](const QFont& f) { apply(widget, f, factor, bold); });
}

}  // namespace smarm::ui
