// View ▸ Text and line size at a projector's 1280×720 (issue 22, cases 4 and 9), under Xvfb:
// at large text the settings dock collapses to View ▸ Show settings and the plots and the 3D
// view share the width, every text scales (the plots' own labels, menus, the pop-ups of combo
// boxes), nothing covers anything (axis numbers, limit labels, change labels and the legend,
// the 3D view's readouts, names and colour bar, the link's tip), and back at 100 % the layout
// is exactly what it was.
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <QAbstractItemView>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyleOptionButton>
#include <QTabWidget>
#include <QtTest/QtTest>
#include <cmath>
#include <set>

#include "core/control/controller_registry.hpp"
#include "core/lesson/lesson.hpp"
#include "core/scenario/presets.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/panels/lesson_panel.hpp"
#include "ui/plots/change_line.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/widgets/controller_editor.hpp"
#include "ui/window/main_window.hpp"

using smarm::test::TestWindow;
using smarm::ui::MainWindow;
using smarm::ui::PlotPanel;

namespace {

const QSize k720p(1280, 720);

// Lets the window take the layout its new text size asks for.
void settle() {
  for (int i = 0; i < 5; ++i) {
    QApplication::processEvents();
    QTest::qWait(30);
  }
}

QDockWidget* settings_dock(MainWindow& w) { return w.findChild<QDockWidget*>("settings"); }

QAction* view_menu_action(MainWindow& w, const QString& text) {
  for (QAction* m : w.menuBar()->actions()) {
    if (!m->menu() || m->text().remove('&') != "View") continue;
    for (QAction* a : m->menu()->actions())
      if (a->text().remove('&') == text) return a;
  }
  return nullptr;
}

// Every widget of the window shown now and where it is in the window, by its path of object
// names and class names (the same widget before and after).
std::map<QWidget*, QRect> geometries(MainWindow& w) {
  std::map<QWidget*, QRect> out;
  for (QWidget* c : w.findChildren<QWidget*>()) {
    if (!c->isVisible() || c->isWindow()) continue;
    out[c] = QRect(c->mapTo(&w, QPoint(0, 0)), c->size());
  }
  return out;
}

QString name_of(const QWidget* w) {
  QString path;
  for (const QWidget* p = w; p; p = p->parentWidget())
    path = QString("%1(%2)/").arg(p->metaObject()->className(), p->objectName()) + path;
  return path;
}

// The rectangles of an axis's numbers as Qwt draws them (its scale widget's pixels).
std::vector<QRect> tick_label_rects(QwtPlot* plot, int axis) {
  QwtScaleWidget* widget = plot->axisWidget(axis);
  const QwtScaleDraw* draw = widget->scaleDraw();
  std::vector<QRect> out;
  for (const double v : draw->scaleDiv().ticks(QwtScaleDiv::MajorTick)) {
    if (draw->label(v).isEmpty()) continue;
    out.push_back(draw->boundingLabelRect(widget->font(), v));
  }
  return out;
}

// Where a marker's label is drawn (QwtPlotMarker::drawLabel of a horizontal line, its label
// left-aligned above or under it), in the canvas's pixels.
QRectF limit_label_rect(QwtPlot* plot, const QwtPlotMarker* m) {
  const QSizeF size = m->label().textSize(plot->canvas()->font());
  const double y = plot->transform(QwtPlot::yLeft, m->yValue());
  const double off = m->spacing() + std::max(0.5, m->linePen().widthF() / 2.0);
  const bool above = m->labelAlignment() & Qt::AlignTop;
  const double left = plot->canvas()->contentsRect().left() + m->spacing();
  return QRectF(QPointF(left, above ? y - off - size.height() : y + off), size);
}

QwtPlotMarker* marker_labelled(QwtPlot* plot, const QString& start) {
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotMarker)) {
    auto* m = static_cast<QwtPlotMarker*>(item);
    if (m->label().text().startsWith(start)) return m;
  }
  return nullptr;
}

QRectF legend_rect(QwtPlot* plot) {
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotLegend))
    return static_cast<QwtPlotLegendItem*>(item)->geometry(plot->canvas()->contentsRect());
  return {};
}

