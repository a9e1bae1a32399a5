#include "ui/plots/figure.hpp"

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <QBuffer>
#include <QFileInfo>
#include <QPainter>
#include <QPdfWriter>
#include <QStringList>
#include <QSvgGenerator>
#include <functional>
#include <memory>
#include <stdexcept>

#include "core/base/file_io.hpp"
#include "core/sim/run_history.hpp"
#include "ui/plots/hysteresis_figure.hpp"
#include "ui/plots/plot_specs.hpp"

namespace smarm::ui {
namespace {

constexpr double kMmPerInch = 25.4;

void render_plot(QwtPlot* plot, QPainter& p, const QRectF& r) {
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground, false);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
  renderer.render(plot, &p, r);
}

// The title band on top and the caption band at the bottom; returns what is left between.
QRectF paint_frame(QPainter& p, const QRectF& target, const QString& title,
                   const QString& caption) {
  p.fillRect(target, Qt::white);
  QFont f = p.font();
  f.setPointSizeF(11.0);
  f.setBold(true);
  p.setFont(f);
  double title_h = 0.0;
  if (!title.isEmpty()) {
    const QRectF area(target.left() + 0.03 * target.width(), target.top(), 0.94 * target.width(),
                      target.height());
    title_h = p.boundingRect(area, Qt::AlignCenter | Qt::TextWordWrap, title).height() +
              0.015 * target.height() + 6.0;
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), target.top(), area.width(), title_h),
               Qt::AlignCenter | Qt::TextWordWrap, title);
  }
  double caption_h = 0.0;
  if (!caption.isEmpty()) {
    QFont cf = p.font();
    cf.setBold(false);
    cf.setPointSizeF(9.0);
    p.setFont(cf);
    const QRectF area(target.left() + 0.04 * target.width(), 0, 0.92 * target.width(),
                      target.height());
    const QRectF needed = p.boundingRect(area, Qt::AlignLeft | Qt::TextWordWrap, caption);
    caption_h = needed.height() + 0.02 * target.height();
    p.setPen(QColor(40, 40, 40));
    p.drawText(QRectF(area.left(), target.bottom() - caption_h, area.width(), caption_h),
               Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, caption);
  }
  return QRectF(target.left(), target.top() + title_h, target.width(),
                target.height() - title_h - caption_h);
}

// The time plots of a panel (or one of them) stacked in `r`.
void paint_time_plots(QPainter& p, const PlotPanel& panel, const QRectF& r,
                      const std::optional<int>& only) {
  std::vector<int> plots;
  if (only) {
    plots.push_back(*only);
  } else {
    for (std::size_t i = 0; i < panel.time_plot_count(); ++i) plots.push_back(static_cast<int>(i));
  }
  const double h = r.height() / static_cast<double>(plots.size());
  for (std::size_t i = 0; i < plots.size(); ++i) {
    QwtPlot* plot = panel.plot(plots[i]);
    // Every stacked plot shows its time axis in a figure, and a plot alone its title too.
    plot->enableAxis(QwtPlot::xBottom, true);
    const QwtText before = plot->axisTitle(QwtPlot::xBottom);
    if (plots.size() == 1 && before.isEmpty()) {
      QwtText t("time (s)");
      QFont f = plot->axisFont(QwtPlot::xBottom);
      f.setPointSizeF(9.0);
      t.setFont(f);
      plot->setAxisTitle(QwtPlot::xBottom, t);
    }
    render_plot(plot, p, QRectF(r.left(), r.top() + h * i, r.width(), h));
    plot->setAxisTitle(QwtPlot::xBottom, before);
  }
}

// The two loops side by side when the area is wide, one above the other when it is tall.
void paint_loops(QPainter& p, const HysteresisFigure& loops, const QRectF& r) {
  if (r.width() >= r.height()) {
    render_plot(loops.theta_voltage(), p, QRectF(r.left(), r.top(), r.width() / 2, r.height()));
    render_plot(loops.xi_temperature(), p,
                QRectF(r.left() + r.width() / 2, r.top(), r.width() / 2, r.height()));
  } else {
    render_plot(loops.theta_voltage(), p, QRectF(r.left(), r.top(), r.width(), r.height() / 2));
    render_plot(loops.xi_temperature(), p,
                QRectF(r.left(), r.top() + r.height() / 2, r.width(), r.height() / 2));
  }
}

