#include "tests/ui/window_fixture.hpp"

#include <QSettings>

#include "core/scenario/presets.hpp"

namespace smarm::test {

TestWindow::TestWindow(const Scenario& scenario, Opening opening)
    : MainWindow(scenario, opening.running) {
  if (opening.size) resize(*opening.size);
  if (opening.shown) show();
}

TestWindow::TestWindow(std::string_view preset, Opening opening)
    : TestWindow(smarm::load_preset(preset), opening) {}

bool TestWindow::exposed() { return QTest::qWaitForWindowExposed(this); }

bool TestWindow::applied_since(int before, int timeout_ms) {
  return QTest::qWaitFor([&] { return applied_changes() > before; }, timeout_ms);
}

bool TestWindow::reached(double t_s, int timeout_ms) {
  return QTest::qWaitFor([&] { return !history().empty() && history().latest().t_s >= t_s; },
                         timeout_ms);
}

OwnSettings::OwnSettings() {
  // Before any QSettings is made: QSettings reads the path when it is constructed.
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
}

}  // namespace smarm::test
