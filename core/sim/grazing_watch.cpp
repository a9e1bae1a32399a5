#include "core/sim/grazing_watch.hpp"

#include <cmath>

namespace smarm {

std::string_view to_string(GrazingKind k) {
  switch (k) {
    case GrazingKind::heating_drive:
      return "heating_drive";
    case GrazingKind::cooling_drive:
      return "cooling_drive";
    case GrazingKind::heating_take_over:
      return "heating_take_over";
    case GrazingKind::cooling_take_over:
      return "cooling_take_over";
  }
  return "?";
}

namespace {

// The parabola through three points (Newton's form): p(t) = g0 + d01 (t − t0) + a (t − t0)(t − t1).
struct Parabola {
  double d01, a;
  std::array<double, 3> t, g;
  double at(double x) const { return g[1] + (x - t[1]) * (d01 + a * (x - t[0])); }
  double slope(double x) const { return d01 + a * (2.0 * x - t[0] - t[1]); }
  double vertex() const { return 0.5 * (t[0] + t[1]) - d01 / (2.0 * a); }
};

Parabola parabola(const std::array<double, 3>& t, const std::array<double, 3>& g) {
  const double d01 = (g[1] - g[0]) / (t[1] - t[0]);
  const double d12 = (g[2] - g[1]) / (t[2] - t[1]);
  return {d01, (d12 - d01) / (t[2] - t[0]), t, g};
}

bool increasing(const std::array<double, 3>& t) { return t[0] < t[1] && t[1] < t[2]; }

}  // namespace

std::optional<Turn> turn_of(const std::array<double, 3>& t, const std::array<double, 3>& g) {
  // A turn: the function rises then falls, or falls then rises, at the middle point.
  if (!((g[1] - g[0]) * (g[2] - g[1]) < 0.0) || !increasing(t)) return {};
  const Parabola p = parabola(t, g);
  const double tv = p.vertex();
  if (tv > t[0] && tv < t[2]) return Turn{tv, p.at(tv)};
  return Turn{t[1], g[1]};
}

std::optional<Turn> turn_after(const std::array<double, 3>& t, const std::array<double, 3>& g) {
  if (!increasing(t)) return {};
  const Parabola p = parabola(t, g);
  const double s = p.slope(t[2]);
  // Slowing down: the slope and the curvature of opposite signs, the vertex ahead.
  if (!(p.a * s < 0.0) || !std::isfinite(p.a)) return {};
  const double tv = p.vertex();
  return Turn{tv, p.at(tv)};
}

void GrazingWatch::feed(Channel& c, GrazingKind kind, double t_s, double gap, double margin) {
  if (!std::isfinite(gap)) {
    c.n = 0;  // the function does not apply now
    return;
  }
  if (c.n > 0 && t_s <= c.t[static_cast<std::size_t>(c.n - 1)]) {
    // The same instant again: its latest value stands for it.
    c.g[static_cast<std::size_t>(c.n - 1)] = gap;
    return;
  }
  if (c.n == 3) {
    c.t = {c.t[1], c.t[2], t_s};
    c.g = {c.g[1], c.g[2], gap};
  } else {
    c.t[static_cast<std::size_t>(c.n)] = t_s;
    c.g[static_cast<std::size_t>(c.n)] = gap;
    ++c.n;
  }
  if (c.n < 3) return;
  const auto turn = turn_of(c.t, c.g);
  if (turn && std::abs(turn->value) <= margin) record(c, kind, *turn);
}

void GrazingWatch::end_segment() {
  static constexpr GrazingKind kinds[] = {GrazingKind::heating_drive, GrazingKind::cooling_drive,
                                          GrazingKind::heating_take_over,
                                          GrazingKind::cooling_take_over};
  for (std::size_t k = 0; k < kGrazingKinds; ++k) {
    Channel& c = channels_[k];
    const double margin = k < 2 ? kGrazingDriveMargin : kGrazingTakeOverMargin_K;
    // The segment ends within a hair of zero (a crossing, or an event beside one) with the
    // function slowing down: it would have turned within the margin. A crossing at speed,
    // whose turn lies far beyond, is a decision, not a graze.
    if (c.n == 3 && std::abs(c.g[2]) <= margin) {
      const auto turn = turn_after(c.t, c.g);
      if (turn && std::abs(turn->value) <= margin) record(c, kinds[k], *turn);
    }
    c.n = 0;
  }
}

void GrazingWatch::record(Channel& c, GrazingKind kind, const Turn& turn) {
  ++log_.turns;
  const bool same = turn.t_s - c.last_turn_s <= kGrazingEpisode_s;
  c.last_turn_s = turn.t_s;
  if (same) {
    if (c.listed >= 0) {
      Grazing& g = log_.listed[static_cast<std::size_t>(c.listed)];
      ++g.turns;
      if (std::abs(turn.value) < std::abs(g.gap)) g.gap = turn.value;
    }
    return;
  }
  ++log_.count;
  ++log_.by_kind[static_cast<std::size_t>(kind)];
  c.listed = -1;
  if (log_.listed.size() < kMaxListedGrazings) {
    c.listed = static_cast<long>(log_.listed.size());
    log_.listed.push_back({turn.t_s, kind, 1, turn.value});
  }
}

void GrazingWatch::add(double t_s, const GrazingGaps& gaps) {
  feed(channels_[0], GrazingKind::heating_drive, t_s, gaps.heating_drive, kGrazingDriveMargin);
  feed(channels_[1], GrazingKind::cooling_drive, t_s, gaps.cooling_drive, kGrazingDriveMargin);
  feed(channels_[2], GrazingKind::heating_take_over, t_s, gaps.heating_take_over_K,
       kGrazingTakeOverMargin_K);
  feed(channels_[3], GrazingKind::cooling_take_over, t_s, gaps.cooling_take_over_K,
       kGrazingTakeOverMargin_K);
}

void GrazingWatch::restart() { end_segment(); }

void GrazingWatch::clear() {
  channels_ = {};
  log_ = {};
}

}  // namespace smarm
