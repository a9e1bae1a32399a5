// An equation as the window's Help ▸ Model shows it (docs/model.md §3–4): its number, its
// text in a light markup, and the symbols it uses, so the text is written once, in the core,
// and every symbol can be looked up (unit, present value) and checked against the docs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace smarm {

/// One equation or rule. `text` is plain Unicode math (², ⁻¹, θ̇, β̂ are characters) with one
/// piece of markup: `X_abc` writes abc as X's subscript, the subscript running over letters
/// and digits (`T_amb`, `ξ_M`, `x*_A`). `symbols` names, in the spelling of the quantity
/// tables (docs/model.md §2, §3.7, §4, §8), every quantity the text uses.
struct Equation {
  std::string number;  ///< "(7)", "(1), (2)", or empty for a rule without a number.
  std::string text;
  std::vector<std::string> symbols;
  std::string note;  ///< When it applies, or what it means; the same markup. May be empty.
};

/// Equations of one topic, as docs/model.md groups them.
struct EquationGroup {
  std::string title;    ///< "Heat transfer"
  std::string section;  ///< "§3.1, eq. 1–6": where docs/model.md derives it.
  std::vector<Equation> equations;
};

/// The markup as HTML: &, < and > escaped, `X_abc` as X<sub>abc</sub>, and a run of spaces
/// kept (each but the last as &nbsp;).
std::string equation_html(std::string_view text);

}  // namespace smarm
