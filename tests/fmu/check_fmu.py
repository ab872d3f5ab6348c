"""Imports f111sim.fmu as a tool would (fmi_importer.py) and checks it:
    check_fmu.py <f111sim.fmu> <work dir>
with the f111sim Python package importable (the comparison flies the same
inputs through f111sim.Flight). Every check prints what it measured; any
failure raises and exits non-zero.
"""

import math
import os
import re
import struct
import sys
import zipfile

import f111sim

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fmi_importer as fmi  # noqa: E402

CONDITION = {"mass_kg": 30000.0, "sweep_deg": 26.0, "mach": 0.7, "altitude_ft": 400.0}
INPUTS = ["stick_lon", "stick_lat", "pedal", "throttle"]
STEP_S = 0.05  # three 60 Hz steps


def bits(value):
    return struct.pack("<d", value)


def difference(a, b):
    """|a - b|, 0 where both are NaN (the reference columns with no
    manoeuvre), infinite where only one is."""
    if math.isnan(a) or math.isnan(b):
        return 0.0 if math.isnan(a) and math.isnan(b) else math.inf
    return abs(a - b)


def same_rows(first, second, skip=()):
    """Every value of every row the same bit for bit."""
    return len(first) == len(second) and all(
        bits(a[n]) == bits(b[n]) for a, b in zip(first, second) for n in a if n not in skip)


def check(condition, what):
    if not condition:
        raise AssertionError(what)
    print("ok:", what)


# FMI 2.0 §2.2.7, the table of causality and variability combinations, and
# which `initial` each allows (None: the attribute must be absent).
ALLOWED_INITIAL = {
    ("parameter", "fixed"): {"exact"},
    ("parameter", "tunable"): {"exact"},
    ("calculatedParameter", "fixed"): {"approx", "calculated"},
    ("calculatedParameter", "tunable"): {"approx", "calculated"},
    ("input", "discrete"): {None},
    ("input", "continuous"): {None},
    ("output", "constant"): {"exact"},
    ("output", "discrete"): {"approx", "calculated", "exact"},
    ("output", "continuous"): {"approx", "calculated", "exact"},
    ("local", "constant"): {"exact"},
    ("local", "fixed"): {"approx", "calculated"},
    ("local", "tunable"): {"approx", "calculated"},
    ("local", "discrete"): {"approx", "calculated", "exact"},
    ("local", "continuous"): {"approx", "calculated", "exact"},
    ("independent", "continuous"): {None},
}
# The default of `initial` where it is absent (§2.2.7).
DEFAULT_INITIAL = {"parameter": "exact", "output": "calculated", "calculatedParameter": "calculated",
                   "local": "calculated"}


