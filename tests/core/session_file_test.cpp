// A session saved mid-run continues exactly (docs/sessions.md): the journal of a live run
// (its changes at the times they applied, the run cut into calls as the window's worker cuts
// it) written to a session file, read back and re-simulated, then continued, gives the
// samples of the run that never stopped, bit for bit. And the file is read strictly.
#include "core/io/session_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/base/file_io.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/run_journal.hpp"
#include "tests/core/same_bits.hpp"

namespace smarm {
namespace {

// A live run as the window makes it: advanced in uneven slices, changes applied between two
// slices through apply_change() and journaled with the time they applied at.
class LiveRun {
 public:
  explicit LiveRun(const Scenario& s) : sim_(std::make_unique<Simulator>(s)) { journal_.start = s; }

  void advance_in_slices(double t_s) {
    while (sim_->time_s() < t_s) {
      slice_ = slice_ > 0.05 ? 0.0137 : slice_ + 0.0111;  // uneven, off the grid
      sim_->advance_to(std::min(t_s, sim_->time_s() + slice_), samples_);
    }
  }
  void change(LiveChangeKind kind, const Scenario& after) {
    LiveChange c{.kind = kind, .t_s = sim_->time_s(), .after = after};
    apply_change(*sim_, {}, c);
    c.after = sim_->scenario();
    journal_.changes.push_back(c);
  }
  Simulator& sim() { return *sim_; }
  const RunJournal& journal() const { return journal_; }
  std::vector<Sample>& samples() { return samples_; }

