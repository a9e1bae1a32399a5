// Every described field of a scenario (core/scenario/scenario_fields.hpp), changed alone: a
// valid scenario that differs from a base in that one field. The tests of the descriptions
// (tests/core/scenario_fields_test.cpp, tests/ui/settings_undo_test.cpp) walk these, so a
// field added to a description is tested without a line more.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/scenario/scenario_fields.hpp"

namespace smarm::testing {

struct FieldChange {
  std::string section;  ///< The section's JSON key ("" for the top level).
  std::string key;      ///< The field's key in it.
  std::string symbol;   ///< What the workbench calls it.
  Scenario changed;     ///< The base with that field alone changed.

  /// "solver.rtol"; "name" at the top level.
  std::string dotted() const { return section.empty() ? key : section + "." + key; }
};

namespace detail {

// A little away from v (1 % away, or 0.01 from zero): inside every rule a default keeps.
inline double nudged(double v) { return v == 0.0 ? 0.01 : v * 1.01; }

template <class Section, class Access>
void add_changes(const Scenario& base, Access section, std::vector<FieldChange>& out) {
  auto add = [&](std::string_view key, std::string_view symbol, auto change) {
    FieldChange c{std::string(Fields<Section>::key), std::string(key), std::string(symbol), base};
    change(section(c.changed));
    out.push_back(std::move(c));
  };
  Fields<Section>::visit(FieldVisitor{
      [&](const NumberField<Section>& f) {
        add(f.key, f.symbol,
            [&](Section& s) { s.*f.member = nudged(s.*f.member / f.to_si) * f.to_si; });
      },
      [&](const WholeField<Section>& f) {
        add(f.key, f.symbol, [&](Section& s) { s.*f.member += 1; });
      },
      [&](const TextField<Section>& f) {
        add(f.key, f.symbol, [&](Section& s) { s.*f.member += " (changed)"; });
      },
      [&](const FlagField<Section>& f) {
        add(f.key, f.symbol, [&](Section& s) { s.*f.member = !(s.*f.member); });
      },
      [&]<class Enum>(const ChoiceField<Section, Enum>& f) {
        add(f.key, f.symbol, [&](Section& s) {
          const auto at = std::find(f.values.begin(), f.values.end(), s.*f.member);
          s.*f.member = f.values[(at - f.values.begin() + 1) % f.values.size()];
        });
      },
  });
}

}  // namespace detail

/// One change per described field of every section, in the sections' and fields' order.
inline std::vector<FieldChange> every_field_change(const Scenario& base) {
  std::vector<FieldChange> out;
  detail::add_changes<Scenario>(
      base, [](Scenario& s) -> Scenario& { return s; }, out);
  detail::add_changes<PlantParameters>(
      base, [](Scenario& s) -> PlantParameters& { return s.plant; }, out);
  detail::add_changes<ActuatorSettings>(
      base, [](Scenario& s) -> ActuatorSettings& { return s.actuator; }, out);
  detail::add_changes<SolverSettings>(
      base, [](Scenario& s) -> SolverSettings& { return s.solver; }, out);
  return out;
}

}  // namespace smarm::testing
