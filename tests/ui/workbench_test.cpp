// Widget tests of the workbench window (run under Xvfb by ctest).
#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <numbers>

#include <QDir>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include "core/io/csv.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "smarm_version.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/plots/figure.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/widgets/labeled_slider.hpp"
#include "ui/widgets/parameter_editor.hpp"
#include "ui/window/main_window.hpp"

using smarm::Sample;
using smarm::test::TestWindow;

namespace {

constexpr double kPi = std::numbers::pi;

// r = ė + α e from the logged signals of the paper's sine reference, rad/s.
double filtered_error(const Sample& s, double alpha) {
  const double deg = kPi / 180.0;
  const double ref_rate = 15.0 * 2 * kPi / 60.0 * std::cos(2 * kPi * s.t_s / 60.0);
  return (ref_rate - s.omega_deg_s) * deg + alpha * s.error_deg * deg;
}

}  // namespace

class WorkbenchTest : public QObject {
  Q_OBJECT

 private slots:
  void opensOnThePaperExperimentRunning() {
    TestWindow w("paper-tracking", {.running = true});
    QVERIFY(w.running());
    QCOMPARE(QString::fromStdString(w.scenario().name), QString("paper-tracking"));
    QVERIFY(w.width() >= 1280 && w.height() >= 800);
    QTRY_VERIFY_WITH_TIMEOUT(w.history().size() > 10, 5000);  // samples are arriving
  }

  void movingTheKSliderChangesTheGainTheSimulationUses() {
    TestWindow w("paper-tracking");
    w.run_until(100.0);
    const int before = w.applied_changes();
    smarm::ui::LabeledSlider* K = w.control_dock()->gain_slider("K");
    K->slider()->setValue(K->slider()->value() - 150);  // drag it left
    const double new_K = K->value();
    QVERIFY(std::abs(new_K - 10.0) > 1.0);
    QVERIFY(w.applied_since(before));
    QCOMPARE(w.scenario().controller["K"], new_K);
    w.run_until(130.0);
    int checked = 0;
    for (const Sample& s : w.history().samples()) {
      if (s.t_s <= 100.0 || s.voltage_V <= 0.0 || s.voltage_V >= 10.0) continue;
      // The command the running simulation applies is β̂ + K_new r.
      QVERIFY2(
          std::abs(s.voltage_V - (s.controller_state[0] + new_K * filtered_error(s, 2.0))) < 1e-6,
          qPrintable(QString("t = %1").arg(s.t_s)));
      ++checked;
    }
    QVERIFY(checked > 100);
  }

  // The status bar's frame rate says how smoothly a run animates: while it runs; paused, the
  // window only redraws, and a rate there (or the 1 fps of a window that was busy running
  // to a time) would read as a slow machine.
  void theFrameRateIsShownWhileRunningOnly() {
    TestWindow w("step");
    auto* fps = w.findChild<QLabel*>("frame_rate");
    QVERIFY(fps);
    w.run_until(5.0);
    QTest::qWait(1300);
    QVERIFY2(fps->text().isEmpty(), qPrintable(fps->text()));
    w.set_running(true);
    QTRY_VERIFY_WITH_TIMEOUT(fps->text().endsWith(" fps"), 3000);
    QVERIFY(fps->text().split(' ').front().toInt() >= 1);
    w.set_running(false);
    QTRY_VERIFY_WITH_TIMEOUT(fps->text().isEmpty(), 3000);
  }

  void resetRestoresTheInitialState() {
    TestWindow w("paper-tracking");
    w.run_until(15.0);
    QVERIFY(w.history().latest().temperature_C > 60.0);
    w.reset_action()->trigger();
    QTRY_VERIFY(w.history().empty());
    w.run_until(0.0);
    QCOMPARE(w.history().size(), std::size_t{1});
    const Sample& s = w.history().latest();
    QCOMPARE(s.t_s, 0.0);
    QCOMPARE(s.theta_deg, 0.0);
    QCOMPARE(s.temperature_C, 25.0);
    QCOMPARE(s.martensite, 1.0);
    QCOMPARE(s.controller_state[0], 0.0);
  }

