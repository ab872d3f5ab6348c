"""A small FMI 2.0 co-simulation importer in ctypes, doing what a tool does
with an FMU: unzip it, read modelDescription.xml, dlopen
binaries/linux64/<modelIdentifier>.so, and drive the standard's calls
(instantiate, setup, initialise, step, get/set values, get/set/serialize
the FMU state, terminate, free). It stands in for the importers a user
would have (FMPy, a Modelica tool, a co-simulation master), which the
machine does not have.

The logger: the standard's logger is variadic (a printf format and its
arguments). ctypes cannot declare a variadic callback, but on x86-64 the
variadic arguments travel like ordinary ones, so the callback takes the
format and one string argument and expands "%s" itself, as FMPy does;
a message whose format is anything else is kept as its format.
"""

import ctypes
import os
import urllib.parse
import xml.etree.ElementTree as ET
import zipfile

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
CO_SIMULATION = 1
LAST_SUCCESSFUL_TIME = 2
TERMINATED = 3

Component = ctypes.c_void_p
Status = ctypes.c_int
ValueReference = ctypes.c_uint

Logger = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_char_p, ctypes.c_char_p)
AllocateMemory = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t)
FreeMemory = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
StepFinished = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int)


class CallbackFunctions(ctypes.Structure):
    _fields_ = [("logger", Logger), ("allocateMemory", AllocateMemory),
                ("freeMemory", FreeMemory), ("stepFinished", StepFinished),
                ("componentEnvironment", ctypes.c_void_p)]


class Variable:
    def __init__(self, index, element):
        self.index = index  # 1-based, as ModelStructure refers to it
        self.element = element
        self.name = element.get("name")
        self.value_reference = int(element.get("valueReference"))
        self.causality = element.get("causality", "local")
        self.variability = element.get("variability", "continuous")
        self.initial = element.get("initial")
        self.description = element.get("description", "")
        self.type_element = next(iter(element))
        self.type = self.type_element.tag
        self.start = self.type_element.get("start")
        self.unit = self.type_element.get("unit")


class ModelDescription:
    def __init__(self, text):
        self.root = ET.fromstring(text)
        self.guid = self.root.get("guid")
        self.co_simulation = self.root.find("CoSimulation")
        self.model_identifier = self.co_simulation.get("modelIdentifier")
        self.variables = [Variable(i + 1, e)
                          for i, e in enumerate(self.root.find("ModelVariables"))]
        self.by_name = {v.name: v for v in self.variables}
        experiment = self.root.find("DefaultExperiment")
        self.default_step = float(experiment.get("stepSize")) if experiment is not None else None

    def reference(self, name):
        return self.by_name[name].value_reference


def _signature(function, restype, *argtypes):
    function.restype = restype
    function.argtypes = list(argtypes)


class Fmu:
    """An unpacked FMU and its loaded binary."""

    def __init__(self, fmu_file, unpack_dir):
        with zipfile.ZipFile(fmu_file) as archive:
            archive.extractall(unpack_dir)
            self.names = archive.namelist()
        self.unpack_dir = os.path.abspath(unpack_dir)
        with open(os.path.join(unpack_dir, "modelDescription.xml"), "rb") as f:
            self.description = ModelDescription(f.read())
        self.binary_path = os.path.join(self.unpack_dir, "binaries", "linux64",
                                        self.description.model_identifier + ".so")
        # RTLD_LOCAL: the FMU's symbols stay its own, as tools load FMUs.
        self.lib = ctypes.CDLL(self.binary_path, mode=os.RTLD_NOW | os.RTLD_LOCAL)
        self.resource_uri = "file://" + urllib.parse.quote(
            os.path.join(self.unpack_dir, "resources"))
        self._declare()

    def _declare(self):
        lib = self.lib
        vr_array = ctypes.POINTER(ValueReference)
        _signature(lib.fmi2GetVersion, ctypes.c_char_p)
        _signature(lib.fmi2GetTypesPlatform, ctypes.c_char_p)
        _signature(lib.fmi2Instantiate, Component, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                   ctypes.c_char_p, ctypes.POINTER(CallbackFunctions), ctypes.c_int, ctypes.c_int)
        _signature(lib.fmi2FreeInstance, None, Component)
        _signature(lib.fmi2SetDebugLogging, Status, Component, ctypes.c_int, ctypes.c_size_t,
                   ctypes.POINTER(ctypes.c_char_p))
        _signature(lib.fmi2SetupExperiment, Status, Component, ctypes.c_int, ctypes.c_double,
                   ctypes.c_double, ctypes.c_int, ctypes.c_double)
        for name in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
                     "fmi2Reset", "fmi2CancelStep"):
            _signature(getattr(lib, name), Status, Component)
        _signature(lib.fmi2GetReal, Status, Component, vr_array, ctypes.c_size_t,
                   ctypes.POINTER(ctypes.c_double))
        _signature(lib.fmi2SetReal, Status, Component, vr_array, ctypes.c_size_t,
                   ctypes.POINTER(ctypes.c_double))
        _signature(lib.fmi2GetInteger, Status, Component, vr_array, ctypes.c_size_t,
                   ctypes.POINTER(ctypes.c_int))
        _signature(lib.fmi2GetString, Status, Component, vr_array, ctypes.c_size_t,
                   ctypes.POINTER(ctypes.c_char_p))
        _signature(lib.fmi2SetString, Status, Component, vr_array, ctypes.c_size_t,
                   ctypes.POINTER(ctypes.c_char_p))
        _signature(lib.fmi2DoStep, Status, Component, ctypes.c_double, ctypes.c_double,
                   ctypes.c_int)
        state_pointer = ctypes.POINTER(ctypes.c_void_p)
        _signature(lib.fmi2GetFMUstate, Status, Component, state_pointer)
        _signature(lib.fmi2SetFMUstate, Status, Component, ctypes.c_void_p)
        _signature(lib.fmi2FreeFMUstate, Status, Component, state_pointer)
        _signature(lib.fmi2SerializedFMUstateSize, Status, Component, ctypes.c_void_p,
                   ctypes.POINTER(ctypes.c_size_t))
        _signature(lib.fmi2SerializeFMUstate, Status, Component, ctypes.c_void_p,
                   ctypes.c_char_p, ctypes.c_size_t)
        _signature(lib.fmi2DeSerializeFMUstate, Status, Component, ctypes.c_char_p,
                   ctypes.c_size_t, state_pointer)
        _signature(lib.fmi2GetRealStatus, Status, Component, ctypes.c_int,
                   ctypes.POINTER(ctypes.c_double))
        _signature(lib.fmi2GetBooleanStatus, Status, Component, ctypes.c_int,
                   ctypes.POINTER(ctypes.c_int))

    def instantiate(self, name="f111", guid=None, resource_uri=None, fmu_type=CO_SIMULATION,
                    logging_on=False):
        return Instance(self, name, guid if guid is not None else self.description.guid,
                        resource_uri if resource_uri is not None else self.resource_uri,
                        fmu_type, logging_on)


