// The figures of `smarm paper` as a reader or a class sees them (docs/paper.md): Fig. 4 numbers
// its cycles in a legend, and `--no-caption` leaves the caption band out (for slides), so the
// plots take its room. The images are read back as pixels.
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_renderer.h>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/plots/hysteresis_figure.hpp"

namespace {

// Runs `smarm ARGS`; fails the test on a non-zero exit.
bool run_smarm(const QStringList& args, QString* err) {
  QProcess p;
  p.start(SMARM_CLI, args);
  if (!p.waitForFinished(240000)) {
    *err = "smarm did not finish";
    return false;
  }
  *err = QString::fromUtf8(p.readAllStandardError());
  return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

// Where a figure's ink is: the lowest row drawn across most of the width (the frame under the
// plot's canvas), and the lowest row with anything on it.
struct Ink {
  int frame_row = -1;
  int last_row = -1;
};

Ink ink_of(const QImage& image) {
  Ink ink;
  for (int y = 0; y < image.height(); ++y) {
    int dark = 0;
    bool any = false;
    for (int x = 0; x < image.width(); ++x) {
      const int grey = qGray(image.pixel(x, y));
      if (grey < 160) ++dark;
      if (grey < 200) any = true;
    }
    if (dark > image.width() / 2) ink.frame_row = y;
    if (any) ink.last_row = y;
  }
  return ink;
}

}  // namespace

class PaperFiguresTest : public QObject {
  Q_OBJECT

 private slots:
  // The case: the cycles were shaded light to dark with nothing to say which is which.
  void figure4NumbersItsCyclesInALegend() {
    const smarm::Scenario s = smarm::load_preset("paper-hysteresis");
    const auto samples = smarm::Simulator(s).run_to_end();
    const smarm::ui::HysteresisFigure figure(samples, s, 450, 400);
    QCOMPARE(figure.cycles(), 4);
    QwtPlot* plot = figure.theta_voltage();
    const QwtPlotItemList legends = plot->itemList(QwtPlotItem::Rtti_PlotLegend);
    QCOMPARE(legends.size(), 1);
    auto* legend = static_cast<QwtPlotLegendItem*>(legends.front());
    QVERIFY(legend->isVisible());
    // Drawn, so that the legend lays its entries out.
    QImage image(450, 400, QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
      QPainter p(&image);
      QwtPlotRenderer().render(plot, &p, QRectF(0, 0, 450, 400));
    }
    QStringList entries;
    std::vector<QColor> colours;
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve)) {
      if (!item->testItemAttribute(QwtPlotItem::Legend)) continue;
      QVERIFY2(!legend->legendGeometries(item).isEmpty(), qPrintable(item->title().text()));
      entries << item->title().text();
      colours.push_back(static_cast<QwtPlotCurve*>(item)->pen().color());
    }
    QCOMPARE(entries, (QStringList{"cycle 1", "cycle 2", "cycle 3", "cycle 4"}));
    // Light to dark, as the caption says: each entry's colour darker than the one before.
    for (std::size_t i = 1; i < colours.size(); ++i) {
      QVERIFY(colours[i].lightness() < colours[i - 1].lightness());
    }
  }

  // The case: every PNG carried its caption, which a slide says itself.
  void noCaptionLeavesTheCaptionBandOut() {
    QTemporaryDir dir;
    QString err;
    const QString with = dir.filePath("with");
    const QString without = dir.filePath("without");
    QVERIFY2(run_smarm({"paper", with, "--size", "900x600"}, &err), qPrintable(err));
    QVERIFY2(run_smarm({"paper", without, "--size", "900x600", "--no-caption"}, &err),
             qPrintable(err));
    for (const char* name : {"fig4-hysteresis", "fig5-tracking", "fig6-voltage"}) {
      const QImage a(with + "/" + name + ".png");
      const QImage b(without + "/" + name + ".png");
      QCOMPARE(a.size(), QSize(900, 600));
      QCOMPARE(b.size(), QSize(900, 600));
      const Ink captioned = ink_of(a);
      const Ink bare = ink_of(b);
      QVERIFY2(captioned.frame_row > 0 && bare.frame_row > 0, name);
      // Under the plot's frame: its numbers and the axis title, and with a caption three
      // lines or more of text below them.
      const int under_captioned = captioned.last_row - captioned.frame_row;
      const int under_bare = bare.last_row - bare.frame_row;
      QVERIFY2(under_captioned > under_bare + 40,
               qPrintable(QString("%1: %2 px under the frame with a caption, %3 without")
                              .arg(name)
                              .arg(under_captioned)
                              .arg(under_bare)));
      // The plots take the band's room, down to the image's foot.
      QVERIFY2(bare.frame_row > captioned.frame_row + 40,
               qPrintable(QString("%1: frame at %2 with a caption, %3 without")
                              .arg(name)
                              .arg(captioned.frame_row)
                              .arg(bare.frame_row)));
      QVERIFY2(bare.last_row > 600 - 40, qPrintable(QString::number(bare.last_row)));
    }
  }
};

SMARM_WINDOW_TEST_MAIN(PaperFiguresTest)
#include "paper_figures_test.moc"
