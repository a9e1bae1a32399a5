// The safe temperature and stress of the wire that a teacher points at: the plots draw the
// limit line and shade the time over them, the 3D view warns when the wire passes them.
#pragma once

namespace smarm {

/// Where the wire stops being safe: over these it ages or breaks sooner (cues, not limits
/// the simulation enforces).
struct SafetyLimits {
  double max_temperature_C = 150.0;  ///< Safe wire temperature, °C.
  double max_stress_MPa = 200.0;     ///< Safe wire stress, MPa.
};

}  // namespace smarm