def check_model_description(fmu):
    md = fmu.description
    root = md.root
    check(root.tag == "fmiModelDescription" and root.get("fmiVersion") == "2.0",
          "fmiModelDescription fmiVersion=2.0")
    for attribute in ("modelName", "guid", "generationTool"):
        check(root.get(attribute), f"fmiModelDescription has {attribute}")
    check(root.get("variableNamingConvention", "flat") in ("flat", "structured"),
          "variableNamingConvention is flat or structured")
    check(re.fullmatch(r"\{[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}\}",
                       md.guid) is not None, f"guid {md.guid} has the GUID form")
    check(root.find("ModelExchange") is None and md.co_simulation is not None,
          "a co-simulation FMU only")
    check(f"binaries/linux64/{md.model_identifier}.so" in fmu.names,
          f"binaries/linux64/{md.model_identifier}.so is in the archive")
    cs = md.co_simulation
    for flag, value in (("canGetAndSetFMUstate", "true"), ("canSerializeFMUstate", "true"),
                        ("canHandleVariableCommunicationStepSize", "true"),
                        ("needsExecutionTool", "false")):
        check(cs.get(flag) == value, f"CoSimulation {flag}={value}")
    check(any(n.startswith("resources/database/") for n in fmu.names),
          "the database is in resources/database/")

    names = [v.name for v in md.variables]
    check(len(names) == len(set(names)), f"{len(names)} variable names, all unique")
    per_type = {}
    for v in md.variables:
        per_type.setdefault(v.type, []).append(v.value_reference)
    for kind, refs in per_type.items():
        check(len(refs) == len(set(refs)), f"{kind} value references unique")
    units = {u.get("name") for u in root.iter("Unit")}
    categories = {c.get("name") for c in root.find("LogCategories")}
    check("logStatusError" in categories, f"log categories {sorted(categories)}")
    for v in md.variables:
        allowed = ALLOWED_INITIAL.get((v.causality, v.variability))
        if allowed is None:
            raise AssertionError(f"{v.name}: causality {v.causality} with variability "
                                 f"{v.variability} is not an FMI 2.0 combination")
        if v.initial not in allowed and not (v.initial is None and
                                             DEFAULT_INITIAL.get(v.causality) in allowed):
            raise AssertionError(f"{v.name}: initial={v.initial} not allowed for "
                                 f"{v.causality}/{v.variability}")
        initial = v.initial or DEFAULT_INITIAL.get(v.causality)
        needs_start = v.causality in ("input", "parameter") or initial in ("exact", "approx")
        if needs_start and v.start is None:
            raise AssertionError(f"{v.name} ({v.causality}) needs a start value")
        if initial == "calculated" and v.start is not None:
            raise AssertionError(f"{v.name} is calculated and must not have a start value")
        if v.unit is not None and v.unit not in units:
            raise AssertionError(f"{v.name}: unit {v.unit} is not in UnitDefinitions")
    print(f"ok: every variable's causality, variability, initial, start and unit is valid")

    outputs = [v.index for v in md.variables if v.causality == "output"]
    structure = root.find("ModelStructure")
    listed = [int(u.get("index")) for u in structure.find("Outputs")]
    check(listed == outputs, f"ModelStructure/Outputs lists the {len(outputs)} outputs in order")
    initial_unknowns = [int(u.get("index")) for u in structure.find("InitialUnknowns")]
    calculated = [v.index for v in md.variables
                  if v.causality == "output" and (v.initial or "calculated") != "exact"]
    check(initial_unknowns == calculated, "ModelStructure/InitialUnknowns lists the calculated "
          "outputs")

    for name in list(CONDITION) + ["database", "tas_mps", "drag_index", "turn_g", "bank_deg",
                                   "pullup_g", "gamma_deg", "sideslip_deg", "turn_rate_degps"]:
        check(md.by_name[name].causality == "parameter", f"parameter {name}")
    for name in INPUTS:
        check(md.by_name[name].causality == "input", f"input {name}")
    columns = column_map(md)
    missing = [c for c in f111sim.ALL_COLUMNS if c not in columns]
    check(not missing, f"every one of the {len(f111sim.ALL_COLUMNS)} all.csv columns is an "
          "output" + (f" (missing {missing})" if missing else ""))
    for column, name in columns.items():
        if name != column:
            check(name == column + "_out" and column in md.by_name,
                  f"all.csv {column} is output {name} (its name is the "
                  f"{md.by_name[column].causality}'s)")


def column_map(md):
    """all.csv column -> output name, from the outputs' descriptions."""
    out = {}
    for v in md.variables:
        match = re.fullmatch(r"all\.csv column (\S+)", v.description)
        if v.causality == "output" and match:
            out[match.group(1)] = v.name
    return out


def start(fmu, condition=CONDITION, inputs=None, name="f111"):
    instance = fmu.instantiate(name)
    check(instance.component, f"{name}: fmi2Instantiate")
    instance.set_reals(condition)
    if inputs:
        instance.set_reals(inputs)
    instance.setup(0.0)
    instance.enter_initialization()
    instance.exit_initialization()
    return instance


