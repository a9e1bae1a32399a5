// How far the window's numbers can be trusted (docs/model.md §10), under Xvfb: the run's
// near-grazings marked on the time axis of the time plots at the times the simulator lists,
// as they happen; and the Compare tab's Verify, each figure ± its spread as smarm compare
// --verify prints it, sensitive runs marked, the plain figures back when it is off.
#include <qwt_plot.h>
#include <qwt_plot_item.h>
#include <qwt_scale_map.h>
#include <QCheckBox>
#include <QHelpEvent>
#include <QProgressBar>
#include <QTableWidget>
#include <QToolTip>
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/control/controller_settings.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/compare.hpp"
#include "core/study/verify.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/window/main_window.hpp"

using smarm::test::TestWindow;

namespace {

// The amber the marks are filled with (ui/plots/plot_specs.cpp, Mark::near_grazing): a
// triangle's inner pixels have it exactly.
const QColor kMarkFill(230, 160, 0);

// The near-grazings of the preset's run to t_s, from a Simulator of the test's own.
std::vector<double> grazing_times(const smarm::Scenario& s, double t_s) {
  smarm::Simulator sim(s);
  std::vector<smarm::Sample> out;
  sim.advance_to(t_s, out);
  std::vector<double> times;
  for (const smarm::Grazing& g : sim.grazings().listed) times.push_back(g.t_s);
  return times;
}

// The times of the marks drawn on a time plot: each run of mark-coloured pixels along a row
// just above the canvas's bottom edge, at its middle, read back through the time axis.
std::vector<double> marks_on(QwtPlot* plot) {
  QWidget* canvas = plot->canvas();
  const QImage image = canvas->grab().toImage();
  const double ratio = image.devicePixelRatioF();
  const int y = static_cast<int>(std::lround((canvas->contentsRect().bottom() - 3) * ratio));
  const QwtScaleMap map = plot->canvasMap(QwtPlot::xBottom);
  std::vector<double> times;
  int start = -1;
  for (int x = 0; x <= image.width(); ++x) {
    const bool mark = x < image.width() && QColor(image.pixel(x, y)) == kMarkFill;
    if (mark && start < 0) start = x;
    if (!mark && start >= 0) {
      times.push_back(map.invTransform(0.5 * (start + x - 1) / ratio));
      start = -1;
    }
  }
  return times;
}

// One time axis pixel of `plot`, s.
double seconds_per_pixel(QwtPlot* plot) {
  const QwtScaleMap map = plot->canvasMap(QwtPlot::xBottom);
  return std::abs(map.invTransform(1.0) - map.invTransform(0.0));
}

// Every time plot shows a mark at each of `expected` and none elsewhere.
bool marks_match(smarm::ui::PlotPanel* panel, const std::vector<double>& expected, QString* why) {
  for (std::size_t p = 0; p < panel->time_plot_count(); ++p) {
    QwtPlot* plot = panel->plot(static_cast<int>(p));
    const std::vector<double> marks = marks_on(plot);
    const double tolerance = 1.5 * seconds_per_pixel(plot);
    bool same = marks.size() == expected.size();
    for (std::size_t i = 0; same && i < marks.size(); ++i)
      same = std::abs(marks[i] - expected[i]) <= tolerance;
    if (!same) {
      QStringList shown;
      for (double t : marks) shown << QString::number(t, 'f', 2);
      QStringList wanted;
      for (double t : expected) wanted << QString::number(t, 'f', 2);
      *why = QString("plot %1: marks at [%2], grazings at [%3] (± %4 s)")
                 .arg(p)
                 .arg(shown.join(", "), wanted.join(", "))
                 .arg(tolerance);
      return false;
    }
  }
  return true;
}

QCheckBox* verify_box(smarm::ui::CompareDock* dock) {
  for (QCheckBox* box : dock->findChildren<QCheckBox*>()) {
    if (box->text().startsWith("Verify")) return box;
  }
  return nullptr;
}

// A metric's row as the table heads it: its label, and its unit in brackets ("°" for degrees).
QString header(const smarm::MetricInfo& m) {
  const QString label = QString::fromUtf8(m.label.data(), static_cast<int>(m.label.size()));
  const QString unit = m.unit == "deg"
                           ? QString("°")
                           : QString::fromUtf8(m.unit.data(), static_cast<int>(m.unit.size()));
  return unit.isEmpty() ? label : QString("%1 (%2)").arg(label, unit);
}

QStringList cells(QTableWidget* t) {
  QStringList out;
  for (int r = 0; r < t->rowCount(); ++r) {
    for (int c = 0; c < t->columnCount(); ++c) out << (t->item(r, c) ? t->item(r, c)->text() : "");
  }
  return out;
}

// The paper's run with a PID beside it, metrics from 120 s: its adaptive run is sensitive
// (docs/model.md §10), the PID's another verdict to show.
smarm::Scenario paper_comparison() {
  smarm::Scenario s = smarm::load_preset("paper-tracking");
  s.metrics_from_s = 120.0;
  s.compare = {s.controller, smarm::default_controller_settings("pid")};
  s.compare_colours = {0, 1};
  return s;
}

}  // namespace

