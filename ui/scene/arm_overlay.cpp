#include "ui/scene/arm_overlay.hpp"

#include <QFontMetrics>
#include <QLinearGradient>
#include <QPainter>
#include <QPolygon>
#include <algorithm>
#include <cmath>
#include <optional>

namespace smarm::ui {
namespace {

// Logical pixels: the painter is scaled by the text scale, and the view is that many times
// smaller, so that the overlay keeps its proportions at every text size.
constexpr int kMargin = 4;
constexpr int kBarWidth = 14;
constexpr int kBarTop = 30;
constexpr int kBarBottomMargin = 40;

QFont sized(const QFont& family, double pt, bool bold) {
  QFont f = family;
  f.setPointSizeF(pt);
  f.setBold(bold);
  return f;
}

QRect scaled(const QRectF& r, double s) {
  return QRectF(r.x() * s, r.y() * s, r.width() * s, r.height() * s).toAlignedRect();
}

struct Line {
  QString text;
  QFont font;
  QColor colour;
};

// The readouts, top left, on a light panel so they read over the model, as wide as their
// longest line but never reaching `right` (the colour bar): in a narrow view the voltage and
// then the time go to lines of their own.
struct Readouts {
  std::vector<Line> lines;
  QRect box;
  bool cut = false;  ///< A line is wider than the panel (it is drawn cut with "…").
};

Readouts lay_out_readouts(const ArmState& s, const QFont& family, int right) {
  const QFont big = sized(family, 12.5, true);
  const QFont small = sized(family, 9.0, false);
  const QFont mid = sized(family, 10.5, true);
  Readouts r;
  std::vector<Line>& lines = r.lines;
  const QColor own = s.own_colour.isValid() ? s.own_colour : QColor(20, 90, 200);
  lines.push_back({s.own_name.isEmpty()
                       ? QString("θ = %1°").arg(s.theta_deg, 0, 'f', 1)
                       : QString("θ = %1°  %2").arg(s.theta_deg, 0, 'f', 1).arg(s.own_name),
                   big, own});
  if (std::isfinite(s.theta_ref_deg)) {
    lines.push_back(
        {QString("θ_d = %1°").arg(s.theta_ref_deg, 0, 'f', 1), big, QColor(215, 105, 0)});
  }
  const QString T_sigma = QString("T = %1 °C   σ = %2 MPa")
                              .arg(s.temperature_C, 0, 'f', 1)
                              .arg(s.stress_MPa, 0, 'f', 0);
  const QString volts = QString("V = %1 V").arg(s.voltage_V, 0, 'f', 2);
  const QString time = QString("t = %1 s").arg(s.t_s, 0, 'f', 1);
  const int room = right - kMargin - 16;  // a line's width inside the panel
  const QFontMetrics sm(small);
  const QColor grey(40, 40, 40);
  if (sm.horizontalAdvance(T_sigma + "   " + volts) <= std::min(room, 288)) {
    lines.push_back({T_sigma + "   " + volts, small, grey});
    lines.push_back({time, small, grey});
  } else if (sm.horizontalAdvance(volts + "   " + time) <= room) {
    lines.push_back({T_sigma, small, grey});
    lines.push_back({volts + "   " + time, small, grey});
  } else if (sm.horizontalAdvance(T_sigma) <= room) {
    for (const QString& l : {T_sigma, volts, time}) lines.push_back({l, small, grey});
  } else {
    const QString T = QString("T = %1 °C").arg(s.temperature_C, 0, 'f', 1);
    const QString sigma = QString("σ = %1 MPa").arg(s.stress_MPa, 0, 'f', 0);
    for (const QString& l : {T, sigma, volts, time}) lines.push_back({l, small, grey});
  }
  if (std::isfinite(s.overlay_theta_deg)) {
    lines.push_back({QString("pinned run: θ = %1°").arg(s.overlay_theta_deg, 0, 'f', 1), small,
                     QColor(100, 100, 110)});
  }
  // The compared runs' angles, each in its colour, under the rest.
  for (const ComparedArm& c : s.compared) {
    lines.push_back({QString("θ = %1°  %2").arg(c.theta_deg, 0, 'f', 1).arg(c.name), mid,
                     c.colour.darker(115)});
  }
  int width = 0;
  int height = 0;
  for (const Line& l : lines) {
    const QFontMetrics m(l.font);
    width = std::max(width, m.horizontalAdvance(l.text));
    height += m.height() + 2;
  }
  r.box = QRect(kMargin, kMargin, std::min(width + 16, right - kMargin), height + 10);
  r.cut = width + 16 > r.box.width();
  return r;
}

void paint_readouts(QPainter& p, const Readouts& r) {
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 190));
  p.drawRoundedRect(r.box, 6, 6);
  int y = r.box.top() + 5;
  for (const Line& l : r.lines) {
    const QFontMetrics m(l.font);
    p.setFont(l.font);
    p.setPen(l.colour);
    p.drawText(QPoint(r.box.left() + 8, y + m.ascent()),
               m.elidedText(l.text, Qt::ElideRight, r.box.width() - 12));
    y += m.height() + 2;
  }
}