def hold_altitude(fmu, set_inputs):
    """20 s with the inputs at their start values: left to the FMU (it gives
    them the trim's controls) or set by the importer from the XML, as many
    tools do."""
    md = fmu.description
    starts = {n: float(md.by_name[n].start) for n in INPUTS}
    how = "set by the importer" if set_inputs else "left unset"
    instance = start(fmu, inputs=starts if set_inputs else None, name=how)
    values = dict(zip(INPUTS, instance.get_reals(INPUTS)))
    check(values == starts, f"inputs {how}: at the default condition they equal their start "
          f"values {starts}")
    worst = 0.0
    for _ in range(round(20.0 / STEP_S)):
        instance.do_step(STEP_S)
        worst = max(worst, abs(instance.get_real("h_ft") - 400.0))
    check(abs(instance.time - 20.0) < 1e-9 and instance.get_integer("flight_status") == 0,
          "flew 20 s, flight_status 0")
    check(worst < 2.0, f"inputs {how}: the altitude holds within 2 ft for 20 s at M0.7 / 400 ft /"
          f" 30 000 kg / 26 deg (largest deviation {worst:.4f} ft)")
    instance.terminate()
    instance.free()
    return worst


def logging(fmu):
    instance = fmu.instantiate("logging", logging_on=True)
    names = (fmi.ctypes.c_char_p * 1)(b"logEvents")
    check(instance.call("fmi2SetDebugLogging", 1, 1, names) == fmi.OK,
          "fmi2SetDebugLogging to logEvents")
    del instance.messages[:]  # (the call itself was logged under logCalls, on until then)
    instance.set_reals(CONDITION)
    instance.setup(0.0)
    instance.enter_initialization()
    instance.exit_initialization()
    categories = {category for _, category, _ in instance.messages}
    check(categories == {"logEvents"} and any("Trim:" in t for _, _, t in instance.messages),
          f"only the chosen category is logged, with the trim's report block: {categories}")
    unknown = (fmi.ctypes.c_char_p * 1)(b"logEverything")
    expect_error(instance, lambda: instance.call("fmi2SetDebugLogging", 1, 1, unknown,
                                                 expect=None),
                 "an unknown log category", r"logEverything")
    instance.free()


def pilot_inputs(trim_inputs, k):
    """The pilot's inputs for communication step k (of STEP_S): a 1 s lateral
    stick pulse at 1 s and one back at 3 s (the wings come back near level:
    at 400 ft a bank left alone ends on the ground), a longitudinal doublet,
    a pedal kick and a throttle step, so that every input moves."""
    u = dict(trim_inputs)
    t = k * STEP_S
    if 1.0 <= t < 2.0:
        u["stick_lat"] = trim_inputs["stick_lat"] + 0.15
    if 3.0 <= t < 4.0:
        u["stick_lat"] = trim_inputs["stick_lat"] - 0.15
    if 4.0 <= t < 4.5:
        u["stick_lon"] = trim_inputs["stick_lon"] - 0.05
    elif 4.5 <= t < 5.0:
        u["stick_lon"] = trim_inputs["stick_lon"] + 0.05
    if 6.0 <= t < 6.5:
        u["pedal"] = trim_inputs["pedal"] + 0.05
    if t >= 7.0:
        u["throttle"] = trim_inputs["throttle"] + 1.0
    return u


def roll_and_compare(fmu):
    columns = column_map(fmu.description)
    instance = start(fmu)
    trim_inputs = dict(zip(INPUTS, instance.get_reals(INPUTS)))
    trim = f111sim.trim(**CONDITION)
    flight = f111sim.Flight(trim, rate_hz=60.0)
    order = list(columns)
    names = [columns[c] for c in order]
    largest = 0.0
    worst_column = None

    def compare():
        nonlocal largest, worst_column
        fmu_values = instance.get_reals(names)
        sample = flight.sample
        for column, value in zip(order, fmu_values):
            d = difference(value, sample[column])
            if d > largest:
                largest, worst_column = d, column

    compare()
    largest_bank = 0.0
    steps_per_communication = round(STEP_S * 60.0)
    for k in range(round(10.0 / STEP_S)):
        u = pilot_inputs(trim_inputs, k)
        instance.set_reals(u)
        instance.do_step(STEP_S)
        flight.step(steps_per_communication, **u)
        compare()
        if k * STEP_S < 3.0:  # the pulse and the 1 s after it
            largest_bank = max(largest_bank, abs(instance.get_real("phi_deg")))
    check(largest_bank > 5.0, f"a 1 s lateral-stick pulse rolls {largest_bank:.2f} deg (> 5)")
    where = f" ({worst_column})" if worst_column else ""
    check(largest <= 1e-9, f"FMU and f111sim.Flight agree under the same inputs over 10 s, every "
          f"all.csv column at every step: largest difference {largest:.3g}{where}")
    instance.terminate()
    instance.free()


