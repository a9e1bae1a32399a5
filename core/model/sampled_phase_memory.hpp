// The phase model's branch memory (docs/model.md §3.2) read back from the martensite
// fraction alone, as a log or the window's history has it: the run's memory is inside the
// simulator, but which branch moved ξ, and from where, shows in ξ's samples. ξ falls only
// on the heating branch and rises only on the cooling one, and a branch's scale is the ξ it
// started from after the other moved last: the quasi-static rules of QuasiStaticPhase,
// applied to the moves of ξ instead of the moves of T.
#pragma once

#include "core/model/phase.hpp"

namespace smarm {

class SampledPhaseMemory {
 public:
  /// From the plant's start: ξ = 1 held, ξ_M = 1, ξ_A = 0, no branch moved yet.
  SampledPhaseMemory() = default;

  /// The next sample's ξ. A fall is the heating branch moving ξ, a rise the cooling one;
  /// a branch that starts after the other moved last takes the ξ of the sample before as
  /// its scale. Both branches moving ξ between two samples (a reversal inside one output
  /// interval) shows as the net move only.
  void add(double xi);
  /// Back to the plant's start.
  void reset() { *this = SampledPhaseMemory(); }

  /// The memory as it holds at the last sample: not following, ξ held at the last ξ, the
  /// scales and the branch that moved last. take_over_C(p, memory(), d) is then branch d's
  /// take-over point, and memory().scale(d) the scale it would have if it took over now.
  const PhaseMemory& memory() const { return memory_; }

 private:
  PhaseMemory memory_;
};

}  // namespace smarm
