// The controls always show what is simulated (the lecture-hall issue, part 1), under Xvfb:
// a load sets every control, Manual θ_d starts where θ_d is and follows undo, one drag is one
// undo step, unsaved changes ask before a preset replaces them, a paused load shows the new
// start, and a number typed outside a box's range says why it is refused.
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_widget.h>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QWheelEvent>
#include <QtTest/QtTest>
#include <cmath>
#include <fstream>
#include <numbers>

#include "core/io/changes.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/run_history.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/panels/lesson_panel.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/widgets/labeled_slider.hpp"
#include "ui/widgets/signal_editor.hpp"
#include "ui/window/main_window.hpp"

using smarm::test::TestWindow;
using smarm::ui::MainWindow;
using smarm::ui::PlotPanel;
using smarm::ui::RecordPart;

namespace {

QAction* preset_action(MainWindow& w, const QString& name) {
  for (QAction* menu : w.menuBar()->actions()) {
    if (menu->text() != "&Presets") continue;
    for (QAction* a : menu->menu()->actions()) {
      if (a->text() == name) return a;
    }
  }
  return nullptr;
}

// Answers the "unsaved changes" question, when it comes, with `button`.
void answer_unsaved(QMessageBox::StandardButton button, bool* asked) {
  QTimer::singleShot(50, [button, asked] {
    for (QWidget* top : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(top);
      if (box && box->objectName() == "unsaved_changes" && box->isVisible()) {
        *asked = true;
        box->button(button)->click();
        return;
      }
    }
  });
}

}  // namespace

class ControlsTruthTest : public QObject {
  Q_OBJECT

 private slots:
  void aPresetLoadedWhileManualShowsItsOwnReference() {
    TestWindow w("paper-tracking");
    w.control_dock()->manual_box()->setChecked(true);
    QTRY_VERIFY(w.scenario().reference->type == smarm::SignalType::constant);
    w.load_preset("step");
    QTRY_COMPARE(QString::fromStdString(w.scenario().name), QString("step"));
    QVERIFY(!w.control_dock()->manual_box()->isChecked());
    QVERIFY(w.control_dock()->reference_editor()->isEnabled());
    // The editor shows the step the simulation runs, so unticking nothing applies stale values.
    QCOMPARE(w.control_dock()->reference_editor()->spec(), *w.scenario().reference);
    QCOMPARE(w.scenario().reference->type, smarm::SignalType::step);
  }

  void manualStartsAtTheCurrentReference() {
    TestWindow w("paper-tracking");
    w.run_until(15.0);  // θ_d = 30° + 15° sin(2π 15/60) = 45°
    const double now = 30.0 + 15.0 * std::sin(2.0 * std::numbers::pi * 15.0 / 60.0);
    QCOMPARE(w.history().latest().theta_ref_deg, now);
    const int before = w.applied_changes();
    w.control_dock()->manual_box()->setChecked(true);
    QVERIFY(w.applied_since(before));
    QCOMPARE(w.control_dock()->manual_slider()->value(), std::round(now * 10.0) / 10.0);
    QCOMPARE(w.scenario().reference->offset, std::round(now * 10.0) / 10.0);
  }

  void oneDragIsOneUndoStepAndTheSliderFollowsUndo() {
    TestWindow w("paper-tracking");
    w.control_dock()->manual_box()->setChecked(true);
    QTRY_VERIFY(w.scenario().reference->type == smarm::SignalType::constant);
    const double start = w.scenario().reference->offset;
    QSlider* slider = w.control_dock()->manual_slider()->slider();
    // A drag: the slider moves through many positions, each applied live.
    slider->setSliderDown(true);
    for (int k = 1; k <= 10; ++k) {
      slider->setValue(slider->value() + 30);
      QTest::qWait(20);
    }
    slider->setSliderDown(false);
    const double end = w.control_dock()->manual_slider()->value();
    QVERIFY(end > start + 10.0);
    QTRY_COMPARE(w.scenario().reference->offset, end);
    w.undo();  // the whole drag
    QTRY_COMPARE(w.scenario().reference->offset, start);
    QCOMPARE(w.control_dock()->manual_slider()->value(), start);
    QVERIFY(w.control_dock()->manual_box()->isChecked());
    w.undo();  // ticking Manual: back to the sine, shown in the editor
    QTRY_VERIFY(w.scenario().reference->type == smarm::SignalType::sine);
    QVERIFY(!w.control_dock()->manual_box()->isChecked());
    QCOMPARE(w.control_dock()->reference_editor()->spec(), *w.scenario().reference);
    w.redo();
    w.redo();
    QTRY_COMPARE(w.scenario().reference->offset, end);
    QCOMPARE(w.scenario().reference->type, smarm::SignalType::constant);
  }