def outputs_of(instance):
    names = [v.name for v in instance.fmu.description.variables
             if v.causality == "output" and v.type == "Real"]
    return dict(zip(names, instance.get_reals(names)))


def fly(instance, trim_inputs, first, count):
    rows = []
    for k in range(first, first + count):
        instance.set_reals(pilot_inputs(trim_inputs, k))
        instance.do_step(STEP_S)
        rows.append(outputs_of(instance))
    return rows


def fmu_state(fmu):
    instance = start(fmu)
    trim_inputs = dict(zip(INPUTS, instance.get_reals(INPUTS)))
    fly(instance, trim_inputs, 0, 30)
    saved = instance.get_state()
    saved_time = instance.time
    first = fly(instance, trim_inputs, 30, 60)
    instance.set_state(saved)
    instance.time = saved_time
    check(abs(instance.last_successful_time() - saved_time) < 1e-9,
          "fmi2SetFMUstate restores the time")
    again = fly(instance, trim_inputs, 30, 60)
    check(same_rows(first, again), "fmi2GetFMUstate/fmi2SetFMUstate: 3 s flown again from the state are "
          "bit for bit the same (every output of 60 steps)")

    data = instance.serialize(saved)
    other = start(fmu, name="other")
    restored = other.deserialize(data)
    other.set_state(restored)
    other.time = saved_time
    replay = fly(other, trim_inputs, 30, 60)
    time_columns = {"t_s"}
    same = same_rows(first, replay, skip=time_columns)
    time_error = max(abs(a["t_s"] - b["t_s"]) for a, b in zip(first, replay))
    check(same and time_error < 1e-12,
          f"a serialized state ({len(data)} bytes) restored in another instance flies the same "
          f"3 s bit for bit (time to {time_error:.2g} s)")
    for state in (saved, restored):
        instance.free_state(state)
    other.free()
    instance.free()


def expect_error(instance, call, what, pattern):
    before = len(instance.messages)
    status = call()
    logged = [text for status_, _, text in instance.messages[before:] if status_ == fmi.ERROR]
    check(status == fmi.ERROR and any(re.search(pattern, t) for t in logged),
          f"{what}: fmi2Error, logged {logged[-1:] if logged else 'nothing'}")