using Painter = std::function<void(QPainter&, const QRectF&)>;

// A white picture of the options' size, with their resolution recorded.
QImage blank_image(const FigureOptions& o) {
  QImage image(o.width_px, o.height_px, QImage::Format_ARGB32);
  const int dpm = static_cast<int>(o.dpi / kMmPerInch * 1000.0);
  image.setDotsPerMeterX(dpm);
  image.setDotsPerMeterY(dpm);
  image.fill(Qt::white);
  return image;
}

QByteArray encode(FigureFormat format, const FigureOptions& o, const QString& title,
                  const Painter& paint) {
  QByteArray bytes;
  QBuffer out(&bytes);
  out.open(QIODevice::WriteOnly);
  switch (format) {
    case FigureFormat::png: {
      QImage image = blank_image(o);
      {
        QPainter p(&image);
        p.setRenderHint(QPainter::Antialiasing);
        paint(p, QRectF(0, 0, o.width_px, o.height_px));
      }
      if (!image.save(&out, "PNG")) throw std::runtime_error("cannot encode the PNG image");
      break;
    }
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
      paint(p, QRectF(0, 0, o.width_px, o.height_px));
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
      paint(p, QRectF(0, 0, pdf.width(), pdf.height()));
      p.end();
      break;
    }
  }
  if (bytes.isEmpty()) throw std::runtime_error("the figure came out empty");
  return bytes;
}

}  // namespace

QByteArray encode_figure(FigureFormat format, const FigureOptions& options, const QString& title,
                         const std::function<void(QPainter&, const QRectF&)>& paint) {
  return encode(format, options, title, paint);
}

QRectF paint_figure_frame(QPainter& p, const QRectF& target, const QString& title,
                          const QString& caption) {
  return paint_frame(p, target, title, caption);
}

QString default_title(const Scenario& s) {
  QString t = QString::fromStdString(s.name);
  if (!s.description.empty()) t += " — " + QString::fromStdString(s.description);
  return t;
}

QImage render_panel_image(const PlotPanel& panel, const QString& title, const FigureOptions& o) {
  QImage image = blank_image(o);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF body = paint_frame(p, QRectF(0, 0, o.width_px, o.height_px), title, o.caption);
  if (o.only && *o.only == PlotPanel::kXYPlot) {
    render_plot(panel.plot(PlotPanel::kXYPlot), p, body);
  } else {
    paint_time_plots(p, panel, body, o.only);
  }
  return image;
}

QByteArray render_panel_figure(const PlotPanel& panel, const QString& title, FigureFormat format,
                               const FigureOptions& o) {
  return encode(format, o, title, [&](QPainter& p, const QRectF& target) {
    const QRectF body = paint_frame(p, target, title, o.caption);
    if (o.only && *o.only == PlotPanel::kXYPlot) {
      render_plot(panel.plot(PlotPanel::kXYPlot), p, body);
    } else {
      paint_time_plots(p, panel, body, o.only);
    }
  });
}

