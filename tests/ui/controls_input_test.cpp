// What the mouse and the keyboard do to the settings (issue: lecture-proof), under Xvfb:
// the wheel scrolls the panel and changes a setting only in the focused control; a refused
// number says why at the box; box and slider share one range; Shift makes a drag fine.
#include <QAbstractScrollArea>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMouseEvent>
#include <QPointer>
#include <QPushButton>
#include <QScrollBar>
#include <QSlider>
#include <QStyleOptionSlider>
#include <QTabWidget>
#include <QToolTip>
#include <QWheelEvent>
#include <QtTest/QtTest>

#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/widgets/controller_editor.hpp"
#include "ui/widgets/labeled_slider.hpp"
#include "ui/window/main_window.hpp"

using smarm::test::TestWindow;
using smarm::ui::LabeledSlider;

namespace {

// One notch of the wheel, down, over the middle of `w`, as the mouse sends it.
void wheel_down(QWidget* w) {
  const QPointF at(w->width() / 2.0, w->height() / 2.0);
  QWheelEvent e(at, w->mapToGlobal(at.toPoint()), QPoint(0, -15), QPoint(0, -120), Qt::NoButton,
                Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &e);
}

QAbstractScrollArea* scroll_area_around(QWidget* w) {
  for (QWidget* p = w->parentWidget(); p; p = p->parentWidget())
    if (auto* a = qobject_cast<QAbstractScrollArea*>(p)) return a;
  return nullptr;
}

QPoint handle_centre(QSlider* s) {
  QStyleOptionSlider opt;
  opt.initFrom(s);
  opt.orientation = s->orientation();
  opt.minimum = s->minimum();
  opt.maximum = s->maximum();
  opt.sliderPosition = s->sliderPosition();
  opt.sliderValue = s->value();
  return s->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, s).center();
}

// Drags the slider's handle by dx pixels, with `modifiers` held while it moves.
void drag(QSlider* s, int dx, Qt::KeyboardModifiers modifiers) {
  const QPoint from = handle_centre(s);
  QTest::mousePress(s, Qt::LeftButton, modifiers, from);
  for (int step = 1; step <= 10; ++step) {
    QMouseEvent move(QEvent::MouseMove, from + QPoint(dx * step / 10, 0), Qt::NoButton,
                     Qt::LeftButton, modifiers);
    QApplication::sendEvent(s, &move);
  }
  QTest::mouseRelease(s, Qt::LeftButton, Qt::NoModifier, from + QPoint(dx, 0));
}

}  // namespace

class ControlsInputTest : public QObject {
  Q_OBJECT

 private slots:
  void theWheelOverTheControllerBoxScrollsThePanelAndChangesNothing() {
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    QComboBox* type = w.control_dock()->controller_type_box();
    QAbstractScrollArea* area = scroll_area_around(type);
    QVERIFY(area);
    QVERIFY2(area->verticalScrollBar()->maximum() > 0, "the Controls tab fits: nothing to scroll");
    const int scrolled = area->verticalScrollBar()->value();
    const int applied = w.applied_changes();
    wheel_down(type);
    QCOMPARE(QString::fromStdString(w.scenario().controller.type), QString("adaptive"));
    QCOMPARE(type->currentIndex(), 0);
    QVERIFY2(area->verticalScrollBar()->value() > scrolled, "the panel did not scroll");
    QTest::qWait(200);
    QCOMPARE(w.applied_changes(), applied);
    QVERIFY(w.change_markers().empty());
    // A slider and a spin box under the wheel: nothing changes either.
    LabeledSlider* K = w.control_dock()->gain_slider("K");
    wheel_down(K->slider());
    wheel_down(K->spin_box());
    QCOMPARE(w.scenario().controller["K"], 10.0);
    QCOMPARE(K->value(), 10.0);
    // The focused control takes the wheel, as it always did.
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    type->setFocus();
    QTRY_VERIFY(type->hasFocus());
    wheel_down(type);
    QVERIFY(type->currentIndex() != 0);
  }

