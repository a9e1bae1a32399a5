#include "ui/plots/heat_map_figure.hpp"

#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPainter>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace smarm::ui {
namespace {

// Viridis at eight even stops (matplotlib's table), interpolated linearly between them.
constexpr std::array<std::array<int, 3>, 8> kViridis{{{68, 1, 84},
                                                      {70, 50, 127},
                                                      {54, 92, 141},
                                                      {39, 127, 142},
                                                      {31, 161, 135},
                                                      {74, 194, 109},
                                                      {159, 218, 58},
                                                      {253, 231, 37}}};

const QColor kFailed(200, 200, 200);

QString label_of(double v) { return QString::number(v, 'g', 4); }

// The edges of the cells along one axis: halfway between the values, half a step beyond the
// ends (one value: ±0.5 about it). The values are a grid's, evenly spaced and increasing or
// decreasing; the edges follow their order.
std::vector<double> edges_of(const std::vector<double>& v) {
  std::vector<double> e(v.size() + 1);
  if (v.size() == 1) {
    e[0] = v[0] - 0.5;
    e[1] = v[0] + 0.5;
    return e;
  }
  for (std::size_t i = 1; i < v.size(); ++i) e[i] = 0.5 * (v[i - 1] + v[i]);
  e.front() = v.front() - (e[1] - v.front());
  e.back() = v.back() + (v.back() - e[v.size() - 1]);
  return e;
}

// At most about `most` of the values get a tick label: every k-th.
std::size_t tick_stride(std::size_t n, std::size_t most) {
  return std::max<std::size_t>(1, (n + most - 1) / most);
}

}  // namespace

QColor viridis(double u) {
  if (!std::isfinite(u)) return kFailed;
  const double x = std::clamp(u, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kViridis.size() - 2);
  const double f = x - static_cast<double>(i);
  const auto mix = [&](int c) {
    return static_cast<int>(std::lround(kViridis[i][static_cast<std::size_t>(c)] * (1 - f) +
                                        kViridis[i + 1][static_cast<std::size_t>(c)] * f));
  };
  return QColor(mix(0), mix(1), mix(2));
}

