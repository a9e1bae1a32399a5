// The plant's equations as Help ▸ Model shows them (docs/model.md §3): the one text of them
// outside the docs, with the symbols each uses. The symbols are those of the parameter
// table (plant_parameter_table()), the sample (kSampleFields) and the derived quantities
// (plant_quantity_table()); a test holds every one to those tables and to docs/model.md.
#pragma once

#include <vector>

#include "core/base/equation.hpp"
#include "core/model/parameters.hpp"

namespace smarm {

/// Heat transfer (eq. 1–6), the phase branches (eq. 7–8) with the take-over points and the
/// direction under `p.branch_rule`, the constitutive model (eq. 9–10), kinematics and
/// dynamics (eq. 11–13) and the end stops, in the order of docs/model.md §3. The notes say
/// what `p.latent_heat` does to eq. (1).
std::vector<EquationGroup> plant_equations(const PlantParameters& p);

}  // namespace smarm
