// File ▸ Fit to a log… (issue 26, docs/identification.md): the dialog opens from the File
// menu with every plant parameter's range prefilled, fits a log the project made with a known
// h0 on a thread while the window stays live, shows the value with its interval, applies it
// to the scenario as one undoable change, and stops at Cancel.
#include <QMenuBar>
#include <QPushButton>
#include <QTableWidget>
#include <QtTest/QtTest>
#include <fstream>

#include "core/io/csv.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/fit_dialog.hpp"
#include "ui/plots/plot_panel.hpp"

using smarm::test::TestWindow;
using smarm::ui::FitDialog;

namespace {

QAction* file_entry(QMenuBar* bar, const QString& text) {
  for (QAction* menu : bar->actions()) {
    if (menu->text() != "&File" || !menu->menu()) continue;
    for (QAction* a : menu->menu()->actions()) {
      if (a->text() == text) return a;
    }
  }
  return nullptr;
}

// The paper's hysteresis run with h0 = 24 W/(m² K) (Table 1: 20), logged at 5 Hz.
QString make_log(const QString& dir, double duration_s = 480.0) {
  smarm::Scenario s = smarm::load_preset("paper-hysteresis");
  s.plant.h0_W_per_m2K = 24.0;
  s.output_rate_hz = 5.0;
  s.duration_s = duration_s;
  const auto samples = smarm::Simulator(s).run_to_end();
  const QString path = dir + "/rig.csv";
  std::ofstream out(path.toStdString());
  smarm::write_csv(out, samples);
  return path;
}

FitDialog* open_dialog(TestWindow& w) {
  QAction* entry = file_entry(w.menuBar(), "Fit to a lo&g…");
  if (!entry) return nullptr;
  entry->trigger();
  return w.findChild<FitDialog*>("fit_dialog");
}

}  // namespace

class FitDialogTest : public QObject {
  Q_OBJECT
 private slots:
  void opensFromTheFileMenuWithTheRangesPrefilled() {
    TestWindow w("paper-hysteresis");
    FitDialog* d = open_dialog(w);
    QVERIFY(d);
    QVERIFY(d->isVisible());
    auto* params = d->findChild<QTableWidget*>("fit_parameters");
    QVERIFY(params);
    bool found = false;
    for (int row = 0; row < params->rowCount(); ++row) {
      if (params->item(row, 1)->text() != "plant.h0_W_per_m2K") continue;
      found = true;
      QCOMPARE(params->item(row, 2)->text(), QString("10"));  // h0 = 20: × 0.5 … × 1.5
      QCOMPARE(params->item(row, 3)->text(), QString("30"));
      QCOMPARE(params->item(row, 0)->checkState(), Qt::Unchecked);
    }
    QVERIFY(found);
  }

  void aFitIsShownAndAppliedAsOneUndoableChange() {
    QTemporaryDir dir;
    const QString log = make_log(dir.path());
    TestWindow w("paper-hysteresis");
    FitDialog* d = open_dialog(w);
    QVERIFY(d);
    d->set_log(log);
    d->choose("plant.h0_W_per_m2K", 10, 40);
    QSignalSpy finished(d, &FitDialog::finished);
    d->start();
    QVERIFY(d->running());
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.front().front().toBool(), true);
    QTableWidget* r = d->results();
    QCOMPARE(r->rowCount(), 1);
    QCOMPARE(r->item(0, 0)->text(), QString("plant.h0_W_per_m2K"));
    const QString shown = r->item(0, 1)->text();  // "23.99999998811 ± 0.00000000058 W/(m² K)"
    QVERIFY2(shown.contains(" ± "), qPrintable(shown));
    QVERIFY2(std::abs(shown.section(" ± ", 0, 0).toDouble() - 24.0) < 1e-3, qPrintable(shown));
    // The range it was fitted in, with its unit, as the value has it.
    QCOMPARE(r->item(0, 2)->text(), QString("10 … 40 W/(m² K)"));
    QVERIFY(d->summary_text().contains("theta_deg: residual RMS"));

