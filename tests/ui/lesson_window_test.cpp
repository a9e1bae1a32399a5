// Lessons in the window (issue 30 case 1, issue 22 cases 5 and 6): images only from the
// lesson's folder and never blocking, the panel's ✓ and ✗ for a step's claims, every
// built-in claim borne out in the window, a lesson's own settings not being unsaved changes,
// a step that pins, and at 1280×720 the text readable and the marked control in view.
#include <sys/stat.h>
#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QImage>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QThread>
#include <QTimer>
#include <QtTest/QtTest>
#include <fstream>

#include "core/lesson/lesson.hpp"
#include "core/scenario/presets.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/panels/lesson_panel.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/window/main_window.hpp"

using smarm::ui::MainWindow;

namespace {

smarm::Lesson builtin(const char* prefix) {
  for (const smarm::Lesson& l : MainWindow::builtin_lessons()) {
    if (l.title.rfind(prefix, 0) == 0) return l;
  }
  return {};
}

// Empty when `marked` is in view in its scroll area from top to bottom, its start (a check
// box's box, a slider's label) shown and the tab not shifted sideways; else where it is.
QString out_of_view(QWidget* marked) {
  QScrollArea* area = nullptr;
  for (QWidget* p = marked->parentWidget(); p && !area; p = p->parentWidget()) {
    area = qobject_cast<QScrollArea*>(p);
  }
  if (!area) return "not in a scroll area";
  if (area->horizontalScrollBar()->value() != 0) return "the tab is shifted sideways";
  const QRect in_view(marked->mapTo(area->viewport(), QPoint(0, 0)), marked->size());
  if (in_view.top() >= 0 && in_view.bottom() < area->viewport()->height() && in_view.left() >= 0 &&
      in_view.left() < area->viewport()->width() / 2) {
    return {};
  }
  return QString("%1,%2 %3x%4 in %5x%6")
      .arg(in_view.x())
      .arg(in_view.y())
      .arg(in_view.width())
      .arg(in_view.height())
      .arg(area->viewport()->width())
      .arg(area->viewport()->height());
}

// Waits until the step shown has checked its claims (the run reached the step's end).
bool wait_for_checks(MainWindow& w, const smarm::Lesson& lesson) {
  const auto& st = lesson.steps[w.lesson_step()];
  if (st.expect.empty()) return true;
  return QTest::qWaitFor([&] { return !w.lesson_checks().empty(); }, 30000);
}

QAction* menu_action(QMenu* menu, const QString& text);

QAction* window_action(MainWindow& w, const QString& text) {
  for (QAction* top : w.menuBar()->actions()) {
    if (top->menu()) {
      if (QAction* found = menu_action(top->menu(), text)) return found;
    }
  }
  return nullptr;
}

QAction* menu_action(QMenu* menu, const QString& text) {
  for (QAction* a : menu->actions()) {
    if (a->text() == text) return a;
    if (a->menu()) {
      if (QAction* found = menu_action(a->menu(), text)) return found;
    }
  }
  return nullptr;
}

}  // namespace

class LessonWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // <img src="/dev/zero"> read the device on the UI thread (9.5 s, +2.2 GB), a FIFO never
  // returned: now each shows a placeholder and a note at once, and only an image of the
  // lesson's own folder is shown.
  void imagesComeOnlyFromTheLessonsFolder() {
    QTemporaryDir dir;
    const QString folder = dir.path() + "/lesson";
    QVERIFY(QDir().mkpath(folder));
    QImage(8, 8, QImage::Format_RGB32).save(folder + "/ok.png");
    QImage(8, 8, QImage::Format_RGB32).save(dir.path() + "/outside.png");
    QVERIFY(::mkfifo((folder + "/fifo.png").toLocal8Bit().constData(), 0600) == 0);
    const std::string path = (folder + "/l.md").toStdString();
    std::ofstream(path)
        << "---\ntitle: t\n---\npreset: step\n\n"
           "![](ok.png) ![](/dev/zero) ![](fifo.png) ![](../outside.png) "
           "<img src=\"https://example.com/x.png\"> ![](data:image/png;base64,AAAA)\n";
    const smarm::Lesson lesson = smarm::load_lesson_file(path);
    MainWindow w(smarm::load_preset("step"), false);
    w.show();
    QElapsedTimer clock;
    clock.start();
    w.open_lesson(lesson);
    QVERIFY2(clock.elapsed() < 5000, qPrintable(QString::number(clock.elapsed())));
    const QString notes = w.lesson_panel()->notes_text();
    const QString all = w.lesson_panel()->findChild<QLabel*>("lesson_notes")->toolTip();
    QVERIFY2(notes.startsWith("Not shown: /dev/zero: not in the lesson's folder"),
             qPrintable(notes));
    QVERIFY2(notes.endsWith("(and 4 more)"), qPrintable(notes));
    QVERIFY2(all.contains("fifo.png: is not a regular file"), qPrintable(all));
    QVERIFY2(all.contains("../outside.png: not in the lesson's folder"), qPrintable(all));
    QVERIFY2(all.contains("https://example.com/x.png: not a file of the lesson's folder"),
             qPrintable(all));
    QVERIFY2(all.contains("data:image/png"), qPrintable(all));
    QVERIFY2(!all.contains("ok.png"), qPrintable(all));
  }

  // The panel says whether each claim held at the step's end: ✓ with the values, or ✗.
  void thePanelShowsWhetherTheClaimsHold() {
    const smarm::Lesson lesson = smarm::lesson_from_markdown(R"(---
title: t
---
preset: step

Start.
---
run_to_s: 10
expect: max(theta_deg) > 30
expect: theta_deg > 1000

The claims.
---
run_to_s: 12

More.
)",
                                                             "l.md");
    MainWindow w(smarm::load_preset("paper-tracking"), false);
    w.show();
    w.set_speed(100.0);
    w.open_lesson(lesson);
    w.lesson_next();
    QVERIFY(w.lesson_panel()->checks_text().startsWith("… max(theta_deg) > 30"));
    QVERIFY(wait_for_checks(w, lesson));
    QStringList lines = w.lesson_panel()->checks_text().split("\n");
    QCOMPARE(lines.size(), 2);
    QVERIFY2(lines[0].startsWith("✓ max(theta_deg) > 30 ("), qPrintable(lines[0]));
    QVERIFY2(lines[1].startsWith("✗ theta_deg > 1000 ("), qPrintable(lines[1]));
    // Back rebuilds the step's end and checks it again.
    w.lesson_next();
    QTRY_VERIFY_WITH_TIMEOUT(!w.running(), 20000);
    w.lesson_back();
    QVERIFY(wait_for_checks(w, lesson));
    lines = w.lesson_panel()->checks_text().split("\n");
    QVERIFY2(lines[0].startsWith("✓ "), qPrintable(lines[0]));
    QVERIFY2(lines[1].startsWith("✗ "), qPrintable(lines[1]));
  }

  // Every claim of every built-in lesson holds in the window too, clicked through at 100×.
  void everyBuiltInClaimHoldsInTheWindow() {
    for (const smarm::Lesson& lesson : MainWindow::builtin_lessons()) {
      MainWindow w(smarm::load_preset("paper-tracking"), false);
      w.show();
      w.set_speed(100.0);
      w.open_lesson(lesson);
      for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
        if (i > 0) w.lesson_next();
        QVERIFY(wait_for_checks(w, lesson));
        for (std::size_t k = 0; k < w.lesson_checks().size(); ++k) {
          QVERIFY2(w.lesson_checks()[k].holds,
                   qPrintable(QString::fromStdString(lesson.title + ", step " +
                                                     std::to_string(i + 1) + ": ") +
                              w.lesson_panel()->checks_text()));
        }
      }
    }
  }

  // Opening lesson 1 in a fresh window marked the title "paper-hysteresis *", and choosing the
  // next lesson asked Save/Discard/Cancel: a lesson's own settings are not the user's edits.
  void aLessonsOwnSettingsAreNotUnsavedChanges() {
    MainWindow w(smarm::load_preset("paper-tracking"), false);
    w.show();
    w.set_speed(100.0);
    QAction* first = window_action(w, QString::fromStdString(builtin("1.").title));
    QVERIFY(first);
    first->trigger();
    QTRY_COMPARE(QString::fromStdString(w.scenario().name), QString("paper-hysteresis"));
    QVERIFY(!w.modified());
    QVERIFY2(!w.windowTitle().endsWith("*"), qPrintable(w.windowTitle()));
    // A step that sets a gain live is the lesson's too.
    const smarm::Lesson live = smarm::lesson_from_markdown(
        "---\ntitle: t\n---\npreset: step\nrun_to_s: 1\n\nx\n---\nset: controller.K=5\n"
        "run_to_s: 2\n\ny\n",
        "l.md");
    w.open_lesson(live);
    QTRY_COMPARE(QString::fromStdString(w.scenario().name), QString("step"));
    QTRY_VERIFY_WITH_TIMEOUT(!w.running(), 20000);
    w.lesson_next();
    QTRY_COMPARE(w.scenario().controller["K"], 5.0);
    QTRY_VERIFY_WITH_TIMEOUT(!w.running(), 20000);
    QVERIFY(!w.modified());
    QVERIFY2(!w.windowTitle().endsWith("*"), qPrintable(w.windowTitle()));
    // Choosing the next lesson does not ask.
    bool asked = false;
    QTimer::singleShot(300, [&asked] {
      for (QWidget* top : QApplication::topLevelWidgets()) {
        auto* box = qobject_cast<QMessageBox*>(top);
        if (box && box->objectName() == "unsaved_changes" && box->isVisible()) {
          asked = true;
          box->button(QMessageBox::Cancel)->click();
        }
      }
    });
    QAction* second = window_action(w, QString::fromStdString(builtin("2.").title));
    QVERIFY(second);
    second->trigger();
    QTest::qWait(500);
    QVERIFY(!asked);
    QTRY_COMPARE(QString::fromStdString(w.scenario().name), QString("paper-tracking"));
    // The user's own edit still counts.
    smarm::ControllerSettings c = w.scenario().controller;
    c.set("K", 7.0);
    emit w.control_dock()->controller_changed(c);
    QTRY_VERIFY(w.modified());
    QTRY_VERIFY(w.windowTitle().endsWith("*"));
  }

  // Lesson 4 shows its before and after: its step pins the run before it as an overlay.
  // (Each of its runs is 120 s at 100×, a second or two; the waits allow for a machine busy
  // with other work, on which the window's real-time runs fall far behind.)
  void lessonFourPinsItsBeforeRun() {
    const smarm::Lesson lesson = builtin("4.");
    QVERIFY(lesson.steps.size() >= 3);
    QVERIFY(lesson.steps[2].pin);
    MainWindow w(smarm::load_preset("paper-tracking"), false);
    w.show();
    w.set_speed(100.0);
    w.open_lesson(lesson);
    w.lesson_next();
    QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().latest().t_s == 120.0, 60000);
    QCOMPARE(w.plot_panel()->overlay_count(), std::size_t{0});
    w.lesson_next();
    QCOMPARE(w.plot_panel()->overlay_count(), std::size_t{1});
    QTRY_VERIFY_WITH_TIMEOUT(
        w.scenario().plant.latent_heat && !w.history().empty() && w.history().latest().t_s == 120.0,
        60000);
    QCOMPARE(w.plot_panel()->overlay_count(), std::size_t{1});
    w.lesson_back();  // before the pin: its overlay goes
    QCOMPARE(w.plot_panel()->overlay_count(), std::size_t{0});
  }

  // Next pressed as a step's run ends: the worker has stopped, and its word of it reaches
  // the window only after the next step has started its own run. That late stop neither
  // pauses the new run nor checks the new step against the old one's samples (issue 22:
  // the next step's run sat at t = 0, 1 run in 10 under load).
  void aNextAsAStepsRunEndsRunsTheNextStep() {
    const smarm::Lesson lesson = builtin("4.");
    MainWindow w(smarm::load_preset("paper-tracking"), false);
    w.show();
    w.set_speed(20.0);
    w.open_lesson(lesson);
    w.lesson_next();
    QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().latest().t_s >= 105.0, 60000);
    QVERIFY(w.running());
    // Events held: the worker runs on to 120 s (0.75 s at 20×), stops, and its report of
    // that waits in the window's queue while Next is pressed.
    QThread::msleep(2000);
    w.lesson_next();  // step 3 loads its scenario and runs it to 120 s
    w.set_speed(100.0);
    QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().latest().t_s > 1.0, 10000);
    QVERIFY(w.lesson_checks().empty());  // not checked against step 2's run
    QTRY_VERIFY_WITH_TIMEOUT(
        !w.history().empty() && w.history().latest().t_s == 120.0 && !w.running(), 60000);
    QCOMPARE(w.lesson_checks().size(), lesson.steps[2].expect.size());
    for (const auto& o : w.lesson_checks()) QVERIFY2(o.holds, qPrintable(QString::number(o.lhs)));
  }

  // At 1280×720 the step's text shows more than a few lines and the marked control is
  // scrolled into view.
  void at720pTheTextIsReadableAndTheMarkedControlInView() {
    // Lesson 3 marks Γ, high in the tab; lesson 4's third step marks latent heat, low in it.
    for (const auto& [prefix, last] : {std::pair{"3.", 3}, std::pair{"4.", 2}}) {
      MainWindow w(smarm::load_preset("paper-tracking"), false);
      w.fit_to(QRect(0, 0, 1280, 720));
      w.show();
      w.set_speed(100.0);
      const smarm::Lesson lesson = builtin(prefix);
      w.open_lesson(lesson);
      for (int i = 1; i <= last; ++i) {
        QTRY_VERIFY_WITH_TIMEOUT(!w.running(), 30000);
        w.lesson_next();
      }
      QVERIFY(lesson.steps[static_cast<std::size_t>(last)].highlight);
      QTest::qWait(200);
      QTextBrowser* text = w.lesson_panel()->text();
      const int lines = text->viewport()->height() / text->fontMetrics().lineSpacing();
      QVERIFY2(lines >= 8, qPrintable(QString::number(lines)));
      QWidget* marked = w.control_dock()->highlighted();
      QVERIFY(marked);
      const QString where = out_of_view(marked);
      QVERIFY2(where.isEmpty(), qPrintable(where));
    }
  }

  // The docks settle after the step that marks a control (the lesson's text, the window's
  // height shared between docks): the marked control stays in view through it, and once the
  // user scrolls the tab, it is theirs.
  void theMarkedControlStaysInViewWhileTheDocksSettle() {
    MainWindow w(smarm::load_preset("paper-tracking"), false);
    w.fit_to(QRect(0, 0, 1280, 720));
    w.show();
    w.set_speed(100.0);
    const smarm::Lesson lesson = builtin("4.");
    w.open_lesson(lesson);
    for (int i = 1; i <= 2; ++i) {
      QTRY_VERIFY_WITH_TIMEOUT(!w.running(), 30000);
      w.lesson_next();
    }
    QWidget* marked = w.control_dock()->highlighted();
    QVERIFY(marked);
    QTRY_VERIFY(out_of_view(marked).isEmpty());
    // The lesson's dock takes most of the height the docks share, as a longer step would.
    auto* lesson_dock = w.findChild<QDockWidget*>("lesson");
    auto* settings = w.findChild<QDockWidget*>("settings");
    QVERIFY(lesson_dock && settings);
    const int settings_height = settings->height();
    w.resizeDocks({lesson_dock, settings}, {520, 120}, Qt::Vertical);
    QTRY_VERIFY(settings->height() < settings_height - 50);  // the docks' layout took it in
    QTRY_VERIFY2(out_of_view(marked).isEmpty(), qPrintable(out_of_view(marked)));
    // The user scrolls to the top: the tab stays there through the next resize.
    QScrollArea* area = nullptr;
    for (QWidget* p = marked->parentWidget(); p && !area; p = p->parentWidget()) {
      area = qobject_cast<QScrollArea*>(p);
    }
    QVERIFY(area);
    area->verticalScrollBar()->triggerAction(QAbstractSlider::SliderToMinimum);
    QCOMPARE(area->verticalScrollBar()->value(), 0);
    w.resizeDocks({lesson_dock, settings}, {420, 220}, Qt::Vertical);
    QTest::qWait(100);
    QCOMPARE(area->verticalScrollBar()->value(), 0);
  }
};

SMARM_WINDOW_TEST_MAIN(LessonWindowTest)
#include "lesson_window_test.moc"
