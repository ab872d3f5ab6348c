"""Issue 28: the Python module on a par with C++ and the CLI (docs/python.md).

trim with every condition of `f111sim trim`, linearize equal to `f111sim
linearize --json`, Flight.from_state and reset, snapshots that pickle and
deep-copy, a docstring on everything public, the module docstring's example
as a doctest, and NaN or out-of-range numbers as InputError at every entry
point. Same environment as test_f111sim.py.
"""

import _thread
import copy
import doctest
import inspect
import json
import math
import os
import pickle
import re
import subprocess
import sys
import tempfile
import threading
import unittest

import numpy

import f111sim
from f111sim import _f111sim
from test_f111sim import APPENDIX_E, LEVEL_TURN, SOURCE, appendix_e_trim, cli, load

BASE = dict(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=10000)
NAN = float("nan")
INF = float("inf")

# Every steady motion the CLI's trim takes, as Python keywords and CLI options.
CONDITIONS = [
    ({}, []),
    ({"turn_g": 3}, ["--turn-g", "3"]),
    ({"turn_g": -2.5, "gamma_deg": 3}, ["--turn-g", "-2.5", "--gamma-deg", "3"]),
    ({"turn_rate_degps": 5}, ["--turn-rate-degps", "5"]),
    ({"bank_deg": -40}, ["--bank-deg", "-40"]),
    ({"pullup_g": 2}, ["--pullup-g", "2"]),
    ({"gamma_deg": 5}, ["--gamma-deg", "5"]),
    ({"gamma_deg": -4}, ["--gamma-deg", "-4"]),
    ({"sideslip_deg": 4}, ["--sideslip-deg", "4"]),
]


def cli_condition(arguments, extra):
    out = []
    for name, value in arguments.items():
        out += ["--" + name.replace("_", "-"), repr(value)]
    return out + extra


def cli_json(command, arguments, extra, *more):
    printed = cli(command, *cli_condition(arguments, extra), *more, "--json")
    return json.loads(printed.stdout)


