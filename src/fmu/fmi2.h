#pragma once

// The FMI 2.0 types and functions this FMU implements, declared from the
// standard's text (FMI 2.0, Modelica Association, §2.1 "C-API" and §4.2
// "Co-Simulation"): the platform types of "fmi2TypesPlatform.h", the
// callback and status types of "fmi2FunctionTypes.h" and the function
// names of "fmi2Functions.h". No header of the standard is on the machine,
// and these are written here rather than copied; the names, types and
// enumeration values are the standard's, which is what lets any importer
// dlsym and call them.

#include <stddef.h>

#if defined(__GNUC__)
#define F111_FMI2_EXPORT __attribute__((visibility("default")))
#else
#define F111_FMI2_EXPORT
#endif

extern "C" {

// §2.1.2 platform types ("default" platform).
using fmi2Component = void*;
using fmi2ComponentEnvironment = void*;
using fmi2FMUstate = void*;
using fmi2ValueReference = unsigned int;
using fmi2Real = double;
using fmi2Integer = int;
using fmi2Boolean = int;
using fmi2Char = char;
using fmi2String = const fmi2Char*;
using fmi2Byte = char;
inline constexpr fmi2Boolean fmi2True = 1;
inline constexpr fmi2Boolean fmi2False = 0;

// §2.1.3 status returned by every function.
enum fmi2Status { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending };

// §2.1.5 the kind of FMU fmi2Instantiate is asked for.
enum fmi2Type { fmi2ModelExchange, fmi2CoSimulation };

// §4.2.3 what fmi2Get*Status asks about.
enum fmi2StatusKind { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated };

// §2.1.5 the environment's callbacks. The logger's message is a printf
// format with its arguments.
using fmi2CallbackLogger = void (*)(fmi2ComponentEnvironment componentEnvironment,
                                    fmi2String instanceName, fmi2Status status, fmi2String category,
                                    fmi2String message, ...);
using fmi2CallbackAllocateMemory = void* (*)(size_t nobj, size_t size);
using fmi2CallbackFreeMemory = void (*)(void* obj);
using fmi2StepFinished = void (*)(fmi2ComponentEnvironment componentEnvironment, fmi2Status status);

struct fmi2CallbackFunctions {
  const fmi2CallbackLogger logger;
  const fmi2CallbackAllocateMemory allocateMemory;
  const fmi2CallbackFreeMemory freeMemory;
  const fmi2StepFinished stepFinished;
  const fmi2ComponentEnvironment componentEnvironment;
};

// §2.1.4 inquire the platform and version.
F111_FMI2_EXPORT const char* fmi2GetTypesPlatform(void);
F111_FMI2_EXPORT const char* fmi2GetVersion(void);

// §2.1.5 creation, destruction and logging.
F111_FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn,
                                                size_t nCategories, const fmi2String categories[]);
F111_FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType,
                                               fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                               const fmi2CallbackFunctions* functions,
                                               fmi2Boolean visible, fmi2Boolean loggingOn);
F111_FMI2_EXPORT void fmi2FreeInstance(fmi2Component c);

// §2.1.6 initialisation, termination, resetting.
F111_FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
                                                fmi2Real tolerance, fmi2Real startTime,
                                                fmi2Boolean stopTimeDefined, fmi2Real stopTime);
F111_FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c);
F111_FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c);
F111_FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c);
F111_FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c);

// §2.1.7 getting and setting variable values.
F111_FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        fmi2Real value[]);
F111_FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[],
                                           size_t nvr, fmi2Integer value[]);
F111_FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[],
                                           size_t nvr, fmi2Boolean value[]);
F111_FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[],
                                          size_t nvr, fmi2String value[]);
F111_FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Real value[]);
F111_FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[],
                                           size_t nvr, const fmi2Integer value[]);
F111_FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[],
                                           size_t nvr, const fmi2Boolean value[]);
F111_FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[],
                                          size_t nvr, const fmi2String value[]);

// §2.1.8 getting and setting the complete FMU state.
F111_FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate);
F111_FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate);
F111_FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate);
F111_FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate,
                                                       size_t* size);
F111_FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                                  fmi2Byte serializedState[], size_t size);
F111_FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c,
                                                    const fmi2Byte serializedState[], size_t size,
                                                    fmi2FMUstate* FMUstate);

// §2.1.9 partial derivatives.
F111_FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c,
                                                         const fmi2ValueReference vUnknown_ref[],
                                                         size_t nUnknown,
                                                         const fmi2ValueReference vKnown_ref[],
                                                         size_t nKnown, const fmi2Real dvKnown[],
                                                         fmi2Real dvUnknown[]);

// §4.2.1 transfer of input and output derivatives.
F111_FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c,
                                                        const fmi2ValueReference vr[], size_t nvr,
                                                        const fmi2Integer order[],
                                                        const fmi2Real value[]);
F111_FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c,
                                                         const fmi2ValueReference vr[], size_t nvr,
                                                         const fmi2Integer order[],
                                                         fmi2Real value[]);

// §4.2.2 computation.
F111_FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                                       fmi2Real communicationStepSize,
                                       fmi2Boolean noSetFMUStatePriorToCurrentPoint);
F111_FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c);

// §4.2.3 retrieving the slave's status.
F111_FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s,
                                          fmi2Status* value);
F111_FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s,
                                              fmi2Real* value);
F111_FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s,
                                                 fmi2Integer* value);
F111_FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s,
                                                 fmi2Boolean* value);
F111_FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s,
                                                fmi2String* value);

}  // extern "C"
