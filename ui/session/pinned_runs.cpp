#include "ui/session/pinned_runs.hpp"

#include <algorithm>
#include <limits>

#include "core/control/controller_registry.hpp"

namespace smarm::ui {

QString PinnedRuns::pin(const RunHistory& run, const Scenario& s) {
  const QString what = QString::fromStdString(summary(s.controller));
  const QString label = QString("run %1: %2").arg(++pinned_).arg(what);
  runs_.push_back(std::make_shared<RunHistory>(run));
  labels_.push_back(label);
  if (runs_.size() > kMax) {
    runs_.erase(runs_.begin());
    labels_.erase(labels_.begin());
  }
  return label;
}

void PinnedRuns::restore(std::vector<std::pair<QString, RunHistory>> runs, long pins_made) {
  clear();
  const std::size_t skip = runs.size() > kMax ? runs.size() - kMax : 0;
  for (std::size_t i = skip; i < runs.size(); ++i) {
    labels_.push_back(runs[i].first);
    runs_.push_back(std::make_shared<RunHistory>(std::move(runs[i].second)));
  }
  pinned_ = std::max(pins_made, static_cast<long>(runs.size()));
}

double PinnedRuns::latest_theta_at(double t_s) const {
  if (runs_.empty() || runs_.back()->empty()) return std::numeric_limits<double>::quiet_NaN();
  const RunHistory& o = *runs_.back();
  const std::size_t j = std::min(o.size() - 1, o.lower_index(t_s - 1e-9));
  return o.samples()[j].theta_deg;
}

}  // namespace smarm::ui