class TrimConditionsTest(unittest.TestCase):
    def test_every_condition_equals_cli_trim_value_by_value(self):
        for keywords, options in CONDITIONS:
            with self.subTest(keywords):
                expected = cli_json("trim", BASE, options)
                self.assertTrue(expected["converged"], expected["message"])
                got = f111sim.trim(**BASE, **keywords).to_dict()
                self.assertEqual(sorted(expected), sorted(got))
                for key, value in expected.items():
                    # The same library call and a round-trip JSON: identical, not close.
                    self.assertEqual(value, got[key], f"{keywords}: {key}")

    def test_conditions_fly_what_they_ask(self):
        turn = f111sim.trim(**BASE, turn_g=3)
        self.assertAlmostEqual(turn.an_g, 3.0, places=6)
        self.assertGreater(turn.phi_deg, 70)
        climb = f111sim.trim(**BASE, gamma_deg=5)
        self.assertAlmostEqual(climb.gamma_deg, 5.0, places=6)
        sideslip = f111sim.trim(**BASE, sideslip_deg=4)
        self.assertAlmostEqual(sideslip.beta_deg, 4.0, places=6)

    def test_out_of_range_is_input_error_where_the_cli_says_out_of_range(self):
        cases = [
            ({"mass_kg": 50000}, "mass_kg", "22600 to 40800 kg"),
            ({"altitude_ft": 60000}, "altitude_ft", "10 to 50000 ft"),
            ({"mach": 2.6}, "mach", "2.5"),
            ({"sweep_deg": 80}, "sweep_deg", "16 to 72.5 deg"),
            ({"bank_deg": 90}, "bank_deg", "85"),
            ({"turn_g": 0.5}, "turn_g", "10 g"),
            ({"turn_g": 11}, "turn_g", "10 g"),
            ({"turn_rate_degps": 60}, "turn_rate_degps", "57.3"),
            ({"pullup_g": 12}, "pullup_g", "-10 to 10 g"),
            ({"gamma_deg": 61}, "gamma_deg", "-60 to 60 deg"),
            ({"sideslip_deg": -25}, "sideslip_deg", "-20 to 20 deg"),
        ]
        for change, field, allowed in cases:
            with self.subTest(change):
                arguments = dict(BASE, **change)
                with self.assertRaises(f111sim.InputError) as raised:
                    f111sim.trim(**arguments)
                error = raised.exception
                self.assertEqual(error.field, field)
                self.assertEqual(error.value, "%g" % change[field])
                self.assertIn(allowed, error.allowed)
                # The CLI refuses the same condition (exit status 2), as out of range with
                # the same message (the sweep before trimming, when it builds the model).
                printed = cli("trim", *cli_condition(arguments, []), check=False)
                self.assertEqual(printed.returncode, 2)
                if field != "sweep_deg":
                    self.assertIn("out of range: " + error.problem, printed.stderr)
        with self.assertRaises(f111sim.InputError) as raised:
            f111sim.trim(mass_kg=30000, sweep_deg=26, tas_mps=1000, altitude_ft=400)
        self.assertEqual(raised.exception.field, "tas_mps")

    def test_nan_and_infinity_of_every_keyword(self):
        names = ["mass_kg", "sweep_deg", "altitude_ft", "mach", "drag_index", "turn_g",
                 "turn_rate_degps", "bank_deg", "pullup_g", "gamma_deg", "sideslip_deg"]
        for name in names:
            for bad in (NAN, INF, -INF):
                with self.subTest(name=name, value=bad):
                    arguments = dict(BASE)
                    arguments[name] = bad
                    with self.assertRaises(f111sim.InputError) as raised:
                        f111sim.trim(**arguments)
                    self.assertEqual(raised.exception.field, name)
                    self.assertEqual(raised.exception.allowed, "a finite number")

    def test_two_motions_at_once_are_refused_as_the_cli_does(self):
        for change, options in (({"turn_g": 2, "bank_deg": 30}, ["--turn-g", "2", "--bank-deg",
                                                                   "30"]),
                                ({"pullup_g": 2, "gamma_deg": 3}, ["--pullup-g", "2",
                                                                   "--gamma-deg", "3"]),
                                ({"sideslip_deg": 3, "turn_rate_degps": 2},
                                 ["--sideslip-deg", "3", "--turn-rate-degps", "2"])):
            with self.subTest(change):
                with self.assertRaises(f111sim.InputError) as raised:
                    f111sim.trim(**BASE, **change)
                for name in change:
                    self.assertIn(name, raised.exception.value)
                printed = cli("trim", *cli_condition(BASE, options), check=False)
                self.assertNotEqual(printed.returncode, 0)
                self.assertIn("excludes", printed.stderr)


def assert_matrix_equal(test, expected_rows, array, where):
    expected = numpy.array(expected_rows, dtype=float)
    test.assertEqual(expected.shape, array.shape, where)
    worst = float(numpy.max(numpy.abs(expected - array))) if expected.size else 0.0
    test.assertLessEqual(worst, 1e-12, f"{where}: largest difference {worst:g}")


