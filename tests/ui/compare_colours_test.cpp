// Compare mode in front of a class (docs/model.md §4.5), under Xvfb: each controller keeps its
// colour for as long as it is compared (removing another recolours nothing; the colours are
// saved, opened and undone with the scenario), is named as an audience reads it ("PID 2", not
// "pid_2") in the table's headers, the legends, the 3D view and an exported figure, and no
// controller's colour is a zone's or a band's; every axis ranges over every run it draws.
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>
#include <QGroupBox>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>

#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/plots/figure.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/plots/plot_specs.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/window/main_window.hpp"

using smarm::ui::comparison_colour;
using smarm::ui::MainWindow;

namespace {

// The pen colour of the angle plot's curve titled `title` ("θ, PID 2"), or an invalid colour.
QColor curve_colour(const MainWindow& w, const QString& title) {
  for (QwtPlotItem* item : w.plot_panel()->plot(0)->itemList(QwtPlotItem::Rtti_PlotCurve)) {
    auto* curve = static_cast<QwtPlotCurve*>(item);
    if (curve->title().text() == title) return curve->pen().color();
  }
  return {};
}

QStringList curve_titles(const MainWindow& w) {
  QStringList titles;
  for (QwtPlotItem* item : w.plot_panel()->plot(0)->itemList(QwtPlotItem::Rtti_PlotCurve)) {
    titles << item->title().text();
  }
  return titles;
}

// The table's column headers as read (a long name takes two lines there), and their colours.
QStringList headers(const MainWindow& w) {
  QStringList out;
  QTableWidget* t = w.compare_dock()->metrics_table();
  for (int c = 0; c < t->columnCount(); ++c) {
    out << t->horizontalHeaderItem(c)->text().replace('\n', ' ');
  }
  return out;
}
QColor header_colour(const MainWindow& w, int column) {
  return w.compare_dock()->metrics_table()->horizontalHeaderItem(column)->foreground().color();
}

// adaptive, pid, sliding_mode, pid: the list, whose colours moved when the first PID
// went.
smarm::Scenario four_controllers() {
  smarm::Scenario s = smarm::load_preset("compare-step");
  smarm::ControllerSettings weak = smarm::default_controller_settings("pid");
  weak.set("Kp", 10.0);
  s.compare.push_back(weak);
  return s;
}

// CIE L*a*b* of an sRGB colour (D65), for distances as the eye judges them.
std::array<double, 3> lab(double r, double g, double b) {
  auto linear = [](double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  r = linear(r);
  g = linear(g);
  b = linear(b);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) {
    return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
  };
  return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

// The colour as drawn on the plots' white: a translucent zone is its blend with white.
std::array<double, 3> on_white(const QColor& c) {
  const double a = c.alphaF();
  auto blend = [a](double v) { return a * v + (1.0 - a); };
  return {blend(c.redF()), blend(c.greenF()), blend(c.blueF())};
}

// Machado, Oliveira and Fernandes (2009), severity 1: what a viewer with protanopia,
// deuteranopia or tritanopia sees, in linear RGB.
constexpr double kCvd[3][3][3] = {{{0.152286, 1.052583, -0.204868},
                                   {0.114503, 0.786281, 0.099216},
                                   {-0.003882, -0.048116, 1.051998}},
                                  {{0.367322, 0.860646, -0.227968},
                                   {0.280085, 0.672501, 0.047413},
                                   {-0.011820, 0.042940, 0.968881}},
                                  {{1.255528, -0.076749, -0.178779},
                                   {-0.078411, 0.930809, 0.147602},
                                   {0.004733, 0.691367, 0.303900}}};

std::array<double, 3> as_seen(std::array<double, 3> rgb, int deficiency) {
  if (deficiency < 0) return rgb;
  auto linear = [](double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  auto encoded = [](double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  };
  const std::array<double, 3> l = {linear(rgb[0]), linear(rgb[1]), linear(rgb[2])};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    double v = 0.0;
    for (int j = 0; j < 3; ++j) v += kCvd[deficiency][i][j] * l[static_cast<std::size_t>(j)];
    out[static_cast<std::size_t>(i)] = encoded(v);
  }
  return out;
}

double delta_e(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const auto p = lab(a[0], a[1], a[2]);
  const auto q = lab(b[0], b[1], b[2]);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

std::array<double, 3> rgb(const QColor& c) { return {c.redF(), c.greenF(), c.blueF()}; }

}  // namespace

class CompareColoursTest : public QObject {
  Q_OBJECT

 private slots:
  // The case: removing controller 2 turned the sliding mode from green to red and the
  // second PID from purple to green.
  void removingAControllerRecoloursNoOther() {
    MainWindow w(four_controllers(), false);
    w.show();
    QTRY_VERIFY_WITH_TIMEOUT(w.comparing(), 5000);
    QCOMPARE(w.scenario().compare.size(), std::size_t{4});
    w.run_until(2.0);
    const QColor adaptive = curve_colour(w, "θ, Adaptive");
    const QColor sliding = curve_colour(w, "θ, Sliding mode");
    const QColor second_pid = curve_colour(w, "θ, PID 2");
    QVERIFY2(adaptive.isValid() && sliding.isValid() && second_pid.isValid(),
             qPrintable(curve_titles(w).join(" | ")));
    QVERIFY(curve_colour(w, "θ, PID 1").isValid());
    QVERIFY(sliding != second_pid && adaptive != sliding && adaptive != second_pid);
    QCOMPARE(header_colour(w, 2), sliding);
    QCOMPARE(header_colour(w, 3), second_pid);
    const QColor first_pid = header_colour(w, 1);

    w.compare_dock()->remove_button(1)->click();  // the first PID goes
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{3});
    w.run_until(2.0);
    // Every other run keeps its colour: on the plot, in the table, as an arm.
    QCOMPARE(curve_colour(w, "θ, Adaptive"), adaptive);
    QCOMPARE(curve_colour(w, "θ, Sliding mode"), sliding);
    QCOMPARE(curve_colour(w, "θ, PID"), second_pid);  // alone now, it drops its number
    QVERIFY(!curve_colour(w, "θ, PID 1").isValid());
    QCOMPARE(headers(w), (QStringList{"Adaptive", "Sliding mode", "PID"}));
    QCOMPARE(header_colour(w, 0), adaptive);
    QCOMPARE(header_colour(w, 1), sliding);
    QCOMPARE(header_colour(w, 2), second_pid);
    const smarm::ui::ArmState& arm = w.arm_view()->state();
    QCOMPARE(arm.own_colour, adaptive);
    QCOMPARE(arm.compared.size(), std::size_t{2});
    QCOMPARE(arm.compared[0].colour, sliding);
    QCOMPARE(arm.compared[1].colour, second_pid);

    // A controller added takes the colour that came free, not one in use.
    w.compare_dock()->add_button()->click();
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{4});
    QCOMPARE(header_colour(w, 3), first_pid);
    QCOMPARE(header_colour(w, 1), sliding);
    QCOMPARE(header_colour(w, 2), second_pid);
  }