  void aPresetOverUnsavedChangesAsksFirst() {
    TestWindow w("paper-tracking");
    w.control_dock()->gain_slider("K")->set_value(4.0);
    QTRY_VERIFY(w.modified());
    QAction* step = preset_action(w, "step");
    QVERIFY(step);
    bool asked = false;
    answer_unsaved(QMessageBox::Cancel, &asked);
    step->trigger();
    QVERIFY(asked);
    QTest::qWait(100);
    QCOMPARE(QString::fromStdString(w.scenario().name), QString("paper-tracking"));
    QCOMPARE(w.scenario().controller["K"], 4.0);
    asked = false;
    answer_unsaved(QMessageBox::Discard, &asked);
    step->trigger();
    QVERIFY(asked);
    QTRY_COMPARE(QString::fromStdString(w.scenario().name), QString("step"));
    // Without changes it does not ask.
    asked = false;
    preset_action(w, "paper-tracking")->trigger();
    QTRY_COMPARE(QString::fromStdString(w.scenario().name), QString("paper-tracking"));
    QVERIFY(!asked);
  }

  void aLoadWhilePausedShowsTheNewStart() {
    TestWindow w("paper-tracking");
    w.run_until(20.0);
    QVERIFY(w.arm_view()->state().temperature_C > 100.0);  // hot at the start-up
    w.load_preset("paper-hysteresis");
    QTRY_COMPARE(QString::fromStdString(w.scenario().name), QString("paper-hysteresis"));
    const smarm::ui::ArmState& a = w.arm_view()->state();
    QCOMPARE(a.t_s, 0.0);
    QCOMPARE(a.temperature_C, w.scenario().plant.T_amb_C);  // the wire at ambient
    QCOMPARE(a.theta_deg, 0.0);                             // hanging at rest
    QVERIFY(std::isnan(a.theta_ref_deg));                   // open loop: no ghost
  }

