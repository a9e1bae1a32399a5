#include "core/model/transformation_temperatures.hpp"

#include "core/model/phase.hpp"

namespace smarm {

TransformationTemperatures transformation_temperatures(const PlantParameters& p, double sigma_Pa) {
  const double austenite_K = stress_shift_K(p, Direction::heating, sigma_Pa);
  const double martensite_K = stress_shift_K(p, Direction::cooling, sigma_Pa);
  return {p.A_s_C + austenite_K, p.A_f_C + austenite_K, p.M_s_C + martensite_K,
          p.M_f_C + martensite_K};
}

}  // namespace smarm
