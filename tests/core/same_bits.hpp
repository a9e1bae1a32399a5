// Two runs' samples compared bit for bit: every logged quantity of kSampleFields, the law
// that ran and its states (a NaN equals a NaN of the same bits). For the tests that a run
// continued, replayed or cut into calls is the same run.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>

#include "core/sim/sample.hpp"

namespace smarm::test {

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// The first difference of two samples ("temperature_C 26.6778 vs 26.6779"), or "".
inline std::string sample_difference(const Sample& a, const Sample& b) {
  auto text = [](std::string_view what, double x, double y) {
    std::ostringstream o;
    o.precision(17);
    o << what << ' ' << x << " vs " << y;
    return o.str();
  };
  for (const SampleField& f : kSampleFields) {
    if (!same_bits(a.*f.member, b.*f.member)) return text(f.column, a.*f.member, b.*f.member);
  }
  if (a.controller_kind != b.controller_kind) return "controller_kind";
  for (std::size_t i = 0; i < a.controller_state.size(); ++i) {
    if (!same_bits(a.controller_state[i], b.controller_state[i])) {
      return text("controller_state[" + std::to_string(i) + "]", a.controller_state[i],
                  b.controller_state[i]);
    }
  }
  return "";
}

/// Asserts that the two runs have the same samples, bit for bit, naming the first that differs.
inline void expect_same_bits(std::span<const Sample> a, std::span<const Sample> b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string d = sample_difference(a[i], b[i]);
    ASSERT_EQ(d, "") << "sample " << i << " at t = " << a[i].t_s;
  }
}

}  // namespace smarm::test
