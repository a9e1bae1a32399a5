// Scenarios: everything that defines a run, read from and written to JSON (nlohmann_json).
// The keys are listed in docs/model.md, "Scenario files". Unknown keys are errors. The
// fields of each section are described once, in core/scenario/scenario_fields.hpp.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/control/controller_settings.hpp"
#include "core/control/signal.hpp"
#include "core/model/parameters.hpp"
#include "core/scenario/figure_layout.hpp"
#include "core/scenario/json_text.hpp"  // parse_json_text(), for every reader of scenarios
#include "core/scenario/scenario_error.hpp"

namespace smarm {

/// Defaults from the convergence study of docs/model.md §6: within 0.002° RMS of the limit
/// of vanishing tolerances on every preset and regime the tests cover, and within 0.01°
/// under CVODE's other step rules. A member is a field of Fields<SolverSettings>
/// (core/scenario/scenario_fields.hpp) too: a test counts them.
struct SolverSettings {
  double rtol = 1e-9;
  double atol = 1e-11;       ///< On the scaled state (°C, MPa, rad, rad/s, V, J, s).
  double max_step_s = 0.05;  ///< Upper bound on CVODE's step, so no event hides inside one.
  long max_steps = 100000;   ///< Most internal steps between two outputs.
  /// A step grows once the error test allows this factor (CVODE's own rule waits for 1.5).
  double step_growth = 1.1;
  /// How far a heating/cooling drive or a branch rate must come back after crossing zero
  /// before that counts, relative to the terms it is the balance of: above rounding noise,
  /// and decades below anything that decides an outcome (docs/model.md §6).
  double switch_hysteresis = 1e-11;
  /// The model's own Jacobian (docs/model.md §3.8, §4.7) for CVODE's Newton iteration, not
  /// differences. Off by default: it rounds differently, and an unconverged outcome (a PID's
  /// clamping on a saturating step, docs/performance.md) then comes out the other way.
  bool analytic_jacobian = false;
  bool operator==(const SolverSettings&) const = default;
};

/// The size of the comparison palette: a colour for each entry of the longest compare list.
inline constexpr int kCompareColours = 4;

/// A member is a field of Fields<Scenario> (core/scenario/scenario_fields.hpp) or a section
/// of its own (plant, controller, actuator, compare and its colours, reference, solver): a
/// test counts them.
struct Scenario {
  std::string name = "untitled";
  std::string description;
  double duration_s = 60.0;
  double output_rate_hz = 100.0;
  /// What `smarm run --png/--svg/--pdf` draws unless --layout says otherwise.
  FigureLayout figure_layout = FigureLayout::stacked;
  /// Where the metrics start unless --metrics-from says (the Compare tab's "From t"), s.
  double metrics_from_s = 0.0;
  PlantParameters plant;
  /// The controller's type and parameters (defaults of the adaptive law; see
  /// core/control/controller_registry.hpp).
  ControllerSettings controller = default_controller_settings(kDefaultControllerKind);
  ActuatorSettings actuator;
  /// The controllers a comparison runs (2 to 4; empty: none named), each on this plant with
  /// this reference: `smarm compare` and the workbench's Compare mode start from them.
  std::vector<ControllerSettings> compare;
  /// The colour of each compare entry: an index into the comparison palette (0 … 3, each
  /// entry its own). An entry keeps its colour while it is in the list, so taking one out
  /// recolours no other (docs/model.md §4.5). Written as each entry's "colour"; empty (a
  /// file without colours): 0, 1, 2, … in the list's order.
  std::vector<int> compare_colours;
  std::optional<SignalSpec> reference = SignalSpec{};  ///< θ_d in degrees; none → no target.
  SolverSettings solver;

  /// Every member: what the window's modified mark and undo compare.
  bool operator==(const Scenario&) const = default;
};

/// Builds and validates a scenario. `base_dir` resolves relative table files.
Scenario scenario_from_json(const nlohmann::json& doc, const std::string& source,
                            const std::filesystem::path& base_dir = {});
/// The text of a scenario file: a regular file of at most kMaxScenarioBytes (ScenarioError
/// naming the file otherwise).
std::string read_scenario_text(const std::filesystem::path& path);
/// Reads a scenario file (errors name the file).
Scenario load_scenario_file(const std::filesystem::path& path);
/// Every key, explicitly: scenario_from_json(scenario_to_json(s)) == s.
nlohmann::json scenario_to_json(const Scenario& s);

/// Applies "a.b.c=VALUE" to a scenario document: VALUE is read as JSON when it parses
/// (numbers, true/false, quoted strings, objects), else taken as a string. Missing objects
/// on the path are created. Setting controller.type to another kind drops the old kind's
/// parameters from the controller object (the new kind starts from its defaults). Throws
/// ScenarioError("--set", …) on a malformed assignment.
void apply_override(nlohmann::json& doc, std::string_view assignment);
/// The node at a dotted key path ("controller.K") of a scenario document, or nullptr.
const nlohmann::json* find_key(const nlohmann::json& doc, const std::string& dotted);

/// The colour of each of s.compare's entries (see Scenario::compare_colours): the scenario's
/// when it gives them, else 0, 1, 2, … in order.
std::vector<int> compare_colours_of(const Scenario& s);
/// The colour a controller added to a compare list of `colours` takes: the lowest no entry
/// has, so no two living entries share one.
int free_compare_colour(const std::vector<int>& colours);

/// Throws ScenarioError if the scenario is not runnable (also used by the GUI before applying).
void validate(const Scenario& s, const std::string& source);

}  // namespace smarm