  void everyLiveChangeIsMarkedKeptAndExported() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("run.csv");
    {
      TestWindow w("step");
      w.run_until(10.0);
      w.control_dock()->gain_slider("K")->set_value(5.0);
      QTRY_COMPARE(w.change_markers().size(), std::size_t{1});
      QCOMPARE(w.change_markers()[0].t_s, 10.0);
      QCOMPARE(QString::fromStdString(w.change_markers()[0].label), QString("K 10 → 5"));
      QCOMPARE(w.plot_panel()->markers(), w.change_markers());
      w.run_until(20.0);
      // A drag of the manual θ_d: one marker from where it started to where it ended.
      w.control_dock()->manual_box()->setChecked(true);
      QTRY_COMPARE(w.change_markers().size(), std::size_t{2});
      w.run_until(30.0);
      QSlider* slider = w.control_dock()->manual_slider()->slider();
      slider->setSliderDown(true);
      for (int k = 0; k < 5; ++k) {
        slider->setValue(slider->value() + 40);
        QTest::qWait(20);
      }
      slider->setSliderDown(false);
      QTRY_COMPARE(w.scenario().reference->offset, w.control_dock()->manual_slider()->value());
      QCOMPARE(w.change_markers().size(), std::size_t{3});
      QCOMPARE(w.change_markers()[2].t_s, 30.0);
      QVERIFY2(QString::fromStdString(w.change_markers()[2].label).startsWith("θ_d offset 30 → "),
               w.change_markers()[2].label.c_str());
      w.run_until(40.0);
      QString error;
      QVERIFY2(w.export_csv(csv, false, &error), qPrintable(error));
      // A reset starts a run without changes.
      w.reset_run();
      QTRY_VERIFY(w.change_markers().empty());
      QVERIFY(w.plot_panel()->markers().empty());
    }
    std::ifstream in(dir.filePath("run.changes.csv").toStdString());
    const auto read = smarm::read_changes_csv(in, "run.changes.csv");
    QCOMPARE(read.size(), std::size_t{3});
    QCOMPARE(read[0].label, std::string("K 10 → 5"));
    // A replay of the log marks them again.
    TestWindow w("step", {.shown = false});
    QString error;
    QVERIFY2(w.open_replay(csv, &error), qPrintable(error));
    QCOMPARE(w.plot_panel()->markers(), read);
  }

  void theRunPausesAtTheScenariosDurationUnlessToldToGoOn() {
    smarm::Scenario s = smarm::load_preset("step");
    s.duration_s = 2.0;
    TestWindow w(s);
    QVERIFY(!w.run_past_end_action()->isChecked());  // the default
    w.set_speed(10.0);
    w.set_running(true);
    // Exactly the end, not a tick beyond, and paused there.
    QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().latest().t_s == 2.0, 5000);
    QTRY_VERIFY(!w.running());
    QTest::qWait(200);
    QCOMPARE(w.history().latest().t_s, 2.0);
    QVERIFY2(w.statusBar()->currentMessage().contains("reached its duration, 2 s"),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(!w.run_action()->isChecked());
    // Run past the end: it goes on.
    w.run_past_end_action()->setChecked(true);
    w.set_running(true);
    QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().latest().t_s > 2.5, 5000);
    QVERIFY(w.running());
    w.set_running(false);
    w.run_past_end_action()->setChecked(false);  // the setting persists: leave it as found
  }

  void theHysteresisPlotShowsWholeLoopsFittedToTheData() {
    TestWindow w("paper-hysteresis");
    w.run_until(300.0);  // the third rise: the plots' 60 s window shows only part of it
    w.drain_samples();
    smarm::ui::PlotPanel* panel = w.plot_panel();
    QVERIFY(panel->xy_whole_run());
    QwtPlot* xy = panel->plot(smarm::ui::PlotPanel::kXYPlot);
    const QwtInterval x = xy->axisInterval(QwtPlot::xBottom);
    // The program spans 0 … 3.2 V: the axis fits it (not the actuator's 0 … 10 V).
    QVERIFY2(x.minValue() < 0.0 && x.minValue() > -0.5, qPrintable(QString::number(x.minValue())));
    QVERIFY2(x.maxValue() > 3.2 && x.maxValue() < 3.7, qPrintable(QString::number(x.maxValue())));
    // Every cycle so far is drawn: the falling branch of the first cycle (t = 60 … 120 s) too.
    const QwtInterval y = xy->axisInterval(QwtPlot::yLeft);
    double top = 0.0;
    for (const smarm::Sample& s : w.history().samples()) top = std::max(top, s.theta_deg);
    QVERIFY(y.maxValue() >= top);
    panel->set_xy_whole_run(false);
    QVERIFY(xy->axisInterval(QwtPlot::xBottom).maxValue() < 3.7);
  }

  void theColourBarReachesTheRunsPeak() {
    TestWindow w("paper-tracking");
    w.run_until(2.0);
    QCOMPARE(w.arm_view()->bar_top(), 200.0);  // the scale a cool wire keeps
    w.run_until(20.0);                         // the start-up reaches about 350 °C
    double peak = 0.0;
    for (const smarm::Sample& s : w.history().samples()) peak = std::max(peak, s.temperature_C);
    QVERIFY(peak > 300.0);
    QVERIFY(w.arm_view()->bar_top() >= peak);
    QCOMPARE(w.arm_view()->bar_top(), std::ceil(peak / 50.0) * 50.0);
    w.reset_run();  // a new run, a new scale
    QTRY_COMPARE(w.arm_view()->bar_top(), 200.0);
  }

  void theWindowFitsTheScreenItOpensOn() {
    TestWindow w("paper-tracking", {.shown = false});
    for (const QRect screen :
         {QRect(0, 0, 1280, 720), QRect(1920, 0, 1024, 700), QRect(0, 0, 1920, 1080)}) {
      w.fit_to(screen);
      w.show();
      QTest::qWait(50);
      QVERIFY2(screen.contains(w.frameGeometry()), qPrintable(QString("%1x%2+%3+%4 in %5x%6+%7+%8")
                                                                  .arg(w.frameGeometry().width())
                                                                  .arg(w.frameGeometry().height())
                                                                  .arg(w.frameGeometry().x())
                                                                  .arg(w.frameGeometry().y())
                                                                  .arg(screen.width())
                                                                  .arg(screen.height())
                                                                  .arg(screen.x())
                                                                  .arg(screen.y())));
      QCOMPARE(w.size(),
               QSize(std::min(1440, screen.width() - 16), std::min(880, screen.height() - 40)));
    }
  }

  void spaceRunsEvenFromANumberBoxAndEscLeavesIt() {
    TestWindow w("paper-tracking");
    QVERIFY(w.exposed());
    QDoubleSpinBox* v_max = w.control_dock()->v_max_box();
    v_max->setFocus();  // (a window manager may not give it: the keys go to the box anyway)
    QTest::keyClick(v_max, Qt::Key_Space);
    QVERIFY(w.running());
    QTest::keyClick(v_max, Qt::Key_Space);
    QVERIFY(!w.running());
    // Typed but not applied, then Esc: the box shows its value again and lets go.
    v_max->selectAll();
    QTest::keyClicks(v_max, "8");
    QCOMPARE(v_max->text(), QString("8 V"));
    QTest::keyClick(v_max, Qt::Key_Escape);
    QVERIFY(!v_max->hasFocus());
    QCOMPARE(v_max->text(), QString("10.00 V"));
    QCOMPARE(w.scenario().actuator.v_max_V, 10.0);
  }

  void helpIsBundledAndListsTheShortcuts() {
    TestWindow w("paper-tracking", {.shown = false});
    const QString quick = smarm::ui::quick_start_text();
    QVERIFY(quick.contains("Four demos"));
    QVERIFY(quick.contains("paper-hysteresis") && quick.contains("compare-step"));
    const QString keys = w.shortcuts_text();
    for (const char* k : {"Space", "Ctrl+R", "Ctrl+Z", "Ctrl+K", "Ctrl+P", "Esc"}) {
      QVERIFY2(keys.contains(k), k);
    }
    QVERIFY(keys.contains("Compare ▸ Compare controllers"));
  }

  void theViewWarnsOfATargetItCannotReach() {
    smarm::ui::ArmView view;
    view.resize(480, 400);
    view.set_plant(smarm::PlantParameters{});
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    smarm::ui::ArmState a;
    a.theta_deg = 40.0;
    a.theta_ref_deg = 40.0;
    view.set_state(a);
    QVERIFY(view.warnings().isEmpty());
    a.theta_ref_deg = 95.0;  // past the 85° stop
    view.set_state(a);
    QCOMPARE(view.warnings().size(), 1);
    QVERIFY2(view.warnings().front().startsWith("θ_d 95° is beyond the end stop at 85°"),
             qPrintable(view.warnings().front()));
    a.theta_ref_deg = 40.0;
    a.theta_deg = 236.0;  // never shown as normal
    view.set_state(a);
    QVERIFY(view.warnings().front().contains("through an end stop"));
    QVERIFY(view.part_labels());
  }

  // Issue 10 §5: File ▸ Record video records what the audience sees, at the pace it ran.
  void aRecordingFromTheWindowKeepsTheWallClockPace() {
    const QString ffprobe = QStandardPaths::findExecutable("ffprobe");
    QVERIFY2(!ffprobe.isEmpty(), "ffprobe is missing: bash packaging/install-deps.sh");
    QTemporaryDir dir;
    TestWindow w("paper-tracking", {.running = true});
    QVERIFY(w.exposed());
    QString error;
    // Refused: an unknown format, a hidden part; nothing starts, the button stays up.
    QVERIFY(!w.start_recording({dir.filePath("talk.avi"), RecordPart::window, 10}, &error));
    QVERIFY2(error.contains(".avi"), qPrintable(error));
    QVERIFY(!w.recording() && !w.record_action()->isChecked());
    w.set_presentation("plots", 1.0);
    QVERIFY(!w.start_recording({dir.filePath("talk.mp4"), RecordPart::scene, 10}, &error));
    QVERIFY2(error.contains("hidden"), qPrintable(error));
    w.set_presentation("both", 1.0);
    // The layout settles, as it has by the time anyone can press Record again (the recording
    // draws without running the event loop, and its size is its first frame's).
    QApplication::processEvents();

    const QString path = dir.filePath("talk.mp4");
    QElapsedTimer clock;
    clock.start();
    QVERIFY2(w.start_recording({path, RecordPart::plots, 10}, &error), qPrintable(error));
    QVERIFY(w.recording() && w.record_action()->isChecked());
    // A second recording is refused; the first goes on.
    QVERIFY(!w.start_recording({dir.filePath("other.mp4"), RecordPart::window, 10}, &error));
    QVERIFY2(error.contains("already recording"), qPrintable(error));
    QVERIFY(w.recording() && w.record_action()->isChecked());
    QTest::qWait(1500);
    const double elapsed = clock.elapsed() / 1000.0;
    QVERIFY2(w.stop_recording(&error), qPrintable(error));
    QVERIFY(!w.recording() && !w.record_action()->isChecked());
    QVERIFY(w.statusBar()->currentMessage().contains("talk.mp4"));

    QProcess probe;
    probe.start(ffprobe, {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=codec_name,width,height,nb_read_frames", "-of",
                          "default=noprint_wrappers=1", path});
    QVERIFY(probe.waitForFinished(30000));
    QMap<QString, QString> info;
    for (const QString& line : QString::fromUtf8(probe.readAllStandardOutput()).split('\n')) {
      const int eq = line.indexOf('=');
      if (eq > 0) info[line.left(eq)] = line.mid(eq + 1).trimmed();
    }
    QCOMPARE(info["codec_name"], QString("h264"));
    QCOMPARE(info["width"].toInt(), w.plot_panel()->width() & ~1);
    QCOMPARE(info["height"].toInt(), w.plot_panel()->height() & ~1);
    // A frame every 0.1 s of the clock (the first at 0), repeated when drawing fell behind.
    const int frames = info["nb_read_frames"].toInt();
    const int due = static_cast<int>(elapsed * 10.0) + 1;
    QVERIFY2(frames >= due - 1 && frames <= due + 2,
             qPrintable(QString("%1 frames for %2 s").arg(frames).arg(elapsed)));
    // Nothing beside the video: the temporary was renamed.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"talk.mp4"});
  }

  // Issue 10 §3: any plot enlarged (double-click, View ▸ Enlarge) or popped out into a
  // window of its own, and back.
  void aPlotIsEnlargedOrPoppedOutAndComesBack() {
    TestWindow w("paper-tracking");
    QVERIFY(w.exposed());
    w.run_until(20.0);
    PlotPanel* p = w.plot_panel();
    const int before = p->plot(1)->height();
    QTest::mouseDClick(p->plot(1)->canvas(), Qt::LeftButton, {}, QPoint(50, 30));
    QCOMPARE(p->enlarged(), std::optional<std::size_t>(1));
    QVERIFY(!p->plot(0)->isVisible() && p->plot(1)->isVisible() && !p->plot(3)->isVisible());
    QCOMPARE(p->plot(1)->axisTitle(QwtPlot::xBottom).text(), QString("time (s)"));
    QTRY_VERIFY(p->plot(1)->height() > 2 * before);
    QAction* voltage = nullptr;
    for (QAction* menu : w.menuBar()->actions())
      if (menu->text() == "&View")
        for (QAction* a : menu->menu()->actions())
          if (a->menu() && a->text() == "&Enlarge a plot")
            for (QAction* b : a->menu()->actions())
              if (b->data().toInt() == 1) voltage = b;
    QVERIFY(voltage && voltage->isChecked());
    QTest::mouseDClick(p->plot(1)->canvas(), Qt::LeftButton, {}, QPoint(50, 30));
    QVERIFY(!p->enlarged());
    QVERIFY(p->plot(0)->isVisible() && p->plot(3)->isVisible());
    QCOMPARE(p->plot(1)->axisTitle(QwtPlot::xBottom).text(), QString());

    // Popped out: its own window, twice as large, still live; closing puts it back.
    const QSize xy_size = p->xy_widget()->size();
    QWidget* xy_window = p->pop_out(PlotPanel::kXYPlot);
    QVERIFY(xy_window && xy_window->isVisible());
    QCOMPARE(p->xy_widget()->window(), xy_window);
    QTRY_VERIFY(p->xy_widget()->width() >= std::max(600, 2 * xy_size.width() - 20));
    QWidget* t_window = p->pop_out(2);
    QCOMPARE(p->plot(2)->window(), t_window);
    QCOMPARE(p->plot(2)->axisTitle(QwtPlot::xBottom).text(), QString("time (s)"));
    w.run_until(40.0);
    QVERIFY(p->plot(2)->axisInterval(QwtPlot::xBottom).maxValue() >= 39.0);
    p->set_enlarged(0);
    QVERIFY(p->plot(2)->isVisible());  // in its window, left as it is
    t_window->close();
    QTRY_COMPARE(p->plot(2)->window(), static_cast<QWidget*>(&w));
    QVERIFY(!p->plot(2)->isVisible());  // back among the others, which the angle plot hides
    p->set_enlarged(std::nullopt);
    QVERIFY(p->plot(2)->isVisible());
    xy_window->close();
    QTRY_COMPARE(p->xy_widget()->window(), static_cast<QWidget*>(&w));
    QVERIFY(p->xy_widget()->isVisible());
    QVERIFY(!p->popped_out(PlotPanel::kXYPlot) && !p->popped_out(2));
    // A plot still out when the window closes goes with it, without a crash.
    p->pop_out(0);
  }

  // Issue 10 §2: the live X–Y plot says which way the loop runs. On the open-loop triangle
  // (0 → 3.2 V in 60 s, back in 60 s) every arrow on θ–V points to higher V while the
  // voltage rises and to lower V while it falls.
  void theHysteresisPlotShowsWhichWayTheLoopRuns() {
    TestWindow w("paper-hysteresis");
    QVERIFY(w.exposed());
    w.run_until(240.0);
    QTest::qWait(100);
    const auto arrows = w.plot_panel()->xy_arrows();
    QVERIFY2(arrows.size() >= 6, qPrintable(QString::number(arrows.size())));
    int rising = 0, falling = 0;
    for (const auto& a : arrows) {
      const double phase = std::fmod(a.t_s, 120.0);
      QVERIFY(std::abs(std::hypot(a.direction.x(), a.direction.y()) - 1.0) < 1e-9);
      if (std::abs(a.direction.x()) < 0.2) continue;  // along θ, where the wire transforms
      if (phase < 60.0) {
        QVERIFY2(a.direction.x() > 0.0, qPrintable(QString("t = %1 s").arg(a.t_s)));
        ++rising;
      } else {
        QVERIFY2(a.direction.x() < 0.0, qPrintable(QString("t = %1 s").arg(a.t_s)));
        ++falling;
      }
    }
    QVERIFY(rising >= 2 && falling >= 2);
  }

  // Issue 11: a long history is drawn decimated, a few points a pixel column, without ever
  // dropping an extreme: a one-sample spike in 200 000 samples stays on the plot.
  void decimationKeepsEveryExtreme() {
    smarm::RunHistory history(300000);
    std::vector<smarm::Sample> samples(200000);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      samples[i].t_s = 0.01 * static_cast<double>(i);
      samples[i].theta_deg = 10.0 + std::sin(0.001 * static_cast<double>(i));
      samples[i].theta_ref_deg = 10.0;
    }
    samples[123457].theta_deg = 80.0;
    samples[77777].theta_deg = -5.0;
    history.append(samples);
    PlotPanel panel(&history);
    panel.resize(900, 800);
    panel.set_whole_run(true);
    panel.refresh();
    const auto* curve = static_cast<const QwtPlotCurve*>(
        panel.plot(0)->itemList(QwtPlotItem::Rtti_PlotCurve).front());
    const auto* data = curve->data();
    QVERIFY(data->size() <= 4000);
    QCOMPARE(data->boundingRect().bottom(), 80.0);
    QCOMPARE(data->boundingRect().top(), -5.0);
    bool spike = false, dip = false;
    double last_t = -1.0;
    for (std::size_t i = 0; i < data->size(); ++i) {
      const QPointF p = data->sample(i);
      QVERIFY(p.x() > last_t);  // in time order
      last_t = p.x();
      spike = spike || (p.y() == 80.0 && p.x() == samples[123457].t_s);
      dip = dip || (p.y() == -5.0 && p.x() == samples[77777].t_s);
    }
    QVERIFY(spike && dip);
  }

  // A figure draws its samples through a RunHistory: a run longer than the history's
  // capacity (smarm run --duration 1e4 --png: a million samples) is drawn from its start,
  // with its extremes, not only its last two hours.
  void aRunLongerThanTheHistoryIsDrawnFromItsStart() {
    smarm::RunHistory history;
    std::vector<smarm::Sample> samples(history.capacity() + history.capacity() / 2);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      samples[i].t_s = 0.01 * static_cast<double>(i);
      samples[i].theta_deg = 20.0 + std::sin(0.0001 * static_cast<double>(i));
    }
    samples[1000].theta_deg = 90.0;  // early on, in what gets thinned
    history.append(samples);
    QVERIFY(history.thinned());
    PlotPanel panel(&history);
    panel.resize(900, 800);
    panel.set_whole_run(true);
    panel.set_figure_resolution(true);
    QCOMPARE(panel.visible_range().first, 0.0);
    QCOMPARE(panel.visible_range().second, samples.back().t_s);
    const auto* data = static_cast<const QwtPlotCurve*>(
                           panel.plot(0)->itemList(QwtPlotItem::Rtti_PlotCurve).front())
                           ->data();
    QCOMPARE(data->boundingRect().bottom(), 90.0);
    QCOMPARE(data->sample(0).x(), 0.0);
  }

  // The points of full buckets are kept from refresh to refresh: as the run grows and the
  // window slides, the drawn curve still holds the window's least and greatest value (a spike
  // in the newest samples included), and nothing of a cleared run survives.
  void decimationStaysTrueAsTheWindowSlides() {
    smarm::RunHistory history;
    PlotPanel panel(&history);
    panel.resize(900, 800);
    panel.set_window_s(300.0);  // 30 000 samples: decimated
    const auto* data = static_cast<const QwtPlotCurve*>(
                           panel.plot(0)->itemList(QwtPlotItem::Rtti_PlotCurve).front())
                           ->data();
    // Empty when the curve is true to the window, else what is wrong.
    auto wrong = [&]() -> QString {
      const auto [t0, t1] = panel.visible_range();
      double lo = 1e300, hi = -1e300;
      for (const smarm::Sample& x : history.samples()) {
        if (x.t_s >= t0 && x.t_s <= t1) {
          lo = std::min(lo, x.theta_deg);
          hi = std::max(hi, x.theta_deg);
        }
      }
      if (data->size() > 4 * 2048) return QString("%1 points").arg(data->size());
      if (data->boundingRect().top() != lo || data->boundingRect().bottom() != hi) {
        return QString("drawn %1 … %2, the window holds %3 … %4")
            .arg(data->boundingRect().top())
            .arg(data->boundingRect().bottom())
            .arg(lo)
            .arg(hi);
      }
      double last = -1.0;
      for (std::size_t i = 0; i < data->size(); ++i) {
        const double t = data->sample(i).x();
        if (t <= last || t < t0 - 1e-9) return QString("point at t = %1 out of order").arg(t);
        last = t;
      }
      return {};
    };
    std::size_t n = 0;
    auto grow = [&](std::size_t count, double offset) {
      std::vector<smarm::Sample> block(count);
      for (smarm::Sample& x : block) {
        x.t_s = 0.01 * static_cast<double>(n);
        // The second run (offset 500) has another shape: its extremes at other samples.
        const bool second = offset > 100.0;
        x.theta_deg = offset + std::sin((second ? 0.0011 : 0.0007) * static_cast<double>(n));
        if (n % (second ? 6007 : 7919) == 0) {
          x.theta_deg = offset + 3.0 + 0.0001 * static_cast<double>(n % 13);
        }
        ++n;
      }
      block.back().theta_deg = offset - 4.0;  // the newest sample is a dip
      history.append(block);
      panel.refresh();
    };
    for (int frame = 0; frame < 120; ++frame) {
      grow(1 + static_cast<std::size_t>(frame * 37 % 900), 10.0);
      const QString error = wrong();
      QVERIFY2(error.isEmpty(), qPrintable(QString("frame %1: %2").arg(frame).arg(error)));
    }
    // A new run as long at once: the same buckets, none of the old run's points.
    const std::size_t as_long = n;
    history.clear();
    n = 0;
    for (int frame = 0; frame < 20; ++frame) {
      grow(frame == 0 ? as_long : 1500, 500.0);
      const QString error = wrong();
      QVERIFY2(error.isEmpty(), qPrintable(QString("after a clear, %1: %2").arg(frame).arg(error)));
      QVERIFY(data->boundingRect().top() >= 490.0);
    }
  }

  // Issue 10 §3: at 1024×700, or with large text, every plot keeps an axis title that fits
  // along its axis (the short one, "T (°C)", where the long one does not).
  void axisTitlesAreNeverCutInASmallWindow() {
    TestWindow w("paper-tracking", {.shown = false});
    w.fit_to(QRect(0, 0, 1024, 700));
    w.show();
    QVERIFY(w.exposed());
    auto all_fit = [&w] {
      for (std::size_t i = 0; i < w.plot_panel()->time_plot_count(); ++i) {
        QwtPlot* plot = w.plot_panel()->plot(static_cast<int>(i));
        const QwtText title = plot->axisTitle(QwtPlot::yLeft);
        if (title.text().isEmpty()) return false;
        if (QFontMetrics(title.font()).horizontalAdvance(title.text()) >
            plot->axisWidget(QwtPlot::yLeft)->height())
          return false;
      }
      return true;
    };
    auto title = [&w](int i) { return w.plot_panel()->plot(i)->axisTitle(QwtPlot::yLeft).text(); };
    QTRY_VERIFY(all_fit());
    QCOMPARE(title(2), QString("T (°C)"));  // "temperature (°C)" is longer than the axis
    w.fit_to(QRect(0, 0, 1600, 1000));
    QTRY_COMPARE(title(2), QString("temperature (°C)"));
    QVERIFY(all_fit());
    w.set_presentation("both", 2.5);
    QTRY_VERIFY(all_fit());
    w.set_presentation("both", 1.0);  // the settings persist: leave them as found
  }

  void presentationScalesTheTextAndShowsWhatIsAsked() {
    TestWindow w("paper-tracking");
    w.run_until(30.0);
    const double base = w.font().pointSizeF();
    // The lines of the plots grow with the text (the curve and its limit lines).
    auto widths = [&w] {
      std::vector<double> out;
      for (QwtPlotItem* item : w.plot_panel()->plot(1)->itemList(QwtPlotItem::Rtti_PlotCurve))
        out.push_back(static_cast<QwtPlotCurve*>(item)->pen().widthF());
      for (QwtPlotItem* item : w.plot_panel()->plot(1)->itemList(QwtPlotItem::Rtti_PlotMarker))
        out.push_back(static_cast<QwtPlotMarker*>(item)->linePen().widthF());
      return out;
    };
    const std::vector<double> thin = widths();
    QVERIFY(!thin.empty());
    w.set_presentation("plots", 2.0);
    const std::vector<double> thick = widths();
    QCOMPARE(thick.size(), thin.size());
    for (std::size_t i = 0; i < thin.size(); ++i) QCOMPARE(thick[i], 2.0 * thin[i]);
    QVERIFY(!w.arm_view()->isVisible());
    QVERIFY(w.plot_panel()->isVisible());
    QCOMPARE(w.plot_panel()->text_scale(), 2.0);
    QCOMPARE(w.arm_view()->text_scale(), 2.0);
    QCOMPARE(w.font().pointSizeF(), 2.0 * base);
    QCOMPARE(w.plot_panel()->plot(0)->axisFont(QwtPlot::yLeft).pointSizeF(), 17.0);
    w.set_presentation("scene", 2.5);
    QVERIFY(w.arm_view()->isVisible());
    QVERIFY(!w.plot_panel()->isVisible());
    QCOMPARE(w.arm_view()->text_scale(), 2.5);
    w.set_presentation("both", 9.0);  // clamped
    QCOMPARE(w.arm_view()->text_scale(), 2.5);
    // Full screen with F11, back with F11.
    QAction* full = nullptr;
    for (QAction* menu : w.menuBar()->actions()) {
      if (menu->text() != "&View") continue;
      for (QAction* a : menu->menu()->actions()) {
        if (a->shortcut() == QKeySequence(Qt::Key_F11)) full = a;
      }
    }
    QVERIFY(full);
    full->trigger();
    QTRY_VERIFY(w.windowState() & Qt::WindowFullScreen);
    full->trigger();
    QTRY_VERIFY(!(w.windowState() & Qt::WindowFullScreen));
    w.set_presentation("both", 1.0);  // the settings persist: leave them as found
    const std::vector<double> back = widths();
    for (std::size_t i = 0; i < thin.size(); ++i) QCOMPARE(back[i], thin[i]);
  }

  // Every lesson that comes with the workbench runs to its end, step by step, as a teacher
  // would click through it, and each step leaves what it says.
  void everyBuiltInLessonRunsToItsEnd() {
    const auto lessons = MainWindow::builtin_lessons();
    QCOMPARE(lessons.size(), std::size_t{4});
    for (const smarm::Lesson& lesson : lessons) {
      TestWindow w("paper-tracking");
      w.set_speed(100.0);
      w.open_lesson(lesson);
      QVERIFY(w.lesson_panel()->isVisible());
      for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
        const int restarts = w.restarts();
        if (i > 0) w.lesson_next();
        QCOMPARE(w.lesson_step(), i);
        const smarm::LessonStep& st = lesson.steps[i];
        // A step that loads starts a new run (the old one may have the same name and time).
        if (i > 0 && (st.preset || st.scenario)) QTRY_VERIFY(w.restarts() > restarts);
        if (st.preset) {
          QTRY_COMPARE(QString::fromStdString(w.scenario().name),
                       QString::fromStdString(*st.preset));
        }
        if (st.run_to_s) {
          QVERIFY(w.reached(*st.run_to_s - 1e-9, 20000));
          QTRY_VERIFY(!w.running());
          QCOMPARE(w.history().latest().t_s, *st.run_to_s);  // paused exactly there
        }
        const smarm::Scenario expected = smarm::apply_assignments(w.scenario(), st.set, "test");
        QVERIFY2(w.scenario() == expected, qPrintable(QString::fromStdString(lesson.title)));
        if (st.highlight) QVERIFY2(w.control_dock()->highlighted(), st.highlight->c_str());
        QVERIFY2(w.last_failure().isEmpty(), qPrintable(w.last_failure()));
      }
      QVERIFY(!w.lesson_panel()->next_button()->isEnabled());
      if (lesson.title.rfind("3.", 0) == 0) {
        // The gentler gains end the limit cycle: settled within 0.5° of 30° at the end.
        QVERIFY2(std::abs(w.history().latest().theta_deg - 30.0) < 0.5,
                 qPrintable(QString::number(w.history().latest().theta_deg)));
        // Back: the step before, as it ended (the paper's gains, t = 30 s).
        w.lesson_back();
        QTRY_VERIFY(!w.history().empty() && w.history().latest().t_s == 30.0 &&
                    w.scenario().controller["K"] == 10.0);
      }
      w.close_lesson();
      QVERIFY(!w.lesson());
    }
  }

  void theCursorReadsTheCurvesAndTheWheelZoomsEveryTimeAxis() {
    TestWindow w("paper-tracking");
    w.run_until(30.0);
    w.drain_samples();
    smarm::ui::PlotPanel* panel = w.plot_panel();
    // At t = 15 s the sine is at its top: θ_d = 30° + 15° = 45°.
    const smarm::Sample& at = w.history().samples()[1500];
    QCOMPARE(at.t_s, 15.0);
    QCOMPARE(panel->values_at(0, 15.001),
             QString("θ = %1°,  θ_d = 45.00°").arg(at.theta_deg, 0, 'f', 2));
    QCOMPARE(panel->values_at(2, 15.0), QString("T = %1 °C").arg(at.temperature_C, 0, 'f', 2));
    QVERIFY(panel->values_at(0, 31.0).isEmpty());  // beyond the run
    // The wheel over the voltage plot zooms the time axis of all four.
    QwtPlot* voltage = panel->plot(1);
    const QPoint centre = voltage->canvas()->rect().center();
    QWheelEvent wheel(centre, voltage->canvas()->mapToGlobal(centre), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(voltage->canvas(), &wheel);
    const QwtInterval x = voltage->axisInterval(QwtPlot::xBottom);
    QVERIFY(std::abs(x.width() - 60.0) > 1.0);  // zoomed from the 60 s window
    for (int i = 0; i < 4; ++i) {
      QCOMPARE(panel->plot(i)->axisInterval(QwtPlot::xBottom).minValue(), x.minValue());
      QCOMPARE(panel->plot(i)->axisInterval(QwtPlot::xBottom).maxValue(), x.maxValue());
    }
  }

  void aNumberOutsideABoxSaysWhyItIsRefused() {
    TestWindow w("paper-tracking");
    QDoubleSpinBox* v_max = w.control_dock()->v_max_box();
    v_max->setFocus();
    v_max->selectAll();
    QTest::keyClicks(v_max, "100");
    QLabel* message = w.control_dock()->message_label();
    QVERIFY(!message->isHidden());
    QVERIFY2(message->text().startsWith("V max: 100 V is beyond 0 … 30 V"),
             qPrintable(message->text()));
    QCOMPARE(w.scenario().actuator.v_max_V, 10.0);
    // A gain's box too, from the registry's range.
    QDoubleSpinBox* K = w.control_dock()->gain_slider("K")->spin_box();
    K->setFocus();
    K->selectAll();
    QTest::keyClicks(K, "1000");
    QVERIFY2(message->text().startsWith("K: 1000 V s/rad is beyond 0.1 … 100 V s/rad"),
             qPrintable(message->text()));
  }
};

SMARM_WINDOW_TEST_MAIN(ControlsTruthTest)
#include "controls_truth_test.moc"