 private:
  std::unique_ptr<Simulator> sim_;
  RunJournal journal_;
  std::vector<Sample> samples_;
  double slice_ = 0.0;
};

// The run: a gain changed at 7.3 s and a new reference at 15.2 s (between the window's
// slices, off the output grid), saved at T1 = 21 s.
LiveRun run_with_edits(double t1) {
  LiveRun live(load_preset("paper-tracking"));
  live.advance_in_slices(7.3);
  Scenario s = live.sim().scenario();
  s.controller.set("K", 4.0);
  live.change(LiveChangeKind::controller, s);
  live.advance_in_slices(15.2);
  s = live.sim().scenario();
  SignalSpec step;
  step.type = SignalType::step;
  step.offset = 20.0;
  step.amplitude = 25.0;
  step.start_s = 16.0;
  s.reference = step;
  live.change(LiveChangeKind::reference, s);
  live.advance_in_slices(t1);
  return live;
}

TEST(SessionFile, ASavedRunContinuesAsTheRunThatNeverStopped) {
  const double t1 = 21.0;
  const double t2 = 33.0;
  LiveRun live = run_with_edits(t1);
  Session saved;
  saved.journal = live.journal();
  saved.time_s = live.sim().time_s();
  const Session opened = session_from_text(session_to_text(saved), "run.smarm-session");
  ASSERT_EQ(opened.journal, saved.journal);
  ASSERT_EQ(opened.time_s, saved.time_s);

  // The uninterrupted run goes on to T2; the session's run is re-simulated to T1 in one
  // call per change, then continued to T2 in slices of its own.
  const std::size_t at_t1 = live.samples().size();
  live.advance_in_slices(t2);
  Simulator replayed(own_scenario(opened.journal));
  std::vector<Sample> again;
  replay_journal(replayed, opened.journal, opened.time_s, again);
  test::expect_same_bits(std::span(live.samples()).first(at_t1), again);
  const std::size_t again_t1 = again.size();
  for (double t = t1 + 0.5; t < t2; t += 1.7) replayed.advance_to(t, again);
  replayed.advance_to(t2, again);
  ASSERT_EQ(replayed.scenario(), live.sim().scenario());
  // (T1, T2] agree within 1e-9 as the issue asks; in fact bit for bit.
  const auto cont_live = std::span(live.samples()).subspan(at_t1);
  const auto cont_again = std::span(again).subspan(again_t1);
  ASSERT_EQ(cont_live.size(), static_cast<std::size_t>(std::lround((t2 - t1) * 100.0)));
  for (std::size_t i = 0; i < cont_live.size(); ++i) {
    ASSERT_NEAR(cont_again[i].theta_deg, cont_live[i].theta_deg, 1e-9) << cont_live[i].t_s;
  }
  test::expect_same_bits(cont_live, cont_again);
  // The reference change shows: θ_d is the step's 45° after 16 s.
  EXPECT_DOUBLE_EQ(cont_again.back().theta_ref_deg, 45.0);
}

TEST(SessionFile, EveryPartComesBack) {
  Session s;
  s.journal = run_with_edits(10.0).journal();  // both changes' kinds, the second past 10 s
  s.time_s = 20.0;
  s.markers = {{7.3, "K 10 → 4"}, {15.2, "θ_d: step, 20 → 45°"}};
  PinnedRunRecord pin;
  pin.label = "run 1: K 10, α 2, Γ 0.2";
  Scenario short_run = load_preset("step");
  short_run.duration_s = 3.0;
  pin.samples = Simulator(short_run).run_to_end();
  s.pinned.push_back(pin);
  s.pins_made = 4;
  s.view = {.shown = "plots",
            .text_scale = 2.0,
            .plot_window_s = 120.0,
            .speed = 5.0,
            .run_past_end = true,
            .cursor_s = 12.5,
            .enlarged_plot = 2,
            .metrics_from_s = 4.0};
  s.scenario_file = "/tmp/lecture.json";
  s.saved_scenario = load_preset("paper-tracking");
  const Session r = session_from_text(session_to_text(s), "all.smarm-session");
  EXPECT_EQ(r.journal, s.journal);
  EXPECT_EQ(r.time_s, 20.0);
  EXPECT_EQ(r.markers, s.markers);
  ASSERT_EQ(r.pinned.size(), 1u);
  EXPECT_EQ(r.pinned[0].label, pin.label);
  ASSERT_EQ(r.pinned[0].samples.size(), pin.samples.size());
  for (std::size_t i = 0; i < pin.samples.size(); ++i) {
    EXPECT_EQ(r.pinned[0].samples[i].t_s, pin.samples[i].t_s);  // times exactly
    // The rest as a CSV log keeps it: ten significant digits.
    EXPECT_NEAR(r.pinned[0].samples[i].theta_deg, pin.samples[i].theta_deg,
                1e-9 * std::max(1.0, std::abs(pin.samples[i].theta_deg)));
  }
  EXPECT_EQ(r.pins_made, 4);
  EXPECT_EQ(r.view, s.view);
  EXPECT_EQ(r.scenario_file, s.scenario_file);
  EXPECT_EQ(r.saved_scenario, s.saved_scenario);
}

TEST(SessionFile, ALongPinnedRunIsBoundedToItsExtremes) {
  std::vector<Sample> many(3 * kMaxPinnedSamples);
  for (std::size_t i = 0; i < many.size(); ++i) {
    many[i].t_s = static_cast<double>(i) * 0.01;
    many[i].theta_deg = std::sin(static_cast<double>(i) * 1e-3);
  }
  many[123456].theta_deg = 99.0;  // a spike keeps its place
  const auto kept = bounded_pinned_samples(many);
  EXPECT_LE(kept.size(), kMaxPinnedSamples);
  EXPECT_EQ(kept.front().t_s, many.front().t_s);
  EXPECT_EQ(kept.back().t_s, many.back().t_s);
  EXPECT_TRUE(std::any_of(kept.begin(), kept.end(), [](const Sample& x) {
    return x.theta_deg == 99.0 && std::abs(x.t_s - 1234.56) < 1e-9;
  }));
}

// The one-line refusal of a session text, or "" when it is read.
std::string refusal(const std::string& text) {
  try {
    session_from_text(text, "lecture.smarm-session");
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

std::string saved_text() {
  Session s;
  s.journal = run_with_edits(10.0).journal();
  s.time_s = 20.0;
  return session_to_text(s);
}

// Replaces the first `from` after `after` in `text`.
void replace(std::string& text, const std::string& from, const std::string& to,
             const std::string& after = "") {
  const auto at = text.find(from, text.find(after));
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

TEST(SessionFile, AnotherVersionIsRefused) {
  std::string text = saved_text();
  replace(text, "\"version\": 1", "\"version\": 2");
  EXPECT_EQ(refusal(text),
            "lecture.smarm-session: version: 2 is not the version this workbench reads (1)");
}

TEST(SessionFile, ATruncatedFileIsRefusedWithWhereItEnds) {
  const std::string text = saved_text();
  const std::string why = refusal(text.substr(0, text.size() / 2));
  EXPECT_EQ(why.rfind("lecture.smarm-session:", 0), 0u) << why;
  EXPECT_NE(why.find("is cut short"), std::string::npos) << why;
}

TEST(SessionFile, AScenarioThatNoLongerValidatesIsRefusedNamingItsKey) {
  std::string text = saved_text();
  // The start's voltage limits the wrong way round, as a hand edit or a stricter rule leaves.
  replace(text, "\"v_max_V\": 10.0", "\"v_max_V\": -1.0", "\"scenario\": {");
  const std::string why = refusal(text);
  EXPECT_EQ(why.rfind("lecture.smarm-session: scenario.actuator", 0), 0u) << why;
}

TEST(SessionFile, UnknownKeysAndBadValuesAreRefused) {
  std::string text = saved_text();
  replace(text, "\"time_s\": 20.0", "\"time_s\": 20.0, \"colour\": 1");
  EXPECT_EQ(refusal(text), "lecture.smarm-session: colour: unknown key");
  text = saved_text();
  replace(text, "\"time_s\": 20.0", "\"time_s\": 3.0");  // before the changes
  EXPECT_EQ(refusal(text), "lecture.smarm-session: time_s: is before the last change");
  text = saved_text();
  replace(text, "\"change\": \"controller\"", "\"change\": \"colour\"");
  EXPECT_EQ(refusal(text).rfind("lecture.smarm-session: changes[0].change: must be", 0), 0u);
  EXPECT_EQ(refusal("[1, 2]"),
            "lecture.smarm-session: is not a session file (its text is not a JSON object)");
  EXPECT_EQ(refusal("{\"format\": \"smarm-scenario\"}"),
            "lecture.smarm-session: format: must be \"smarm-session\": this is not a session file");
}

TEST(SessionFile, IsWrittenWholeAndReadBoundedFromDisk) {
  const auto dir = std::filesystem::temp_directory_path() / "smarm_session_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "a.smarm-session";
  Session s;
  s.journal.start = load_preset("step");
  s.time_s = 1.5;
  save_session_file(path, s);
  EXPECT_EQ(load_session_file(path).journal, s.journal);
  EXPECT_THROW(load_session_file(dir), FileError);  // a folder
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smarm