  void namesReachTheAudienceWhereverItLooks() {
    MainWindow w(four_controllers(), false);
    w.show();
    QTRY_VERIFY_WITH_TIMEOUT(w.comparing(), 5000);
    w.run_until(2.0);
    // The table: a column each, headed by its name in its colour (not "1 2 3 4").
    QCOMPARE(headers(w), (QStringList{"Adaptive", "PID 1", "Sliding mode", "PID 2"}));
    for (int c = 0; c < 4; ++c) QCOMPARE(header_colour(w, c), comparison_colour(c));
    // The rows above it name each controller in its colour too.
    QStringList boxes;
    for (QGroupBox* box : w.compare_dock()->findChildren<QGroupBox*>()) boxes << box->title();
    for (const char* name :
         {"Adaptive (blue)", "PID 1 (green)", "Sliding mode (pink)", "PID 2 (black)"}) {
      QVERIFY2(std::any_of(boxes.begin(), boxes.end(),
                           [&](const QString& t) { return t.startsWith(name); }),
               qPrintable(boxes.join(" | ")));
    }
    // The legend names every run so; no machine name reaches it.
    const QStringList titles = curve_titles(w);
    for (const char* t : {"θ, Adaptive", "θ, PID 1", "θ, Sliding mode", "θ, PID 2"}) {
      QVERIFY2(titles.contains(t), qPrintable(titles.join(" | ")));
    }
    for (const QString& t : titles)
      QVERIFY2(!t.contains('_') || t.startsWith("θ_d"), qPrintable(t));
    // The 3D view's readout lines.
    const smarm::ui::ArmState& arm = w.arm_view()->state();
    QCOMPARE(arm.own_name, QString("Adaptive"));
    QCOMPARE(arm.compared.size(), std::size_t{3});
    QCOMPARE(arm.compared[0].name, QString("PID 1"));
    QCOMPARE(arm.compared[1].name, QString("Sliding mode"));
    QCOMPARE(arm.compared[2].name, QString("PID 2"));
    // An exported figure's legend and caption; the CSV keeps the machine names.
    QTemporaryDir dir;
    QString error;
    const QString svg = dir.filePath("compare.svg");
    QVERIFY2(w.export_run_figure(svg, smarm::ui::FigureOptions{}, &error), qPrintable(error));
    std::ifstream in(svg.toStdString());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* name : {"Sliding mode", "PID 2", "Adaptive"}) {
      QVERIFY2(text.find(name) != std::string::npos, name);
    }
    QVERIFY(text.find("sliding_mode") == std::string::npos);
    QVERIFY(text.find("pid_2") == std::string::npos);
    const QString csv = dir.filePath("compare.csv");
    QVERIFY2(w.export_csv(csv, false, &error), qPrintable(error));
    std::ifstream csv_in(csv.toStdString());
    std::string header;
    std::getline(csv_in, header);
    QVERIFY2(header.find("pid_2.theta_deg") != std::string::npos, header.c_str());
    QVERIFY2(header.find("sliding_mode.theta_deg") != std::string::npos, header.c_str());
  }

  void coloursAreSavedOpenedAndUndoneWithTheScenario() {
    QTemporaryDir dir;
    const QString path = dir.filePath("three.json");
    MainWindow w(four_controllers(), false);
    w.show();
    QTRY_VERIFY_WITH_TIMEOUT(w.comparing(), 5000);
    w.compare_dock()->remove_button(1)->click();
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{3});
    QCOMPARE(w.scenario().compare_colours, (std::vector<int>{0, 2, 3}));
    QString error;
    QVERIFY2(w.save_scenario(path, &error), qPrintable(error));
    QCOMPARE(smarm::load_scenario_file(path.toStdString()).compare_colours,
             (std::vector<int>{0, 2, 3}));
    {
      MainWindow again(smarm::load_preset("step"), false);
      again.show();
      QVERIFY2(again.open_scenario(path, &error), qPrintable(error));
      QTRY_VERIFY(again.comparing());
      QCOMPARE(again.compare_dock()->colours(), (std::vector<int>{0, 2, 3}));
      QCOMPARE(curve_colour(again, "θ, Sliding mode"), comparison_colour(2));
      QCOMPARE(curve_colour(again, "θ, PID"), comparison_colour(3));
    }
    w.undo();  // the first PID comes back, in its colour
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{4});
    QCOMPARE(w.scenario().compare_colours, (std::vector<int>{0, 1, 2, 3}));
    QTRY_COMPARE(curve_colour(w, "θ, PID 1"), comparison_colour(1));
    w.redo();
    QTRY_COMPARE(w.scenario().compare.size(), std::size_t{3});
    QCOMPARE(w.compare_dock()->colours(), (std::vector<int>{0, 2, 3}));
  }

  // No controller's colour is one a zone, a band or a mark is drawn in, nor the reference's,
  // by the distance the eye judges (CIE ΔE*ab, 2.3 a just-noticeable difference, 20 and more
  // clearly another colour); and the controllers' colours stay apart for colour-blind viewers.
  void thePaletteIsClearOfEveryMarkAndTellsApartForColourBlindViewers() {
    std::vector<std::pair<QString, QColor>> marks;
    int m = 0;
    for (smarm::ui::Mark mark : smarm::ui::kMarks) {
      marks.emplace_back(QString("mark %1").arg(m++), smarm::ui::mark_colour(mark));
    }
    for (const smarm::ui::PlotSpec& spec : smarm::ui::time_plot_specs()) {
      for (std::size_t i = 1; i < spec.curves.size(); ++i) {  // θ_d: not a run's curve
        marks.emplace_back(spec.curves[i].legend, spec.curves[i].colour);
      }
    }
    QVERIFY(marks.size() >= 10);
    for (int slot = 0; slot < smarm::kCompareColours; ++slot) {
      const QColor c = comparison_colour(slot);
      for (const auto& [what, colour] : marks) {
        const double opaque = delta_e(rgb(c), rgb(colour));
        const double drawn = delta_e(rgb(c), on_white(colour));
        QVERIFY2(
            std::min(opaque, drawn) > 30.0,
            qPrintable(
                QString("%1 is %2 from %3").arg(c.name()).arg(std::min(opaque, drawn)).arg(what)));
      }
      for (int other = 0; other < slot; ++other) {
        for (int cvd = -1; cvd < 3; ++cvd) {
          const double d =
              delta_e(as_seen(rgb(c), cvd), as_seen(rgb(comparison_colour(other)), cvd));
          QVERIFY2(d > (cvd < 0 ? 40.0 : 15.0),
                   qPrintable(QString("%1 and %2: %3 (deficiency %4)")
                                  .arg(c.name(), comparison_colour(other).name())
                                  .arg(d)
                                  .arg(cvd)));
        }
      }
    }
    // Each colour's name for captions is its own.
    QSet<QString> names;
    for (int slot = 0; slot < smarm::kCompareColours; ++slot)
      names << smarm::ui::comparison_colour_name(slot);
    QCOMPARE(names.size(), smarm::kCompareColours);
  }

  // The case: with a cool controller first, the temperature axis stopped at 200 °C
  // and cut the others' 350 °C start-ups off.
  void everyAxisRangesOverEveryRunItDraws() {
    smarm::Scenario s = smarm::load_preset("compare-tracking");
    std::swap(s.compare[0], s.compare[1]);  // the PID first
    s.controller = s.compare[0];
    MainWindow w(s, false);
    w.show();
    QTRY_VERIFY_WITH_TIMEOUT(w.comparing(), 5000);
    w.run_until(6.0);  // the others' start-ups are past 300 °C; the PID's peak is behind it
    std::vector<const smarm::RunHistory*> runs = {&w.history()};
    for (std::size_t i = 0; i + 1 < w.scenario().compare.size(); ++i) {
      runs.push_back(&w.compared_history(i));
    }
    const auto& specs = smarm::ui::time_plot_specs();
    double own_peak = 0.0;
    double peak = 0.0;
    for (std::size_t p = 0; p < specs.size(); ++p) {
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      const auto member = smarm::ui::curve_member(specs[p].curves.front());
      for (const smarm::RunHistory* h : runs) {
        for (const smarm::Sample& x : h->samples()) {
          lo = std::min(lo, x.*member);
          hi = std::max(hi, x.*member);
          if (specs[p].y_range == smarm::ui::YRange::temperature) {
            peak = std::max(peak, x.temperature_C);
            if (h == runs.front()) own_peak = std::max(own_peak, x.temperature_C);
          }
        }
      }
      const QwtScaleDiv& axis =
          w.plot_panel()->plot(static_cast<int>(p))->axisScaleDiv(QwtPlot::yLeft);
      QVERIFY2(axis.lowerBound() <= lo && axis.upperBound() >= hi,
               qPrintable(QString("%1: axis %2 … %3, runs %4 … %5")
                              .arg(specs[p].name)
                              .arg(axis.lowerBound())
                              .arg(axis.upperBound())
                              .arg(lo)
                              .arg(hi)));
    }
    // The case the test is about: the own run cool, the others hot.
    QVERIFY2(own_peak < 200.0 && peak > 300.0,
             qPrintable(QString("own %1 °C, all %2 °C").arg(own_peak).arg(peak)));
  }
};

SMARM_WINDOW_TEST_MAIN(CompareColoursTest)
#include "compare_colours_test.moc"
