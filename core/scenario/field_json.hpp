// A described section (core/scenario/scenario_fields.hpp) to and from JSON, and its rules:
// what scenario_from_json(), scenario_to_json() and validate() do with each field.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"
#include "core/scenario/scenario_fields.hpp"
#include "core/scenario/strict_reader.hpp"

namespace smarm {

/// Reads each field the object has into `s` (a value in the file's unit, scaled); a key the
/// object lacks leaves its field as it was. Unknown keys are the caller's (r.finish()).
template <class Section>
void read_fields(StrictReader& r, Section& s) {
  Fields<Section>::visit(FieldVisitor{
      [&](const NumberField<Section>& f) {
        double v = s.*f.member / f.to_si;
        r.number(f.key, v);
        s.*f.member = v * f.to_si;
      },
      [&](const WholeField<Section>& f) { r.integer(f.key, s.*f.member, f.lo, f.hi); },
      [&](const TextField<Section>& f) { r.string(f.key, s.*f.member); },
      [&](const FlagField<Section>& f) { r.boolean(f.key, s.*f.member); },
      [&]<class Enum>(const ChoiceField<Section, Enum>& f) {
        std::string name(f.name(s.*f.member));
        r.string(f.key, name);
        const auto value = f.parse(name);
        if (!value) {
          const std::string quoted = "'" + excerpt(name) + "'";
          r.fail(f.key,
                 "unknown " + std::string(f.symbol) + " " + quoted + " (known: " + f.known() + ")");
        }
        s.*f.member = *value;
      }});
}

/// Reads the section's object when the document `top` has one: its fields, and no other key.
template <class Section>
void read_section(StrictReader& top, Section& s, const std::string& source) {
  if (const nlohmann::json* obj = top.find(Fields<Section>::key)) {
    StrictReader r(*obj, std::string(Fields<Section>::key), source);
    read_fields(r, s);
    r.finish();
  }
}

/// Every field of `s` as a JSON object, in the file's units.
template <class Section>
nlohmann::json write_fields(const Section& s) {
  nlohmann::json j = nlohmann::json::object();
  Fields<Section>::visit(FieldVisitor{
      [&](const NumberField<Section>& f) { j[std::string(f.key)] = s.*f.member / f.to_si; },
      [&](const WholeField<Section>& f) { j[std::string(f.key)] = s.*f.member; },
      [&](const TextField<Section>& f) { j[std::string(f.key)] = s.*f.member; },
      [&](const FlagField<Section>& f) { j[std::string(f.key)] = s.*f.member; },
      [&]<class Enum>(const ChoiceField<Section, Enum>& f) {
        j[std::string(f.key)] = std::string(f.name(s.*f.member));
      }});
  return j;
}

/// Throws ScenarioError(source, "section.key", "must be RULE (got VALUE)") for the first
/// field, in visiting order, outside its rule.
template <class Section>
void check_fields(const Section& s, const std::string& source) {
  const std::string section(Fields<Section>::key);
  auto check = [&](std::string_view key, const std::optional<Range>& rule, double value,
                   const std::string& shown) {
    if (rule && !rule->contains(value)) {
      throw ScenarioError(source, join_key(section, key),
                          "must be " + std::string(rule->text) + " (got " + shown + ")");
    }
  };
  Fields<Section>::visit(FieldVisitor{
      [&](const NumberField<Section>& f) {
        const double v = s.*f.member / f.to_si;
        check(f.key, f.rule, v, num(v));
      },
      [&](const WholeField<Section>& f) {
        check(f.key, f.rule, static_cast<double>(s.*f.member), std::to_string(s.*f.member));
      },
      [](const auto&) {}});  // text, flags and choices are checked as they are read
}

}  // namespace smarm