void write_encoded(const QString& path, const std::function<QByteArray(FigureFormat)>& render) {
  const auto format = figure_format_for(path.toStdString());
  const std::string where = path.toStdString();
  if (!format) {
    throw std::runtime_error(where + ": unknown figure format '." +
                             QFileInfo(path).suffix().toStdString() + "' (use .png, .svg or .pdf)");
  }
  AtomicFile file(where);  // before the drawing: a path that cannot be written fails first
  QByteArray bytes;
  try {
    bytes = render(*format);
  } catch (const std::exception& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
  file.write(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  file.commit();
}

void write_panel_figure(PlotPanel& panel, const QString& title, const QString& path,
                        const FigureOptions& o) {
  struct ScreenAfter {
    PlotPanel& panel;
    ~ScreenAfter() {
      try {
        panel.set_figure_resolution(false);
      } catch (...) {  // not while another exception unwinds; the next refresh redoes it
      }
    }
  } screen_after{panel};
  panel.set_figure_resolution(true);
  write_encoded(path, [&](FigureFormat f) { return render_panel_figure(panel, title, f, o); });
}

QByteArray render_figure(const std::vector<Sample>& samples, const Scenario& scenario,
                         FigureFormat format, const FigureOptions& o) {
  RunHistory history;
  history.append(samples);
  PlotPanel panel(&history);
  panel.resize(o.width_px, o.height_px);
  panel.set_scenario(scenario);
  panel.set_markers(o.markers);
  panel.set_whole_run(true);
  panel.set_figure_resolution(true);
  const QString title = o.title.isEmpty() ? default_title(scenario) : o.title;
  if (o.only || o.layout == FigureLayout::stacked) {
    return render_panel_figure(panel, title, format, o);
  }
  // The loops are shaped for about the size they are drawn at.
  const bool both = o.layout == FigureLayout::both;
  const int loops_h = both ? static_cast<int>(0.38 * o.height_px) : o.height_px;
  const bool wide = o.width_px >= loops_h;
  const HysteresisFigure loops(samples, scenario, wide ? o.width_px / 2 : o.width_px,
                               wide ? loops_h : loops_h / 2);
  return encode(format, o, title, [&](QPainter& p, const QRectF& target) {
    const QRectF body = paint_frame(p, target, title, o.caption);
    if (!both) {
      paint_loops(p, loops, body);
      return;
    }
    const double split = 0.62 * body.height();
    paint_time_plots(p, panel, QRectF(body.left(), body.top(), body.width(), split), {});
    paint_loops(p, loops,
                QRectF(body.left(), body.top() + split, body.width(), body.height() - split));
  });
}

QString comparison_caption(const std::vector<QString>& names, const std::vector<int>& colours) {
  QStringList parts;
  for (std::size_t i = 0; i < names.size() && i < colours.size(); ++i) {
    parts << names[i] + " " + comparison_colour_name(colours[i]);
  }
  return "The same plant and reference; each controller in its colour: " + parts.join(", ") +
         ". θ_d dashed orange.";
}

QByteArray render_comparison_figure(const std::vector<std::vector<Sample>>& runs,
                                    const std::vector<QString>& names,
                                    const std::vector<int>& colours, const Scenario& scenario,
                                    FigureFormat format, const FigureOptions& o) {
  if (runs.empty() || runs.size() != names.size() || runs.size() != colours.size()) {
    throw std::runtime_error("a comparison figure needs a name and a colour for each run");
  }
  std::vector<std::shared_ptr<RunHistory>> histories;
  for (const auto& r : runs) {
    auto h = std::make_shared<RunHistory>();
    h->append(r);
    histories.push_back(h);
  }
  PlotPanel panel(histories.front().get());
  panel.resize(o.width_px, o.height_px);
  panel.set_scenario(scenario);
  panel.set_markers(o.markers);
  panel.set_whole_run(true);
  std::vector<PlotPanel::ComparedTrace> others;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    others.push_back({histories[i], names[i], comparison_colour(colours[i])});
  }
  panel.set_compared(names.front(), comparison_colour(colours.front()), others);
  panel.set_figure_resolution(true);
  FigureOptions with = o;
  if (o.no_caption) {
    with.caption.clear();
  } else if (o.caption.isEmpty()) {
    with.caption = comparison_caption(names, colours);
  }
  const QString title = o.title.isEmpty() ? default_title(scenario) : o.title;
  return render_panel_figure(panel, title, format, with);
}

void write_comparison_figure(const std::vector<std::vector<Sample>>& runs,
                             const std::vector<QString>& names, const std::vector<int>& colours,
                             const Scenario& scenario, const QString& path,
                             const FigureOptions& o) {
  write_encoded(path, [&](FigureFormat f) {
    return render_comparison_figure(runs, names, colours, scenario, f, o);
  });
}

void write_figure(const std::vector<Sample>& samples, const Scenario& scenario, const QString& path,
                  const FigureOptions& o) {
  write_encoded(path, [&](FigureFormat f) { return render_figure(samples, scenario, f, o); });
}

}  // namespace smarm::ui
