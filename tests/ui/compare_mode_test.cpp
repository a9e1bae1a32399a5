// The workbench's Compare mode (docs/model.md §4.5), under Xvfb: two to four controllers
// in lock step, each run exactly what that controller does alone, the table of their
// metrics, add, remove, stop, live gains, undo, save and reopen, and the export.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/compare.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/widgets/controller_editor.hpp"
#include "ui/widgets/labeled_slider.hpp"
#include "ui/window/main_window.hpp"

using smarm::ControllerSettings;
using smarm::Sample;
using smarm::test::TestWindow;

namespace {

// The controller's run alone, from its own Simulator: what a compared run must equal.
std::vector<Sample> run_alone(const smarm::Scenario& base, const ControllerSettings& c,
                              double t_s) {
  smarm::Simulator sim(smarm::compared_scenario(base, c));
  std::vector<Sample> out;
  sim.advance_to(t_s, out);
  return out;
}

std::vector<std::string> types(const smarm::Scenario& s) {
  std::vector<std::string> out;
  for (const ControllerSettings& c : s.compare) out.push_back(c.type);
  return out;
}

}  // namespace

class CompareModeTest : public QObject {
  Q_OBJECT

 private slots:
  void aCompareListOpensInCompareModeAndEachRunIsThatControllerAlone() {
    const smarm::Scenario preset = smarm::load_preset("compare-step");
    TestWindow w(preset);
    QTRY_VERIFY_WITH_TIMEOUT(w.comparing(), 5000);
    QCOMPARE(w.scenario().compare.size(), std::size_t{3});
    QCOMPARE(w.plot_panel()->compared_count(), std::size_t{2});
    QVERIFY(w.compare_action()->isChecked());
    QCOMPARE(w.compare_dock()->entries(), std::size_t{3});
    w.run_until(12.0);
    // Lock step: every run has a sample at each time of the scenario's own.
    const auto& own = w.history().samples();
    QVERIFY(own.size() > 1000);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& other = w.compared_history(i).samples();
      QCOMPARE(other.size(), own.size());
      for (std::size_t k = 0; k < own.size(); ++k) QCOMPARE(other[k].t_s, own[k].t_s);
    }
    // Each run is, bit for bit, its controller's run alone.
    for (std::size_t i = 0; i < 3; ++i) {
      const auto alone = run_alone(preset, preset.compare[i], 12.0);
      const auto& shown = i == 0 ? own : w.compared_history(i - 1).samples();
      QCOMPARE(shown.size(), alone.size());
      for (std::size_t k = 0; k < alone.size(); ++k) {
        QCOMPARE(shown[k].theta_deg, alone[k].theta_deg);
        QCOMPARE(shown[k].voltage_V, alone[k].voltage_V);
      }
    }
    // The three controllers do differ on this step (else the test above proves nothing).
    QVERIFY(std::abs(own[300].theta_deg - w.compared_history(0).samples()[300].theta_deg) > 1.0);

    // The table: a column each, the RMS error of each run as computed from its samples,
    // and the lowest in bold.
    w.drain_samples();
    QTableWidget* table = w.compare_dock()->metrics_table();
    QCOMPARE(table->columnCount(), 3);
    std::vector<double> rms;
    for (int c = 0; c < 3; ++c) {
      const auto alone = run_alone(preset, preset.compare[static_cast<std::size_t>(c)], 12.0);
      double sum = 0.0;
      for (const Sample& s : alone) sum += s.error_deg * s.error_deg;
      rms.push_back(std::sqrt(sum / static_cast<double>(alone.size())));
      // The tooltip has it to 8 digits; the cell to three significant digits (two decimals
      // at most), so within half its last digit.
      QTRY_VERIFY(std::abs(table->item(0, c)->toolTip().section(' ', 0, 0).toDouble() -
                           rms.back()) < 1e-6 * std::max(1.0, rms.back()));
      const QString text = table->item(0, c)->text();
      const int decimals = text.contains('.') ? static_cast<int>(text.section('.', 1).size()) : 0;
      QCOMPARE(decimals,
               std::clamp(3 - static_cast<int>(std::floor(std::log10(rms.back()))) - 1, 0, 2));
      QVERIFY(std::abs(text.toDouble() - rms.back()) <= 0.5 * std::pow(10.0, -decimals) + 1e-12);
    }
    const int best = static_cast<int>(std::min_element(rms.begin(), rms.end()) - rms.begin());
    for (int c = 0; c < 3; ++c) QCOMPARE(table->item(0, c)->font().bold(), c == best);

