// A number option of the rig commands, read strictly: "3.5" is, "3.5V", "nan" and "" are not.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

#include "app/smarm/exit_status.hpp"
#include "core/base/text.hpp"

namespace smarm::cli {

/// The finite number `text` is, else BadInput "OPTION TEXT: expected a number".
inline double rig_number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw BadInput(option + " " + excerpt(text) + ": expected a number");
  }
  return v;
}

}  // namespace smarm::cli