int bar_bottom(int H) { return std::max(kBarTop + 40, H - kBarBottomMargin); }
int bar_x(int W) { return W - kBarWidth - 44; }

// The rectangle the colour bar takes with its numbers, title and pointer.
QRect colour_bar_area(const QFont& family, int W, int H) {
  const QFontMetrics m(sized(family, 9.0, false));
  return QRect(QPoint(bar_x(W) - 12, kBarTop - 10 - m.ascent() - 2),
               QPoint(W - 1, bar_bottom(H) + m.height()));
}

// The colour bar with °C numbers along the right edge, the safe limit and the temperature's
// pointer on it.
void paint_colour_bar(QPainter& p, const OverlayContent& c, const QFont& family, int W, int H) {
  const int top = kBarTop;
  const int bottom = bar_bottom(H);
  const int x = bar_x(W);
  const double cold = c.cold_C;
  const double hot = std::max(c.hot_C, cold + 1.0);
  QLinearGradient grad(0, bottom, 0, top);
  for (int i = 0; i <= 10; ++i) {
    grad.setColorAt(i / 10.0, temperature_colour(cold + (hot - cold) * i / 10.0, cold, hot));
  }
  p.fillRect(QRect(x, top, kBarWidth, bottom - top), grad);
  p.setPen(QColor(90, 90, 90));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRect(x, top, kBarWidth, bottom - top));
  auto y_of = [&](double T) {
    return bottom -
           static_cast<int>((std::clamp(T, cold, hot) - cold) / (hot - cold) * (bottom - top));
  };
  const QFont small = sized(family, 9.0, false);
  p.setFont(small);
  std::vector<double> ticks{cold};
  const double step = hot > 300.0 ? 100.0 : 50.0;
  for (double T = step; T <= hot + 1e-9; T += step) ticks.push_back(T);
  for (double T : ticks) {
    if (T < cold || (T != cold && T - cold < 0.06 * (hot - cold))) continue;
    const int y = y_of(T);
    p.drawLine(x + kBarWidth, y, x + kBarWidth + 4, y);
    p.drawText(QPoint(x + kBarWidth + 6, y + 4), QString("%1").arg(T, 0, 'f', 0));
  }
  p.drawText(QPoint(x - 8, top - 10), "wire °C");
  // Safe limit and the current temperature on the bar.
  p.setPen(QPen(QColor(200, 0, 0), 2));
  p.drawLine(x - 4, y_of(c.max_temperature_C), x + kBarWidth + 4, y_of(c.max_temperature_C));
  const int yt = y_of(c.state.temperature_C);
  QPolygon tri;
  tri << QPoint(x - 2, yt) << QPoint(x - 10, yt - 5) << QPoint(x - 10, yt + 5);
  p.setBrush(Qt::black);
  p.setPen(Qt::NoPen);
  p.drawPolygon(tri);
}

