// A claim a lesson step makes about the run where the step ends (docs/lessons.md,
// "Expectations"): `theta_deg > theta_ref_deg + 5`, `voltage_V == 0`,
// `abs(theta_deg - 30) < 0.5`, `max(theta_deg) - min(theta_deg) > 10`. The names are the
// CSV columns (docs/model.md §8) and the states of the step's controller; a name stands for
// its value in the last sample at or before the step's end, min(NAME) and max(NAME) for its
// extremes over the samples of the step.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "core/sim/sample.hpp"

namespace smarm {

struct ControllerKind;

/// Longest expectation, characters.
inline constexpr std::size_t kMaxExpectationChars = 200;

class Expectation {
 public:
  struct Node;

  /// What the two sides came to, and whether the claim holds (a NaN side never does).
  struct Outcome {
    bool holds = false;
    double lhs = 0.0;
    double rhs = 0.0;
  };

  /// Parses `text` (`SUM OP SUM`, `SUM == SUM ± TOL`) for a step whose run has the controller
  /// `kind` and, when `has_reference`, a reference. Throws std::invalid_argument with a
  /// short reason ("unknown name \"thta_deg\" (a column such as theta_deg, …)").
  static Expectation parse(std::string_view text, const ControllerKind& kind, bool has_reference);

  /// The claim on the samples of a step, the last of them where it ends (none: never holds).
  Outcome evaluate(std::span<const Sample> step) const;

  /// As written (trimmed).
  const std::string& text() const { return text_; }
  bool operator==(const Expectation& o) const { return text_ == o.text_; }

 private:
  std::string text_;
  std::shared_ptr<const Node> claim_;  ///< Immutable: copies share it.
};

}  // namespace smarm
