// The description of each scenario section whose keys are fields (docs/model.md §7): the top
// level's own values, the solver, the actuator and the plant. Each lists its fields once, in
// the order a file is read; reading and writing JSON (scenario.cpp), validate(), the tests and
// the workbench's undo (ui/session/settings_undo.cpp) iterate it, and Scenario's == compares
// every member. The controller, the compare list and the reference are described by the
// controller registry and SignalSpec instead.
#pragma once

#include <string_view>

#include "core/control/controller_settings.hpp"
#include "core/model/parameters.hpp"
#include "core/scenario/field.hpp"
#include "core/scenario/scenario.hpp"

namespace smarm {

/// `Fields<S>::key` is the JSON key of section S (empty for the top level), and
/// `Fields<S>::visit(v)` calls v once with each field of S: a NumberField<S>, WholeField<S>,
/// TextField<S>, FlagField<S> or ChoiceField<S, E>.
template <class Section>
struct Fields;

/// The top level's own values (its sections are members of their own).
template <>
struct Fields<Scenario> {
  static constexpr std::string_view key = "";
  template <class Visitor>
  static void visit(Visitor&& v) {
    using S = Scenario;
    v(TextField<S>{"name", &S::name, "name"});
    v(TextField<S>{"description", &S::description, "description"});
    v(NumberField<S>{"duration_s", &S::duration_s, "duration", "s",
                     Range{.lo = 0.0, .lo_open = true, .hi = 1e6, .text = "in (0, 1e6] s"}});
    v(NumberField<S>{"output_rate_hz", &S::output_rate_hz, "output rate", "Hz",
                     Range{.lo = 0.0, .lo_open = true, .hi = 10000.0, .text = "in (0, 10000] Hz"}});
    v(NumberField<S>{"metrics_from_s", &S::metrics_from_s, "metrics from", "s",
                     Range{.lo = 0.0, .hi_open = true, .text = "0 or more seconds"}});
    v(ChoiceField<S, FigureLayout>{"figure_layout", &S::figure_layout, "layout", kFigureLayouts,
                                   &to_string});
  }
};

template <>
struct Fields<SolverSettings> {
  static constexpr std::string_view key = "solver";
  template <class Visitor>
  static void visit(Visitor&& v) {
    using S = SolverSettings;
    v(NumberField<S>{"rtol", &S::rtol, "rtol", "1",
                     Range{.lo = 1e-12, .hi = 0.1, .text = "in [1e-12, 0.1]"}});
    v(NumberField<S>{"atol", &S::atol, "atol", "1",
                     Range{.lo = 0.0, .lo_open = true, .hi = 1.0, .text = "in (0, 1]"}});
    v(NumberField<S>{"max_step_s", &S::max_step_s, "max step", "s",
                     Range{.lo = 0.0, .lo_open = true, .text = "positive"}});
    v(WholeField<S>{"max_steps", &S::max_steps, "max steps", 1, 100'000'000,
                    Range{.lo = 1.0, .text = "at least 1"}});
    v(NumberField<S>{"switch_hysteresis", &S::switch_hysteresis, "switch hysteresis", "1",
                     Range{.lo = 1e-15, .hi = 1e-3, .text = "in [1e-15, 1e-3]"}});
    // Exactly 1 would be CVODE's "use the default" (1.5), not "always grow".
    v(NumberField<S>{"step_growth", &S::step_growth, "step growth", "1",
                     Range{.lo = 1.0, .lo_open = true, .hi = 10.0, .text = "in (1, 10]"}});
    v(FlagField<S>{"analytic_jacobian", &S::analytic_jacobian, "analytic Jacobian"});
  }
};

/// Checked as a whole by check(ActuatorSettings) (core/control/controller_registry.hpp).
template <>
struct Fields<ActuatorSettings> {
  static constexpr std::string_view key = "actuator";
  template <class Visitor>
  static void visit(Visitor&& v) {
    using S = ActuatorSettings;
    v(NumberField<S>{"v_min_V", &S::v_min_V, "V_min", "V"});
    v(NumberField<S>{"v_max_V", &S::v_max_V, "V_max", "V"});
    v(NumberField<S>{"anti_windup_time_s", &S::anti_windup_time_s, "T_t", "s"});
  }
};

/// The numbers are plant_parameter_table()'s rows (their rules too: validate(PlantParameters)
/// checks them); then the two switches of the model.
template <>
struct Fields<PlantParameters> {
  static constexpr std::string_view key = "plant";
  template <class Visitor>
  static void visit(Visitor&& v) {
    using S = PlantParameters;
    for (const PlantParameterInfo& info : plant_parameter_table()) {
      v(NumberField<S>{info.key, info.member, info.symbol, info.unit, std::nullopt, info.to_si});
    }
    v(FlagField<S>{"latent_heat", &S::latent_heat, "latent heat"});
    v(ChoiceField<S, BranchRule>{"branch_rule", &S::branch_rule, "branch rule", kBranchRules,
                                 &to_string});
  }
};

}  // namespace smarm
