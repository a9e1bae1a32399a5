// A field of a scenario section as data: its key, the member it is, the symbol and unit the
// workbench shows, and the rule its value keeps. A section's description
// (core/scenario/scenario_fields.hpp) visits each of its fields once, as Drake's
// Serialize(Archive*) visits the fields of a config, and reading, writing, validation and the
// undo's change text all iterate it: a field added there reaches every one of them.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace smarm {

/// The interval a number must lie in, each end closed unless marked open (a missing end is
/// ±∞, closed: max_step_s may be ∞); NaN lies in none. `text` says it in a message, after
/// "must be " ("in (0, 1e6] s").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_open = false;
  double hi = std::numeric_limits<double>::infinity();
  bool hi_open = false;
  std::string_view text;

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

/// A real number: a JSON number in the file, scaled into the member.
template <class Section>
struct NumberField {
  std::string_view key;     ///< JSON key, unit suffix included ("max_step_s").
  double Section::*member;  ///< Where the value lives.
  std::string_view symbol;  ///< How the workbench names it in a change ("T_amb 25 → 30 °C").
  std::string_view unit;    ///< Of the file's value: "s", "°C", "deg", "1" (dimensionless).
  /// What validate() checks; none when the section checks itself (the plant's rules are in
  /// its table, the actuator's in check(ActuatorSettings)).
  std::optional<Range> rule = std::nullopt;
  double to_si = 1.0;  ///< The file's value × to_si = the member (π/180 for degrees).
};

/// A whole number: a file may give lo … hi (1e5 counts); validate() checks `rule`.
template <class Section>
struct WholeField {
  std::string_view key;
  long Section::*member;
  std::string_view symbol;
  long lo;
  long hi;
  std::optional<Range> rule = std::nullopt;
};

/// UTF-8 text.
template <class Section>
struct TextField {
  std::string_view key;
  std::string Section::*member;
  std::string_view symbol;
};

/// true or false ("latent heat on").
template <class Section>
struct FlagField {
  std::string_view key;
  bool Section::*member;
  std::string_view symbol;
};

/// One of a few named values, a string in the file ("unknown branch rule 'x' (known: …)").
template <class Section, class Enum>
struct ChoiceField {
  std::string_view key;
  Enum Section::*member;
  std::string_view symbol;
  std::span<const Enum> values;      ///< Every value, in the order messages list them.
  std::string_view (*name)(Enum e);  ///< A value's name in the file.

  /// The value of a name, or nothing.
  std::optional<Enum> parse(std::string_view text) const {
    for (Enum e : values) {
      if (name(e) == text) return e;
    }
    return std::nullopt;
  }
  /// "temperature, shifted_temperature".
  std::string known() const {
    std::string list;
    for (Enum e : values) list += (list.empty() ? "" : ", ") + std::string(name(e));
    return list;
  }
};

/// A visitor of fields from one callable per kind of field:
/// `Fields<S>::visit(FieldVisitor{[&](const NumberField<S>& f) {…}, …})`.
template <class... Callables>
struct FieldVisitor : Callables... {
  using Callables::operator()...;
};
// Spelled out for clang 14 (the fuzzing build), which does not deduce an aggregate's
// template arguments from its initializers as C++20 lets g++ do.
template <class... Callables>
FieldVisitor(Callables...) -> FieldVisitor<Callables...>;

}  // namespace smarm
