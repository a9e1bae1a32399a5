// Help ▸ Model (docs/model.md §3.7): the window opens from the Help menu and from a lesson
// step, shows the law the scenario runs, and its values are the run's: the latest sample's
// (to the precision shown, following the run as it advances), the scrubbed time's, and the
// plant parameters as the Plant parameters tab sets them.
#include <QComboBox>
#include <QMenuBar>
#include <QScreen>
#include <QScrollBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QTextTable>
#include <QtTest/QtTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/lesson/lesson.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/panels/model_view.hpp"
#include "ui/widgets/parameter_editor.hpp"

using smarm::test::TestWindow;
using smarm::ui::ModelView;

namespace {

// The number a shown value stands for, and half a unit of its last digit: what it may
// differ by from the value it was rounded from. Plain decimals only (no ×10ⁿ).
struct Shown {
  double value = std::nan("");
  double half_unit = 0.0;
};

Shown parse(QString text) {
  text.replace("−", "-");
  Shown s;
  bool ok = false;
  s.value = text.toDouble(&ok);
  if (!ok) return {};
  const int dot = text.indexOf('.');
  const int decimals = dot < 0 ? 0 : text.size() - dot - 1;
  s.half_unit = 0.5 * std::pow(10.0, -decimals);
  return s;
}

// Whether the shown text is `expected` rounded to the digits it shows.
bool shows(const QString& text, double expected) {
  const Shown s = parse(text);
  return std::isfinite(s.value) &&
         std::abs(s.value - expected) <= s.half_unit * (1.0 + 1e-9) + 1e-12 * std::abs(expected);
}

QString explain(const QString& text, double expected) {
  return QString("shown %1, the sample's %2").arg(text).arg(expected, 0, 'g', 10);
}

QAction* help_entry(QMenuBar* bar, const QString& text) {
  for (QAction* menu : bar->actions()) {
    if (menu->text() != "&Help" || !menu->menu()) continue;
    for (QAction* a : menu->menu()->actions()) {
      if (a->text() == text) return a;
    }
  }
  return nullptr;
}

}  // namespace

class ModelViewTest : public QObject {
  Q_OBJECT

 private slots:
  void helpModelOpensTheEquations() {
    TestWindow w("paper-tracking");
    QAction* entry = help_entry(w.menuBar(), "&Model");
    QVERIFY2(entry, "no Help ▸ Model");
    QCOMPARE(entry, w.model_action());
    QVERIFY(!w.model_view()->isVisible());
    entry->trigger();
    QVERIFY(w.model_view()->isVisible());
    QVERIFY(!w.model_view()->isModal());  // the workbench stays usable beside it
    const QString text = w.model_view()->browser()->toPlainText();
    for (const char* title : {"Heat transfer", "Phase transformation", "Constitutive model",
                              "Kinematics and dynamics", "End stops", "Adaptive controller"}) {
      QVERIFY2(text.contains(title), title);
    }
    // Eq. (12) as written, with its subscripts: k_s, b_s, m_link.
    QVERIFY(text.contains("J dω/dt = τw − ks θ − (bs + c) ω − mlink g (L/2) sin θ + τstop"));
    QVERIFY(w.model_view()->browser()->toHtml().contains("link</span>"));
    // Written for a reader, not as the CSV or the scenario file spells it: no "nan", and a
    // Greek letter's subscript is a subscript (θ_d as θ<sub>d</sub>).
    QVERIFY2(!text.contains(QRegularExpression("\\bnan\\b")), qPrintable(text));
    QVERIFY2(!text.contains(QRegularExpression("[\\x{0370}-\\x{03FF}]_")), qPrintable(text));
  }

  void ctrlMOpensItAndNoOtherEntryTakesTheKey() {
    TestWindow w("paper-tracking");
    QVERIFY(w.exposed());
    QCOMPARE(w.model_action()->shortcut(), QKeySequence("Ctrl+M"));
    for (QAction* a : w.findChildren<QAction*>()) {
      if (a != w.model_action() && a->shortcut() == QKeySequence("Ctrl+M")) {
        QFAIL(qPrintable("Ctrl+M is also " + a->text()));
      }
    }
    QVERIFY(w.shortcuts_text().contains("Help ▸ Model"));
    w.activateWindow();
    QTRY_VERIFY(w.isActiveWindow());
    QTest::keyClick(&w, Qt::Key_M, Qt::ControlModifier);
    QTRY_VERIFY(w.model_view()->isVisible());
  }