class LinearizeTest(unittest.TestCase):
    def compare(self, keywords, options, *more):
        states = more[1] if more else "rigid-body"
        expected = cli_json("linearize", BASE, options, *more)
        got = f111sim.linearize(**BASE, **keywords, states=states)
        where = f"{keywords} {states}"
        self.assertEqual(got.states_set, expected["states_set"])
        for name in ("A", "B", "C", "D"):
            array = getattr(got, name)
            self.assertIsInstance(array, numpy.ndarray)
            self.assertFalse(array.flags.writeable)
            assert_matrix_equal(self, expected[name], array, f"{where} {name}")
        for group in ("states", "inputs", "outputs"):
            singular = group[:-1]
            self.assertEqual([s["name"] for s in expected[group]],
                             getattr(got, singular + "_names"), where)
            self.assertEqual([s["unit"] for s in expected[group]],
                             getattr(got, singular + "_units"), where)
        self.assertEqual(len(got.modes), len(expected["modes"]))
        for want, have in zip(expected["modes"], got.modes):
            self.assertEqual(sorted(want), sorted(have), want["name"])
            for key, value in want.items():
                if isinstance(value, float):
                    self.assertLessEqual(abs(value - have[key]), 1e-12,
                                         f"{where} {want['name']} {key}")
                else:
                    self.assertEqual(value, have[key], f"{where} {want['name']} {key}")
        self.assertEqual(expected["flying_qualities"], got.flying_qualities)
        self.assertEqual(expected["trim"], got.trim.to_dict())
        return got

    def test_equals_cli_linearize_json(self):
        for (keywords, options), more in ((CONDITIONS[0], ()),
                                          (CONDITIONS[1], ("--states", "full")),
                                          (CONDITIONS[5], ("--states", "longitudinal")),
                                          (CONDITIONS[8], ("--states", "lateral"))):
            with self.subTest(keywords=keywords, more=more):
                got = self.compare(keywords, options, *more)
        self.assertTrue(got.modes)

    def test_modes_are_eigenvalues_of_a(self):
        model = f111sim.linearize(**BASE)
        eigenvalues = numpy.linalg.eigvals(model.A)
        short = model.mode("short_period")
        self.assertTrue(short["found"])
        self.assertLess(numpy.min(numpy.abs(eigenvalues - complex(short["real"], short["imag"]))),
                        1e-9)
        with self.assertRaisesRegex(KeyError, "known: short_period"):
            model.mode("shortperiod")

    def test_bad_arguments(self):
        for keywords, field in (({"states": "body"}, "states"), ({"category": "D"}, "category"),
                                ({"mach": NAN}, "mach"), ({"bank_deg": 90}, "bank_deg"),
                                ({"altitude_ft": INF}, "altitude_ft")):
            with self.subTest(keywords):
                arguments = dict(BASE, **keywords)
                with self.assertRaises(f111sim.InputError) as raised:
                    f111sim.linearize(**arguments)
                self.assertEqual(raised.exception.field, field)
        with self.assertRaises(f111sim.TrimError):
            f111sim.linearize(mass_kg=30000, sweep_deg=26, mach=2.4, altitude_ft=400)


def pilot_and_manoeuvre(flight):
    """A host's mix of calls: a manoeuvre, the pilot taking over, another manoeuvre."""
    flight.command(LEVEL_TURN)
    flight.advance_to(4.0)
    flight.step(30, stick_lon=-0.15, stick_lat=0.1)
    flight.step(12, throttle=9)
    flight.command(dict(LEVEL_TURN, direction="left", delay_s=0))
    flight.advance_to(9.0)


