// What the window says about itself (issue: lecture-proof, "stale and small"), under Xvfb: the
// shortcut list has every shortcut, the speed slider sets exact factors, a stale "reached its
// duration" goes with a restart, and a headless recording looks like a running workbench.
#include <QAction>
#include <QGroupBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QtTest/QtTest>

#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/metrics.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/widgets/eliding_status_bar.hpp"
#include "ui/widgets/signal_editor.hpp"
#include "ui/window/main_window.hpp"

using smarm::test::TestWindow;
using smarm::ui::MainWindow;

namespace {

// Every action with a shortcut in `menu` and its submenus.
void collect_shortcuts(const QMenu& menu, QList<QAction*>& out) {
  for (QAction* a : menu.actions()) {
    if (a->menu())
      collect_shortcuts(*a->menu(), out);
    else if (!a->shortcut().isEmpty())
      out << a;
  }
}

QSlider* speed_slider(MainWindow& w) {
  for (QSlider* s : w.findChildren<QSlider*>())
    if (s->toolTip().startsWith("Simulated seconds per real second")) return s;
  return nullptr;
}

}  // namespace

class PresentationTest : public QObject {
  Q_OBJECT

 private slots:
  void theShortcutListHasEveryShortcutOfEveryMenuAndSubmenu() {
    TestWindow w("paper-tracking", {.shown = false});
    QList<QAction*> actions;
    for (QAction* m : w.menuBar()->actions())
      if (m->menu()) collect_shortcuts(*m->menu(), actions);
    const QString text = w.shortcuts_text();
    int in_submenus = 0;
    for (QAction* a : actions) {
      const QString keys = a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped();
      QVERIFY2(text.contains("<b>" + keys + "</b>"), qPrintable(keys + " is not listed"));
      QVERIFY2(text.contains(a->text().remove('&').toHtmlEscaped()), qPrintable(a->text()));
      if (keys.startsWith("Ctrl+") && keys.size() == 6 && keys[5].isDigit()) ++in_submenus;
    }
    QVERIFY2(in_submenus >= 5, "Ctrl+0 … Ctrl+4 (View ▸ Enlarge) are not listed");
    QVERIFY(text.contains("Double-click"));
  }