    // The log replayed with the fitted model over it: the log as the file has it (from 0),
    // and the model, the plant at the fitted h0 driven by the log's voltage, within 0.01° of
    // it (the log was made with h0 = 24 and no noise).
    QVERIFY(w.replaying());
    QVERIFY2(w.windowTitle().contains("fit to rig.csv"), qPrintable(w.windowTitle()));
    QCOMPARE(w.plot_panel()->compared_count(), std::size_t{1});
    const smarm::CsvLog logged = smarm::read_csv_log_file(log.toStdString());
    const auto measured = w.history().samples();
    QVERIFY(w.fitted_run());
    const auto model = w.fitted_run()->samples();
    QCOMPARE(measured.size(), logged.samples.size());
    QCOMPARE(model.size(), logged.samples.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < measured.size(); ++i) {
      QCOMPARE(measured[i].t_s, logged.samples[i].t_s);  // the log starts at 0
      QCOMPARE(measured[i].theta_deg, logged.samples[i].theta_deg);
      QCOMPARE(model[i].t_s, logged.samples[i].t_s);
      worst = std::max(worst, std::abs(model[i].theta_deg - logged.samples[i].theta_deg));
    }
    QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));

    QVERIFY(!w.can_undo());
    const int before = w.applied_changes();
    d->findChild<QPushButton*>("fit_apply")->click();
    QVERIFY(w.applied_since(before));
    QVERIFY(std::abs(w.scenario().plant.h0_W_per_m2K - 24.0) < 1e-3);
    QCOMPARE(w.scenario().plant.A_s_C, 88.0);  // not fitted: as it was
    QVERIFY(w.can_undo());
    w.undo();
    QTRY_COMPARE(w.scenario().plant.h0_W_per_m2K, 20.0);
    QVERIFY(!w.can_undo());  // the fit was one change
    w.set_running(true);     // back to the simulation: the log goes with the fit's run
    QVERIFY(!w.replaying());
    QCOMPARE(w.plot_panel()->compared_count(), std::size_t{0});
    QVERIFY(!w.fitted_run());
  }

  void cancelStopsTheFit() {
    QTemporaryDir dir;
    const QString log = make_log(dir.path());
    TestWindow w("paper-hysteresis");
    FitDialog* d = open_dialog(w);
    QVERIFY(d);
    d->set_log(log);
    for (const char* key : {"plant.h0_W_per_m2K", "plant.A_s_C", "plant.A_f_C", "plant.M_s_C",
                            "plant.M_f_C", "plant.eps_L"}) {
      d->choose(key, key == std::string("plant.eps_L") ? 0.01 : 10,
                key == std::string("plant.eps_L") ? 0.04 : 130);
    }
    QSignalSpy finished(d, &FitDialog::finished);
    d->start();
    d->cancel();
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.front().front().toBool(), false);
    QCOMPARE(d->summary_text(), QString("cancelled"));
    QCOMPARE(d->results()->rowCount(), 0);
    QVERIFY(!d->findChild<QPushButton*>("fit_apply")->isEnabled());
  }

  void aBadLogIsRefusedNamingTheLine() {
    QTemporaryDir dir;
    const QString path = dir.path() + "/bad.csv";
    {
      std::ofstream out(path.toStdString());
      out << "t_s,voltage_V,theta_deg\n";
      for (int i = 0; i < 20; ++i) out << 0.1 * i << "," << (i == 4 ? "nan" : "1") << ",2\n";
    }
    TestWindow w("paper-hysteresis");
    FitDialog* d = open_dialog(w);
    QVERIFY(d);
    d->set_log(path);
    d->choose("plant.h0_W_per_m2K", 10, 40);
    QSignalSpy finished(d, &FitDialog::finished);
    d->start();
    QVERIFY(finished.wait(10000));
    QCOMPARE(finished.front().front().toBool(), false);
    QVERIFY2(d->summary_text().endsWith("line 6: voltage_V is not a number"),
             qPrintable(d->summary_text()));
  }
};

SMARM_WINDOW_TEST_MAIN(FitDialogTest)
#include "fit_dialog_test.moc"