  void theWheelOverTheCompareTabScrollsItAndChangesNothing() {
    TestWindow w("paper-tracking", {.size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    auto* tabs = w.findChild<QTabWidget*>();
    QVERIFY(tabs);
    for (int i = 0; i < tabs->count(); ++i)
      if (tabs->widget(i)->isAncestorOf(w.compare_dock())) tabs->setCurrentIndex(i);
    QVERIFY(w.compare_dock()->isVisible());
    w.set_comparison({smarm::default_controller_settings("pid"),
                      smarm::default_controller_settings("open_loop")});
    QTRY_VERIFY(w.comparing() && w.compare_dock()->entries() == 3);
    // Guarded: a box whose kind the wheel changed is rebuilt (and this one deleted).
    std::vector<QPointer<QComboBox>> boxes;
    std::vector<int> before;
    for (QComboBox* b : w.compare_dock()->findChildren<QComboBox*>()) {
      boxes.emplace_back(b);
      before.push_back(b->currentIndex());
    }
    QVERIFY(!boxes.empty());
    for (const QPointer<QComboBox>& b : boxes)
      if (b) wheel_down(b);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      QVERIFY2(boxes[i], "the wheel changed a controller's kind: its editor was rebuilt");
      QCOMPARE(boxes[i]->currentIndex(), before[i]);
    }
  }

  void aRefusedNumberSaysWhyAtTheBox() {
    TestWindow w("paper-tracking");
    QVERIFY(w.exposed());
    QDoubleSpinBox* K = w.control_dock()->gain_slider("K")->spin_box();
    QLabel* message = w.control_dock()->message_label();
    const struct {
      const char* typed;
      const char* said;
    } cases[] = {
        {"-5", "K: cannot be negative: 0.1 … 100 V s/rad"},
        {"abc", "K: “c” is not a number: 0.1 … 100 V s/rad"},  // each letter refused
        {"1000",
         "K: 1000 V s/rad is beyond 0.1 … 100 V s/rad (the slider's range; a scenario "
         "file may set"},
    };
    for (const auto& c : cases) {
      K->setFocus();
      K->selectAll();
      QTest::keyClicks(K, c.typed);
      QVERIFY2(message->text().startsWith(QString::fromUtf8(c.said)),
               qPrintable(QString("typed %1, said: %2").arg(c.typed, message->text())));
      QVERIFY2(QToolTip::isVisible() &&
                   QToolTip::text().startsWith(QString::fromUtf8(c.said).section(": ", 1)),
               qPrintable(QString("typed %1, the tooltip: %2").arg(c.typed, QToolTip::text())));
      QCOMPARE(w.scenario().controller["K"], 10.0);
    }
  }

  void theBoxAndTheSliderShareOneRange() {
    TestWindow w("paper-tracking");
    LabeledSlider* K = w.control_dock()->gain_slider("K");
    QCOMPARE(K->spin_box()->maximum(), 100.0);  // the slider's end (the registry's slider_max)
    K->set_value(100.0);
    QCOMPARE(K->slider()->value(), K->slider()->maximum());
    // A value a file set beyond the slider's span is shown as it is, not clamped: the box and
    // the slider widen together.
    smarm::Scenario s = smarm::load_preset("paper-tracking");
    s.controller.set("K", 500.0);
    TestWindow from_file(s, {.shown = false});
    LabeledSlider* K2 = from_file.control_dock()->gain_slider("K");
    QCOMPARE(K2->value(), 500.0);
    QCOMPARE(K2->spin_box()->maximum(), 500.0);
    QCOMPARE(K2->slider()->value(), K2->slider()->maximum());
  }

  void aDragWithShiftMovesTheHandleATenthAsFar() {
    LabeledSlider K("K", "V s/rad", 0.1, 100.0, 2, true);
    K.resize(320, 30);
    K.show();
    QVERIFY(QTest::qWaitForWindowExposed(&K));
    QSlider* s = K.slider();
    s->setValue(500);
    drag(s, 40, Qt::NoModifier);
    const int coarse = s->value() - 500;
    s->setValue(500);
    drag(s, 40, Qt::ShiftModifier);
    const int fine = s->value() - 500;
    QVERIFY2(coarse > 50, qPrintable(QString("a 40 px drag moved %1 steps").arg(coarse)));
    QVERIFY2(std::abs(fine - coarse / 10) <= 1,
             qPrintable(QString("coarse %1 steps, fine %2").arg(coarse).arg(fine)));
    // Pressing Shift mid-drag does not make the handle jump.
    s->setValue(500);
    const QPoint from = handle_centre(s);
    QTest::mousePress(s, Qt::LeftButton, Qt::NoModifier, from);
    QMouseEvent coarse_move(QEvent::MouseMove, from + QPoint(20, 0), Qt::NoButton, Qt::LeftButton,
                            Qt::NoModifier);
    QApplication::sendEvent(s, &coarse_move);
    const int at_shift = s->value();
    QMouseEvent same_place(QEvent::MouseMove, from + QPoint(20, 0), Qt::NoButton, Qt::LeftButton,
                           Qt::ShiftModifier);
    QApplication::sendEvent(s, &same_place);
    QCOMPARE(s->value(), at_shift);
    QTest::mouseRelease(s, Qt::LeftButton, Qt::NoModifier, from + QPoint(20, 0));
  }
};

SMARM_WINDOW_TEST_MAIN(ControlsInputTest)
#include "controls_input_test.moc"
