#include "ui/plots/time_zones.hpp"

#include <qwt_plot.h>
#include <qwt_plot_zoneitem.h>
#include <algorithm>
#include <utility>

#include "ui/plots/plot_specs.hpp"
#include "ui/plots/plot_style.hpp"

namespace smarm::ui {
namespace {

// Sets zones of the pool to the time intervals where pred holds, hiding the rest.
template <typename Pred>
void mark_intervals(std::vector<QwtPlotZoneItem*>& pool, QwtPlot* plot, QColor color,
                    const SampleView& s, std::size_t i0, std::size_t i1, Pred pred) {
  std::size_t used = 0;
  std::size_t i = i0;
  while (i < i1) {
    while (i < i1 && !pred(s[i])) ++i;
    if (i >= i1) break;
    const std::size_t start = i;
    while (i < i1 && pred(s[i])) ++i;
    if (used == pool.size()) pool.push_back(add_band(plot, color, Qt::Vertical));
    pool[used]->setInterval(s[start].t_s, s[std::min(i, i1 - 1)].t_s);
    pool[used]->setVisible(true);
    ++used;
  }
  for (std::size_t k = used; k < pool.size(); ++k) pool[k]->setVisible(false);
}

}  // namespace

TimeZones::TimeZones(std::vector<QwtPlot*> plots)
    : plots_(std::move(plots)), zones_(plots_.size()) {}

void TimeZones::update(const SampleView& s, std::size_t i0, std::size_t i1,
                       const ActuatorSettings& g, const SafetyLimits& safety) {
  const auto& specs = time_plot_specs();
  for (std::size_t i = 0; i < plots_.size(); ++i) {
    Zones& z = zones_[i];
    if (specs[i].has(Decoration::saturation_zones)) {
      mark_intervals(
          z.saturation, plots_[i], mark_colour(Mark::saturation_zone), s, i0, i1,
          [&](const Sample& x) { return x.command_V > g.v_max_V || x.command_V < g.v_min_V; });
    }
    if (specs[i].has(Decoration::hot_zones)) {
      mark_intervals(z.hot, plots_[i], mark_colour(Mark::hot_zone), s, i0, i1,
                     [&](const Sample& x) { return x.temperature_C > safety.max_temperature_C; });
    }
    if (specs[i].has(Decoration::stress_zones)) {
      mark_intervals(z.stress, plots_[i], mark_colour(Mark::stress_zone), s, i0, i1,
                     [&](const Sample& x) { return x.stress_MPa > safety.max_stress_MPa; });
    }
  }
}

}  // namespace smarm::ui
