// The SMA arm as an FMI 2.0 co-simulation slave (docs/fmu.md), with no FMI C types: the
// variables, the standard's allowed sequence of calls (§4.2.4), doStep over the project's
// Simulator, and the whole state taken, put back and serialized (core/fmu/fmu_state.hpp).
// fmu/fmi2_functions.cpp is the C face over it.
//
// A refused call (one out of order, an unknown value reference, a NaN, a value the scenario's
// rules refuse, a bad state) returns FmuStatus::error with one line through the logger and
// changes nothing: the instance stays where it was. A solver failure in a step returns
// FmuStatus::error and puts the instance in the error mode, from which only getting values,
// putting a saved state back, reset and freeing are allowed, as the standard says.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/fmu/fmu_state.hpp"
#include "core/fmu/fmu_variables.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {

/// fmi2Status's values, in its order.
enum class FmuStatus { ok, warning, discard, error, fatal };

class FmuModel {
 public:
  /// Hears each message: its status, a category ("logStatusError", "logAll") and the text.
  using Logger = std::function<void(FmuStatus, std::string_view category, const std::string&)>;

  /// An instance of the FMU made from `scenario` (the scenario file's, not yet the model's:
  /// fmu_model_scenario() is applied here), in the mode Instantiated. `base_dir` resolves a
  /// table signal's file in a deserialized state (the FMU's resources folder). Throws
  /// ScenarioError when the scenario cannot run.
  FmuModel(const Scenario& scenario, bool plant_only, std::filesystem::path base_dir,
           Logger logger);
  ~FmuModel();
  FmuModel(const FmuModel&) = delete;
  FmuModel& operator=(const FmuModel&) = delete;

  const std::vector<FmuVariable>& variables() const { return variables_; }
  FmuMode mode() const { return state_.mode; }
  /// The FMU's time: the experiment's start plus the simulated time, s.
  double time_s() const;
  bool plant_only() const { return plant_only_; }

  /// fmi2SetupExperiment: the tolerance becomes the solver's relative tolerance; the
  /// scenario's t = 0 is the experiment's start. The stop time is not a limit.
  FmuStatus setup_experiment(std::optional<double> tolerance, double start_time_s);
  FmuStatus enter_initialization();
  FmuStatus exit_initialization();
  FmuStatus terminate();
  /// Back to Instantiated with the scenario's values, as freshly instantiated.
  FmuStatus reset();

  /// Values of `type` by value reference, in the variables' units (a Boolean 0 or 1).
  FmuStatus get(FmuType type, std::span<const unsigned> vr, std::span<double> values);
  /// Sets parameters and inputs: before the run they change the scenario it starts from;
  /// between steps they are live changes applied at the start of the next doStep, from the
  /// communication point on (Simulator::set_*). Checked first: none is taken when one is
  /// refused.
  FmuStatus set(FmuType type, std::span<const unsigned> vr, std::span<const double> values);
  /// fmi2DoStep: integrates from `communication_point_s` (the time reached) over `step_s`,
  /// handling every event inside, as `smarm run` does.
  FmuStatus do_step(double communication_point_s, double step_s);

  FmuStatus get_state(FmuSnapshot& out);
  /// Puts a state back: the run is made again from t = 0 through its journal (its cost
  /// grows with the simulated time: docs/fmu.md).
  FmuStatus set_state(const FmuSnapshot& s);
  /// A state from fmi2SerializeFMUstate's bytes (error on bytes that are not one).
  FmuStatus deserialize(std::string_view bytes, FmuSnapshot& out);
  /// Checks that a call of the state functions is allowed now.
  FmuStatus check_state_call(const char* call);

  /// fmi2GetRealStatus(fmi2LastSuccessfulTime) and fmi2GetBooleanStatus(fmi2Terminated).
  FmuStatus last_successful_time(double& t_s);
  FmuStatus terminated(bool& yes);

  /// Logs and returns `status`: the C face's own refusals (a null pointer, an unsupported
  /// function) go through here too.
  FmuStatus report(FmuStatus status, const std::string& message);

 private:
  const FmuVariable* variable(unsigned vr) const;
  bool allowed(const char* call, std::initializer_list<FmuMode> modes);
  Scenario current_scenario() const;
  void build_simulator();
  void apply(const std::vector<FmuChange>& changes);
  void advance(double t_s);

  Scenario scenario_;  ///< The model scenario as instantiated (reset goes back to it).
  bool plant_only_;
  std::filesystem::path base_dir_;
  Logger logger_;
  std::vector<FmuVariable> variables_;
  FmuSnapshot state_;
  std::unique_ptr<Simulator> sim_;  ///< From the initialization mode on.
  std::vector<Sample> scratch_;     ///< The samples a step makes, dropped.
};

}  // namespace smarm