  void plotsReceiveSamples() {
    TestWindow w("paper-hysteresis");
    QCOMPARE(w.plot_panel()->plotted_points(), std::size_t{0});
    w.run_until(30.0);
    QCOMPARE(w.plot_panel()->plotted_points(), std::size_t{3001});  // 30 s at 100 Hz
    w.plot_panel()->set_window_s(10.0);
    QCOMPARE(w.plot_panel()->plotted_points(), std::size_t{1001});
  }

  void parameterEditorRejectsAnInvalidValueAndKeepsTheOld() {
    TestWindow w("paper-tracking");
    smarm::ui::ParameterEditor* editor = w.parameter_editor();
    const int row = editor->row_of("A_f_C");
    QVERIFY(row >= 0);
    editor->table()->item(row, 1)->setText("50");  // below A_s = 88
    QVERIFY2(editor->message().contains("plant.A_f_C"),
             qPrintable(editor->message() + " / " + editor->table()->item(row, 1)->text()));
    QVERIFY(editor->message().contains("A_s_C"));
    QCOMPARE(editor->table()->item(row, 1)->text(), QString("98"));
    QCOMPARE(editor->parameters().A_f_C, 98.0);
    editor->table()->item(row, 1)->setText("abc");
    QVERIFY(editor->message().contains("not a number"));
    QCOMPARE(editor->table()->item(row, 1)->text(), QString("98"));
    // A valid edit is applied by the simulation.
    const int before = w.applied_changes();
    editor->table()->item(editor->row_of("T_amb_C"), 1)->setText("30");
    QVERIFY(editor->message().isEmpty());
    QVERIFY(w.applied_since(before));
    QCOMPARE(w.scenario().plant.T_amb_C, 30.0);
    QCOMPARE(w.scenario().plant.A_f_C, 98.0);
  }

  // Issue 30 §8: 1e308 °C passes no check of its own kind, but is no ambient temperature:
  // the editor refuses it by the parameter table's range, before the solver ever sees it.
  void parameterEditorRefusesAPhysicallyAbsurdValue() {
    TestWindow w("paper-tracking");
    smarm::ui::ParameterEditor* editor = w.parameter_editor();
    const int row = editor->row_of("T_amb_C");
    QVERIFY(row >= 0);
    const int before = w.applied_changes();
    editor->table()->item(row, 1)->setText("1e308");
    QCOMPARE(editor->message(), QString("plant.T_amb_C: must be at most 1500 °C (got 1e+308)"));
    QCOMPARE(editor->table()->item(row, 1)->text(), QString("25"));
    QTest::qWait(100);
    QCOMPARE(w.applied_changes(), before);
    QCOMPARE(w.scenario().plant.T_amb_C, 25.0);
  }

  void invalidGainsAreNotSent() {
    TestWindow w("paper-tracking");
    const int before = w.applied_changes();
    w.control_dock()->v_max_box()->setValue(0.0);  // V_max ≤ V_min = 0
    QVERIFY(!w.control_dock()->message_label()->isHidden());
    QVERIFY(w.control_dock()->message_label()->text().contains("actuator.v_max_V"));
    QTest::qWait(100);
    QCOMPARE(w.applied_changes(), before);
    QCOMPARE(w.scenario().actuator.v_max_V, 10.0);
  }

  void manualModeMakesTheReferenceFollowTheSlider() {
    TestWindow w("paper-tracking");
    w.control_dock()->manual_box()->setChecked(true);
    w.control_dock()->manual_slider()->set_value(55.0);
    QTRY_VERIFY(w.scenario().reference && w.scenario().reference->offset == 55.0);
    QCOMPARE(w.scenario().reference->type, smarm::SignalType::constant);
    w.run_until(5.0);
    QCOMPARE(w.history().latest().theta_ref_deg, 55.0);
  }

