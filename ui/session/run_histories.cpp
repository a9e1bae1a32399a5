#include "ui/session/run_histories.hpp"

#include <algorithm>
#include <limits>

namespace smarm::ui {

RunHistories::RunHistories(SimulationThread& sim) : sim_(sim) {
  for (auto& h : companions_) h = std::make_shared<RunHistory>();
}

bool RunHistories::drain() {
  if (showing_log()) return false;
  bool began_thinning = false;
  auto batch = sim_.buffer().take_all();
  if (batch.run != own_run_) {  // the first samples of a new run
    own_.clear();
    own_run_ = batch.run;
  }
  if (!batch.samples.empty()) {
    for (const Sample& x : batch.samples) peak_T_C_ = std::max(peak_T_C_, x.temperature_C);
    const bool was_thinned = own_.thinned();
    own_.append(batch.samples);
    began_thinning = own_.thinned() && !was_thinned;
  }
  for (std::size_t i = 0; i < companions_.size(); ++i) {
    auto companion = sim_.companion_buffer(i).take_all();
    if (companion.run != companion_runs_[i]) {
      companions_[i]->clear();
      companion_runs_[i] = companion.run;
    }
    companions_[i]->append(companion.samples);
  }
  return began_thinning;
}

void RunHistories::restarted() {
  if (own_run_ != sim_.buffer().run()) {
    own_.clear();
    own_run_ = sim_.buffer().run();
  }
  recompute_peak();
  for (std::size_t i = 0; i < companions_.size(); ++i) {
    if (companion_runs_[i] != sim_.companion_buffer(i).run()) {
      companions_[i]->clear();
      companion_runs_[i] = sim_.companion_buffer(i).run();
    }
  }
}

void RunHistories::show_log(std::span<const Sample> samples,
                            std::shared_ptr<const RunHistory> fitted) {
  if (!aside_) aside_ = std::move(own_);
  own_ = RunHistory();
  own_.append(samples);
  fitted_ = std::move(fitted);
  recompute_peak();
}

void RunHistories::show_rig() {
  show_log({});
  // The same objects for a new run on the rig: the plots hold them.
  if (!rig_model_) {
    rig_model_ = std::make_shared<RunHistory>();
    difference_ = std::make_shared<RunHistory>();
  }
  rig_model_->clear();
  difference_->clear();
  fitted_ = rig_model_;
  difference_shown_ = difference_;
  unpaired_measured_.clear();
  unpaired_model_.clear();
}

namespace {
// measured − model of one time, every quantity (a NaN where either lacks it); the reference
// and the controller's states are the PC's own, the same on both sides, so left out.
Sample difference_of(const Sample& measured, const Sample& model) {
  Sample d;
  for (const SampleField& f : kSampleFields) d.*f.member = measured.*f.member - model.*f.member;
  d.t_s = measured.t_s;
  d.theta_ref_deg = std::numeric_limits<double>::quiet_NaN();
  d.error_deg = std::numeric_limits<double>::quiet_NaN();
  return d;
}
}  // namespace

void RunHistories::append_rig(std::span<const Sample> measured, std::span<const Sample> model) {
  if (!rig_model_) return;
  unpaired_measured_.insert(unpaired_measured_.end(), measured.begin(), measured.end());
  unpaired_model_.insert(unpaired_model_.end(), model.begin(), model.end());
  const std::size_t n = std::min(unpaired_measured_.size(), unpaired_model_.size());
  if (n == 0) return;
  const std::span<const Sample> m(unpaired_measured_.data(), n);
  const std::span<const Sample> twin(unpaired_model_.data(), n);
  std::vector<Sample> d;
  d.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    d.push_back(difference_of(m[i], twin[i]));
    peak_T_C_ = std::max(peak_T_C_, m[i].temperature_C);
  }
  own_.append(m);
  rig_model_->append(twin);
  difference_->append(d);
  unpaired_measured_.erase(unpaired_measured_.begin(),
                           unpaired_measured_.begin() + static_cast<std::ptrdiff_t>(n));
  unpaired_model_.erase(unpaired_model_.begin(),
                        unpaired_model_.begin() + static_cast<std::ptrdiff_t>(n));
}

void RunHistories::show_run() {
  if (!aside_) return;
  own_ = std::move(*aside_);
  aside_.reset();
  fitted_.reset();
  rig_model_.reset();
  difference_.reset();
  difference_shown_.reset();
  recompute_peak();
}

void RunHistories::recompute_peak() {
  peak_T_C_ = 0.0;
  for (const Sample& x : own_.samples()) peak_T_C_ = std::max(peak_T_C_, x.temperature_C);
}

std::size_t RunHistories::compared(const Scenario& s) const {
  return s.compare.size() >= kMinCompared && !showing_log() ? s.compare.size() - 1 : 0;
}

double RunHistories::whole_from_s(const Scenario& s) const {
  double from = -std::numeric_limits<double>::infinity();
  auto take = [&](const RunHistory& h) {
    if (h.thinned()) from = std::max(from, h.whole_samples().front().t_s);
  };
  take(own_);
  for (std::size_t i = 0; i < compared(s); ++i) take(*companions_[i]);
  return from;
}

std::vector<ComparedRun> RunHistories::runs(const Scenario& s,
                                            std::optional<std::pair<double, double>> range,
                                            bool whole_only) const {
  // Whole samples from the same time in every run: each history thins on its own, a frame
  // apart, and the comparison's rows pair samples by index.
  const double from = whole_only ? whole_from_s(s) : -std::numeric_limits<double>::infinity();
  auto chosen = [&](const RunHistory& h) {
    std::vector<Sample> out;
    for (const Sample& x : whole_only ? h.whole_samples() : h.samples()) {
      if (x.t_s < from) continue;
      if (!range || (x.t_s >= range->first && x.t_s <= range->second)) out.push_back(x);
    }
    return out;
  };
  const bool with_others = compared(s) > 0;
  const std::vector<std::string> labels =
      with_others ? comparison_labels(s.compare) : std::vector<std::string>{""};
  const std::vector<std::string> names =
      with_others ? comparison_names(s.compare) : std::vector<std::string>{""};
  const std::vector<int> colours = with_others ? compare_colours_of(s) : std::vector<int>{0};
  std::vector<ComparedRun> out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    ComparedRun r;
    r.label = labels[i];
    r.name = names[i];
    r.colour = colours[i];
    r.controller = with_others ? s.compare[i] : s.controller;
    r.samples = chosen(i == 0 ? own_ : *companions_[i - 1]);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace smarm::ui
