#include "ui/session/pinned_runs.hpp"

#include <algorithm>
#include <limits>

#include "core/control/controller_registry.hpp"

namespace smarm::ui {

QString PinnedRuns::pin(const RunHistory& run, const Scenario& s) {
  runs_.push_back(std::make_shared<RunHistory>(run));
  if (runs_.size() > kMax) runs_.erase(runs_.begin());
  const QString what = QString::fromStdString(summary(s.controller));
  return QString("run %1: %2").arg(++pinned_).arg(what);
}

double PinnedRuns::latest_theta_at(double t_s) const {
  if (runs_.empty() || runs_.back()->empty()) return std::numeric_limits<double>::quiet_NaN();
  const RunHistory& o = *runs_.back();
  const std::size_t j = std::min(o.size() - 1, o.lower_index(t_s - 1e-9));
  return o.samples()[j].theta_deg;
}

}  // namespace smarm::ui