class FromStateAndResetTest(unittest.TestCase):
    def test_from_a_trims_state_flies_as_the_trimmed_flight(self):
        trimmed = appendix_e_trim()
        reference = f111sim.Flight(trimmed)
        by_name = f111sim.Flight.from_state(reference.state, reference.inputs, sweep_deg=26)
        by_vector = f111sim.Flight.from_state(list(reference.state_vector), reference.inputs,
                                              sweep_deg=26, database=f111sim.Database())
        for flight in (reference, by_name, by_vector):
            pilot_and_manoeuvre(flight)
        numpy.testing.assert_array_equal(by_name.state_vector, reference.state_vector)
        numpy.testing.assert_array_equal(by_vector.state_vector, reference.state_vector)
        for name in ("t_s", "phi_deg", "an_g", "stick_lat"):
            numpy.testing.assert_array_equal(by_name.history()[name], reference.history()[name])

    def test_an_arbitrary_state_and_controls(self):
        flight = f111sim.Flight(appendix_e_trim())
        state = dict(flight.state)
        state["phi_rad"] = math.radians(30)  # banked, controls as trimmed: it turns
        state["altitude_m"] = 2000.0
        banked = f111sim.Flight.from_state(state, dict(flight.inputs, stick_lat=0.05),
                                           sweep_deg=26)
        self.assertEqual(banked.state["phi_rad"], math.radians(30))
        self.assertEqual(banked.inputs["stick_lat"], 0.05)
        banked.step(120)
        self.assertEqual(banked.status, "flying")
        self.assertNotEqual(banked.state["psi_rad"], flight.state["psi_rad"])

    def test_bad_states_and_controls(self):
        flight = f111sim.Flight(appendix_e_trim())
        state, inputs = dict(flight.state), dict(flight.inputs)

        def refused(field, state=state, inputs=inputs, **keywords):
            with self.assertRaises(f111sim.InputError) as raised:
                f111sim.Flight.from_state(state, inputs, **dict({"sweep_deg": 26}, **keywords))
            if field is not None:
                self.assertEqual(raised.exception.field, field)
            return raised.exception

        for name in ("alpha_rad", "tas_mps", "x15", "mass_kg"):
            for bad in (NAN, INF):
                refused(name, state=dict(state, **{name: bad}))
        refused("state", state={k: v for k, v in state.items() if k != "theta_rad"})
        refused("state", state=dict(state, alpha=0.1))
        refused("state", state=list(state.values())[:-1])
        refused("alpha_rad", state=dict(state, alpha_rad=1.5))
        refused("mass_kg", state=dict(state, mass_kg=1000.0))
        refused("altitude_m", state=dict(state, altitude_m=-5.0))
        refused(None, state=dict(state, tas_mps=0.5))  # the model's domain
        for name, bad in (("stick_lon", 0.7), ("stick_lat", -1.2), ("pedal", NAN),
                          ("throttle", 0.5), ("throttle", INF)):
            refused(name, inputs=dict(inputs, **{name: bad}))
        refused("inputs", inputs={k: v for k, v in inputs.items() if k != "pedal"})
        refused("sweep_deg", sweep_deg=NAN)
        refused("sweep_deg", sweep_deg=90)
        refused("drag_index", drag_index=-1)
        refused("rate_hz", rate_hz=NAN)
        for state_argument in (5, dict(state, alpha_rad="high")):
            with self.assertRaises(TypeError):
                f111sim.Flight.from_state(state_argument, inputs, sweep_deg=26)

    def test_reset_replays_bit_identically(self):
        flight = f111sim.Flight(appendix_e_trim())
        pilot_and_manoeuvre(flight)
        first_state = flight.state_vector.copy()
        first_history = flight.history()
        flight.reset()
        self.assertEqual((flight.time_s, flight.steps, flight.status), (0.0, 0, "flying"))
        self.assertEqual(len(flight.history()["t_s"]), 0)
        self.assertTrue(flight.done)
        pilot_and_manoeuvre(flight)
        numpy.testing.assert_array_equal(flight.state_vector, first_state)
        for name in f111sim.ALL_COLUMNS:
            numpy.testing.assert_array_equal(flight.history()[name], first_history[name], name)

    def test_reset_clears_a_failure(self):
        start = dict(f111sim.Flight(appendix_e_trim()).state)
        # The controls held as given (the default would hold wings and speed).
        flight = f111sim.Flight.from_state(start, {"stick_lon": 0.64, "stick_lat": 0, "pedal": 0,
                                                   "throttle": 5}, sweep_deg=26,
                                           unflown_axes="held_controls")
        flight.advance_to(60.0)  # full forward stick: the flight ends (alpha leaves the tables)
        self.assertNotEqual(flight.status, "flying")
        self.assertIsNotNone(flight.failure)
        flight.reset()
        self.assertEqual(flight.status, "flying")
        self.assertIsNone(flight.failure)
        numpy.testing.assert_array_equal(flight.state_vector, [start[k] for k in start])


# Flown in another process: prints the pickled snapshot (hex) and the state
# 120 steps after it, in turbulence, during a level turn.
CHILD = r"""
import pickle, sys
import f111sim
env = {"turbulence": {"model": "dryden", "intensity": "moderate", "seed": 11}}
trimmed = f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=400)
flight = f111sim.Flight(trimmed, environment=env)
flight.command(%r)
flight.advance_to(5.0)
flight.step(20, stick_lon=-0.1)
snapshot = flight.get_state()
flight.step(120)
print(pickle.dumps(snapshot).hex())
print(repr(list(flight.state_vector)))
"""