def error_paths(fmu):
    instance = start(fmu)
    saved = instance.get_state()
    expect_error(instance, lambda: instance.do_step(0.01, expect=None),
                 "a communication step that is no multiple of 1/60 s", r"multiple")
    expect_error(instance, lambda: instance.do_step(STEP_S, expect=None),
                 "fmi2DoStep in the error state", r"not allowed")
    check(instance.set_state(saved) == fmi.OK and instance.do_step(STEP_S) == fmi.OK,
          "after the error the saved FMU state restores and steps")
    expect_error(instance, lambda: instance.set_reals({"mass_kg": 31000.0}, expect=None),
                 "a fixed parameter set after initialisation", r"fixed parameter")
    instance.reset()
    expect_error(instance, lambda: instance.do_step(STEP_S, expect=None),
                 "fmi2DoStep before initialisation", r"not allowed")
    instance.reset()
    expect_error(instance, lambda: instance.set_reals({"stick_lat": math.nan}, expect=None),
                 "a NaN input", r"finite")
    instance.reset()
    instance.set_reals({"mass_kg": 90000.0})
    instance.enter_initialization()
    expect_error(instance, lambda: instance.exit_initialization(expect=None),
                 "mass_kg = 90000 (outside 22600 to 40800)", r"trim.*(mass|out_of_range)")
    instance.reset()
    instance.set_reals({"simulation_rate_hz": 20.0})
    instance.enter_initialization()
    expect_error(instance, lambda: instance.exit_initialization(expect=None),
                 "simulation_rate_hz = 20", r"simulation_rate_hz")
    instance.reset()
    instance.set_reals({"mach": 0.7, "tas_mps": 200.0})
    instance.enter_initialization()
    expect_error(instance, lambda: instance.exit_initialization(expect=None),
                 "both mach and tas_mps", r"exactly one")
    instance.reset()
    instance.set_string("database", "nosuchvariant")
    instance.enter_initialization()
    expect_error(instance, lambda: instance.exit_initialization(expect=None),
                 "an unknown database variant", r"nosuchvariant")
    instance.reset()
    bad = (fmi.ValueReference * 1)(99999)
    value = (fmi.ctypes.c_double * 1)()
    instance.enter_initialization()
    expect_error(instance, lambda: instance.call("fmi2GetReal", bad, 1, value, expect=None),
                 "an unknown value reference", r"99999")
    instance.reset()
    check(instance.get_state() is not None, "fmi2Reset returns to a usable instance")
    instance.set_reals(CONDITION)
    instance.setup(0.0)
    instance.enter_initialization()
    instance.exit_initialization()
    check(instance.do_step(STEP_S) == fmi.OK, "after fmi2Reset the instance trims and steps again")
    instance.free_state(saved)
    instance.free()

    wrong = fmu.instantiate("wrong-guid", guid="{00000000-0000-0000-0000-000000000000}")
    check(not wrong.component and any("GUID" in t for t in wrong.errors()),
          f"a wrong GUID: fmi2Instantiate returns NULL, logged {wrong.errors()[-1:]}")
    exchange = fmu.instantiate("model-exchange", fmu_type=0)
    check(not exchange.component and exchange.errors(),
          "model exchange asked for: NULL with a logged message")
    nowhere = fmu.instantiate("no-resources", resource_uri="http://example.invalid/")
    check(not nowhere.component and nowhere.errors(),
          "a resource location that is no file: URI: NULL with a logged message")


def inputs_take_the_trim(fmu):
    condition = {"mass_kg": 32000.0, "sweep_deg": 35.0, "mach": 0.8, "altitude_ft": 5000.0}
    instance = start(fmu, condition)
    trim = f111sim.trim(**condition)
    flight = f111sim.Flight(trim, rate_hz=60.0)
    expected = dict(flight.inputs)
    got = dict(zip(INPUTS, instance.get_reals(INPUTS)))
    check(got == expected, f"inputs the importer did not set take the trim's controls at "
          f"M0.8 / 5000 ft: {got}")
    instance.free()
    chosen = start(fmu, condition, {"throttle": 5.0}, name="chosen")
    check(chosen.get_real("throttle") == 5.0 and chosen.get_real("stick_lon") ==
          expected["stick_lon"], "an input the importer set keeps its value, the others take the "
          "trim's")
    chosen.free()


def main():
    fmu_file, work = sys.argv[1], sys.argv[2]
    fmu = fmi.Fmu(fmu_file, os.path.join(work, "unpacked"))
    check(fmu.lib.fmi2GetVersion() == b"2.0" and fmu.lib.fmi2GetTypesPlatform() == b"default",
          "fmi2GetVersion 2.0, fmi2GetTypesPlatform default")
    check_model_description(fmu)
    hold_altitude(fmu, set_inputs=False)
    hold_altitude(fmu, set_inputs=True)
    logging(fmu)
    roll_and_compare(fmu)
    fmu_state(fmu)
    error_paths(fmu)
    inputs_take_the_trim(fmu)
    with zipfile.ZipFile(fmu_file) as archive:
        print(f"all checks passed on {fmu_file} ({len(archive.namelist())} files)")


if __name__ == "__main__":
    main()
