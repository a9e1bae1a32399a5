// modelDescription.xml of the FMU (FMI 2.0 §2.2): the co-simulation capabilities, the units,
// the default experiment and every variable of fmu_variables() with the model structure.
#pragma once

#include <string>
#include <string_view>

#include "core/scenario/scenario.hpp"

namespace smarm {

/// The document for an FMU made from `scenario` (the file's), `guid` from fmu_guid(), naming
/// `tool` as its generation tool ("smarm 0.1.0"). The same inputs give the same bytes (no
/// date in it), so that an FMU made twice is the same file.
std::string model_description_xml(const Scenario& scenario, bool plant_only, std::string_view guid,
                                  std::string_view tool);

}  // namespace smarm