QString text_of(const QRect& r) {
  return QString("%1,%2 %3×%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

}  // namespace

class TextSizeTest : public QObject {
  Q_OBJECT

 private slots:
  // At 150 % and 200 % the dock that took 43 % of the width collapses; View ▸ Show settings
  // (checkable, F9) brings it back, and the plots and the 3D view share the whole width.
  void largeTextCollapsesTheSettingsToAToggle() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    QDockWidget* dock = settings_dock(w);
    QVERIFY(dock && dock->isVisible());
    QAction* toggle = view_menu_action(w, "Show settings");
    QVERIFY2(toggle, "View ▸ Show settings is missing");
    QVERIFY(toggle->isCheckable());
    QVERIFY(!toggle->shortcut().isEmpty());
    QVERIFY(toggle->isChecked());
    for (const double scale : {1.5, 2.0, 2.5}) {
      w.set_presentation("both", scale);
      settle();
      QVERIFY2(!dock->isVisible(), qPrintable(QString("at %1").arg(scale)));
      QVERIFY(!toggle->isChecked());
      QCOMPARE(w.size(), k720p);  // the window did not grow off the projector's screen
      QVERIFY(w.centralWidget()->width() >= k720p.width() - 4);
      const QRect arm(w.arm_view()->mapTo(&w, QPoint()), w.arm_view()->size());
      const QRect plots(w.plot_panel()->mapTo(&w, QPoint()), w.plot_panel()->size());
      QVERIFY2(arm.width() >= 0.3 * k720p.width() && plots.width() >= 0.4 * k720p.width(),
               qPrintable(text_of(arm) + " " + text_of(plots)));
    }
    toggle->trigger();  // as F9 does
    settle();
    QVERIFY(dock->isVisible());
    QVERIFY(toggle->isChecked());
    toggle->trigger();
    settle();
    QVERIFY(!dock->isVisible());
  }

  // Going back to 100 % puts every widget where it was (the plots' margins too).
  void backAt100TheLayoutIsExactlyTheOriginal() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    settle();
    const auto before = geometries(w);
    for (const double scale : {2.0, 1.5, 2.5}) {
      w.set_presentation("both", scale);
      settle();
    }
    w.set_presentation("both", 1.0);
    settle();
    const auto after = geometries(w);
    QStringList moved;
    for (const auto& [widget, rect] : before) {
      if (!after.count(widget))
        moved << name_of(widget) + " is no longer shown";
      else if (after.at(widget) != rect)
        moved << name_of(widget) + " was " + text_of(rect) + ", now " + text_of(after.at(widget));
    }
    QVERIFY2(moved.isEmpty(), qPrintable(moved.mid(0, 8).join("\n")));
    QCOMPARE(after.size(), before.size());
  }

  // The time plots share one time axis: a time is at the same x on each, at any text size
  // (at large text only the lowest shows the time numbers, and its axis once mapped the times
  // onto a span shorter by half its last number), and as the numbers grow with the run.
  void theTimePlotsLineUp() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    for (const double until : {20.0, 240.0}) {
      w.run_until(until);
      for (const double scale : {1.0, 1.5, 2.0, 2.5}) {
        w.set_presentation("both", scale);
        settle();
        PlotPanel* panel = w.plot_panel();
        QStringList at;
        std::set<std::pair<int, int>> xs;
        for (int i = 0; i < static_cast<int>(panel->time_plot_count()); ++i) {
          QwtPlot* plot = panel->plot(i);
          const QwtInterval range = plot->axisInterval(QwtPlot::xBottom);
          const QwtScaleMap map = plot->canvasMap(QwtPlot::xBottom);
          const int x0 = plot->canvas()->mapTo(panel, QPoint(0, 0)).x();
          const std::pair<int, int> ends{
              x0 + static_cast<int>(std::lround(map.transform(range.minValue()))),
              x0 + static_cast<int>(std::lround(map.transform(range.maxValue())))};
          xs.insert(ends);
          at << QString("%1…%2").arg(ends.first).arg(ends.second);
        }
        QVERIFY2(xs.size() == 1, qPrintable(QString("at t %1, %2: the time window at x %3")
                                                .arg(until)
                                                .arg(scale)
                                                .arg(at.join(", "))));
      }
    }
  }

  // Paused at t = 0 (how a lecture often starts), before the run has data, the hysteresis
  // plot shows its angle's or ξ's own axis: at large text on its short plot its numbers take
  // a coarser step rather than overlap (its 15° step once stacked seven numbers in 80 px).
  void theHysteresisAxisNumbersNeverOverlapBeforeTheRunHasData() {
    TestWindow w("compare-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    for (const auto mode :
         {PlotPanel::XYMode::theta_vs_voltage, PlotPanel::XYMode::xi_vs_temperature}) {
      w.plot_panel()->set_xy_mode(mode);
      for (const double scale : {1.0, 1.5, 2.0, 2.5}) {
        w.set_presentation("both", scale);
        settle();
        QwtPlot* plot = w.plot_panel()->plot(PlotPanel::kXYPlot);
        const auto rects = tick_label_rects(plot, QwtPlot::yLeft);
        QVERIFY2(rects.size() >= 2,
                 qPrintable(QString("at %1: %2 numbers").arg(scale).arg(rects.size())));
        for (std::size_t k = 1; k < rects.size(); ++k) {
          QVERIFY2(!rects[k - 1].intersects(rects[k]),
                   qPrintable(QString("at %1: numbers %2 and %3 overlap (%4 px tall)")
                                  .arg(scale)
                                  .arg(text_of(rects[k - 1]), text_of(rects[k]))
                                  .arg(plot->canvas()->height())));
        }
      }
    }
  }

  // No two numbers of an axis overlap, on any plot, at any text size.
  void axisNumbersNeverOverlap() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    w.run_until(60.0);
    for (const double scale : {1.0, 1.5, 2.0, 2.5}) {
      w.set_presentation("both", scale);
      settle();
      PlotPanel* panel = w.plot_panel();
      for (int i = PlotPanel::kXYPlot; i < static_cast<int>(panel->time_plot_count()); ++i) {
        QwtPlot* plot = panel->plot(i);
        // Its left axis's title whole along the axis (Qwt cuts a longer one).
        const QwtText title = plot->axisTitle(QwtPlot::yLeft);
        QVERIFY2(QFontMetrics(title.font()).horizontalAdvance(title.text()) <=
                     plot->axisWidget(QwtPlot::yLeft)->height(),
                 qPrintable(QString("plot %1 at %2: %3").arg(i).arg(scale).arg(title.text())));
        for (const int axis : {QwtPlot::yLeft, QwtPlot::xBottom}) {
          // At large text only the lowest shows the time numbers (the others' axes are bare).
          if (!plot->axisEnabled(axis) ||
              !plot->axisWidget(axis)->scaleDraw()->hasComponent(QwtAbstractScaleDraw::Labels))
            continue;
          const auto rects = tick_label_rects(plot, axis);
          const QwtInterval range = plot->axisInterval(axis);
          QVERIFY2(
              rects.size() >= 2,
              qPrintable(
                  QString("plot %1, axis %2, at %3: %4 numbers on %5 … %6, canvas %7")
                      .arg(i)
                      .arg(axis)
                      .arg(scale)
                      .arg(rects.size())
                      .arg(range.minValue())
                      .arg(range.maxValue())
                      .arg(text_of(plot->canvas()->geometry()))
                      .append(
                          QString(" ticks %1")
                              .arg(
                                  plot->axisScaleDiv(axis).ticks(QwtScaleDiv::MajorTick).size()))));
          for (std::size_t k = 1; k < rects.size(); ++k) {
            QVERIFY2(!rects[k - 1].intersects(rects[k]),
                     qPrintable(QString("plot %1, axis %2, at %3: %4 and %5 overlap")
                                    .arg(i)
                                    .arg(axis)
                                    .arg(scale)
                                    .arg(text_of(rects[k - 1]), text_of(rects[k]))));
          }
        }
      }
    }
  }

  // The labels on the plots (safe limit, V_max, V_min, a change's) grow with the text.
  void inPlotLabelsGrowWithTheText() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    w.run_until(5.0);
    smarm::ControllerSettings c = w.scenario().controller;
    c.set("K", 5.0);
    const int before = w.applied_changes();
    emit w.control_dock()->controller_changed(c);
    QVERIFY(w.applied_since(before));
    w.run_until(8.0);
    for (const double scale : {1.0, 2.0}) {
      w.set_presentation("both", scale);
      settle();
      PlotPanel* panel = w.plot_panel();
      int labels = 0;
      for (int i = PlotPanel::kXYPlot; i < static_cast<int>(panel->time_plot_count()); ++i) {
        for (QwtPlotItem* item : panel->plot(i)->itemList(QwtPlotItem::Rtti_PlotMarker)) {
          const auto* m = static_cast<QwtPlotMarker*>(item);
          if (m->label().isEmpty()) continue;
          ++labels;
          QVERIFY2(std::abs(m->label().font().pointSizeF() - smarm::ui::kNotePt * scale) < 0.01,
                   qPrintable(m->label().text()));
        }
      }
      QVERIFY(labels >= 4);  // V_min, V_max, the safe limit, the change "K 10 → 5"
    }
  }

  // The menus and a combo box's list are windows of their own: they scale too.
  void menusAndComboPopUpsGrowWithTheText() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    const double base = w.menuBar()->actions().front()->menu()->font().pointSizeF();
    QComboBox* combo = w.control_dock()->findChild<QComboBox*>();
    QVERIFY(combo);
    for (const double scale : {2.0, 1.5, 1.0}) {
      w.set_presentation("both", scale);
      settle();
      for (QAction* m : w.menuBar()->actions()) {
        if (!m->menu()) continue;
        QCOMPARE(m->menu()->font().pointSizeF(), base * scale);
        m->menu()->popup(QPoint(10, 10));
        QVERIFY(QTest::qWaitForWindowExposed(m->menu()));
        QCOMPARE(QFontInfo(m->menu()->font()).pointSizeF(), QFontInfo(w.font()).pointSizeF());
        m->menu()->hide();
        break;
      }
      settings_dock(w)->show();
      combo->showPopup();
      QTRY_VERIFY(combo->view()->isVisible());
      QCOMPARE(combo->view()->font().pointSizeF(), base * scale);
      combo->hidePopup();
      settle();
    }
  }

  // V_max's and V_min's labels are inside the canvas, not cut at its top and bottom.
  void voltageLimitLabelsLieInsideThePlot() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    w.run_until(30.0);
    for (const double scale : {1.0, 1.5, 2.0, 2.5}) {
      w.set_presentation("both", scale);
      settle();
      QwtPlot* plot = nullptr;
      for (std::size_t i = 0; i < w.plot_panel()->time_plot_count() && !plot; ++i)
        if (marker_labelled(w.plot_panel()->plot(int(i)), "V_max"))
          plot = w.plot_panel()->plot(int(i));
      QVERIFY(plot);
      const QRectF canvas = plot->canvas()->contentsRect();
      for (const QString& name : {QString("V_max"), QString("V_min")}) {
        const QRectF label = limit_label_rect(plot, marker_labelled(plot, name));
        QVERIFY2(canvas.contains(label), qPrintable(QString("%1 at %2: %3 in %4")
                                                        .arg(name)
                                                        .arg(scale)
                                                        .arg(text_of(label.toAlignedRect()),
                                                             text_of(canvas.toAlignedRect()))));
      }
    }
  }

  // A change near the live end is at the right, where the legend is: its label goes clear.
  void changeLabelsAreNotUnderTheLegend() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    for (const double at : {55.0, 58.5}) {
      w.run_until(at);
      QTest::qWait(1700);  // beyond ChangeLog's merge window: two markers, not one drag
      smarm::ControllerSettings c = w.scenario().controller;
      c.set("K", at == 55.0 ? 5.0 : 8.0);
      const int before = w.applied_changes();
      emit w.control_dock()->controller_changed(c);
      QVERIFY(w.applied_since(before));
    }
    w.run_until(60.0);
    for (const double scale : {1.0, 2.0}) {
      w.set_presentation("both", scale);
      settle();
      QwtPlot* angle = w.plot_panel()->plot(0);
      angle->replot();
      QApplication::processEvents();
      (void)angle->canvas()->grab();  // drawn, so the labels have their places
      const QRectF legend = legend_rect(angle);
      QVERIFY(!legend.isEmpty());
      int labels = 0;
      for (QwtPlotItem* item : angle->itemList(QwtPlotItem::Rtti_PlotMarker)) {
        const auto* line = dynamic_cast<const smarm::ui::ChangeLine*>(item);
        if (!line || line->label().isEmpty()) continue;
        ++labels;
        const QRectF r = line->label_rect();
        QVERIFY2(!r.isEmpty() && !r.intersects(legend),
                 qPrintable(QString("%1 at %2: %3, legend %4")
                                .arg(line->label().text())
                                .arg(scale)
                                .arg(text_of(r.toAlignedRect()), text_of(legend.toAlignedRect()))));
        QVERIFY(angle->canvas()->contentsRect().contains(r.toAlignedRect()));
      }
      QCOMPARE(labels, 2);  // two changes: a label each, on the angle plot
    }
  }

  // The readouts are covered by neither a part's name nor the colour bar, in Compare mode
  // (whose readouts reach down over the wire) too.
  void theReadoutsAreNeverCovered() {
    smarm::Scenario s = smarm::load_preset("compare-step");
    TestWindow w(s, {.size = k720p});
    QVERIFY(w.exposed());
    QTRY_VERIFY(w.comparing());
    w.run_until(15.0);
    for (const double scale : {1.0, 1.5, 2.0, 2.5}) {
      w.set_presentation("both", scale);
      settle();
      (void)w.arm_view()->grabFramebuffer();  // a paint lays the overlay out
      const auto& o = w.arm_view()->overlay();
      QVERIFY(!o.readouts.isEmpty());
      const QString where = QString("at %1: readouts %2, bar %3, view %4×%5")
                                .arg(scale)
                                .arg(text_of(o.readouts), text_of(o.colour_bar))
                                .arg(w.arm_view()->width())
                                .arg(w.arm_view()->height());
      QVERIFY2(!o.readouts.intersects(o.colour_bar), qPrintable(where));
      QVERIFY2(w.arm_view()->rect().contains(o.readouts), qPrintable(where));
      QVERIFY2(w.arm_view()->rect().contains(o.colour_bar), qPrintable(where));
      if (scale == 1.0) QVERIFY(o.labels.size() >= 4);
      for (const auto& [rect, text] : o.labels) {
        QVERIFY2(!rect.intersects(o.readouts) && !rect.intersects(o.colour_bar),
                 qPrintable(QString("%1 at %2: %3").arg(text).arg(scale).arg(text_of(rect))));
        QVERIFY2(w.arm_view()->rect().contains(rect), qPrintable(text));
        for (const auto& [banner, why] : o.banners) QVERIFY(!rect.intersects(banner));
      }
      for (const auto& [banner, why] : o.banners) {
        QVERIFY2(!banner.intersects(o.readouts) && !banner.intersects(o.colour_bar),
                 qPrintable(why + " " + where));
      }
    }
  }

  // The arm is never under its own readouts nor under a note: at every text size the link's
  // tip, at either end stop, is clear of both (at 200 % they once covered most of the arm).
  void theArmIsClearOfTheReadoutsAndNotes() {
    for (const char* preset : {"paper-tracking", "compare-step"}) {
      TestWindow w(preset, {.size = k720p});
      QVERIFY(w.exposed());
      if (std::string_view(preset) == "compare-step") QTRY_VERIFY(w.comparing());
      for (const double scale : {1.0, 1.5, 2.0, 2.5}) {
        w.set_presentation("both", scale);
        settle();
        smarm::ui::ArmState a = w.arm_view()->state();
        a.command_V = a.voltage_V + 5.0;  // a saturation note shown
        for (const double theta :
             {w.scenario().plant.theta_min_rad, w.scenario().plant.theta_max_rad}) {
          a.theta_deg = theta * 180.0 / M_PI;
          w.arm_view()->set_state(a);
          (void)w.arm_view()->grabFramebuffer();  // lays the overlay out, frames the camera
          (void)w.arm_view()->grabFramebuffer();  // drawn in the camera framed for it
          const auto& o = w.arm_view()->overlay();
          const auto tip = w.arm_view()->link_tip();
          QVERIFY(tip && !o.banners.empty());
          const QRectF ball(*tip - QPointF(6, 6), QSizeF(12, 12));
          QString where = QString("%1 at %2, θ %3°: tip %4,%5, readouts %6")
                              .arg(preset)
                              .arg(scale)
                              .arg(a.theta_deg)
                              .arg(tip->x())
                              .arg(tip->y())
                              .arg(text_of(o.readouts));
          QVERIFY2(!ball.intersects(QRectF(o.readouts)), qPrintable(where));
          for (const auto& [banner, why] : o.banners)
            QVERIFY2(!ball.intersects(QRectF(banner)), qPrintable(where + ", " + why));
        }
      }
    }
  }

  // "Projection of β̂": its hat is shown beside the β, not floating a line above it (where a
  // check box, which clips its text to one line, cut it off), at every text size: the text
  // drawn unclipped has no ink above the font's ascent, and the box on screen shows all of it.
  void aCheckBoxShowsTheHatOfBeta() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    QCheckBox* box =
        w.control_dock()->findChild<smarm::ui::ControllerEditor*>()->flag_box("projection");
    QVERIFY(box && box->text().contains(QString::fromUtf8("β")));
    auto dark_rows = [](const QImage& image) {
      const QImage g = image.convertToFormat(QImage::Format_Grayscale8);
      std::vector<int> n(static_cast<std::size_t>(g.height()), 0);
      for (int y = 0; y < g.height(); ++y) {
        const uchar* row = g.constScanLine(y);
        n[static_cast<std::size_t>(y)] =
            static_cast<int>(std::count_if(row, row + g.width(), [](uchar v) { return v < 140; }));
      }
      return n;
    };
    for (const double scale : {1.0, 2.0}) {
      w.set_presentation("both", scale);
      settle();
      const QFontMetrics m(box->font());
      const int baseline = m.height() + m.ascent();
      QImage alone(m.horizontalAdvance(box->text()) + 40, 3 * m.height(), QImage::Format_RGB32);
      alone.fill(Qt::white);
      {
        QPainter p(&alone);
        p.setFont(box->font());
        p.setPen(Qt::black);
        p.drawText(20, baseline, box->text());
      }
      const std::vector<int> rows = dark_rows(alone);
      int above = 0;
      for (int y = 0; y < baseline - m.ascent(); ++y) above += rows[static_cast<std::size_t>(y)];
      QVERIFY2(above == 0,
               qPrintable(QString("at %1: %2 dark px above the line").arg(scale).arg(above)));
      // As many lines of pixels with ink on screen as drawn alone: none cut off.
      auto inked = [](const std::vector<int>& r) {
        return std::count_if(r.begin(), r.end(), [](int v) { return v > 0; });
      };
      QStyleOptionButton opt;
      opt.initFrom(box);
      const QRect text_area = box->style()->subElementRect(QStyle::SE_CheckBoxContents, &opt, box);
      const auto shown = inked(dark_rows(box->grab().toImage().copy(text_area)));
      const auto expected = inked(rows);
      QVERIFY2(std::abs(shown - expected) <= 1,
               qPrintable(QString("at %1: ink on %2 lines of pixels on screen, %3 drawn alone")
                              .arg(scale)
                              .arg(shown)
                              .arg(expected)));
    }
  }

  // A lesson's title (larger) and the controls' notes (smaller) follow the text size too.
  void titlesAndNotesGrowWithTheText() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    const smarm::Lesson lesson = MainWindow::builtin_lessons().front();
    w.open_lesson(lesson);
    QLabel* title = nullptr;
    for (QLabel* l : w.lesson_panel()->findChildren<QLabel*>())
      if (l->text() == QString::fromStdString(lesson.title)) title = l;
    QLabel* note = nullptr;
    for (QLabel* l : w.control_dock()->findChildren<QLabel*>())
      if (l->text().startsWith("Off: the paper's rule")) note = l;
    QVERIFY(title && note);
    for (const double scale : {2.0, 1.5, 1.0}) {
      w.set_presentation("both", scale);
      settle();
      const double base = QApplication::font().pointSizeF();
      QCOMPARE(title->font().pointSizeF(), base * 1.1);
      QVERIFY(title->font().bold());
      QCOMPARE(note->font().pointSizeF(), base * 0.9);
    }
  }

  // At its end stop the link's tip is in the view, left of the colour bar.
  void theLinksTipIsNeverBehindTheColourBar() {
    for (const char* preset : {"paper-tracking", "compare-step"}) {
      TestWindow w(preset, {.size = k720p});
      QVERIFY(w.exposed());
      if (std::string_view(preset) == "compare-step") QTRY_VERIFY(w.comparing());
      for (const double scale : {1.0, 1.5, 2.0, 2.5}) {
        w.set_presentation("both", scale);
        settle();
        smarm::ui::ArmState a = w.arm_view()->state();
        a.theta_deg = w.scenario().plant.theta_max_rad * 180.0 / M_PI;
        w.arm_view()->set_state(a);
        (void)w.arm_view()->grabFramebuffer();
        const auto tip = w.arm_view()->link_tip();
        QVERIFY(tip);
        const QRect bar = w.arm_view()->overlay().colour_bar;
        // The tip's ball is 7 mm across its centre: some pixels at this size.
        QVERIFY2(tip->x() + 10 < bar.left() && tip->x() > 10 && tip->y() > 10 &&
                     tip->y() < w.arm_view()->height() - 10,
                 qPrintable(QString("%1 at %2: the tip at %3,%4, the bar from %5")
                                .arg(preset)
                                .arg(scale)
                                .arg(tip->x())
                                .arg(tip->y())
                                .arg(bar.left())));
      }
    }
  }

  // With a lesson open beside them, every control of the settings is whole on screen or
  // reached by scrolling its tab, at 100 % and at 200 % with the settings shown.
  void withALessonOpenEverySettingIsReachable() {
    TestWindow w("paper-tracking", {.size = k720p});
    QVERIFY(w.exposed());
    w.open_lesson(MainWindow::builtin_lessons().front());
    for (const double scale : {1.0, 2.0}) {
      w.set_presentation("both", scale);
      settle();
      QDockWidget* dock = settings_dock(w);
      if (!dock->isVisible()) view_menu_action(w, "Show settings")->trigger();  // F9
      settle();
      QVERIFY(dock->isVisible());
      QVERIFY(w.findChild<QDockWidget*>("lesson")->isVisible());
      auto* tabs = dock->findChild<QTabWidget*>();
      for (int t = 0; t < tabs->count(); ++t) {
        tabs->setCurrentIndex(t);
        settle();
        QWidget* page = tabs->currentWidget();
        // The tab itself is whole inside the dock.
        QVERIFY2(QRect(QPoint(), dock->size())
                     .contains(QRect(page->mapTo(dock, QPoint()), page->size())),
                 qPrintable(tabs->tabText(t)));
        const QList<QWidget*> controls = page->findChildren<QWidget*>();
        for (QWidget* c : controls) {
          if (!c->isVisibleTo(page) || !c->findChildren<QWidget*>().isEmpty()) continue;
          if (qobject_cast<QScrollBar*>(c) || !c->isEnabled()) continue;
          // Scrolled to, as a user would: by the scroll area or the table it is in.
          QAbstractScrollArea* area = nullptr;
          for (QWidget* p = c->parentWidget(); p && p != page->parentWidget();
               p = p->parentWidget()) {
            if (auto* a = qobject_cast<QAbstractScrollArea*>(p);
                a && a->viewport()->isAncestorOf(c)) {
              area = a;
              break;
            }
          }
          if (auto* scroll = qobject_cast<QScrollArea*>(area)) scroll->ensureWidgetVisible(c, 0, 0);
          if (auto* view = qobject_cast<QAbstractItemView*>(area)) {
            const QPoint in_view = c->mapTo(view->viewport(), QPoint(1, 1));
            const QModelIndex index = view->indexAt(in_view);
            if (index.isValid()) view->scrollTo(index);
          }
          QApplication::processEvents();
          const QRect on_screen(c->mapTo(page, QPoint()), c->size());
          QRect shown(QPoint(), page->size());
          if (area)
            shown &= QRect(area->viewport()->mapTo(page, QPoint()), area->viewport()->size());
          QVERIFY2(shown.contains(on_screen),
                   qPrintable(QString("%1 at %2 in %3: %4 of %5")
                                  .arg(name_of(c))
                                  .arg(scale)
                                  .arg(tabs->tabText(t))
                                  .arg(text_of(on_screen), text_of(shown))));
        }
      }
    }
  }
};

SMARM_WINDOW_TEST_MAIN(TextSizeTest)
#include "text_size_test.moc"