  // The units of docs/model.md: §2 and §4's tables for parameters and gains, §8's columns for
  // the state, §3.7's for what the core derives.
  void everySymbolShowsDocsModelMdsUnit() {
    TestWindow w("paper-tracking");
    w.run_until(2.0);
    w.show_model();
    ModelView* view = w.model_view();
    const std::vector<std::pair<const char*, const char*>> plant = {
        {"T", "°C"},    {"T_amb", "°C"}, {"σ", "MPa"},        {"ξ", ""},
        {"V", "V"},     {"ω", "deg/s"},  {"θ", "deg"},        {"h(T)", "W/(m² K)"},
        {"P_el", "W"},  {"R_wire", "Ω"}, {"c_p", "J/(kg K)"}, {"ΔH", "J/m³"},
        {"J", "kg m²"}, {"τ_w", "N m"},  {"M_s", "°C"},       {"C_A", "Pa/K"}};
    for (const auto& [symbol, unit] : plant) {
      QVERIFY2(!view->shown_value(symbol).isEmpty(), symbol);
      QCOMPARE(view->shown_unit(symbol), QString(unit));
    }
    const std::vector<std::pair<const char*, const char*>> law = {
        {"K", "V s/rad"}, {"α", "1/s"},   {"Γ", "rad/V"}, {"β̂", "V"},
        {"e", "deg"},     {"r", "rad/s"}, {"u", "V"},     {"V_max", "V"}};
    for (const auto& [symbol, unit] : law) {
      QVERIFY2(!view->shown_value(symbol, true).isEmpty(), symbol);
      QCOMPARE(view->shown_unit(symbol, true), QString(unit));
    }
  }

  void itShowsTheLawTheScenarioRuns() {
    TestWindow w("paper-tracking");
    w.show_model();
    QCOMPARE(w.model_view()->shown_law(), QString("Adaptive controller"));
    QCOMPARE(w.model_view()->shown_value("K", true), QString("10"));
    QVERIFY(!w.model_view()->shown_value("β̂", true).isEmpty());
    QVERIFY(w.model_view()->browser()->toPlainText().contains("r = ė + α e"));
    QVERIFY(w.model_view()->shown_value("K_p", true).isEmpty());  // no PID on screen
    const int before = w.applied_changes();
    QComboBox* type = w.control_dock()->controller_type_box();
    type->setCurrentIndex(type->findText("PID"));
    QVERIFY(w.applied_since(before));
    QCOMPARE(QString::fromStdString(w.scenario().controller.type), QString("pid"));
    QTRY_COMPARE_WITH_TIMEOUT(w.model_view()->shown_law(), QString("PID controller"), 2000);
    QCOMPARE(w.model_view()->shown_value("K_p", true), QString("20"));
    QVERIFY(w.model_view()->browser()->toPlainText().contains("u = Kp e + I + D"));
    QVERIFY(!w.model_view()->browser()->toPlainText().contains("r = ė + α e"));
  }