QByteArray render_heat_map(const HeatMap& map, FigureFormat format, const FigureOptions& options) {
  const std::size_t nx = map.x.size();
  const std::size_t ny = map.y.size();
  if (nx == 0 || ny == 0 || map.value.size() != nx * ny || map.hatched.size() != nx * ny) {
    throw std::runtime_error("a heat map needs a value and a mark for every cell of its grid");
  }
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : map.value) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) lo = hi = 0.0;  // every run failed: all grey
  const double span = hi > lo ? hi - lo : 1.0;
  const std::vector<double> xe = edges_of(map.x);
  const std::vector<double> ye = edges_of(map.y);

  const QString title = QString::fromStdString(map.title);
  return encode_figure(format, options, title, [&](QPainter& p, const QRectF& target) {
    const QString caption = options.no_caption ? QString() : QString::fromStdString(map.caption);
    const QRectF r = paint_figure_frame(p, target, title, caption);
    QFont font = p.font();
    font.setBold(false);
    font.setPointSizeF(9.0);
    p.setFont(font);
    const QFontMetricsF fm(font, p.device());
    const double line = fm.height();
    // The plot area: room for the y labels and title on the left, the x labels and title
    // below, the colour bar and its labels on the right.
    const QRectF area(r.left() + 7.0 * line, r.top() + 1.0 * line, r.width() - 19.0 * line,
                      r.height() - 5.0 * line);
    const auto sx = [&](double x) {
      return area.left() + (x - xe.front()) / (xe.back() - xe.front()) * area.width();
    };
    const auto sy = [&](double y) {
      return area.bottom() - (y - ye.front()) / (ye.back() - ye.front()) * area.height();
    };
    // The cells, then the hatching over the sensitive ones.
    p.setPen(Qt::NoPen);
    for (std::size_t i = 0; i < nx; ++i) {
      for (std::size_t j = 0; j < ny; ++j) {
        const QRectF cell =
            QRectF(QPointF(sx(xe[i]), sy(ye[j])), QPointF(sx(xe[i + 1]), sy(ye[j + 1])))
                .normalized();
        const double v = map.value[i * ny + j];
        p.fillRect(cell, std::isfinite(v) ? viridis((v - lo) / span) : kFailed);
        if (map.hatched[i * ny + j]) {
          p.fillRect(cell, QBrush(Qt::white, Qt::BDiagPattern));
          p.fillRect(cell, QBrush(Qt::black, Qt::FDiagPattern));
        }
      }
    }
    p.setPen(QPen(Qt::black, 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(area);
    // Ticks at the grid's values (every k-th where there are many), labelled.
    const std::size_t kx = tick_stride(nx, 10);
    for (std::size_t i = 0; i < nx; i += kx) {
      const double x = sx(map.x[i]);
      p.drawLine(QPointF(x, area.bottom()), QPointF(x, area.bottom() + 0.3 * line));
      p.drawText(QRectF(x - 3.0 * line, area.bottom() + 0.3 * line, 6.0 * line, line),
                 Qt::AlignHCenter | Qt::AlignTop, label_of(map.x[i]));
    }
    const std::size_t ky = tick_stride(ny, 10);
    for (std::size_t j = 0; j < ny; j += ky) {
      const double y = sy(map.y[j]);
      p.drawLine(QPointF(area.left() - 0.3 * line, y), QPointF(area.left(), y));
      p.drawText(QRectF(area.left() - 5.0 * line, y - 0.5 * line, 4.6 * line, line),
                 Qt::AlignRight | Qt::AlignVCenter, label_of(map.y[j]));
    }
    p.drawText(QRectF(area.left(), area.bottom() + 1.5 * line, area.width(), line),
               Qt::AlignHCenter | Qt::AlignTop, QString::fromStdString(map.x_label));
    p.save();
    p.translate(area.left() - 6.0 * line, area.center().y());
    p.rotate(-90.0);
    p.drawText(QRectF(-area.height() / 2, -0.5 * line, area.height(), line), Qt::AlignCenter,
               QString::fromStdString(map.y_label));
    p.restore();
    // The colour bar: the scale from the lowest value to the highest, five labels.
    const QRectF bar(area.right() + 1.5 * line, area.top(), 1.2 * line, area.height());
    QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
    for (int k = 0; k <= 16; ++k) gradient.setColorAt(k / 16.0, viridis(k / 16.0));
    p.fillRect(bar, gradient);
    p.drawRect(bar);
    for (int k = 0; k <= 4; ++k) {
      const double y = bar.bottom() - bar.height() * k / 4.0;
      p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 0.3 * line, y));
      p.drawText(QRectF(bar.right() + 0.5 * line, y - 0.5 * line, 5.0 * line, line),
                 Qt::AlignLeft | Qt::AlignVCenter, label_of(lo + (hi - lo) * k / 4.0));
    }
    p.save();
    p.translate(bar.right() + 6.2 * line, bar.center().y());
    p.rotate(90.0);
    p.drawText(QRectF(-bar.height() / 2, -0.5 * line, bar.height(), line), Qt::AlignCenter,
               QString::fromStdString(map.value_label));
    p.restore();
    // What the hatching and the grey mean, below the bar.
    const QRectF key(bar.left(), area.bottom() + 1.5 * line, line, line);
    if (map.verified) {
      p.fillRect(key, QBrush(Qt::black, Qt::FDiagPattern));
      p.drawRect(key);
      p.drawText(QRectF(key.right() + 0.4 * line, key.top(), 6.0 * line, line),
                 Qt::AlignLeft | Qt::AlignVCenter, "sensitive");
    }
  });
}

}  // namespace smarm::ui
