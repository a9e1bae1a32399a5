// Small text helpers: g++ 12 has no <format>, and messages only need numbers in %g form.
#pragma once

#include <cstdio>
#include <string>

namespace smarm {

/// A number as people read it in messages: shortest of fixed/scientific, 6 significant digits.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace smarm