  void itsValuesAreTheLatestSamplesAndFollowTheRun() {
    TestWindow w("paper-tracking");
    w.run_until(5.0);
    w.show_model();
    ModelView* view = w.model_view();
    const smarm::Sample first = w.history().latest();
    QCOMPARE(view->shown_time_s(), first.t_s);
    QVERIFY2(shows(view->shown_value("T"), first.temperature_C),
             qPrintable(explain(view->shown_value("T"), first.temperature_C)));
    QVERIFY2(shows(view->shown_value("θ", true), first.theta_deg),
             qPrintable(explain(view->shown_value("θ", true), first.theta_deg)));
    QVERIFY2(shows(view->shown_value("V"), first.voltage_V),
             qPrintable(explain(view->shown_value("V"), first.voltage_V)));
    QVERIFY2(shows(view->shown_value("ω"), first.omega_deg_s),
             qPrintable(explain(view->shown_value("ω"), first.omega_deg_s)));
    QVERIFY2(shows(view->shown_value("ξ"), first.martensite),
             qPrintable(explain(view->shown_value("ξ"), first.martensite)));
    QVERIFY2(shows(view->shown_value("e", true), first.error_deg),
             qPrintable(explain(view->shown_value("e", true), first.error_deg)));
    // The adaptive law's estimate is the sample's controller state.
    QVERIFY2(shows(view->shown_value("β̂", true), first.controller_state[0]),
             qPrintable(explain(view->shown_value("β̂", true), first.controller_state[0])));
    // P_el = V²/R_wire with R_wire = R l0 = 20 Ω/m × 0.37 m (docs/model.md §2).
    const double P_el = first.voltage_V * first.voltage_V / (20.0 * 0.37);
    QVERIFY2(shows(view->shown_value("P_el"), P_el),
             qPrintable(explain(view->shown_value("P_el"), P_el)));
    const QString T_before = view->shown_value("T");
    // The run goes on while the view is open: it follows on its own timer.
    w.run_until(20.0);
    QTRY_COMPARE_WITH_TIMEOUT(view->shown_time_s(), w.history().latest().t_s,
                              5 * ModelView::kRefreshInterval_ms);
    const smarm::Sample later = w.history().latest();
    QVERIFY(view->shown_value("T") != T_before);
    QVERIFY2(shows(view->shown_value("T"), later.temperature_C),
             qPrintable(explain(view->shown_value("T"), later.temperature_C)));
    QVERIFY2(shows(view->shown_value("σ"), later.stress_MPa),
             qPrintable(explain(view->shown_value("σ"), later.stress_MPa)));
  }

  void itShowsTheTimeScrubbedTo() {
    TestWindow w("paper-tracking");
    w.run_until(20.0);
    w.show_model();
    w.scrub_to(2.0);
    QTRY_COMPARE_WITH_TIMEOUT(w.model_view()->shown_time_s(), 2.0,
                              5 * ModelView::kRefreshInterval_ms);
    const smarm::Sample& at = w.history().samples()[w.history().lower_index(2.0 - 1e-9)];
    QVERIFY2(shows(w.model_view()->shown_value("T"), at.temperature_C),
             qPrintable(explain(w.model_view()->shown_value("T"), at.temperature_C)));
    w.resume_live();
    QTRY_COMPARE_WITH_TIMEOUT(w.model_view()->shown_time_s(), w.history().latest().t_s,
                              5 * ModelView::kRefreshInterval_ms);
  }

  void aParameterChangedInThePlantTabChangesTheValueShown() {
    TestWindow w("paper-tracking");
    w.run_until(2.0);
    w.show_model();
    QCOMPARE(w.model_view()->shown_value("T_amb"), QString("25"));
    QCOMPARE(w.model_view()->shown_value("h0"), QString("20"));
    smarm::ui::ParameterEditor* editor = w.parameter_editor();
    int before = w.applied_changes();
    editor->table()->item(editor->row_of("T_amb_C"), 1)->setText("31.5");
    QVERIFY(w.applied_since(before));
    QTRY_COMPARE_WITH_TIMEOUT(w.model_view()->shown_value("T_amb"), QString("31.5"),
                              5 * ModelView::kRefreshInterval_ms);
    // A derived value follows its parameter: h(T) = h0 + h2 T² at the sample's T.
    before = w.applied_changes();
    editor->table()->item(editor->row_of("h0_W_per_m2K"), 1)->setText("40");
    QVERIFY(w.applied_since(before));
    QTRY_COMPARE_WITH_TIMEOUT(w.model_view()->shown_value("h0"), QString("40"),
                              5 * ModelView::kRefreshInterval_ms);
    const double T = w.history().latest().temperature_C;
    QVERIFY2(shows(w.model_view()->shown_value("h(T)"), 40.0 + 0.001 * T * T),
             qPrintable(explain(w.model_view()->shown_value("h(T)"), 40.0 + 0.001 * T * T)));
  }