    // The 3D view shows the other two arms in their colours, with their angles.
    const smarm::ui::ArmState& a = w.arm_view()->state();
    QCOMPARE(a.compared.size(), std::size_t{2});
    QCOMPARE(a.compared[0].theta_deg, w.compared_history(0).latest().theta_deg);
    QCOMPARE(a.compared[1].label, QString("sliding_mode"));
  }

  void startAddRemoveAndStopFromTheWindow() {
    TestWindow w("step");
    QVERIFY(!w.comparing());
    QVERIFY(w.compare_dock()->start_button()->isVisible() ||
            !w.compare_dock()->isVisible());  // the tab may not be the one shown
    w.run_until(5.0);
    const int restarts = w.restarts();
    w.compare_action()->trigger();
    QTRY_VERIFY(w.comparing());
    // A second controller of another kind, and every run from t = 0.
    QCOMPARE(types(w.scenario()), (std::vector<std::string>{"adaptive", "pid"}));
    QVERIFY(w.restarts() > restarts);
    QTRY_VERIFY(w.history().empty() || w.history().samples().front().t_s == 0.0);
    smarm::ui::CompareDock* dock = w.compare_dock();
    QVERIFY(dock->isVisible());  // the Compare tab came to the front
    dock->add_button()->click();
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{3});
    QCOMPARE(w.scenario().compare[2].type, std::string("sliding_mode"));
    dock->add_button()->click();
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{4});
    // Every kind is in: the fourth compares gains of the last again.
    QCOMPARE(w.scenario().compare[3], w.scenario().compare[2]);
    QVERIFY(!dock->add_button()->isEnabled());
    QCOMPARE(w.plot_panel()->compared_count(), std::size_t{3});
    w.run_until(2.0);
    QCOMPARE(w.compared_history(2).size(), w.history().size());

    dock->remove_button(1)->click();  // the PID goes, the others stay in order
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{3});
    QCOMPARE(types(w.scenario()),
             (std::vector<std::string>{"adaptive", "sliding_mode", "sliding_mode"}));
    dock->stop_button()->click();
    QTRY_VERIFY(!w.comparing());
    QCOMPARE(w.plot_panel()->compared_count(), std::size_t{0});
    QVERIFY(!w.compare_action()->isChecked());
    QVERIFY(w.arm_view()->state().compared.empty() || w.history().empty());
  }

  void aCompanionsGainAppliesLiveAndUndoes() {
    TestWindow w("compare-step");
    QTRY_VERIFY(w.comparing());
    w.run_until(3.0);
    const int restarts = w.restarts();
    const double kp = w.scenario().compare[1]["Kp"];
    smarm::ui::LabeledSlider* slider = w.compare_dock()->editor(1)->slider("Kp");
    QVERIFY(slider);
    slider->set_value(2.0 * kp);
    QTRY_COMPARE(w.scenario().compare[1]["Kp"], 2.0 * kp);
    QCOMPARE(w.restarts(), restarts);  // live: the runs go on
    w.run_until(5.0);
    QVERIFY(w.history().latest().t_s >= 5.0 - 1e-9);
    QCOMPARE(w.compared_history(0).size(), w.history().size());
    w.undo();
    QTRY_COMPARE(w.scenario().compare[1]["Kp"], kp);
    QCOMPARE(w.compare_dock()->editor(1)->slider("Kp")->value(), kp);

    // Controller 1's editor on the Compare tab is the scenario's own controller.
    w.compare_dock()->editor(0)->slider("K")->set_value(4.0);
    QTRY_COMPARE(w.scenario().controller["K"], 4.0);
    QCOMPARE(w.scenario().compare[0]["K"], 4.0);
  }

  void theReferenceAndThePlantApplyToEveryRun() {
    TestWindow w("compare-step");
    QTRY_VERIFY(w.comparing());
    w.run_until(10.0);
    w.control_dock()->manual_box()->setChecked(true);
    w.control_dock()->manual_slider()->set_value(50.0);
    QTRY_VERIFY(w.scenario().reference && w.scenario().reference->offset == 50.0);
    w.run_until(40.0);
    // Every run now has θ_d = 50° and is heading there (the step alone would hold 30°).
    for (const smarm::RunHistory* h :
         {&w.history(), &w.compared_history(0), &w.compared_history(1)}) {
      QCOMPARE(h->latest().theta_ref_deg, 50.0);
      QVERIFY2(h->latest().theta_deg > 40.0, qPrintable(QString::number(h->latest().theta_deg)));
    }
    QCOMPARE(w.compared_history(0).size(), w.history().size());
  }

  void undoOfStartingAComparisonIsOneRunAgain() {
    TestWindow w("step");
    w.compare_action()->trigger();
    QTRY_VERIFY(w.comparing());
    w.undo();
    QTRY_VERIFY(!w.comparing());
    QCOMPARE(w.plot_panel()->compared_count(), std::size_t{0});
    w.redo();
    QTRY_VERIFY(w.comparing());
  }

  void theTableStartsWhereTheScenarioSays() {
    TestWindow w("compare-tracking");
    QTRY_VERIFY(w.comparing());
    QCOMPARE(w.compare_dock()->metrics_from_s(), 120.0);
    w.run_until(60.0);
    w.drain_samples();
    // No sample in the window yet: every cell says so.
    QCOMPARE(w.compare_dock()->metrics_table()->item(0, 0)->text(), QString("—"));
  }

  void aComparisonThatCannotRunIsRefusedWithAReason() {
    // The open-loop preset has no reference: a tracking controller cannot join it.
    TestWindow w("paper-hysteresis");
    w.set_comparison({smarm::default_controller_settings("pid")});
    QTRY_VERIFY(w.statusBar()->currentMessage().startsWith("Not applied:"));
    QVERIFY2(w.statusBar()->currentMessage().contains("reference"),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(!w.comparing());
  }

  // Each run's history thins on its own, a frame apart; an export pairs samples of one time
  // in each row, from where every run still has them whole (docs/performance.md, "Memory").
  void aLongCompareRunExportsRowsOfOneTime() {
    smarm::Scenario s = smarm::load_preset("step");
    s.output_rate_hz = 1000.0;
    const double end_s = 660.0;  // 660 000 samples a run: past the history's whole part
    TestWindow w(s);
    w.set_comparison({smarm::default_controller_settings("sliding_mode")});
    QTRY_VERIFY(w.comparing());
    w.run_until(end_s);
    QVERIFY(w.history().thinned() && w.compared_history(0).thinned());
    QTemporaryDir dir;
    const QString csv = dir.filePath("long.csv");
    QString error;
    QVERIFY2(w.export_csv(csv, false, &error), qPrintable(error));
    QVERIFY(w.statusBar()->currentMessage().contains("only extremes"));
    const double from = std::max(w.history().whole_samples().front().t_s,
                                 w.compared_history(0).whole_samples().front().t_s);
    // Each controller alone, from its own Simulator.
    const auto adaptive = run_alone(w.scenario(), w.scenario().compare[0], end_s);
    const auto sliding = run_alone(w.scenario(), w.scenario().compare[1], end_s);
    std::ifstream in(csv.toStdString());
    std::string line;
    std::getline(in, line);
    const QStringList header = QString::fromStdString(line).split(',');
    const int a = static_cast<int>(header.indexOf("adaptive.theta_deg"));
    const int b = static_cast<int>(header.indexOf("sliding_mode.theta_deg"));
    QVERIFY(a > 0 && b > 0);
    std::size_t rows = 0;
    while (std::getline(in, line)) {
      const QStringList cells = QString::fromStdString(line).split(',');
      const double t = cells[0].toDouble();
      if (rows == 0) QCOMPARE(t, from);
      const auto i = static_cast<std::size_t>(std::llround(t * 1000.0));
      if (rows % 4999 == 0) {
        QVERIFY2(std::abs(cells[a].toDouble() - adaptive[i].theta_deg) < 1e-7,
                 qPrintable(line.c_str()));
        QVERIFY2(std::abs(cells[b].toDouble() - sliding[i].theta_deg) < 1e-7,
                 qPrintable(line.c_str()));
      }
      ++rows;
    }
    QVERIFY(rows > 500000);
  }

  void saveReopenAndExportACompareRun() {
    QTemporaryDir dir;
    const QString path = dir.filePath("mine.json");
    const QString csv = dir.filePath("mine.csv");
    {
      TestWindow w("step");
      w.set_comparison({smarm::default_controller_settings("sliding_mode")});
      QTRY_VERIFY(w.comparing());
      w.run_until(4.0);
      QString error;
      QVERIFY2(w.save_scenario(path, &error), qPrintable(error));
      QVERIFY2(w.export_csv(csv, false, &error), qPrintable(error));
      QVERIFY(!w.modified());
    }
    const smarm::Scenario saved = smarm::load_scenario_file(path.toStdString());
    QCOMPARE(types(saved), (std::vector<std::string>{"adaptive", "sliding_mode"}));
    // The CSV has a column group per controller, as `smarm compare --csv` writes.
    std::ifstream in(csv.toStdString());
    std::string header;
    std::getline(in, header);
    QVERIFY2(header.find("adaptive.theta_deg") != std::string::npos, header.c_str());
    QVERIFY2(header.find("sliding_mode.theta_deg") != std::string::npos, header.c_str());
    QVERIFY2(header.find("adaptive.beta_hat") != std::string::npos, header.c_str());
    TestWindow again("step", {.shown = false});
    QString error;
    QVERIFY2(again.open_scenario(path, &error), qPrintable(error));
    QTRY_VERIFY(again.comparing());
    QCOMPARE(types(again.scenario()), types(saved));
  }
};

SMARM_WINDOW_TEST_MAIN(CompareModeTest)
#include "compare_mode_test.moc"
