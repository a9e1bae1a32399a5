#include "ui/plots/grazing_marks.hpp"

#include <qwt_graphic.h>
#include <qwt_plot.h>
#include <qwt_plot_item.h>
#include <qwt_scale_map.h>
#include <QEvent>
#include <QHelpEvent>
#include <QPainter>
#include <QPolygonF>
#include <QStringList>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "ui/plots/plot_specs.hpp"

namespace smarm::ui {
namespace {

// The triangle's height and its base's half-width at text scale 1, px: small beside the
// curves, but a mark a pointer can find.
constexpr double kHeight_px = 9.0;
constexpr double kHalfBase_px = 5.0;
// A tooltip answers the pointer this far from a mark's edges, px.
constexpr double kPointerSlack_px = 3.0;

QColor outline_colour() { return mark_colour(Mark::near_grazing).darker(170); }

// An upward triangle with its base on `base_y`, centred on x.
QPolygonF triangle(double x, double base_y, double scale) {
  const double h = kHeight_px * scale;
  const double w = kHalfBase_px * scale;
  return QPolygonF({QPointF(x - w, base_y), QPointF(x + w, base_y), QPointF(x, base_y - h)});
}

void paint_triangle(QPainter* painter, const QPolygonF& t) {
  painter->setPen(QPen(outline_colour(), 1.0));
  painter->setBrush(mark_colour(Mark::near_grazing));
  painter->drawPolygon(t);
}

}  // namespace

// The marks of one time plot, drawn over the curves at the bottom of its canvas.
class GrazingMarkItem : public QwtPlotItem {
 public:
  GrazingMarkItem(const std::vector<double>* times, const double* scale)
      : QwtPlotItem(QwtText("near-grazing")), times_(times), scale_(scale) {
    setZ(45);  // over the curves and the change lines, under the cursor's line
    setItemAttribute(QwtPlotItem::Legend, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
  }

  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 24; }

  void draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap&,
            const QRectF& canvas) const override {
    painter->save();
    for (double t : *times_) {
      const double x = x_map.transform(t);
      if (x < canvas.left() - kHalfBase_px * *scale_ || x > canvas.right() + kHalfBase_px * *scale_)
        continue;
      paint_triangle(painter, triangle(x, canvas.bottom(), *scale_));
    }
    painter->restore();
  }

  QwtGraphic legendIcon(int, const QSizeF& size) const override {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    icon.setRenderHint(QwtGraphic::RenderPensUnscaled, true);
    QPainter painter(&icon);
    painter.setRenderHint(QPainter::Antialiasing, true);
    const double scale =
        std::min(size.height() / (kHeight_px + 1.0), size.width() / (2.0 * kHalfBase_px + 1.0));
    paint_triangle(&painter,
                   triangle(0.5 * size.width(), 0.5 * (size.height() + kHeight_px * scale), scale));
    return icon;
  }

 private:
  const std::vector<double>* times_;
  const double* scale_;
};

GrazingMarks::GrazingMarks(const std::vector<QwtPlot*>& plots, QObject* parent)
    : QObject(parent), plots_(plots) {
  for (QwtPlot* plot : plots_) {
    auto* item = new GrazingMarkItem(&times_, &scale_);
    item->attach(plot);
    items_.push_back(item);
    plot->canvas()->installEventFilter(this);  // the tooltip over a mark
  }
  set_text_scale(1.0);
}

// The plots own and delete the items.
GrazingMarks::~GrazingMarks() = default;

void GrazingMarks::set_times(std::vector<double> times_s) {
  const bool listed = !times_.empty();
  times_ = std::move(times_s);
  if (items_.empty() || listed == !times_.empty()) return;
  // The first plot's legend names the mark while there is one (a legend keeps an entry for
  // an item attached with the attribute set, so it is attached again).
  GrazingMarkItem* first = items_.front();
  first->detach();
  first->setItemAttribute(QwtPlotItem::Legend, !times_.empty());
  first->attach(plots_.front());
}

void GrazingMarks::set_text_scale(double scale) {
  scale_ = scale;
  for (GrazingMarkItem* item : items_) {
    item->setLegendIconSize(QSize(static_cast<int>(std::lround(12 * scale)),
                                  static_cast<int>(std::lround(10 * scale))));
    item->itemChanged();
  }
}

QString GrazingMarks::tooltip(double t_s) {
  return QString(
             "Near-grazing at t = %1 s: the outcome here turns on a hair (docs/model.md §10, "
             "Sensitivity). The branch rule's switching function came within a hair of zero: a "
             "change of 10⁻⁶ in a parameter could have sent the run the other way.")
      .arg(t_s, 0, 'f', 2);
}

bool GrazingMarks::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() != QEvent::ToolTip || times_.empty()) return false;
  for (QwtPlot* plot : plots_) {
    if (plot->canvas() != watched) continue;
    const auto* help = static_cast<const QHelpEvent*>(e);
    const QRectF canvas = plot->canvas()->contentsRect();
    const QwtScaleMap x_map = plot->canvasMap(QwtPlot::xBottom);
    const double reach_x = kHalfBase_px * scale_ + kPointerSlack_px;
    const double reach_y = kHeight_px * scale_ + kPointerSlack_px;
    if (help->pos().y() < canvas.bottom() - reach_y) return false;
    QStringList found;
    for (double t : times_) {
      if (std::abs(x_map.transform(t) - help->pos().x()) <= reach_x) found << tooltip(t);
    }
    if (found.isEmpty()) return false;
    QToolTip::showText(help->globalPos(), found.join("\n\n"), plot->canvas());
    return true;
  }
  return false;
}

}  // namespace smarm::ui