  void closedItRestsAndReopenedItShowsTheLatest() {
    TestWindow w("paper-tracking");
    w.run_until(2.0);
    w.show_model();
    ModelView* view = w.model_view();
    const double closed_at = w.history().latest().t_s;
    QCOMPARE(view->shown_time_s(), closed_at);
    QTest::keyClick(view, Qt::Key_Escape);
    QVERIFY(!view->isVisible());
    w.run_until(6.0);
    QTest::qWait(3 * ModelView::kRefreshInterval_ms);
    QVERIFY(w.history().latest().t_s > closed_at);
    QCOMPARE(view->shown_time_s(), closed_at);  // no refresh while it is closed
    w.model_action()->trigger();
    QVERIFY(view->isVisible());
    QCOMPARE(view->shown_time_s(), w.history().latest().t_s);  // at once, not a tick later
    // Closing the workbench closes it too.
    QVERIFY(w.close());
    QVERIFY(!view->isVisible());
  }

  // The workbench at 1280×720 (a projector's): the view inside the screen, every equation and
  // table row in full (no sideways scrolling), beside the Controls tab rather than over it.
  // (ctest's screen is 1600×1000; run alone under a 1280×720 one it holds there too.)
  void at1280x720ItFitsBesideTheControls() {
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    w.move(0, 0);
    QVERIFY(w.exposed());
    w.run_until(30.0);
    w.show_model();
    ModelView* view = w.model_view();
    QVERIFY(QTest::qWaitForWindowExposed(view));
    const QRect screen = view->screen()->availableGeometry();
    QVERIFY(screen.contains(view->frameGeometry()));
    QVERIFY(!view->browser()->horizontalScrollBar()->isVisible());
    // Each equation on one line: the equations' tables are those of two columns (the
    // equation, its number), a note spanning both.
    int equations = 0;
    for (QTextFrame* frame : view->browser()->document()->rootFrame()->childFrames()) {
      auto* table = qobject_cast<QTextTable*>(frame);
      if (!table || table->columns() != 2) continue;
      for (int row = 0; row < table->rows(); ++row) {
        const QTextTableCell cell = table->cellAt(row, 0);
        if (cell.columnSpan() != 1) continue;
        const QTextBlock block = cell.firstCursorPosition().block();
        ++equations;
        QVERIFY2(block.layout()->lineCount() == 1, qPrintable(block.text()));
      }
    }
    QVERIFY(equations >= 25);
    QVERIFY(view->browser()->document()->idealWidth() <= view->browser()->viewport()->width());
    QWidget* controls = w.control_dock();
    const QRect dock(controls->mapToGlobal(QPoint(0, 0)), controls->size());
    QVERIFY2(!view->frameGeometry().intersects(dock),
             qPrintable(QString("the view at x %1, the controls to x %2")
                            .arg(view->frameGeometry().left())
                            .arg(dock.right())));
  }

  void itTakesTheWindowsTextSize() {
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    w.show_model();
    const double normal = w.model_view()->browser()->font().pointSizeF();
    const int width = w.model_view()->width();
    w.model_view()->hide();
    w.set_presentation("both", 2.0);  // View ▸ Text and line size ▸ 200 %
    QCOMPARE(w.model_view()->browser()->font().pointSizeF(), 2.0 * normal);
    w.show_model();
    QCOMPARE(w.model_view()->width(), width);  // sized once: the user's size is kept
    QVERIFY(w.model_view()->width() <= 1280);
  }

  void aLessonStepOpensIt() {
    TestWindow w("paper-tracking");
    const smarm::Lesson lesson =
        smarm::lesson_from_json(nlohmann::json::parse(R"({"title": "t", "steps": [
          {"preset": "step", "text": "A step."},
          {"open": "model", "text": "The equations."}]})"),
                                "lesson.json");
    w.open_lesson(lesson);
    QVERIFY(!w.model_view()->isVisible());
    w.lesson_next();
    QVERIFY(w.model_view()->isVisible());
  }
};

SMARM_WINDOW_TEST_MAIN(ModelViewTest)
#include "model_view_test.moc"