class SnapshotTest(unittest.TestCase):
    def flown(self, **keywords):
        flight = f111sim.Flight(appendix_e_trim(), **keywords)
        pilot_and_manoeuvre(flight)
        return flight

    def test_copy_deepcopy_and_pickle_restore_bit_identically(self):
        flight = self.flown()
        snapshot = flight.get_state()
        flight.step(150)
        expected = flight.state_vector.copy()
        restored = [copy.copy(snapshot), copy.deepcopy(snapshot),
                    pickle.loads(pickle.dumps(snapshot))]
        self.assertIsInstance(restored[2], f111sim.FlightSnapshot)
        self.assertEqual(restored[2].time_s, snapshot.time_s)
        for again in restored:
            flight.set_state(again)
            self.assertEqual(flight.time_s, snapshot.time_s)
            flight.step(150)
            numpy.testing.assert_array_equal(flight.state_vector, expected)
        # An unpickled snapshot restores on another flight from an equal trim.
        other = f111sim.Flight(appendix_e_trim())
        other.set_state(pickle.loads(pickle.dumps(snapshot)))
        other.step(150)
        numpy.testing.assert_array_equal(other.state_vector, expected)

    def test_a_snapshot_pickled_in_another_process(self):
        child = subprocess.run([sys.executable, "-c", CHILD % (LEVEL_TURN,)], check=True,
                               capture_output=True, text=True)
        pickled, state = child.stdout.splitlines()
        env = {"turbulence": {"model": "dryden", "intensity": "moderate", "seed": 11}}
        flight = f111sim.Flight(appendix_e_trim(), environment=env)
        flight.set_state(pickle.loads(bytes.fromhex(pickled)))
        flight.step(120)
        numpy.testing.assert_array_equal(flight.state_vector, numpy.array(eval(state)))
        self.assertNotEqual(flight.sample["turb_w_mps"], 0.0)

    def test_an_interrupted_flight_pickles_as_interrupted(self):
        flight = f111sim.Flight(appendix_e_trim(), record=False)
        timer = threading.Timer(0.3, _thread.interrupt_main)
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                flight.advance_to(1e5)
        finally:
            timer.cancel()
        self.assertEqual(flight.status, "interrupted")
        other = f111sim.Flight(appendix_e_trim(), record=False)
        other.set_state(pickle.loads(pickle.dumps(flight.get_state())))
        self.assertEqual((other.status, other.time_s), ("interrupted", flight.time_s))
        numpy.testing.assert_array_equal(other.state_vector, flight.state_vector)
        numpy.testing.assert_equal(other.failure, flight.failure)  # NaN references equal

    def test_refused_on_another_flight(self):
        snapshot = pickle.loads(pickle.dumps(self.flown().get_state()))
        for keywords, differs in (({"rate_hz": 120}, "rate_hz"),
                                  ({"gains": "tuned"}, "gains"),
                                  ({"environment": {"wind": {"speed_mps": 5, "from_deg": 0}}},
                                   "environment")):
            with self.subTest(keywords):
                other = f111sim.Flight(appendix_e_trim(), **keywords)
                with self.assertRaisesRegex(f111sim.InputError, differs):
                    other.set_state(snapshot)
        heavier = f111sim.Flight(f111sim.trim(mass_kg=31000, sweep_deg=26, mach=0.7,
                                              altitude_ft=400))
        with self.assertRaisesRegex(f111sim.InputError, "whose (inputs|state) differs"):
            heavier.set_state(snapshot)
        with self.assertRaises(f111sim.InputError):
            pickle.loads(pickle.dumps(snapshot).replace(b"f111sim-snapshot/1",
                                                        b"f111sim-snapshot/9"))


def undocumented(owner, name, value):
    """The name of `value` when it has no docstring of its own (pybind11's
    generated signature lines do not count)."""
    doc = inspect.getdoc(value) or ""
    lines = [line for line in doc.splitlines()
             if line.strip() and not re.match(r"^\s*(\d+\. )?\w+\(.*\)( -> .*)?$", line)
             and line.strip() != "Overloaded function."]
    return [] if lines else [f"{owner}.{name}"]


def public_members(cls):
    for name, value in inspect.getmembers(cls):
        if name.startswith("_"):
            continue
        defined = next((k for k in cls.__mro__ if name in vars(k)), None)
        if defined is None or defined.__module__ in ("builtins", "collections.abc",
                                                     "pybind11_builtins"):
            continue  # inherited from Python or pybind11 (Mapping.get, args, ...)
        yield name, inspect.getattr_static(defined, name)


