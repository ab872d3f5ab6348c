// The exported FMI 2.0 co-simulation functions (fmi2.h) of f111sim.so:
// each checks its pointer arguments, catches everything (no exception may
// cross the C boundary) and calls the instance (fmu_instance.h).

#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>

#include "fmi2.h"
#include "fmu_instance.h"
#include "fmu_model.h"

namespace {

using f111::fmu::Instance;
using f111::fmu::Phase;
using f111::fmu::SavedState;

Instance* instance_of(fmi2Component c) { return static_cast<Instance*>(c); }

// Runs body on the instance; an exception is an error (bad_alloc fatal),
// logged through the instance's logger.
template <typename Body>
fmi2Status guarded(fmi2Component c, const char* function, Body&& body) noexcept {
  Instance* instance = instance_of(c);
  if (instance == nullptr) return fmi2Error;  // no logger to tell
  try {
    if (instance->phase() == Phase::kFatal) return fmi2Fatal;
    instance->log_call(function);
    return body(*instance);
  } catch (const std::bad_alloc&) {
    try {
      instance->log(fmi2Fatal, "logStatusError", std::string(function) + ": out of memory");
    } catch (...) {
    }
    return fmi2Fatal;
  } catch (const std::exception& e) {
    try {
      return instance->error(std::string(function) + ": " + e.what());
    } catch (...) {
      return fmi2Error;
    }
  } catch (...) {
    return fmi2Error;
  }
}

// The folder a file: URI names (RFC 8089: file:///path, file:/path or
// file://localhost/path, percent-encoded); empty when it is not one.
std::string path_of_file_uri(const char* uri) {
  std::string text = uri == nullptr ? "" : uri;
  std::string rest;
  if (text.rfind("file:///", 0) == 0) {
    rest = text.substr(7);
  } else if (text.rfind("file://localhost/", 0) == 0) {
    rest = text.substr(16);
  } else if (text.rfind("file:/", 0) == 0) {
    rest = text.substr(5);
  } else {
    return {};
  }
  std::string path;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '%' && i + 2 < rest.size()) {
      path += static_cast<char>(std::stoi(rest.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += rest[i];
    }
  }
  return path;
}

void log_without_instance(const fmi2CallbackFunctions* functions, fmi2String name,
                          const std::string& message) {
  if (functions != nullptr && functions->logger != nullptr) {
    functions->logger(functions->componentEnvironment, name != nullptr ? name : "", fmi2Error,
                      "logStatusError", "%s", message.c_str());
  }
}

fmi2Status unsupported(fmi2Component c, const char* function, const char* why) {
  return guarded(c, function,
                 [&](Instance& i) { return i.error(std::string(function) + ": " + why); });
}

bool null_arrays(Instance& i, const char* function, size_t n, const void* vr, const void* value) {
  if (n > 0 && (vr == nullptr || value == nullptr)) {
    i.error(std::string(function) + ": vr or value is NULL with nvr = " + std::to_string(n));
    return true;
  }
  return false;
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](Instance& i) {
    return i.set_debug_logging(loggingOn != fmi2False, nCategories, categories);
  });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean /*visible*/,
                              fmi2Boolean loggingOn) {
  try {
    if (functions == nullptr) return nullptr;  // no logger to tell why
    if (instanceName == nullptr || *instanceName == '\0') {
      log_without_instance(functions, instanceName, "fmi2Instantiate: instanceName is empty");
      return nullptr;
    }
    if (fmuType != fmi2CoSimulation) {
      log_without_instance(functions, instanceName,
                           "fmi2Instantiate: fmuType " + std::to_string(fmuType) +
                               ": this FMU is for co-simulation only (fmi2CoSimulation = 1)");
      return nullptr;
    }
    if (fmuGUID == nullptr || f111::fmu::guid() != fmuGUID) {
      log_without_instance(functions, instanceName,
                           std::string("fmi2Instantiate: GUID ") +
                               (fmuGUID != nullptr ? fmuGUID : "(null)") + " is not this FMU's " +
                               f111::fmu::guid() +
                               " (a modelDescription.xml of another build or model)");
      return nullptr;
    }
    const std::string resources = path_of_file_uri(fmuResourceLocation);
    if (resources.empty()) {
      log_without_instance(functions, instanceName,
                           std::string("fmi2Instantiate: fmuResourceLocation \"") +
                               (fmuResourceLocation != nullptr ? fmuResourceLocation : "(null)") +
                               "\" is not a file: URI of the FMU's resources folder (it holds "
                               "database/)");
      return nullptr;
    }
    return new Instance(instanceName, *functions, resources, loggingOn != fmi2False);
  } catch (const std::exception& e) {
    log_without_instance(functions, instanceName, std::string("fmi2Instantiate: ") + e.what());
    return nullptr;
  } catch (...) {
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) { delete instance_of(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean /*toleranceDefined*/,
                               fmi2Real /*tolerance: fixed-step RK4*/, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return guarded(c, "fmi2SetupExperiment", [&](Instance& i) {
    return i.setup_experiment(startTime, stopTimeDefined != fmi2False, stopTime);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode",
                 [](Instance& i) { return i.enter_initialization(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode",
                 [](Instance& i) { return i.exit_initialization(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [](Instance& i) { return i.terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](Instance& i) { return i.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](Instance& i) {
    return null_arrays(i, "fmi2GetReal", nvr, vr, value) ? fmi2Error : i.get_real(vr, nvr, value);
  });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return guarded(c, "fmi2GetInteger", [&](Instance& i) {
    return null_arrays(i, "fmi2GetInteger", nvr, vr, value) ? fmi2Error
                                                            : i.get_integer(vr, nvr, value);
  });
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference /*vr*/[], size_t nvr,
                          fmi2Boolean /*value*/[]) {
  return guarded(c, "fmi2GetBoolean",
                 [&](Instance& i) { return i.refuse_values("fmi2GetBoolean", nvr); });
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  return guarded(c, "fmi2GetString", [&](Instance& i) {
    return null_arrays(i, "fmi2GetString", nvr, vr, value) ? fmi2Error
                                                           : i.get_string(vr, nvr, value);
  });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](Instance& i) {
    return null_arrays(i, "fmi2SetReal", nvr, vr, value) ? fmi2Error : i.set_real(vr, nvr, value);
  });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference /*vr*/[], size_t nvr,
                          const fmi2Integer /*value*/[]) {
  return guarded(c, "fmi2SetInteger", [&](Instance& i) {
    return nvr == 0 ? fmi2OK
                    : i.error(
                          "fmi2SetInteger: the only Integer variable, flight_status, is an "
                          "output");
  });
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference /*vr*/[], size_t nvr,
                          const fmi2Boolean /*value*/[]) {
  return guarded(c, "fmi2SetBoolean",
                 [&](Instance& i) { return i.refuse_values("fmi2SetBoolean", nvr); });
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  return guarded(c, "fmi2SetString", [&](Instance& i) {
    return null_arrays(i, "fmi2SetString", nvr, vr, value) ? fmi2Error
                                                           : i.set_string(vr, nvr, value);
  });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return guarded(c, "fmi2GetFMUstate", [&](Instance& i) {
    if (FMUstate == nullptr) return i.error("fmi2GetFMUstate: FMUstate is NULL");
    // A state passed in is overwritten in place (§2.1.8): free the old one.
    if (*FMUstate != nullptr) {
      delete static_cast<SavedState*>(*FMUstate);
      *FMUstate = nullptr;
    }
    return i.get_state(FMUstate);
  });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  return guarded(c, "fmi2SetFMUstate", [&](Instance& i) {
    if (FMUstate == nullptr) return i.error("fmi2SetFMUstate: FMUstate is NULL");
    return i.set_state(*static_cast<const SavedState*>(FMUstate));
  });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return guarded(c, "fmi2FreeFMUstate", [&](Instance&) {
    if (FMUstate != nullptr) {
      delete static_cast<SavedState*>(*FMUstate);
      *FMUstate = nullptr;
    }
    return fmi2OK;
  });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize", [&](Instance& i) {
    if (FMUstate == nullptr || size == nullptr) {
      return i.error("fmi2SerializedFMUstateSize: FMUstate or size is NULL");
    }
    return i.serialized_size(*static_cast<const SavedState*>(FMUstate), size);
  });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](Instance& i) {
    if (FMUstate == nullptr || serializedState == nullptr) {
      return i.error("fmi2SerializeFMUstate: FMUstate or serializedState is NULL");
    }
    return i.serialize(*static_cast<const SavedState*>(FMUstate), serializedState, size);
  });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](Instance& i) {
    if (serializedState == nullptr || FMUstate == nullptr) {
      return i.error("fmi2DeSerializeFMUstate: serializedState or FMUstate is NULL");
    }
    if (*FMUstate != nullptr) {
      delete static_cast<SavedState*>(*FMUstate);
      *FMUstate = nullptr;
    }
    return i.deserialize(serializedState, size, FMUstate);
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return unsupported(c, "fmi2GetDirectionalDerivative",
                     "not provided (providesDirectionalDerivative=\"false\")");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return unsupported(c, "fmi2SetRealInputDerivatives",
                     "the inputs are held over a step (canInterpolateInputs=\"false\")");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return unsupported(c, "fmi2GetRealOutputDerivatives",
                     "not provided (maxOutputDerivativeOrder=\"0\")");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean /*noSetFMUStatePriorToCurrentPoint*/) {
  return guarded(c, "fmi2DoStep", [&](Instance& i) {
    return i.do_step(currentCommunicationPoint, communicationStepSize);
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return unsupported(c, "fmi2CancelStep",
                     "fmi2DoStep never returns fmi2Pending, so there is no step to cancel");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind /*s*/, fmi2Status* /*value*/) {
  // §4.2.3: only for a fmi2DoStep that returned fmi2Pending, which this
  // FMU's never does.
  return guarded(c, "fmi2GetStatus", [](Instance& i) {
    i.log(fmi2Discard, "logStatusDiscard",
          "fmi2GetStatus: no asynchronous step (fmi2DoStep never returns fmi2Pending)");
    return fmi2Discard;
  });
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus", [&](Instance& i) {
    if (value == nullptr) return i.error("fmi2GetRealStatus: value is NULL");
    if (s != fmi2LastSuccessfulTime) {
      i.log(fmi2Discard, "logStatusDiscard",
            "fmi2GetRealStatus: only fmi2LastSuccessfulTime has a Real status");
      return fmi2Discard;
    }
    return i.last_successful_time(value);
  });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind /*s*/,
                                fmi2Integer* /*value*/) {
  return guarded(c, "fmi2GetIntegerStatus", [](Instance& i) {
    i.log(fmi2Discard, "logStatusDiscard", "fmi2GetIntegerStatus: no Integer status is defined");
    return fmi2Discard;
  });
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus", [&](Instance& i) {
    if (value == nullptr) return i.error("fmi2GetBooleanStatus: value is NULL");
    if (s != fmi2Terminated) {
      i.log(fmi2Discard, "logStatusDiscard",
            "fmi2GetBooleanStatus: only fmi2Terminated has a Boolean status");
      return fmi2Discard;
    }
    return i.terminated(value);
  });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind /*s*/, fmi2String* /*value*/) {
  return guarded(c, "fmi2GetStringStatus", [](Instance& i) {
    i.log(fmi2Discard, "logStatusDiscard",
          "fmi2GetStringStatus: no String status (fmi2PendingStatus needs fmi2Pending)");
    return fmi2Discard;
  });
}

}  // extern "C"
