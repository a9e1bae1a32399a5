#include "ui/figure.hpp"

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <QBuffer>
#include <QFileInfo>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <stdexcept>

#include "core/file_io.hpp"
#include "ui/run_history.hpp"

namespace smarm::ui {
namespace {

constexpr double kMmPerInch = 25.4;

// Draws the title and the chosen plots into `target` (device pixels of the painter).
void paint_figure(QPainter& p, const PlotPanel& panel, const QString& title, const QRectF& target,
                  const FigureOptions& o) {
  p.fillRect(target, Qt::white);
  QFont f = p.font();
  f.setPointSizeF(11.0);
  f.setBold(true);
  p.setFont(f);
  const double title_h = title.isEmpty() ? 0.0 : 0.06 * target.height();
  if (!title.isEmpty()) {
    p.setPen(Qt::black);
    p.drawText(
        QRectF(target.left() + 0.03 * target.width(), target.top(), 0.94 * target.width(), title_h),
        Qt::AlignCenter | Qt::TextWordWrap, title);
  }
  std::vector<int> plots;
  if (o.only) {
    plots.push_back(*o.only);
  } else {
    for (std::size_t i = 0; i < panel.time_plot_count(); ++i) plots.push_back(static_cast<int>(i));
  }
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground, false);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
  const double h = (target.height() - title_h) / static_cast<double>(plots.size());
  for (std::size_t i = 0; i < plots.size(); ++i) {
    QwtPlot* plot = panel.plot(plots[i]);
    // Every stacked plot shows its time axis in a figure, with its title on the last.
    plot->enableAxis(QwtPlot::xBottom, true);
    renderer.render(plot, &p,
                    QRectF(target.left(), target.top() + title_h + h * i, target.width(), h));
  }
}

QString default_title(const Scenario& s) {
  QString t = QString::fromStdString(s.name);
  if (!s.description.empty()) t += " — " + QString::fromStdString(s.description);
  return t;
}

}  // namespace

QImage render_panel_image(const PlotPanel& panel, const QString& title, const FigureOptions& o) {
  QImage image(o.width_px, o.height_px, QImage::Format_ARGB32);
  const int dpm = static_cast<int>(o.dpi / kMmPerInch * 1000.0);
  image.setDotsPerMeterX(dpm);
  image.setDotsPerMeterY(dpm);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  paint_figure(p, panel, title, QRectF(0, 0, o.width_px, o.height_px), o);
  return image;
}

QByteArray render_panel_figure(const PlotPanel& panel, const QString& title, FigureFormat format,
                               const FigureOptions& o) {
  QByteArray bytes;
  QBuffer out(&bytes);
  out.open(QIODevice::WriteOnly);
  switch (format) {
    case FigureFormat::png:
      if (!render_panel_image(panel, title, o).save(&out, "PNG")) {
        throw std::runtime_error("cannot encode the PNG image");
      }
      break;
    case FigureFormat::svg: {
      QSvgGenerator svg;
      svg.setOutputDevice(&out);
      svg.setSize(QSize(o.width_px, o.height_px));
      svg.setViewBox(QRect(0, 0, o.width_px, o.height_px));
      svg.setResolution(static_cast<int>(o.dpi));
      svg.setTitle(title);
      svg.setDescription("SMArm Workbench figure");
      QPainter p;
      if (!p.begin(&svg)) throw std::runtime_error("cannot draw the SVG figure");
      paint_figure(p, panel, title, QRectF(0, 0, o.width_px, o.height_px), o);
      p.end();
      break;
    }
    case FigureFormat::pdf: {
      QPdfWriter pdf(&out);
      pdf.setResolution(static_cast<int>(o.dpi));
      pdf.setPageSize(
          QPageSize(QSizeF(o.width_px / o.dpi * kMmPerInch, o.height_px / o.dpi * kMmPerInch),
                    QPageSize::Millimeter));
      pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
      pdf.setTitle(title);
      pdf.setCreator("SMArm Workbench");
      QPainter p;
      if (!p.begin(&pdf)) throw std::runtime_error("cannot draw the PDF figure");
      paint_figure(p, panel, title, QRectF(0, 0, pdf.width(), pdf.height()), o);
      p.end();
      break;
    }
  }
  if (bytes.isEmpty()) throw std::runtime_error("the figure came out empty");
  return bytes;
}

void write_panel_figure(const PlotPanel& panel, const QString& title, const QString& path,
                        const FigureOptions& o) {
  const auto format = figure_format_for(path.toStdString());
  const std::string where = path.toStdString();
  if (!format) {
    throw std::runtime_error(where + ": unknown figure format '." +
                             QFileInfo(path).suffix().toStdString() + "' (use .png, .svg or .pdf)");
  }
  AtomicFile file(where);  // before the drawing: a path that cannot be written fails first
  QByteArray bytes;
  try {
    bytes = render_panel_figure(panel, title, *format, o);
  } catch (const std::exception& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
  file.write(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  file.commit();
}

QByteArray render_figure(const std::vector<Sample>& samples, const Scenario& scenario,
                         FigureFormat format, const FigureOptions& o) {
  RunHistory history;
  history.append(samples);
  PlotPanel panel(&history);
  panel.resize(o.width_px, o.height_px);
  panel.set_scenario(scenario);
  panel.set_whole_run(true);
  panel.refresh();
  return render_panel_figure(panel, o.title.isEmpty() ? default_title(scenario) : o.title, format,
                             o);
}

}  // namespace smarm::ui