class DocumentationTest(unittest.TestCase):
    def test_everything_public_has_a_docstring(self):
        missing = undocumented("f111sim", "", f111sim)
        for module in (f111sim, _f111sim):
            names = module.__all__ if hasattr(module, "__all__") else dir(module)
            for name in names:
                if name.startswith("_"):
                    continue
                value = getattr(module, name)
                if not (inspect.isclass(value) or callable(value)):
                    continue
                missing += undocumented(module.__name__, name, value)
                if inspect.isclass(value):
                    for member, attribute in public_members(value):
                        missing += undocumented(f"{module.__name__}.{name}", member, attribute)
        self.assertEqual(missing, [], "public names without a docstring")

    def test_the_walk_finds_a_missing_docstring(self):
        class Bare:
            def method(self):
                pass

        self.assertEqual(undocumented("x", "method", Bare.method), ["x.method"])
        self.assertEqual(undocumented("x", "ok", f111sim.trim), [])

    def test_module_docstring_example_runs(self):
        tests = doctest.DocTestFinder(recurse=False).find(f111sim)
        runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
        here = os.getcwd()
        os.chdir(SOURCE)  # the example names data/scenarios/appendix_e.json
        try:
            for test in tests:
                runner.run(test)
        finally:
            os.chdir(here)
        results = runner.summarize(verbose=False)
        self.assertGreaterEqual(results.attempted, 6)
        self.assertEqual(results.failed, 0)


class NumbersAreCheckedTest(unittest.TestCase):
    """NaN, infinity or an out-of-range number is InputError at every entry point."""

    def assert_input_error(self, call, field):
        with self.assertRaises(f111sim.InputError) as raised:
            call()
        self.assertIn(field, raised.exception.field)

    def test_flight_options(self):
        trimmed = appendix_e_trim()
        for keywords, field in (({"rate_hz": NAN}, "rate_hz"), ({"rate_hz": INF}, "rate_hz"),
                                ({"rate_hz": 30}, "simulation_rate_hz"),
                                ({"output_rate_hz": NAN}, "output_rate_hz"),
                                ({"output_rate_hz": 0}, "output_rate_hz"),
                                ({"output_rate_hz": 7}, "output_rate_hz"),
                                ({"transfer_time_constant_s": NAN}, "transfer_time_constant_s"),
                                ({"transfer_time_constant_s": -1}, "transfer_time_constant_s")):
            with self.subTest(keywords):
                self.assert_input_error(lambda: f111sim.Flight(trimmed, **keywords), field)

    def test_step_command_advance_and_set_state(self):
        flight = f111sim.Flight(appendix_e_trim())
        for keywords in ({"stick_lon": INF}, {"stick_lon": 0.65}, {"stick_lat": 1.01},
                         {"pedal": -INF}, {"throttle": 0.9}, {"throttle": 15.5},
                         {"throttle": NAN}):
            with self.subTest(keywords):
                self.assert_input_error(lambda: flight.step(**keywords), next(iter(keywords)))
        self.assert_input_error(lambda: flight.step(0), "n")
        for value in (NAN, INF):
            self.assert_input_error(lambda: flight.command(dict(LEVEL_TURN, normal_accel_g=value)),
                                    "/normal_accel_g")
        for value in (NAN, INF, -INF, -1.0, 1e12):
            self.assert_input_error(lambda: flight.advance_to(value), "t_s")
        self.assertEqual((flight.steps, flight.status), (0, "flying"))
        with self.assertRaises(TypeError):
            flight.set_state(float("nan"))

    def test_run_and_batch_keywords(self):
        for rate in (NAN, INF, -60, 0, 65):
            with self.subTest(rate_hz=rate):
                self.assert_input_error(lambda: f111sim.run(APPENDIX_E, rate_hz=rate), "rate_hz")
        self.assert_input_error(lambda: f111sim.run(APPENDIX_E, rate_hz=5000), "simulation_rate")
        for jobs in (NAN, INF, 2.5, 2.0, True, -1, 1025):
            with self.subTest(jobs=jobs):
                self.assert_input_error(lambda: f111sim.batch({}, jobs=jobs), "jobs")
        scenario = load(APPENDIX_E)
        scenario["trim"]["altitude_ft"] = INF
        self.assert_input_error(lambda: f111sim.run(scenario), "/trim/altitude_ft")


if __name__ == "__main__":
    unittest.main()