class FmiError(RuntimeError):
    def __init__(self, function, status, messages):
        super().__init__(f"{function} returned {STATUS_NAMES[status]}: {messages[-3:]}")
        self.status = status


class Instance:
    """One instance; every call checks the status unless asked for it."""

    def __init__(self, fmu, name, guid, resource_uri, fmu_type, logging_on):
        self.fmu = fmu
        self.lib = fmu.lib
        self.messages = []  # (status, category, text) as logged
        self._logger = Logger(self._log)
        # canNotUseMemoryManagementFunctions: the FMU never calls these.
        self._callbacks = CallbackFunctions(self._logger, AllocateMemory(), FreeMemory(),
                                            StepFinished(), None)
        self.component = self.lib.fmi2Instantiate(name.encode(), fmu_type, guid.encode(),
                                                  resource_uri.encode(),
                                                  ctypes.byref(self._callbacks), 0,
                                                  1 if logging_on else 0)
        self.time = 0.0

    def _log(self, _environment, _name, status, category, message, argument):
        text = message.decode()
        if text == "%s" and argument is not None:
            text = argument.decode()
        self.messages.append((status, category.decode() if category else "", text))

    def call(self, function, *args, expect=OK):
        status = getattr(self.lib, function)(self.component, *args)
        if expect is not None and status != expect:
            raise FmiError(function, status, self.messages)
        return status

    def _vrs(self, names):
        refs = [self.fmu.description.reference(n) for n in names]
        return (ValueReference * len(refs))(*refs)

    def setup(self, start_time=0.0, stop_time=None):
        self.call("fmi2SetupExperiment", 0, 0.0, start_time, 0 if stop_time is None else 1,
                  0.0 if stop_time is None else stop_time)
        self.time = start_time

    def enter_initialization(self, **expect):
        return self.call("fmi2EnterInitializationMode", **expect)

    def exit_initialization(self, **expect):
        return self.call("fmi2ExitInitializationMode", **expect)

    def get_reals(self, names, **expect):
        values = (ctypes.c_double * len(names))()
        self.call("fmi2GetReal", self._vrs(names), len(names), values, **expect)
        return list(values)

    def get_real(self, name):
        return self.get_reals([name])[0]

    def set_reals(self, values, **expect):
        names = list(values)
        array = (ctypes.c_double * len(names))(*[values[n] for n in names])
        return self.call("fmi2SetReal", self._vrs(names), len(names), array, **expect)

    def get_integer(self, name):
        value = (ctypes.c_int * 1)()
        self.call("fmi2GetInteger", self._vrs([name]), 1, value)
        return value[0]

    def set_string(self, name, text, **expect):
        value = (ctypes.c_char_p * 1)(text.encode())
        return self.call("fmi2SetString", self._vrs([name]), 1, value, **expect)

    def get_string(self, name):
        value = (ctypes.c_char_p * 1)()
        self.call("fmi2GetString", self._vrs([name]), 1, value)
        return value[0].decode()

    def do_step(self, h, **expect):
        status = self.call("fmi2DoStep", self.time, h, 1, **expect)
        if status == OK:
            self.time += h
        return status

    def get_state(self):
        state = ctypes.c_void_p()
        self.call("fmi2GetFMUstate", ctypes.byref(state))
        return state

    def set_state(self, state, **expect):
        return self.call("fmi2SetFMUstate", state, **expect)

    def free_state(self, state):
        self.call("fmi2FreeFMUstate", ctypes.byref(state))

    def serialize(self, state):
        size = ctypes.c_size_t()
        self.call("fmi2SerializedFMUstateSize", state, ctypes.byref(size))
        buffer = ctypes.create_string_buffer(size.value)
        self.call("fmi2SerializeFMUstate", state, buffer, size.value)
        return buffer.raw

    def deserialize(self, data, **expect):
        state = ctypes.c_void_p()
        self.call("fmi2DeSerializeFMUstate", data, len(data), ctypes.byref(state), **expect)
        return state

    def last_successful_time(self):
        value = ctypes.c_double()
        self.call("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME, ctypes.byref(value))
        return value.value

    def terminate(self, **expect):
        return self.call("fmi2Terminate", **expect)

    def reset(self, **expect):
        return self.call("fmi2Reset", **expect)

    def free(self):
        if self.component:
            self.lib.fmi2FreeInstance(self.component)
            self.component = None

    def errors(self):
        return [text for status, _, text in self.messages if status == ERROR]