  void theSpeedSliderSetsExactFactors() {
    TestWindow w("paper-tracking", {.shown = false});
    QSlider* s = speed_slider(w);
    QVERIFY(s);
    const std::vector<double> expected = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100};
    QCOMPARE(s->maximum() - s->minimum() + 1, static_cast<int>(expected.size()));
    for (int pos = s->minimum(); pos <= s->maximum(); ++pos) {
      s->setValue(pos);
      QTRY_COMPARE(w.status().requested_factor, expected[static_cast<std::size_t>(pos)]);
    }
    w.set_speed(0.98);  // the nearest position: exactly 1×
    QTRY_COMPARE(w.status().requested_factor, 1.0);
    const auto labels = s->parentWidget()->findChildren<QLabel*>();
    bool shown = false;
    for (QLabel* l : labels) shown = shown || l->text() == QString("1×");
    QVERIFY2(shown, "the toolbar does not say 1×");
  }

  void aRestartClearsTheLineThatTheRunReachedItsEnd() {
    smarm::Scenario s = smarm::load_preset("step");
    s.duration_s = 1.0;
    TestWindow w(s);
    w.set_speed(100.0);
    w.set_running(true);
    QTRY_VERIFY_WITH_TIMEOUT(w.statusBar()->currentMessage().contains("reached its duration"),
                             10000);
    // Compare mode restarts every run at t = 0: the run has not reached its end any more.
    w.set_comparison({smarm::default_controller_settings("pid")});
    QTRY_VERIFY(w.comparing());
    QTRY_VERIFY(w.restarts() > 0);
    QVERIFY2(!w.statusBar()->currentMessage().contains("reached its duration"),
             qPrintable(w.statusBar()->currentMessage()));
  }

  // After a scenario with a step reference, one without any shows none, not the step.
  void aScenarioWithoutAReferenceShowsNoneNotThePreviousOne() {
    TestWindow w("step");
    const smarm::SignalSpec before = w.control_dock()->reference_editor()->spec();
    QCOMPARE(before.type, smarm::SignalType::step);
    const int restarts = w.restarts();
    w.load_preset("paper-hysteresis");
    QTRY_VERIFY(w.restarts() > restarts);
    QVERIFY(!w.scenario().reference);
    const smarm::SignalSpec shown = w.control_dock()->reference_editor()->spec();
    QCOMPARE(shown.type, smarm::SignalSpec{}.type);
    QCOMPARE(shown.offset, 0.0);
    QCOMPARE(shown.amplitude, 0.0);
    bool says_none = false;
    for (QGroupBox* b : w.control_dock()->findChildren<QGroupBox*>())
      says_none = says_none || (b->title().startsWith("Reference θ_d: none"));
    QVERIFY(says_none);
  }

  // The θ_d ghost is translucent orange, as θ_d is everywhere else (it rendered tan: shaded,
  // and its alpha blended into the framebuffer's), and the view stays opaque under it.
  void theTargetGhostIsTranslucentOrange() {
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    w.run_until(45.0);  // θ 26°, θ_d 15°: the ghost apart from the link
    QTest::qWait(300);
    const QImage view = w.arm_view()->grabFramebuffer();
    int translucent = 0;
    int orange = 0;
    for (int y = 0; y < view.height(); ++y) {
      for (int x = 0; x < view.width(); ++x) {
        const QColor c = view.pixelColor(x, y);
        if (c.alpha() != 255) ++translucent;
        // θ_d's orange (hue 20–40°), mixed with the background but still clearly orange.
        if (c.hue() >= 20 && c.hue() <= 40 && c.saturationF() > 0.45 && c.valueF() > 0.8) ++orange;
      }
    }
    QCOMPARE(translucent, 0);
    QVERIFY2(orange > 1500, qPrintable(QString("%1 orange pixels").arg(orange)));
  }

  // The Compare tab's rows are kMetrics' rows marked for it, labelled, in their order: a new
  // metric reaches the tab as it reaches every other table (docs/architecture.md).
  void theCompareTabShowsTheMetricsOfKMetrics() {
    TestWindow w("compare-step");
    w.set_comparison({smarm::default_controller_settings("pid")});
    QTRY_VERIFY(w.comparing());
    QTableWidget* table = w.compare_dock()->metrics_table();
    int row = 0;
    for (const smarm::MetricInfo& m : smarm::kMetrics) {
      if (!m.compared) continue;
      QVERIFY2(row < table->rowCount(), "the table has fewer rows than kMetrics");
      const QString header = table->verticalHeaderItem(row)->text();
      QVERIFY2(header.startsWith(QString::fromUtf8(m.label.data(), int(m.label.size()))),
               qPrintable(header));
      ++row;
    }
    QCOMPARE(table->rowCount(), row);
    QVERIFY(row >= 10);
  }

  // A long status line stops where the readouts begin ("Run past thet = 240.00 s" at 720p),
  // cut with "…", its whole text in the tooltip; at 200 % text too.
  void aLongStatusLineNeverRunsUnderTheReadouts() {
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    for (const double scale : {1.0, 2.0}) {
      w.set_presentation("both", scale);
      QApplication::processEvents();
      const QString long_line =
          "The run has reached its duration, 240 s: Reset to run it again, or tick Simulation ▸ "
          "Run past the end";
      w.statusBar()->showMessage(long_line);
      auto* bar = qobject_cast<smarm::ui::ElidingStatusBar*>(w.statusBar());
      QVERIFY(bar);
      int readouts_left = bar->width();
      for (QLabel* l : bar->findChildren<QLabel*>())
        if (l->isVisible()) readouts_left = std::min(readouts_left, l->x());
      const QString shown = bar->shown_message();
      QVERIFY2(shown.endsWith(QChar(0x2026)), qPrintable(shown));
      QVERIFY(bar->message_rect().right() < readouts_left);
      QVERIFY(bar->fontMetrics().horizontalAdvance(shown) <= bar->message_rect().width());
      QCOMPARE(bar->toolTip(), long_line);
      QCOMPARE(w.statusBar()->currentMessage(), long_line);  // what tests and code read
    }
  }

  // The 3D view's banners wrap instead of cutting their text ("…the controller a…" at 720p),
  // stay inside the view, and repeat their text in a tooltip.
  void theBannersWrapInsteadOfCuttingTheirText() {
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    w.run_until(45.0);  // saturated at 0 V, the controller asking for less
    for (const double scale : {1.0, 2.0}) {
      w.set_presentation("both", scale);
      QTest::qWait(200);
      (void)w.arm_view()->grabFramebuffer();  // a paint, which lays the banners out
      const auto& banners = w.arm_view()->banners();
      QVERIFY(!banners.empty());
      bool saturated = false;
      for (const auto& [rect, text] : banners) {
        QVERIFY2(w.arm_view()->rect().contains(rect), qPrintable(text));
        saturated = saturated || text.contains(QRegularExpression(
                                     "^Saturated at 0\\.0 V: the controller asks -?[0-9.]+ V$"));
      }
      QVERIFY(saturated);
    }
  }

  // The saturation note says only what its one decimal can show: a command a hair below the
  // limit ("asks -0.0 V", as a law at rest or a rig's loop asks) is no saturation to a class.
  void aSaturationNoteNeedsAnExcessItsDecimalShows() {
    TestWindow w("step", {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    auto saturation_notes = [&](double voltage_V, double command_V) {
      smarm::ui::ArmState a = w.arm_view()->state();
      a.voltage_V = voltage_V;
      a.command_V = command_V;
      w.arm_view()->set_state(a);
      (void)w.arm_view()->grabFramebuffer();  // a paint, which lays the banners out
      QStringList found;
      for (const auto& [rect, text] : w.arm_view()->banners())
        if (text.startsWith("Saturated")) found << text;
      return found;
    };
    QVERIFY(saturation_notes(0.0, -0.02).isEmpty());
    QVERIFY(saturation_notes(10.0, 10.04).isEmpty());
    QCOMPARE(saturation_notes(0.0, -0.3),
             QStringList{"Saturated at 0.0 V: the controller asks -0.3 V"});
    QCOMPARE(saturation_notes(10.0, 12.3),
             QStringList{"Saturated at 10.0 V: the controller asks 12.3 V"});
  }

  void aHeadlessRecordingShowsARunningWorkbench() {
    TestWindow w("paper-tracking");
    w.show_as_running(5.0);
    w.run_until(2.0);
    QApplication::processEvents();
    QCOMPARE(w.run_action()->text(), QString("Pause"));
    bool says_paused = false;
    bool says_speed = false;
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>()) {
      says_paused = says_paused || l->text() == "paused";
      says_speed = says_speed || l->text().startsWith("speed 5×");
    }
    QVERIFY(!says_paused);
    QVERIFY(says_speed);
  }
};

SMARM_WINDOW_TEST_MAIN(PresentationTest)
#include "presentation_test.moc"