// One banner per note and warning, stacked from the bottom, each as wide as its text up to
// `right` (the colour bar), and wrapped onto more lines where it is wider: never cut off.
std::vector<std::pair<QRect, QString>> lay_out_banners(const OverlayContent& c, const QFont& font,
                                                       int right, int H) {
  std::vector<std::pair<QRect, QString>> out;
  const QFontMetrics m(font);
  int banner_bottom = H - 8;
  const int text_room = std::max(120, right - 8) - 12;  // the text's width in a banner
  auto add = [&](const QString& text) {
    const QRect text_rect = m.boundingRect(
        QRect(0, 0, text_room, 10 * H), static_cast<int>(Qt::TextWordWrap) | Qt::AlignLeft, text);
    const QRect box(8, banner_bottom - text_rect.height() - 8, text_rect.width() + 12,
                    text_rect.height() + 8);
    out.push_back({box, text});
    banner_bottom = box.top() - 4;
  };
  for (const QString& n : c.notes) add(n);
  for (const QString& w : c.warnings) add("⚠ " + w);
  return out;
}

void paint_banners(QPainter& p, const std::vector<std::pair<QRect, QString>>& banners,
                   const QFont& font, std::size_t notes) {
  p.setFont(font);
  for (std::size_t i = 0; i < banners.size(); ++i) {
    const auto& [box, text] = banners[i];
    p.setPen(Qt::NoPen);
    p.setBrush(i < notes ? QColor(30, 90, 170, 215) : QColor(200, 20, 20, 225));
    p.drawRoundedRect(box, 5, 5);
    p.setPen(Qt::white);
    p.drawText(box.adjusted(6, 4, -6, -4),
               static_cast<int>(Qt::TextWordWrap) | Qt::AlignLeft | Qt::AlignVCenter, text);
  }
}

// The parts' names, each beside its part where it covers none of `taken` (the readouts, the
// bar, the banners, the names placed before): first where the label asks, then a line at a
// time down and up, then on the other side of its part; a name with no such place is left
// out rather than drawn over the readouts.
std::vector<std::pair<QRect, QString>> paint_part_labels(QPainter& p, const OverlayContent& c,
                                                         const QFont& family, double s, int W,
                                                         int H, std::vector<QRectF> taken) {
  std::vector<std::pair<QRect, QString>> out;
  const QFont f = sized(family, 8.5, false);
  p.setFont(f);
  const QFontMetrics m(f);
  const QRectF view(2, 2, W - 4, H - 4);
  for (const PartLabel& l : c.parts) {
    const QPointF at = l.anchor / s;
    const int text_w = m.horizontalAdvance(l.text);
    auto box_at = [&](QPointF baseline) {
      return QRectF(m.boundingRect(l.text).adjusted(-3, -1, 3, 1).translated(baseline.toPoint()));
    };
    auto free = [&](const QRectF& b) {
      // A pixel apart, so that the scaled rectangles (rounded out) do not touch either.
      const QRectF apart = b.adjusted(-1, -1, 1, 1);
      return view.contains(b) && std::none_of(taken.begin(), taken.end(),
                                              [&](const QRectF& t) { return apart.intersects(t); });
    };
    const QPointF right_side = at + l.offset;
    const QPointF left_side(at.x() - std::abs(l.offset.x()) - text_w, at.y() + l.offset.y());
    std::optional<QPointF> place;
    const double step = m.height() + 2;
    for (const QPointF& first : {right_side, left_side}) {
      for (int k = 0; !place && k < 2 * static_cast<int>(H / step) + 2; ++k) {
        // 0, +1, −1, +2, −2 … lines from where it asks.
        const double dy = (k % 2 == 1 ? 1 : -1) * ((k + 1) / 2) * step;
        const QPointF candidate = first + QPointF(0, dy);
        if (free(box_at(candidate))) place = candidate;
      }
      if (place) break;
    }
    if (!place) continue;
    const QRectF box = box_at(*place);
    taken.push_back(box);
    p.setPen(QPen(QColor(60, 60, 70, 160), 1.0));
    p.drawLine(at, *place + QPointF(place->x() < at.x() ? text_w : 0, 0));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 200));
    p.drawRoundedRect(box, 3, 3);
    p.setPen(QColor(40, 40, 50));
    p.drawText(*place, l.text);
    out.push_back({scaled(box, s), l.text});
  }
  return out;
}

}  // namespace

