#include "ui/window/compare_view.hpp"

#include <QThread>
#include <algorithm>
#include <optional>
#include <stdexcept>

#include "core/sim/metrics.hpp"
#include "core/study/compare.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/plots/plot_specs.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/session/run_histories.hpp"

namespace smarm::ui {

CompareView::CompareView(const Scenario& settings, const RunHistories& runs, PlotPanel& plots,
                         CompareDock& dock)
    : settings_(settings),
      runs_(runs),
      plots_(plots),
      dock_(dock),
      verifier_(std::make_unique<ComparisonVerifier>()) {
  metrics_clock_.start();
  settle_clock_.start();
  // Every core but the one the simulation runs on (at least one).
  verifier_->set_threads(QThread::idealThreadCount() - 1);
  ComparisonVerifier* v = verifier_.get();
  QObject::connect(v, &ComparisonVerifier::progress, &dock_, &CompareDock::show_verify_progress);
  QObject::connect(v, &ComparisonVerifier::failed, &dock_, &CompareDock::show_verify_failure);
  QObject::connect(v, &ComparisonVerifier::finished, &dock_,
                   [this](const std::vector<ComparedRun>& verified) {
                     if (asked_) dock_.set_verified(verified, asked_->scenario.duration_s);
                   });
  QObject::connect(&dock_, &CompareDock::verify_toggled, v, [this] { update_verification(); });
}

// The verifier's thread ends before the dock it reports to.
CompareView::~CompareView() { verifier_->cancel(); }

namespace {
// A log against the model fitted to it, or a rig against its model twin: the measurement in
// the palette's black, the model in its blue over it, as a figure of a fit draws them.
constexpr int kModelColour = 0;
constexpr int kMeasuredColour = 3;
// A rig in the loop: their difference in pink, about zero when the model matches the rig.
constexpr int kDifferenceColour = 2;
}  // namespace

bool CompareView::update_plots() {
  std::vector<Drawn> drawn;
  const std::shared_ptr<const RunHistory>& fitted = runs_.fitted();
  const std::shared_ptr<const RunHistory>& difference = runs_.difference();
  if (fitted && difference) {
    drawn = {{"measured", "measured", kMeasuredColour},
             {"model", "model", kModelColour},
             {"difference", "measured − model", kDifferenceColour}};
  } else if (fitted) {
    drawn = {{"measured", "measured", kMeasuredColour}, {"fitted", "fitted model", kModelColour}};
  } else if (runs_.compared(settings_) > 0) {
    const auto labels = comparison_labels(settings_.compare);
    const auto names = comparison_names(settings_.compare);
    const auto colours = compare_colours_of(settings_);
    for (std::size_t i = 0; i < labels.size(); ++i)
      drawn.push_back({labels[i], names[i], colours[i]});
  }
  if (drawn == plotted_) return false;
  const bool began = plotted_.empty() && !drawn.empty() && !fitted;
  plotted_ = drawn;
  std::vector<PlotPanel::ComparedTrace> others;
  for (std::size_t i = 1; i < drawn.size(); ++i) {
    const std::shared_ptr<const RunHistory> run = !fitted  ? runs_.shared_companion(i - 1)
                                                  : i == 1 ? fitted
                                                           : difference;
    others.push_back({run, QString::fromStdString(drawn[i].name),
                      comparison_colour(drawn[i].colour), run != difference});
  }
  if (drawn.empty()) {
    plots_.set_compared(QString(), QColor(), {});
  } else {
    plots_.set_compared(QString::fromStdString(drawn.front().name),
                        comparison_colour(drawn.front().colour), std::move(others));
  }
  update_metrics();
  return began;
}

void CompareView::update_metrics() {
  metrics_clock_.restart();
  if (settings_.compare.size() < kMinCompared) return;
  const double from = dock_.metrics_from_s();
  const double whole_from = runs_.whole_from_s(settings_);
  auto metrics_of = [from, whole_from](const RunHistory& h) -> std::optional<RunMetrics> {
    try {
      // Over whole samples only: the thinned older part is no uniform grid to integrate on.
      MetricsAccumulator metrics(std::max(from, whole_from));
      for (const Sample& x : h.whole_samples()) metrics.add(x);
      return metrics.result();
    } catch (const std::invalid_argument&) {  // no sample in the window yet
      return std::nullopt;
    }
  };
  std::vector<std::optional<RunMetrics>> m{metrics_of(runs_.own())};
  for (std::size_t i = 0; i + 1 < settings_.compare.size(); ++i) {
    m.push_back(metrics_of(runs_.companion(i)));
  }
  dock_.set_metrics(m);
}

void CompareView::refresh_metrics() {
  if (runs_.compared(settings_) > 0 && metrics_clock_.elapsed() > 500) update_metrics();
  update_verification();
}

void CompareView::update_verification() {
  if (!dock_.verifying() || settings_.compare.size() < kMinCompared) {
    if (asked_ || wanted_) {
      verifier_->cancel();
      asked_.reset();
      wanted_.reset();
      dock_.clear_verified();
    }
    return;
  }
  const VerifyRequest want{settings_, dock_.metrics_from_s()};
  if (asked_ == want) return;
  if (wanted_ != want) {
    // Changed: what was verified is stale now, and what is verifying is cancelled.
    wanted_ = want;
    settle_clock_.restart();
    if (asked_) {
      verifier_->cancel();
      asked_.reset();
    }
    dock_.show_verify_progress(0, 0);
    return;
  }
  if (settle_clock_.elapsed() < kVerifySettle_ms) return;
  asked_ = want;
  verifier_->start(want);
}

void CompareView::add_arms(ArmState& arm, double t_s) const {
  if (runs_.showing_rig() && runs_.fitted() && !runs_.fitted()->empty()) {
    // The rig's measured arm, and its model twin as the translucent one.
    const RunHistory& model = *runs_.fitted();
    const std::size_t j = std::min(model.size() - 1, model.lower_index(t_s - 1e-9));
    arm.own_colour = comparison_colour(kMeasuredColour);
    arm.own_name = "measured";
    arm.compared.push_back(
        {model.samples()[j].theta_deg, comparison_colour(kModelColour), "model", "model"});
    return;
  }
  const std::size_t n = runs_.compared(settings_);
  if (n == 0 || plotted_.size() != n + 1) return;
  arm.own_colour = comparison_colour(plotted_.front().colour);
  arm.own_name = QString::fromStdString(plotted_.front().name);
  for (std::size_t k = 0; k < n; ++k) {
    const RunHistory& h = runs_.companion(k);
    if (h.empty()) continue;
    const std::size_t j = std::min(h.size() - 1, h.lower_index(t_s - 1e-9));
    const Drawn& d = plotted_.at(k + 1);
    arm.compared.push_back({h.samples()[j].theta_deg, comparison_colour(d.colour),
                            QString::fromStdString(d.label), QString::fromStdString(d.name)});
  }
}

}  // namespace smarm::ui