class SensitivityWindowTest : public QObject {
  Q_OBJECT

 private slots:
  // paper-tracking grazes seven times (docs/model.md §10: 86.2, 93.4, 131.2, 155.2, 191.1,
  // 214.8 and 234.6 s): a mark at each on every time plot, only those the run has reached,
  // none elsewhere; the legend names them and a mark's tooltip says what it is.
  void nearGrazingsAreMarkedOnTheTimeAxisAsTheyHappen() {
    const smarm::Scenario preset = smarm::load_preset("paper-tracking");
    TestWindow w(preset, {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    smarm::ui::PlotPanel* panel = w.plot_panel();
    panel->set_whole_run(true);  // every mark so far in view
    w.run_until(100.0);
    QString why;
    const std::vector<double> early = grazing_times(preset, 100.0);
    QCOMPARE(early.size(), std::size_t{2});  // 86.2 and 93.4 s
    QTRY_VERIFY2(marks_match(panel, early, &why), qPrintable(why));
    w.run_until(240.0);
    const std::vector<double> all = grazing_times(preset, 240.0);
    const double docs[] = {86.2, 93.4, 131.2, 155.2, 191.1, 214.8, 234.6};
    QCOMPARE(all.size(), std::size(docs));
    for (std::size_t i = 0; i < all.size(); ++i) QVERIFY(std::abs(all[i] - docs[i]) < 0.05);
    QTRY_VERIFY2(marks_match(panel, all, &why), qPrintable(why));

    // The angle plot's legend names the mark.
    QwtPlot* angle = panel->plot(0);
    const auto items = angle->itemList();
    QVERIFY(std::any_of(items.begin(), items.end(), [](const QwtPlotItem* item) {
      return item->testItemAttribute(QwtPlotItem::Legend) &&
             item->title().text().contains("near-grazing");
    }));
    // Over a mark, the tooltip says what it is; away from it, there is none.
    QWidget* canvas = angle->canvas();
    const QwtScaleMap map = angle->canvasMap(QwtPlot::xBottom);
    const QPoint on(static_cast<int>(std::lround(map.transform(all[2]))),
                    canvas->contentsRect().bottom() - 3);
    QHelpEvent over(QEvent::ToolTip, on, canvas->mapToGlobal(on));
    QApplication::sendEvent(canvas, &over);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains("turns on a hair") &&
                 QToolTip::text().contains("docs/model.md §10") &&
                 QToolTip::text().contains("131.18"),
             qPrintable(QToolTip::text()));
    QToolTip::hideText();
    QTRY_VERIFY(!QToolTip::isVisible());
    const QPoint away(static_cast<int>(std::lround(map.transform(0.5 * (all[3] + all[4])))),
                      canvas->contentsRect().bottom() - 3);
    QHelpEvent elsewhere(QEvent::ToolTip, away, canvas->mapToGlobal(away));
    QApplication::sendEvent(canvas, &elsewhere);
    QTest::qWait(200);
    QVERIFY(!QToolTip::isVisible() || !QToolTip::text().contains("near-grazing"));

    // A new run starts without them.
    w.reset_run();
    QTRY_VERIFY2(marks_match(panel, {}, &why), qPrintable(why));
  }

  // Another scenario's run takes its own marks: the paper's seven go with it, and a run
  // that never grazes (the stress-shifted rule: docs/model.md §10) has none, nor a legend
  // entry for them.
  void anotherRunTakesItsOwnMarksAndOneThatNeverGrazesHasNone() {
    const smarm::Scenario stress_rule = smarm::load_preset("paper-tracking-stress-rule");
    QVERIFY(grazing_times(stress_rule, 240.0).empty());
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    w.plot_panel()->set_whole_run(true);
    w.run_until(240.0);
    QString why;
    QTRY_VERIFY2(marks_match(w.plot_panel(),
                             grazing_times(smarm::load_preset("paper-tracking"), 240.0), &why),
                 qPrintable(why));
    const int restarts = w.restarts();
    w.load_preset("paper-tracking-stress-rule");
    QTRY_VERIFY(w.restarts() > restarts);
    QVERIFY(w.scenario().plant.branch_rule == stress_rule.plant.branch_rule);
    w.run_until(240.0);
    QTRY_VERIFY2(marks_match(w.plot_panel(), {}, &why), qPrintable(why));
    const auto items = w.plot_panel()->plot(0)->itemList();
    QVERIFY(std::none_of(items.begin(), items.end(), [](const QwtPlotItem* item) {
      return item->testItemAttribute(QwtPlotItem::Legend) &&
             item->title().text().contains("near-grazing");
    }));
  }

  // Verify: the table's figures become each run's, made again, ± its spread, exactly as the
  // core's run_comparison() and verify_comparison() (what smarm compare --verify prints)
  // give them here; the sensitive run is marked in amber and named; off, the live figures
  // come back as they were.
  void verifyShowsEachFiguresSpreadAndOffBringsThePlainFiguresBack() {
    const smarm::Scenario s = paper_comparison();
    TestWindow w(s, {.size = QSize(1280, 720)});
    QTRY_VERIFY_WITH_TIMEOUT(w.comparing(), 5000);
    w.run_until(240.0);
    w.drain_samples();
    smarm::ui::CompareDock* dock = w.compare_dock();
    QTableWidget* table = dock->metrics_table();
    QTest::qWait(700);  // the live metrics refreshed once more at the end
    w.drain_samples();
    const QStringList plain = cells(table);
    const int plain_rows = table->rowCount();
    QVERIFY(!plain.join(" ").contains("±"));

    // What smarm compare --verify computes, on the test's own threads.
    auto runs = smarm::run_comparison(s, s.compare, s.metrics_from_s);
    smarm::verify_comparison(s, runs, s.metrics_from_s, smarm::VerifySettings{}, 2);
    QVERIFY(runs[0].verdict && !runs[0].verdict->robust());  // docs/model.md §10

    QCheckBox* verify = verify_box(dock);
    QVERIFY(verify);
    QVERIFY(!verify->isChecked());  // off by default
    verify->setChecked(true);
    // The verification runs on a thread of its own with its progress shown, the window live.
    QProgressBar* progress = dock->findChild<QProgressBar*>();
    QVERIFY(progress);
    QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(table->item(0, 0)->text().contains("±"), 120000);
    QVERIFY(!progress->isVisible());

    // Every verified figure the table shows is the core's, as smarm compare --verify prints.
    int checked = 0;
    for (int r = 0; r < table->rowCount() - 1; ++r) {
      const QString row = table->verticalHeaderItem(r)->text();
      const auto metric =
          std::find_if(smarm::kMetrics.begin(), smarm::kMetrics.end(),
                       [&](const smarm::MetricInfo& m) { return header(m) == row; });
      QVERIFY2(metric != smarm::kMetrics.end(), qPrintable(row));
      for (int c = 0; c < 2; ++c) {
        const smarm::FigureSpread* f =
            runs[static_cast<std::size_t>(c)].verdict->find(metric->name);
        if (!f || !std::isfinite(f->value)) continue;
        // On two lines, the spread under the value.
        QCOMPARE(table->item(r, c)->text().replace('\n', ' '),
                 QString::fromStdString(smarm::value_with_spread(*f)));
        const bool amber = table->item(r, c)->background().style() != Qt::NoBrush;
        QCOMPARE(amber, f->sensitive());
        ++checked;
      }
    }
    QVERIFY(checked >= 12);
    // The verdict row: sensitive in amber, its tooltip naming the metrics; or robust.
    const int verdict_row = table->rowCount() - 1;
    QCOMPARE(table->rowCount(), plain_rows + 1);
    QCOMPARE(table->verticalHeaderItem(verdict_row)->text(), QString("Verdict"));
    for (int c = 0; c < 2; ++c) {
      const smarm::Verdict& v = *runs[static_cast<std::size_t>(c)].verdict;
      QTableWidgetItem* cell = table->item(verdict_row, c);
      QCOMPARE(cell->text(), v.robust() ? QString("robust") : QString("sensitive"));
      QCOMPARE(cell->background().style() != Qt::NoBrush, !v.robust());
      if (!v.robust()) QVERIFY2(cell->toolTip().contains("RMS error"), qPrintable(cell->toolTip()));
    }
    QVERIFY(dock->isAncestorOf(verify));

    // Off again: the plain figures, as before.
    verify->setChecked(false);
    QCOMPARE(table->rowCount(), plain_rows);
    QCOMPARE(cells(table), plain);
  }

  // A change of the comparison while it verifies cancels that verification: what the table
  // shows at the end is the new settings' verification.
  void aChangedComparisonIsVerifiedAgain() {
    smarm::Scenario s = paper_comparison();
    TestWindow w(s, {.size = QSize(1280, 720)});
    QTRY_VERIFY_WITH_TIMEOUT(w.comparing(), 5000);
    smarm::ui::CompareDock* dock = w.compare_dock();
    QCheckBox* verify = verify_box(dock);
    QVERIFY(verify);
    verify->setChecked(true);
    QProgressBar* progress = dock->findChild<QProgressBar*>();
    QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible(), 5000);
    // The PID's K_p changed while the first verification runs.
    smarm::ControllerSettings pid = s.compare[1];
    pid.params["Kp"] = 2.0 * pid.params.at("Kp");
    const int before = w.applied_changes();
    emit dock->controller_changed(1, pid);
    QVERIFY(w.applied_since(before));

    s.compare[1] = pid;
    auto runs = smarm::run_comparison(s, s.compare, s.metrics_from_s);
    smarm::verify_comparison(s, runs, s.metrics_from_s, smarm::VerifySettings{}, 2);
    const smarm::FigureSpread* rms = runs[1].verdict->find("rms_error_deg");
    QVERIFY(rms);
    const QString expected = QString::fromStdString(smarm::value_with_spread(*rms));
    // The first verification's PID figure is another one.
    auto first = smarm::run_comparison(paper_comparison(), paper_comparison().compare, 120.0);
    QVERIFY(first[1].metrics && std::abs(first[1].metrics->rms_error_deg - rms->value) > 0.01);
    QTRY_COMPARE_WITH_TIMEOUT(dock->metrics_table()->item(0, 1)->text().replace('\n', ' '),
                              expected, 120000);
    QVERIFY(!progress->isVisible());
  }
};

SMARM_WINDOW_TEST_MAIN(SensitivityWindowTest)
#include "sensitivity_window_test.moc"
