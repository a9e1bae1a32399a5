#include "ui/window/help_text.hpp"

#include <qwt_global.h>
#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>
#include <osg/Version>

#include "core/solve/cvode_integrator.hpp"
#include "smarm_version.hpp"
#include "ui/window/bundled_resources.hpp"

namespace smarm::ui {

QString about_text() {
  return QString(
             "<b>SMArm Workbench %1</b>"
             "<p>A one-joint arm pulled by a shape-memory-alloy wire, and the adaptive controller "
             "of the paper it implements:<br><i>Adaptive Control of Robotic arm with Hysteretic "
             "Joint</i> (a one-degree-of-freedom arm with an SMA-actuated joint, its model after "
             "Table 1, and an adaptive law with Lyapunov stability analysis). The model and its "
             "conventions are in docs/model.md, installed in /usr/share/doc/smarm.</p>"
             "<p>3D view: left drag orbits, right drag zooms, middle drag pans, double-click "
             "resets. Plots: drag a box to zoom, right-click to zoom out, middle drag pans, the "
             "wheel zooms.</p>"
             "<p>SMArm Workbench is free software under the MIT licence. It uses:</p><ul>"
             "<li>Qt %2 (LGPL-3.0), the Qt Company and contributors</li>"
             "<li>Qwt %3 (Qwt License 1.0: LGPL-2.1 with exceptions), Uwe Rathmann</li>"
             "<li>OpenSceneGraph %4 (OpenSceneGraph Public License: LGPL-2.1 with exceptions)</li>"
             "<li>SUNDIALS %5, CVODE (BSD-3-Clause), Lawrence Livermore National Security; %8</li>"
             "<li>Eigen %7 (MPL-2.0), for the solver's Newton matrix (its LU)</li>"
             "<li>nlohmann/json %6 (MIT), Niels Lohmann</li>"
             "<li>CLI11 (BSD-3-Clause), in the command-line tool smarm</li></ul>")
      .arg(QString::fromUtf8(smarm::kVersionString), QString::fromUtf8(qVersion()),
           QString::fromUtf8(QWT_VERSION_STR), QString::fromUtf8(osgGetVersion()),
           QString::fromStdString(smarm::sundials_version()),
           QString("%1.%2.%3")
               .arg(NLOHMANN_JSON_VERSION_MAJOR)
               .arg(NLOHMANN_JSON_VERSION_MINOR)
               .arg(NLOHMANN_JSON_VERSION_PATCH),
           QString::fromStdString(smarm::eigen_version()),
           QString::fromStdString(smarm::cvode_build()).toHtmlEscaped());
}

QString quick_start_text() {
  register_bundled_resources();
  QFile f(":/help/quickstart.html");
  if (!f.open(QIODevice::ReadOnly)) return "The quick start is missing from this build.";
  return QString::fromUtf8(f.readAll());
}

namespace {

// The rows of every action with a shortcut in `menu` and its submenus, named by their path
// ("View ▸ Text and line size ▸ 150 %").
void shortcut_rows(const QMenu& menu, const QString& path, QString& rows) {
  for (QAction* a : menu.actions()) {
    const QString name = a->text().remove('&');
    if (a->menu()) {
      shortcut_rows(*a->menu(), path + " ▸ " + name, rows);
      continue;
    }
    if (a->shortcut().isEmpty()) continue;
    rows += QString("<tr><td><b>%1</b></td><td>%2 ▸ %3</td></tr>")
                .arg(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                     path.toHtmlEscaped(), name.toHtmlEscaped());
  }
}

}  // namespace

QString keyboard_shortcuts_text(const QMenuBar& menus) {
  QString rows;
  for (QAction* menu : menus.actions()) {
    if (menu->menu()) shortcut_rows(*menu->menu(), menu->text().remove('&'), rows);
  }
  return "<h3>Keyboard shortcuts</h3><table cellspacing=6>" + rows +
         "<tr><td><b>Space</b></td><td>Run or pause, also while a number box has the "
         "focus</td></tr>"
         "<tr><td><b>Esc</b></td><td>Leave a number box without applying what was "
         "typed</td></tr>"
         "<tr><td><b>Double-click</b></td><td>3D view: back to the front view</td></tr>"
         "</table>";
}

void show_help(QWidget* parent, const QString& title, const QString& html) {
  auto* box = new QDialog(parent);
  box->setObjectName("help");
  box->setWindowTitle(title);
  box->setAttribute(Qt::WA_DeleteOnClose);
  auto* layout = new QVBoxLayout(box);
  auto* text = new QTextBrowser;
  text->setHtml(html);
  text->setOpenExternalLinks(false);
  layout->addWidget(text);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  QObject::connect(buttons, &QDialogButtonBox::rejected, box, &QDialog::close);
  layout->addWidget(buttons);
  box->resize(640, 620);
  box->show();
}

}  // namespace smarm::ui
