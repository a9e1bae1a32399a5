// The FMU's C entry points (FMI 2.0 co-simulation) over core/fmu's FmuModel. Each function
// checks its instance and pointers, converts FMI's types and turns every exception into
// fmi2Error with a message through the logger: nothing thrown crosses into the importer.
// Only these functions are exported (fmi2.map, -fvisibility=hidden).
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "app/fmu/fmi2_api.hpp"
#include "core/fmu/fmu_model.hpp"
#include "core/fmu/fmu_resources.hpp"

namespace {

using smarm::FmuModel;
using smarm::FmuSnapshot;
using smarm::FmuStatus;
using smarm::FmuType;

// Tells one of our instances from a stale or foreign pointer.
constexpr std::uint64_t kMagic = 0x534d41524d464d55ull;  // "SMARMFMU"

struct Instance {
  std::uint64_t magic = kMagic;
  std::string name;
  fmi2CallbackLogger logger = nullptr;
  fmi2ComponentEnvironment environment = nullptr;
  bool logging_on = false;
  std::unique_ptr<FmuModel> model;
};

fmi2Status status_of(FmuStatus s) { return static_cast<fmi2Status>(static_cast<int>(s)); }

// Errors and warnings always reach the logger, as they are the only way the importer learns
// why a call failed; anything else only with debug logging on.
void log_through(fmi2CallbackLogger logger, fmi2ComponentEnvironment env, const char* name,
                 bool logging_on, FmuStatus status, std::string_view category,
                 const std::string& message) {
  if (!logger) return;
  if (status == FmuStatus::ok && !logging_on) return;
  const std::string cat(category);
  logger(env, name, status_of(status), cat.c_str(), "%s", message.c_str());
}

Instance* instance(fmi2Component c) {
  auto* i = static_cast<Instance*>(c);
  return i && i->magic == kMagic && i->model ? i : nullptr;
}

// Runs `f` on the instance, turning what it throws into fmi2Error.
template <class F>
fmi2Status guarded(fmi2Component c, const char* call, F&& f) {
  Instance* i = instance(c);
  if (!i) return fmi2Error;  // no instance: nowhere to log to
  try {
    return status_of(f(*i));
  } catch (const std::bad_alloc&) {
    return status_of(i->model->report(FmuStatus::error, std::string(call) + ": out of memory"));
  } catch (const std::exception& e) {
    return status_of(i->model->report(FmuStatus::error, std::string(call) + ": " + e.what()));
  } catch (...) {
    return status_of(i->model->report(FmuStatus::error, std::string(call) + ": failed"));
  }
}

bool arrays_given(Instance& i, const char* call, const void* vr, std::size_t n, const void* v) {
  if (n == 0 || (vr && v)) return true;
  i.model->report(FmuStatus::error, std::string(call) + ": a null array");
  return false;
}

template <class T>
fmi2Status get_values(fmi2Component c, const char* call, FmuType type,
                      const fmi2ValueReference vr[], std::size_t n, T value[]) {
  return guarded(c, call, [&](Instance& i) {
    if (!arrays_given(i, call, vr, n, value)) return FmuStatus::error;
    std::vector<double> v(n);
    const FmuStatus s = i.model->get(type, {vr, n}, v);
    if (s == FmuStatus::ok)
      for (std::size_t k = 0; k < n; ++k) value[k] = static_cast<T>(v[k]);
    return s;
  });
}

template <class T>
fmi2Status set_values(fmi2Component c, const char* call, FmuType type,
                      const fmi2ValueReference vr[], std::size_t n, const T value[]) {
  return guarded(c, call, [&](Instance& i) {
    if (!arrays_given(i, call, vr, n, value)) return FmuStatus::error;
    std::vector<double> v(value, value + n);
    if (type == FmuType::boolean)
      for (double& x : v) x = x != 0.0 ? 1.0 : 0.0;
    return i.model->set(type, {vr, n}, v);
  });
}

FmuSnapshot* snapshot(fmi2FMUstate s) { return static_cast<FmuSnapshot*>(s); }

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, std::size_t,
                               const fmi2String[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](Instance& i) {
    i.logging_on = loggingOn != fmi2False;
    return FmuStatus::ok;
  });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean,
                              fmi2Boolean loggingOn) {
  const fmi2CallbackLogger logger = functions ? functions->logger : nullptr;
  const fmi2ComponentEnvironment env = functions ? functions->componentEnvironment : nullptr;
  const char* name = instanceName ? instanceName : "";
  auto fail = [&](const std::string& message) -> fmi2Component {
    log_through(logger, env, name, true, FmuStatus::error, "logStatusError",
                "fmi2Instantiate: " + message);
    return nullptr;
  };
  try {
    if (!instanceName || !*instanceName) return fail("no instance name");
    if (fmuType != fmi2CoSimulation) return fail("this FMU is for co-simulation only");
    if (!fmuResourceLocation) return fail("no fmuResourceLocation");
    const smarm::FmuResources r =
        smarm::read_fmu_resources(smarm::path_of_file_uri(fmuResourceLocation));
    if (!fmuGUID || r.guid != fmuGUID) {
      return fail(std::string("the GUID ") + (fmuGUID ? fmuGUID : "(none)") +
                  " is not this FMU's, " + r.guid + " (another modelDescription.xml?)");
    }
    auto i = std::make_unique<Instance>();
    i->name = name;
    i->logger = logger;
    i->environment = env;
    i->logging_on = loggingOn != fmi2False;
    Instance* raw = i.get();
    i->model = std::make_unique<FmuModel>(
        r.scenario, r.plant_only, smarm::path_of_file_uri(fmuResourceLocation),
        [raw](FmuStatus s, std::string_view category, const std::string& message) {
          log_through(raw->logger, raw->environment, raw->name.c_str(), raw->logging_on, s,
                      category, message);
        });
    return i.release();
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

void fmi2FreeInstance(fmi2Component c) {
  if (Instance* i = instance(c)) {
    i->magic = 0;
    delete i;
  }
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean, fmi2Real) {
  return guarded(c, "fmi2SetupExperiment", [&](Instance& i) {
    return i.model->setup_experiment(
        toleranceDefined ? std::optional<double>(tolerance) : std::nullopt, startTime);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode",
                 [](Instance& i) { return i.model->enter_initialization(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode",
                 [](Instance& i) { return i.model->exit_initialization(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [](Instance& i) { return i.model->terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](Instance& i) { return i.model->reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       fmi2Real value[]) {
  return get_values(c, "fmi2GetReal", FmuType::real, vr, n, value);
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                          fmi2Integer value[]) {
  return get_values(c, "fmi2GetInteger", FmuType::integer, vr, n, value);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                          fmi2Boolean value[]) {
  return get_values(c, "fmi2GetBoolean", FmuType::boolean, vr, n, value);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                         fmi2String[]) {
  return guarded(c, "fmi2GetString", [&](Instance& i) {
    if (n == 0) return FmuStatus::ok;
    return i.model->report(FmuStatus::error, "fmi2GetString: the FMU has no String variable (" +
                                                 std::to_string(vr ? vr[0] : 0) + ")");
  });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       const fmi2Real value[]) {
  return set_values(c, "fmi2SetReal", FmuType::real, vr, n, value);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                          const fmi2Integer value[]) {
  return set_values(c, "fmi2SetInteger", FmuType::integer, vr, n, value);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                          const fmi2Boolean value[]) {
  return set_values(c, "fmi2SetBoolean", FmuType::boolean, vr, n, value);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                         const fmi2String[]) {
  return guarded(c, "fmi2SetString", [&](Instance& i) {
    if (n == 0) return FmuStatus::ok;
    return i.model->report(FmuStatus::error, "fmi2SetString: the FMU has no String variable (" +
                                                 std::to_string(vr ? vr[0] : 0) + ")");
  });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2GetFMUstate", [&](Instance& i) {
    if (!state) return i.model->report(FmuStatus::error, "fmi2GetFMUstate: a null pointer");
    FmuSnapshot s;
    const FmuStatus status = i.model->get_state(s);
    if (status != FmuStatus::ok) return status;
    // A state given back is overwritten (the standard's reuse of an earlier state).
    if (*state) {
      *snapshot(*state) = std::move(s);
    } else {
      *state = new FmuSnapshot(std::move(s));
    }
    return FmuStatus::ok;
  });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, "fmi2SetFMUstate", [&](Instance& i) {
    if (!state) return i.model->report(FmuStatus::error, "fmi2SetFMUstate: a null state");
    return i.model->set_state(*snapshot(state));
  });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2FreeFMUstate", [&](Instance& i) {
    if (!state) return i.model->report(FmuStatus::error, "fmi2FreeFMUstate: a null pointer");
    delete snapshot(*state);
    *state = nullptr;
    return FmuStatus::ok;
  });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, std::size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize", [&](Instance& i) {
    if (!state || !size) {
      return i.model->report(FmuStatus::error, "fmi2SerializedFMUstateSize: a null pointer");
    }
    if (i.model->check_state_call("fmi2SerializedFMUstateSize") != FmuStatus::ok) {
      return FmuStatus::error;
    }
    *size = smarm::serialize(*snapshot(state)).size();
    return FmuStatus::ok;
  });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[],
                                 std::size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](Instance& i) {
    if (!state || !bytes) {
      return i.model->report(FmuStatus::error, "fmi2SerializeFMUstate: a null pointer");
    }
    if (i.model->check_state_call("fmi2SerializeFMUstate") != FmuStatus::ok) {
      return FmuStatus::error;
    }
    const std::string text = smarm::serialize(*snapshot(state));
    if (text.size() != size) {
      return i.model->report(FmuStatus::error, "fmi2SerializeFMUstate: the buffer is " +
                                                   std::to_string(size) + " bytes, the state " +
                                                   std::to_string(text.size()) +
                                                   " (fmi2SerializedFMUstateSize)");
    }
    std::memcpy(bytes, text.data(), size);
    return FmuStatus::ok;
  });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], std::size_t size,
                                   fmi2FMUstate* state) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](Instance& i) {
    if (!bytes || !state) {
      return i.model->report(FmuStatus::error, "fmi2DeSerializeFMUstate: a null pointer");
    }
    FmuSnapshot s;
    const FmuStatus status = i.model->deserialize({bytes, size}, s);
    if (status != FmuStatus::ok) return status;
    if (*state) {
      *snapshot(*state) = std::move(s);
    } else {
      *state = new FmuSnapshot(std::move(s));
    }
    return FmuStatus::ok;
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                        const fmi2ValueReference[], std::size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return guarded(c, "fmi2GetDirectionalDerivative", [](Instance& i) {
    return i.model->report(FmuStatus::error,
                           "fmi2GetDirectionalDerivative: not provided "
                           "(providesDirectionalDerivative is false)");
  });
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return guarded(c, "fmi2SetRealInputDerivatives", [](Instance& i) {
    return i.model->report(FmuStatus::error,
                           "fmi2SetRealInputDerivatives: inputs are held over a step "
                           "(canInterpolateInputs is false)");
  });
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return guarded(c, "fmi2GetRealOutputDerivatives", [](Instance& i) {
    return i.model->report(FmuStatus::error,
                           "fmi2GetRealOutputDerivatives: not provided "
                           "(maxOutputDerivativeOrder is 0)");
  });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean) {
  return guarded(c, "fmi2DoStep", [&](Instance& i) {
    return i.model->do_step(currentCommunicationPoint, communicationStepSize);
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(c, "fmi2CancelStep", [](Instance& i) {
    return i.model->report(FmuStatus::error,
                           "fmi2CancelStep: no step runs asynchronously "
                           "(canRunAsynchronuously is false)");
  });
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return guarded(c, "fmi2GetStatus", [](Instance& i) {
    return i.model->report(FmuStatus::discard,
                           "fmi2GetStatus: no step runs asynchronously; doStep's status is "
                           "its return value");
  });
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus", [&](Instance& i) {
    if (!value) return i.model->report(FmuStatus::error, "fmi2GetRealStatus: a null pointer");
    if (s != fmi2LastSuccessfulTime) {
      return i.model->report(FmuStatus::discard,
                             "fmi2GetRealStatus: only fmi2LastSuccessfulTime is a Real status");
    }
    return i.model->last_successful_time(*value);
  });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, "fmi2GetIntegerStatus", [](Instance& i) {
    return i.model->report(FmuStatus::discard, "fmi2GetIntegerStatus: no Integer status");
  });
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus", [&](Instance& i) {
    if (!value) return i.model->report(FmuStatus::error, "fmi2GetBooleanStatus: a null pointer");
    if (s != fmi2Terminated) {
      return i.model->report(FmuStatus::discard,
                             "fmi2GetBooleanStatus: only fmi2Terminated is a Boolean status");
    }
    bool yes = false;
    const FmuStatus status = i.model->terminated(yes);
    *value = yes ? fmi2True : fmi2False;
    return status;
  });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, "fmi2GetStringStatus", [](Instance& i) {
    return i.model->report(FmuStatus::discard,
                           "fmi2GetStringStatus: no String status (no step is pending)");
  });
}

}  // extern "C"