QColor temperature_colour(double T_C, double cold_C, double hot_C) {
  const double f = std::clamp((T_C - cold_C) / std::max(1.0, hot_C - cold_C), 0.0, 1.0);
  // Blue → violet → red, at constant-ish lightness so that every step reads.
  const QColor stops[] = {QColor(40, 100, 235), QColor(150, 70, 200), QColor(230, 35, 35)};
  const double x = f * 2.0;
  const int i = std::min(1, static_cast<int>(x));
  const double w = x - i;
  auto mix = [&](int a, int b) { return static_cast<int>(std::lround(a + (b - a) * w)); };
  return {mix(stops[i].red(), stops[i + 1].red()), mix(stops[i].green(), stops[i + 1].green()),
          mix(stops[i].blue(), stops[i + 1].blue())};
}

OverlayLayout paint_arm_overlay(QPainter& p, QSize size, double text_scale, const QFont& font,
                                const OverlayContent& content) {
  // At the text scale, unless the readouts and the banners would then not both fit in the
  // view's height, a readout would be cut (a small view at large text in Compare mode), or
  // the arm would be left less than two fifths of the view below or beside the readouts:
  // then as large as they fit. The room a note of two lines takes ("Saturated at …", the most
  // frequent) is kept for it, shown or not, so that the text does not jump when one comes.
  const QFont banner_font = sized(font, 10.0, true);
  OverlayContent typical;
  typical.notes << "Saturated at 10.0 V: the controller asks 12.3 V";
  double s = std::clamp(text_scale, 1.0, 2.5);
  int W = 0;
  int H = 0;
  QRect bar;
  Readouts readouts;
  std::vector<std::pair<QRect, QString>> banners;
  QRect below;
  QRect beside;
  for (;;) {
    W = static_cast<int>(size.width() / s);
    H = static_cast<int>(size.height() / s);
    bar = colour_bar_area(font, W, H);
    readouts = lay_out_readouts(content.state, font, bar.left() - kMargin);
    banners = lay_out_banners(content, banner_font, bar.left() - kMargin, H);
    const int banners_top = banners.empty() ? H : banners.back().first.top();
    const int kept_top =
        std::min(banners_top,
                 lay_out_banners(typical, banner_font, bar.left() - kMargin, H).back().first.top());
    below = QRect(QPoint(kMargin, readouts.box.bottom() + 6),
                  QPoint(bar.left() - kMargin, kept_top - 4));
    beside = QRect(QPoint(readouts.box.right() + 6, kMargin),
                   QPoint(bar.left() - kMargin, kept_top - 4));
    const bool arm_has_room = below.height() >= 0.4 * H || beside.width() >= 0.4 * W;
    if (s <= 1.0 || (readouts.box.bottom() + 4 < banners_top && !readouts.cut && arm_has_room))
      break;
    s = std::max(1.0, s - 0.05);
  }
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.scale(s, s);
  paint_colour_bar(p, content, font, W, H);
  paint_readouts(p, readouts);
  std::vector<QRectF> taken{QRectF(readouts.box), QRectF(bar)};
  for (const auto& b : banners) taken.emplace_back(b.first);
  OverlayLayout out;
  out.labels = paint_part_labels(p, content, font, s, W, H, taken);
  paint_banners(p, banners, banner_font, static_cast<std::size_t>(content.notes.size()));
  p.restore();
  out.readouts = scaled(readouts.box, s);
  out.colour_bar = scaled(bar, s);
  out.arm_below = scaled(below, s);
  out.arm_beside = scaled(beside, s);
  for (const auto& [box, text] : banners) out.banners.push_back({scaled(box, s), text});
  return out;
}

}  // namespace smarm::ui
