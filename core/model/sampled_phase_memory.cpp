#include "core/model/sampled_phase_memory.hpp"

#include <cmath>

namespace smarm {

void SampledPhaseMemory::add(double xi) {
  if (!std::isfinite(xi)) return;  // a log's missing value says nothing about the memory
  if (xi != memory_.xi) {
    // start() reads the scale from the held ξ, which is the sample before's.
    memory_.start(xi < memory_.xi ? Direction::heating : Direction::cooling);
  }
  memory_.hold(xi);
}

}  // namespace smarm
