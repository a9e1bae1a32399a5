// The transformation temperatures a stress moves the wire's phase change to (docs/model.md
// §3.2): what the plots mark as A_s…A_f and M_f…M_s, where eq. (7)–(8) start and finish.
#pragma once

#include "core/model/parameters.hpp"

namespace smarm {

/// A_s, A_f, M_s and M_f at one stress, °C.
struct TransformationTemperatures {
  double A_s_C = 0.0;  ///< Austenite start: the heating branch (eq. 7) begins here.
  double A_f_C = 0.0;  ///< Austenite finish: ξ reaches 0.
  double M_s_C = 0.0;  ///< Martensite start: the cooling branch (eq. 8) begins here.
  double M_f_C = 0.0;  ///< Martensite finish: ξ reaches 1.
};

/// The four temperatures at stress σ (Pa): the zero-stress ones of the parameters, A_s and
/// A_f raised by σ/C_A, M_s and M_f by σ/C_M. The branches depend on T and σ only through
/// x = T − σ/C, so a branch's range A_s ≤ x ≤ A_f is A_s + σ/C_A ≤ T ≤ A_f + σ/C_A
/// (docs/model.md §3.2).
TransformationTemperatures transformation_temperatures(const PlantParameters& p, double sigma_Pa);

}  // namespace smarm
