// Unit factors, one place for all: a value in the left unit times the factor is in the right.
// Inside the core everything is SI (docs/model.md §1); people see degrees, MPa and °C.
#pragma once

#include <numbers>

namespace smarm::units {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;  ///< degrees → radians
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;  ///< radians → degrees
inline constexpr double kPaPerMPa = 1e6;                        ///< MPa → Pa
inline constexpr double kKelvinOffset = 273.15;                 ///< °C + this = K

}  // namespace smarm::units