  void solverFailurePausesAndSaysWhy() {
    smarm::Scenario s = smarm::load_preset("paper-tracking");
    s.solver.max_steps = 3;
    TestWindow w(s, {.running = true});
    QTRY_VERIFY_WITH_TIMEOUT(!w.running(), 5000);
    QVERIFY(w.run_action()->text() == "Run");
    // The message says when and why, in the status bar (and a dialog).
    QTRY_VERIFY(w.statusBar()->currentMessage().contains("solver failed at t ="));
  }

  void theArmMovesBetweenTwoSimulatedTimes() {
    TestWindow w("paper-tracking");
    QVERIFY(w.exposed());
    w.run_until(0.0);
    QTest::qWait(100);
    const QImage start = w.arm_view()->grabFramebuffer();
    w.run_until(8.0);  // θ goes from 0° to about 38°
    QTest::qWait(100);
    const QImage later = w.arm_view()->grabFramebuffer();
    QCOMPARE(start.size(), later.size());
    int changed = 0;
    for (int y = 0; y < start.height(); ++y) {
      for (int x = 0; x < start.width(); ++x) changed += start.pixel(x, y) != later.pixel(x, y);
    }
    QVERIFY2(changed > 3000, qPrintable(QString("%1 pixels changed").arg(changed)));
    QVERIFY(w.arm_view()->state().theta_deg > 30.0);
    // And the wire has left its ambient colour as the simulation heated it.
    const QColor cold = smarm::ui::temperature_colour(25.0, 25.0, 200.0);
    auto cold_pixels = [&](const QImage& img) {
      int n = 0;
      for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width() - 80; ++x) {
          const QColor p = img.pixelColor(x, y);
          n += std::abs(p.red() - cold.red()) + std::abs(p.green() - cold.green()) +
                   std::abs(p.blue() - cold.blue()) <
               30;
        }
      }
      return n;
    };
    QVERIFY(w.history().latest().temperature_C > 150.0);
    QVERIFY(cold_pixels(start) > 100);
    QVERIFY(cold_pixels(later) < cold_pixels(start) / 4);
  }

  void armViewIsNotBlankMovesAndColoursTheWire() {
    smarm::ui::ArmView view;
    view.resize(480, 400);
    view.set_plant(smarm::PlantParameters{});
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.set_state({0.0, std::nan(""), 25.0, 0.0, 0.0, 0.0});
    QTest::qWait(100);
    const QImage down = view.grabFramebuffer();
    const QRgb background = down.pixel(5, down.height() / 2);
    int drawn = 0;
    for (int y = 0; y < down.height(); y += 2) {
      for (int x = 0; x < down.width(); x += 2) drawn += down.pixel(x, y) != background;
    }
    QVERIFY2(drawn > down.width() * down.height() / 4 / 20, "the 3D view is blank");
    // The colour bar's cold end shows the ambient colour, not veiled by another layer.
    const QColor bar = down.pixelColor(down.width() - 14 - 44 + 7, down.height() - 40 - 3);
    const QColor ambient = smarm::ui::temperature_colour(25.0, 25.0, 200.0);
    QVERIFY2(std::abs(bar.red() - ambient.red()) + std::abs(bar.green() - ambient.green()) +
                     std::abs(bar.blue() - ambient.blue()) <
                 40,
             qPrintable(bar.name()));

    view.set_state({60.0, std::nan(""), 25.0, 0.0, 0.0, 10.0});
    QTest::qWait(100);
    const QImage up = view.grabFramebuffer();
    int moved = 0;
    for (int y = 0; y < up.height(); ++y) {
      for (int x = 0; x < up.width(); ++x) moved += up.pixel(x, y) != down.pixel(x, y);
    }
    QVERIFY2(moved > 2000, qPrintable(QString("only %1 pixels changed").arg(moved)));

    // The wire takes the colour bar's colour for its temperature.
    auto count_near = [](const QImage& img, QColor c) {
      int n = 0;
      for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width() - 80; ++x) {  // leave out the colour bar
          const QColor p = img.pixelColor(x, y);
          n += std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) +
                   std::abs(p.blue() - c.blue()) <
               30;
        }
      }
      return n;
    };
    const QColor cold = smarm::ui::temperature_colour(25.0, 25.0, 200.0);
    const QColor warm = smarm::ui::temperature_colour(140.0, 25.0, 200.0);
    const int cold_before = count_near(up, cold);
    const int warm_before = count_near(up, warm);
    view.set_state({60.0, std::nan(""), 140.0, 100.0, 3.0, 10.0});
    QTest::qWait(100);
    const QImage hot = view.grabFramebuffer();
    QVERIFY2(cold_before > 100, qPrintable(QString("cold wire pixels: %1").arg(cold_before)));
    QVERIFY(count_near(hot, warm) > 100 + warm_before);
    QVERIFY(count_near(hot, cold) < cold_before / 4);
  }

  void savedScenarioLoadsBackToTheSameSimulation() {
    QTemporaryDir dir;
    TestWindow w("paper-tracking");
    // Change what a user would, then save.
    w.control_dock()->gain_slider("K")->set_value(6.0);
    w.control_dock()->manual_box()->setChecked(true);
    w.control_dock()->manual_slider()->set_value(40.0);
    QTRY_VERIFY(w.scenario().reference && w.scenario().reference->offset == 40.0 &&
                w.scenario().controller["K"] == 6.0);
    QVERIFY(w.modified());
    QVERIFY(w.windowTitle().endsWith("*"));
    const QString path = dir.filePath("mine.json");
    QString error;
    QVERIFY2(w.save_scenario(path, &error), qPrintable(error));
    QVERIFY(!w.modified());
    QVERIFY(!w.windowTitle().endsWith("*"));
    const smarm::Scenario loaded = smarm::load_scenario_file(path.toStdString());
    QVERIFY(loaded == w.scenario());
    smarm::Scenario a = w.scenario();
    smarm::Scenario b = loaded;
    a.duration_s = b.duration_s = 30.0;
    const auto ra = smarm::Simulator(a).run_to_end();
    const auto rb = smarm::Simulator(b).run_to_end();
    QCOMPARE(ra.size(), rb.size());
    for (std::size_t i = 0; i < ra.size(); ++i) QCOMPARE(ra[i].theta_deg, rb[i].theta_deg);
    // Opening it in a fresh window runs the same.
    TestWindow w2("step", {.shown = false});
    QVERIFY(w2.open_scenario(path, &error));
    QTRY_VERIFY(w2.scenario() == loaded);
    QCOMPARE(w2.current_file(), path);
  }

  void openingABadFileKeepsTheSession() {
    QTemporaryDir dir;
    TestWindow w("paper-tracking");
    w.run_until(5.0);
    const std::size_t samples = w.history().size();
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{\n  \"controller\": {\"K\": \"ten\"}\n}\n");
    bad.close();
    QString error;
    QVERIFY(!w.open_scenario(dir.filePath("bad.json"), &error));
    QVERIFY2(error.contains("controller.K") && error.contains("bad.json"), qPrintable(error));
    QVERIFY(!w.open_scenario(dir.filePath("absent.json"), &error));
    QTest::qWait(100);
    QCOMPARE(w.history().size(), samples);
    QCOMPARE(QString::fromStdString(w.scenario().name), QString("paper-tracking"));
  }

  void csvExportOfTheVisibleRangeHasExactlyThoseSamples() {
    QTemporaryDir dir;
    TestWindow w("paper-tracking");
    w.plot_panel()->set_window_s(10.0);
    w.run_until(30.0);
    const auto [t0, t1] = w.plot_panel()->visible_range();
    QCOMPARE(t0, 20.0);
    QCOMPARE(t1, 30.0);
    QString error;
    const QString path = dir.filePath("visible.csv");
    QVERIFY2(w.export_csv(path, true, &error), qPrintable(error));
    const smarm::CsvLog log = smarm::read_csv_log_file(path.toStdString());
    std::vector<Sample> expected;
    for (const Sample& s : w.history().samples()) {
      if (s.t_s >= t0 && s.t_s <= t1) expected.push_back(s);
    }
    QCOMPARE(log.samples.size(), expected.size());
    QCOMPARE(log.samples.size(), std::size_t{1001});
    QCOMPARE(log.samples.front().t_s, 20.0);
    QCOMPARE(log.samples.back().t_s, 30.0);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      QVERIFY(std::abs(log.samples[i].theta_deg - expected[i].theta_deg) < 1e-7);
    }
    QCOMPARE(log.columns.front(), std::string("t_s"));
    // The scenario that produced it, beside it, loads back.
    smarm::Scenario beside =
        smarm::load_scenario_file(dir.filePath("visible.scenario.json").toStdString());
    QVERIFY(QString::fromStdString(beside.description).contains("when exported"));
    beside.description = w.scenario().description;
    QVERIFY(beside == w.scenario());
    // And the whole run.
    QVERIFY(w.export_csv(dir.filePath("all.csv"), false, &error));
    QCOMPARE(smarm::read_csv_log_file(dir.filePath("all.csv").toStdString()).samples.size(),
             std::size_t{3001});
    QVERIFY(!w.export_csv(dir.filePath("no/such/dir/x.csv"), false, &error));
    QVERIFY(error.contains("x.csv"));
  }

  void aLongRunKeepsItsExtremesAndExportsOnlyWholeSamples() {
    // 660 000 samples at 1 kHz: past the history's whole part (576 000), so its oldest
    // samples are thinned to their extremes (docs/performance.md, "Memory").
    smarm::Scenario s = smarm::load_preset("paper-tracking");
    s.output_rate_hz = 1000.0;
    const double end_s = 660.0;
    TestWindow w(s);
    w.run_until(end_s);  // in one call: more than a sample buffer holds
    const smarm::RunHistory& h = w.history();
    QVERIFY(h.thinned());
    QVERIFY(h.size() <= h.capacity());
    QVERIFY(w.statusBar()->currentMessage().contains("thinned"));
    // The same run made by the core alone: the history keeps each quantity's extremes.
    smarm::Simulator sim(s);
    std::vector<Sample> all;
    sim.advance_to(end_s, all);
    QCOMPARE(h.latest().t_s, all.back().t_s);
    auto extremes = [](const auto& v, double Sample::*m) {
      auto [lo, hi] = std::minmax_element(
          v.begin(), v.end(), [m](const Sample& a, const Sample& b) { return a.*m < b.*m; });
      return std::pair{(*lo).*m, (*hi).*m};
    };
    for (double Sample::*m : {&Sample::theta_deg, &Sample::temperature_C, &Sample::voltage_V,
                              &Sample::martensite, &Sample::stress_MPa}) {
      const auto [lo, hi] = extremes(all, m);
      const auto [hlo, hhi] = extremes(h.samples(), m);
      QVERIFY(std::abs(lo - hlo) < 1e-9 && std::abs(hi - hhi) < 1e-9);
    }
    // A CSV export holds the whole samples only, and says from when.
    QTemporaryDir dir;
    QString error;
    QVERIFY2(w.export_csv(dir.filePath("long.csv"), false, &error), qPrintable(error));
    QVERIFY(w.statusBar()->currentMessage().contains("only extremes"));
    const smarm::CsvLog log = smarm::read_csv_log_file(dir.filePath("long.csv").toStdString());
    QCOMPARE(log.samples.size(), h.whole_samples().size());
    const double from = log.samples.front().t_s;
    QVERIFY(from > 0.0);
    const std::size_t first = static_cast<std::size_t>(std::llround(from * 1000.0));
    for (std::size_t i = 0; i < log.samples.size(); i += 997) {
      QCOMPARE(log.samples[i].t_s, all[first + i].t_s);
      QVERIFY(std::abs(log.samples[i].theta_deg - all[first + i].theta_deg) < 1e-7);
    }
  }

  void exportedFiguresAreValidFiles() {
    QTemporaryDir dir;
    TestWindow w("paper-tracking");
    w.run_until(60.0);
    smarm::ui::FigureOptions o;
    o.width_px = 1000;
    o.height_px = 1200;
    QString error;
    for (const char* ext : {"png", "svg", "pdf"}) {
      QVERIFY2(w.export_figure(dir.filePath(QString("fig.") + ext), o, &error), qPrintable(error));
      QVERIFY(QFileInfo(dir.filePath(QString("fig.") + ext)).size() > 20000);
    }
    auto head = [&](const char* name, int n) {
      QFile f(dir.filePath(name));
      f.open(QIODevice::ReadOnly);
      return f.read(n);
    };
    QCOMPARE(head("fig.png", 8), QByteArray("\x89PNG\r\n\x1a\n", 8));
    QCOMPARE(head("fig.pdf", 5), QByteArray("%PDF-"));
    // The SVG is well-formed XML and draws the curves (polylines or paths) and the labels.
    QFile svg(dir.filePath("fig.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&svg);
    int paths = 0;
    QString text;
    while (!xml.atEnd()) {
      if (xml.readNext() == QXmlStreamReader::StartElement &&
          (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline"))) {
        ++paths;
      }
      if (xml.isCharacters()) text += xml.text();
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(paths >= 8);
    QVERIFY(text.contains("temperature (°C)"));
    QVERIFY(text.contains("time (s)"));
    QVERIFY(text.contains("θ") &&
            text.contains("(reference)"));  // the legend (split by glyph runs)
    // One plot only, at another size.
    o.only = smarm::ui::PlotPanel::kXYPlot;
    QVERIFY(w.export_figure(dir.filePath("xy.png"), o, &error));
    QCOMPARE(QImage(dir.filePath("xy.png")).size(), QSize(1000, 1200));
    QVERIFY(!w.export_figure(dir.filePath("fig.bmp"), o, &error));
    QVERIFY(error.contains(".bmp"));
  }

  void scrubbingShowsTheArmAtTheLoggedAngle() {
    TestWindow w("paper-tracking");
    w.run_until(120.0);
    for (double t : {10.0, 47.5, 99.99}) {
      w.scrub_to(t);
      const auto& s = w.history().samples()[w.history().lower_index(t - 1e-9)];
      QCOMPARE(s.t_s, t);
      QCOMPARE(w.arm_view()->state().theta_deg, s.theta_deg);
      QCOMPARE(w.arm_view()->state().temperature_C, s.temperature_C);
      QCOMPARE(*w.plot_panel()->cursor(), t);
    }
    w.resume_live();
    QVERIFY(!w.cursor());
    QCOMPARE(w.arm_view()->state().theta_deg, w.history().latest().theta_deg);
  }

  void replayPlaysALogThroughTheViewAndPlots() {
    QTemporaryDir dir;
    {
      TestWindow w("step", {.shown = false});
      w.run_until(20.0);
      QString error;
      QVERIFY(w.export_csv(dir.filePath("run.csv"), false, &error));
    }
    TestWindow w("paper-tracking");
    w.run_until(7.0);  // the run a replay interrupts
    const std::size_t run_samples = w.history().size();
    w.set_speed(100.0);
    QString error;
    QVERIFY2(w.open_replay(dir.filePath("run.csv"), &error), qPrintable(error));
    QVERIFY(w.replaying());
    QCOMPARE(w.history().size(), std::size_t{2001});
    QCOMPARE(*w.cursor(), 0.0);
    w.set_replay_playing(true);
    QTRY_VERIFY_WITH_TIMEOUT(*w.cursor() >= 20.0, 5000);  // 20 s at 100x
    QCOMPARE(w.arm_view()->state().theta_deg, w.history().latest().theta_deg);
    QVERIFY(!w.open_replay(dir.filePath("absent.csv"), &error));
    // Run goes back to the simulation: the run it interrupted, where it was.
    w.run_action()->trigger();
    QTRY_VERIFY(!w.replaying());
    QVERIFY(w.history().size() >= run_samples);
    QCOMPARE(w.history().samples().front().t_s, 0.0);
    QCOMPARE(w.history().samples()[run_samples - 1].t_s, 7.0);
    QCOMPARE(w.restarts(), 0);
  }

  void undoRestoresTheSettingsBeforeAChange() {
    TestWindow w("paper-tracking");
    w.run_until(20.0);
    QVERIFY(!w.can_undo());
    w.control_dock()->gain_slider("K")->set_value(4.0);
    QTRY_VERIFY(w.scenario().controller["K"] == 4.0);
    {
      auto* editor = w.parameter_editor();
      editor->table()->item(editor->row_of("T_amb_C"), 1)->setText("35");
      QTRY_VERIFY(w.scenario().plant.T_amb_C == 35.0);
    }
    QVERIFY(w.can_undo());
    const double beta_before = w.history().latest().controller_state[0];
    w.undo();  // the ambient temperature
    QTRY_VERIFY(w.scenario().plant.T_amb_C == 25.0);
    QCOMPARE(w.scenario().controller["K"], 4.0);
    w.undo();  // the gain
    QTRY_VERIFY(w.scenario().controller["K"] == 10.0);
    QCOMPARE(w.control_dock()->gain_slider("K")->value(), 10.0);
    QVERIFY(!w.can_undo());
    w.run_until(20.01);
    QVERIFY(std::abs(w.history().latest().controller_state[0] - beta_before) <
            0.05);  // β̂ kept, not reset
    // Opening a preset can be undone too: the previous settings come back (on a new run).
    w.load_preset("step");
    QTRY_VERIFY(w.scenario().name == "step");
    QVERIFY(w.can_undo());
    w.undo();
    QTRY_VERIFY(w.scenario().name == "paper-tracking");
  }

  // The worker's reset and the window's drain of the shared buffer run on two threads; in
  // whatever order they interleave, the new run's history starts at t = 0.
  void resetWhileRunningKeepsTheNewRunsFirstSamples() {
    for (const double speed : {1.0, 100.0}) {
      TestWindow w("paper-tracking", {.running = true, .shown = false});
      w.set_speed(speed);
      w.show();
      for (int round = 0; round < 8; ++round) {
        QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().latest().t_s > 0.3, 5000);
        const int restarts = w.restarts();
        w.reset_action()->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(w.restarts() > restarts, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(w.history().size() > 20, 5000);
        QVERIFY2(w.history().samples().front().t_s == 0.0,
                 qPrintable(QString("speed %1, reset %2: the history starts at t = %3 s")
                                .arg(speed)
                                .arg(round)
                                .arg(w.history().samples().front().t_s)));
        // Whole, too: one sample every 10 ms from there.
        const auto& h = w.history().samples();
        for (std::size_t i = 1; i < h.size(); ++i)
          QVERIFY(std::abs(h[i].t_s - h[i - 1].t_s - 0.01) < 1e-9);
        QTest::qWait(static_cast<int>(37 * round % 90));
      }
    }
  }

  // A run that fails before the picture is taken makes --screenshot fail; here the same
  // failure reaches last_failure(), which the command line reads.
  void aSolverFailureIsReported() {
    smarm::Scenario s = smarm::load_preset("paper-tracking");
    s.solver.max_steps = 3;
    TestWindow w(s);
    w.run_until(10.0);
    QTRY_VERIFY(!w.last_failure().isEmpty());
    QVERIFY(w.last_failure().contains("t = "));
    QVERIFY(!w.running());
  }

  // The branch-rule switch beside latent heat changes what the simulation runs, live, and a
  // preset that names the rule sets the switch.
  void theBranchRuleSwitchAppliesLive() {
    TestWindow w("paper-tracking");
    w.run_until(20.0);
    QCheckBox* box = w.control_dock()->stress_rule_box();
    QVERIFY(!box->isChecked());
    box->setChecked(true);
    QTRY_VERIFY(w.scenario().plant.branch_rule == smarm::BranchRule::shifted_temperature);
    w.load_preset("paper-tracking-stress-rule");
    QTRY_VERIFY(w.scenario().name == "paper-tracking-stress-rule");
    QVERIFY(box->isChecked());
    w.load_preset("step");
    QTRY_VERIFY(w.scenario().name == "step");
    QVERIFY(!box->isChecked());
  }

  // A change the simulation refuses is no undo step; redo puts an undone change back; the
  // Edit menu names the change.
  void aRefusedChangeDoesNotShiftTheUndoStackAndRedoWorks() {
    TestWindow w("paper-tracking");
    w.run_until(10.0);
    w.control_dock()->gain_slider("K")->set_value(4.0);
    QTRY_VERIFY(w.scenario().controller["K"] == 4.0);
    auto* editor = w.parameter_editor();
    editor->table()->item(editor->row_of("A_f_C"), 1)->setText("50");  // below A_s: refused
    QTRY_VERIFY(!editor->message().isEmpty());
    QCOMPARE(w.scenario().plant.A_f_C, 98.0);
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    for (QAction* a : w.findChildren<QAction*>()) {
      if (a->text().startsWith("&Undo")) undo = a;
      if (a->text().startsWith("&Redo")) redo = a;
    }
    QVERIFY(undo && redo);
    QVERIFY2(undo->text().contains("K 10 → 4"), qPrintable(undo->text()));
    w.undo();  // the gain, not the refused A_f
    QTRY_VERIFY(w.scenario().controller["K"] == 10.0);
    QVERIFY(!w.can_undo());
    QVERIFY(redo->isEnabled());
    w.redo();
    QTRY_VERIFY(w.scenario().controller["K"] == 4.0);
    QVERIFY(w.can_undo());
  }

  // File ▸ Export figure, whole run in a layout, gives the pixels `smarm run --layout` gives
  // for the same size: the same samples through the same renderer.
  void aWholeRunExportIsTheHeadlessFigure() {
    const smarm::Scenario s = smarm::load_preset("paper-hysteresis");
    TestWindow w(s);
    w.run_until(s.duration_s);
    QTemporaryDir dir;
    smarm::ui::FigureOptions o;
    o.width_px = 900;
    o.height_px = 1000;
    o.layout = smarm::FigureLayout::both;
    const QString path = dir.filePath("both.png");
    QString error;
    QVERIFY2(w.export_run_figure(path, o, &error), qPrintable(error));
    const auto samples = smarm::Simulator(s).run_to_end();
    QCOMPARE(w.history().size(), samples.size());
    const QByteArray headless = smarm::ui::render_figure(samples, s, smarm::FigureFormat::png, o);
    QImage a(path);
    QImage b = QImage::fromData(headless, "PNG");
    QCOMPARE(a.size(), QSize(900, 1000));
    QVERIFY(a == b);
  }

  // Help ▸ About shows what `smarm --version` prints, the paper, and every library linked with
  // its licence.
  void theAboutBoxNamesTheVersionThePaperAndTheLicences() {
    const QString text = smarm::ui::about_text();
    QVERIFY(text.contains(QString::fromUtf8(smarm::kVersionString)));
    QVERIFY(text.contains("Adaptive Control of Robotic arm with Hysteretic"));
    for (const char* name : {"Qt", "Qwt", "OpenSceneGraph", "SUNDIALS", "nlohmann/json", "CLI11",
                             "LGPL-3.0", "BSD-3-Clause", "MIT"}) {
      QVERIFY2(text.contains(name), name);
    }
  }

  void pinnedRunIsOverlaidWithAGhostArm() {
    TestWindow w("paper-tracking");
    w.run_until(30.0);
    const double theta_at_30 = w.history().latest().theta_deg;
    w.pin_overlay();
    QCOMPARE(w.plot_panel()->overlay_count(), std::size_t{1});
    w.reset_action()->trigger();
    QTRY_VERIFY(w.history().empty());
    w.control_dock()->gain_slider("K")->set_value(3.0);
    QTRY_VERIFY(w.scenario().controller["K"] == 3.0);
    w.run_until(30.0);
    QCOMPARE(w.arm_view()->state().overlay_theta_deg, theta_at_30);
    QVERIFY(w.arm_view()->state().theta_deg != theta_at_30);
    w.clear_overlays();
    QCOMPARE(w.plot_panel()->overlay_count(), std::size_t{0});
    QVERIFY(std::isnan(w.arm_view()->state().overlay_theta_deg));
  }
};

SMARM_WINDOW_TEST_MAIN(WorkbenchTest)
#include "workbench_test.moc"
