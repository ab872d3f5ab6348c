"""The Python package f111sim (docs/python.md) against the f111sim CLI.

Environment (tests/python/tests.cmake sets it): PYTHONPATH holding the
package, F111SIM_CLI the f111sim executable, F111SIM_SOURCE_DIR the source
tree. Written as unittest cases so that pytest and unittest both run them.
"""

import _thread
import copy
import csv
import json
import math
import os
import pathlib
import subprocess
import tempfile
import threading
import time
import unittest

import numpy

import f111sim

SOURCE = pathlib.Path(os.environ["F111SIM_SOURCE_DIR"])
CLI = os.environ["F111SIM_CLI"]
APPENDIX_E = SOURCE / "data" / "scenarios" / "appendix_e.json"
TOLERANCE = 1e-9


def load(path):
    with open(path) as file:
        return json.load(file)


def cli(*arguments, check=True):
    return subprocess.run([CLI, *arguments], capture_output=True, text=True, check=check)


def cli_run(scenario):
    """Flies `scenario` with the CLI; returns (summary.json, all.csv rows, header)."""
    folder = tempfile.mkdtemp(prefix="f111sim-cli-")
    cli("run", str(scenario), "--out", folder)
    with open(os.path.join(folder, "all.csv")) as file:
        rows = list(csv.reader(file))
    return load(os.path.join(folder, "summary.json")), rows[1:], rows[0]


def assert_close_mapping(test, expected, actual, where):
    test.assertEqual(sorted(expected), sorted(actual), where)
    for key, value in expected.items():
        if isinstance(value, float) or isinstance(actual[key], float):
            test.assertLessEqual(abs(value - actual[key]), TOLERANCE * max(1.0, abs(value)),
                                 f"{where}: {key} {value} != {actual[key]}")
        else:
            test.assertEqual(value, actual[key], f"{where}: {key}")


def failing_scenario():
    """Appendix E's trim, then a 30 deg dive from 400 ft to pull up at 100 ft with 2 g: the
    pull-up cannot stop the sink in time, ground contact. (A descent whose target is below the
    ground is refused by validate since issue 27.)"""
    scenario = load(APPENDIX_E)
    scenario["manoeuvres"] = [{
        "type": "dive_climb", "sequence": "dive", "gamma_min_deg": -30, "altitude_min_ft": 100,
        "normal_accel_max_g": 2, "normal_accel_min_g": 0, "throttle": {"mode": "constant_speed"},
        "delay_s": 1, "duration_s": 40}]
    return scenario


class TrimTest(unittest.TestCase):
    def test_every_key_and_value_of_cli_trim_json(self):
        expected = json.loads(cli("trim", "--mass-kg", "30000", "--sweep-deg", "26", "--mach",
                                  "0.7", "--altitude-ft", "400", "--json").stdout)
        result = f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=400)
        assert_close_mapping(self, expected, result.to_dict(), "trim")
        self.assertEqual(result.alpha_deg, result["alpha_deg"])
        self.assertIn("Trim", result.brief_report() + result.full_report())

    def test_true_airspeed_drag_index_and_shared_database(self):
        database = f111sim.Database("flighttest")
        result = f111sim.trim(mass_kg=30000, sweep_deg=45, tas_mps=250, altitude_ft=5000,
                              database=database, drag_index=50)
        self.assertAlmostEqual(result.tas_mps, 250, places=9)
        self.assertEqual(result.database, "flighttest")
        self.assertEqual(result.drag_index, 50)
        by_name = f111sim.trim(mass_kg=30000, sweep_deg=45, tas_mps=250, altitude_ft=5000,
                               database="flighttest", drag_index=50)
        self.assertEqual(result.to_dict(), by_name.to_dict())

    def test_failed_trim_raises_with_the_reason(self):
        with self.assertRaises(f111sim.TrimError) as raised:
            f111sim.trim(mass_kg=30000, sweep_deg=26, mach=2.4, altitude_ft=400)
        error = raised.exception
        self.assertEqual(error.status, "insufficient thrust")
        self.assertIn("afterburner thrust", error.message)
        self.assertFalse(error.summary["converged"])
        self.assertIsInstance(error, f111sim.ComputationError)

    def test_bad_arguments_raise_input_error_with_its_fields(self):
        with self.assertRaises(f111sim.InputError) as raised:
            f111sim.trim(mass_kg=30000, sweep_deg=6, mach=0.7, altitude_ft=400)
        self.assertEqual(raised.exception.field, "sweep_deg")
        self.assertEqual(raised.exception.value, "6")
        self.assertIn("16 to 72.5", raised.exception.allowed)
        with self.assertRaises(f111sim.InputError) as raised:
            f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, tas_mps=200, altitude_ft=400)
        self.assertEqual(raised.exception.field, "mach, tas_mps")
        with self.assertRaises(f111sim.InputError):
            f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=400,
                         database="nosuchvariant")

    def test_unknown_key_fails_loudly(self):
        result = f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=400)
        with self.assertRaisesRegex(AttributeError, "did you mean alpha_deg"):
            result.alpha
        with self.assertRaisesRegex(KeyError, "unknown trim key"):
            result["alpha"]


class RunTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cli_summary, cls.cli_rows, cls.cli_header = cli_run(APPENDIX_E)
        cls.result = f111sim.run(APPENDIX_E)

    def test_appendix_e_end_states_equal_the_cli_to_1e_9(self):
        self.assertEqual(self.result.status, "ok")
        python_manoeuvres = self.result.summary["manoeuvres"]
        self.assertEqual(len(python_manoeuvres), len(self.cli_summary["manoeuvres"]))
        for expected, actual in zip(self.cli_summary["manoeuvres"], python_manoeuvres):
            self.assertEqual(expected["type"], actual["type"])
            assert_close_mapping(self, expected["end_state"], actual["end_state"],
                                 f"manoeuvre {expected['index']} end state")
            self.assertAlmostEqual(expected["end_time_s"], actual["end_time_s"], delta=TOLERANCE)
        assert_close_mapping(self, self.cli_summary["trim"], self.result.summary["trim"], "trim")

    def test_summary_has_every_key_of_summary_json(self):
        self.assertEqual(sorted(self.cli_summary), sorted(self.result.summary))
        self.assertEqual(self.cli_summary["scenario"], self.result.summary["scenario"])

    def test_columns_are_all_csv_without_a_csv_round_trip(self):
        columns = self.result.columns
        self.assertEqual(list(columns), self.cli_header)
        self.assertEqual(list(f111sim.ALL_COLUMNS), self.cli_header)
        for index, name in enumerate(self.cli_header):
            array = columns[name]
            self.assertIsInstance(array, numpy.ndarray)
            self.assertFalse(array.flags.writeable)
            self.assertEqual(len(array), len(self.cli_rows))
            expected = numpy.array([float(row[index]) for row in self.cli_rows])
            same_nan = numpy.isnan(expected) == numpy.isnan(array)
            self.assertTrue(same_nan.all(), name)
            finite = ~numpy.isnan(expected)
            # all.csv holds about ten significant digits (format_value).
            numpy.testing.assert_allclose(array[finite], expected[finite], rtol=1e-9, atol=1e-9,
                                          err_msg=name)

    def test_unknown_column_fails_loudly(self):
        with self.assertRaisesRegex(KeyError, "did you mean h_ft"):
            self.result.columns["h_fft"]

    def test_to_pandas(self):
        frame = self.result.to_pandas()
        self.assertEqual(list(frame.columns), self.cli_header)
        self.assertEqual(len(frame), len(self.cli_rows))
        self.assertEqual(frame["h_ft"].iloc[-1], self.result.columns["h_ft"][-1])

    def test_out_writes_the_usual_files(self):
        with tempfile.TemporaryDirectory() as folder:
            result = f111sim.run(str(APPENDIX_E), out=pathlib.Path(folder))
            files = sorted(os.listdir(folder))
            self.assertIn("all.csv", files)
            self.assertIn("summary.json", files)
            self.assertGreaterEqual(len(files), 7)
            written = load(os.path.join(folder, "summary.json"))
            written.pop("wall_time_s")
            returned = dict(result.summary)
            returned.pop("wall_time_s")
            self.assertEqual(written, returned)

    def test_a_dict_flies_like_its_file(self):
        result = f111sim.run(load(APPENDIX_E))
        for name in ("t_s", "h_ft", "phi_deg", "xe_m"):
            numpy.testing.assert_array_equal(result.columns[name], self.result.columns[name])

    def test_dict_with_a_typo_raises_with_its_json_pointer(self):
        scenario = load(APPENDIX_E)
        scenario["manoeuvres"][1]["normal_accel_gg"] = 2
        with self.assertRaises(f111sim.InputError) as raised:
            f111sim.run(scenario)
        error = raised.exception
        self.assertEqual(error.field, "/manoeuvres/1/normal_accel_gg")
        self.assertEqual([p.pointer for p in error.problems], ["/manoeuvres/1/normal_accel_gg"])
        self.assertIn('did you mean "normal_accel_g"', str(error))

    def test_a_failed_flight_returns_its_failure_and_samples(self):
        result = f111sim.run(failing_scenario())
        self.assertFalse(result.ok)
        self.assertEqual(result.status, "failed")
        self.assertEqual(result.failure["kind"], "ground_contact")
        self.assertGreater(len(result.columns["t_s"]), 10)

    def test_values_without_json_form_are_type_errors(self):
        scenario = load(APPENDIX_E)
        scenario["title"] = object()
        with self.assertRaisesRegex(TypeError, "/title"):
            f111sim.run(scenario)
        with self.assertRaises(TypeError):
            f111sim.run(42)

    def test_bad_rate(self):
        with self.assertRaises(f111sim.InputError) as raised:
            f111sim.run(APPENDIX_E, rate_hz=65)
        self.assertEqual(raised.exception.field, "rate_hz")


class ValidateTest(unittest.TestCase):
    def test_valid_scenarios_have_no_problems(self):
        self.assertEqual(f111sim.validate(APPENDIX_E), [])
        self.assertEqual(f111sim.validate(load(APPENDIX_E)), [])

    def test_problems_are_the_lines_the_cli_prints(self):
        scenario = load(APPENDIX_E)
        scenario["trim"]["mach"] = 7
        scenario["manoeuvres"][0]["normal_accel_gg"] = 3
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "bad.json")
            with open(path, "w") as file:
                json.dump(scenario, file)
            printed = cli("validate", path, check=False)
            self.assertEqual(printed.returncode, 2)
            problems = f111sim.validate(path)
        cli_lines = printed.stderr.splitlines()[:-1]  # the last is the count
        self.assertEqual([str(p) for p in problems], cli_lines)
        self.assertEqual(len(problems), 2)
        pointers = {p.pointer for p in problems}
        self.assertEqual(pointers, {"/trim/mach", "/manoeuvres/0/normal_accel_gg"})
        for problem in problems:
            self.assertTrue(problem.message and problem.allowed)
        from_dict = f111sim.validate(scenario)
        self.assertEqual([(p.pointer, p.message, p.allowed) for p in from_dict],
                         [(p.pointer, p.message, p.allowed) for p in problems])
        self.assertTrue(str(from_dict[0]).startswith("<dict>: /"))


def small_matrix():
    return {
        "base": load(APPENDIX_E),
        "axes": [{"name": "mach", "pointer": "/trim/mach", "values": [0.6, 0.7, 0.8]}],
        "figures": [{"name": "h_end_ft", "column": "h_ft", "manoeuvre": 2},
                    {"name": "tas_end_mps", "column": "tas_mps", "manoeuvre": 1}],
    }


class BatchTest(unittest.TestCase):
    def test_index_as_structured_array_and_dataframe(self):
        with tempfile.TemporaryDirectory() as folder:
            result = f111sim.batch(small_matrix(), jobs=2, out=folder)
            with open(os.path.join(folder, "index.csv")) as file:
                rows = list(csv.reader(file))
        index = result.index
        self.assertEqual(list(index.dtype.names), rows[0])
        self.assertEqual(list(index["case_id"]), [row[0] for row in rows[1:]])
        self.assertEqual(list(index["status"]), ["ok"] * 3)
        numpy.testing.assert_allclose(index["h_end_ft"], [float(r[4]) for r in rows[1:]],
                                      rtol=1e-9)
        frame = result.to_pandas()
        self.assertEqual(list(frame.columns), rows[0])
        self.assertTrue(result.ok)

    def test_jobs_do_not_change_results_and_match_run(self):
        serial = f111sim.batch(small_matrix(), jobs=1)
        parallel = f111sim.batch(small_matrix(), jobs=2)
        numpy.testing.assert_array_equal(serial.index, parallel.index)
        self.assertIsNone(serial.out)
        scenario = load(APPENDIX_E)
        scenario["trim"]["mach"] = 0.8
        flown = f111sim.run(scenario)
        self.assertEqual(serial.index["h_end_ft"][2], flown.end_states[1]["h_ft"])

    def test_bad_matrix_names_its_pointer(self):
        matrix = small_matrix()
        matrix["axes"][0]["pointer"] = "/trim/machh"
        with self.assertRaises(f111sim.InputError) as raised:
            f111sim.batch(matrix)
        self.assertTrue(any("/axes/0" in p.pointer for p in raised.exception.problems),
                        [str(p) for p in raised.exception.problems])


class InputChecksTest(unittest.TestCase):
    """Issue 27: arguments with no JSON form raise InputError, never crash the interpreter."""

    def test_a_dict_or_list_that_contains_itself(self):
        scenario = load(APPENDIX_E)
        scenario["self"] = scenario
        for call in (f111sim.validate, f111sim.run):
            with self.assertRaises(f111sim.InputError) as raised:
                call(scenario)
            self.assertEqual(raised.exception.field, "/self")
            self.assertIn("contains itself", str(raised.exception))
        cycle = []
        cycle.append(cycle)
        scenario = load(APPENDIX_E)
        scenario["manoeuvres"] = cycle
        with self.assertRaisesRegex(f111sim.InputError, "/manoeuvres/0"):
            f111sim.run(scenario)
        matrix = small_matrix()
        matrix["base"]["loop"] = matrix
        with self.assertRaises(f111sim.InputError):
            f111sim.batch(matrix)

    def test_a_shared_value_is_not_a_cycle(self):
        scenario = load(APPENDIX_E)
        manoeuvre = scenario["manoeuvres"][0]
        scenario["manoeuvres"] = [manoeuvre, manoeuvre]  # one dict twice: no cycle
        self.assertEqual(f111sim.validate(scenario), [])

    def test_nesting_deeper_than_the_cli_allows(self):
        deep = {}
        node = deep
        for _ in range(100000):
            node["a"] = {}
            node = node["a"]
        scenario = load(APPENDIX_E)
        scenario["title"] = deep
        with self.assertRaisesRegex(f111sim.InputError, "nested too deep.*at most 64"):
            f111sim.validate(scenario)
        nested = []
        for _ in range(62):
            nested = [nested]
        scenario["title"] = nested  # 64 deep with the scenario: the wrong type, not too deep
        self.assertTrue(f111sim.validate(scenario))

    def test_nan_is_input_error(self):
        scenario = load(APPENDIX_E)
        scenario["trim"]["mach"] = float("nan")
        with self.assertRaisesRegex(f111sim.InputError, "/trim/mach.*finite"):
            f111sim.run(scenario)

    def test_jobs_cap_of_the_cli(self):
        for jobs in (10**6, 1025, -1):
            with self.assertRaises(f111sim.InputError) as raised:
                f111sim.batch(small_matrix(), jobs=jobs)
            self.assertEqual(raised.exception.field, "jobs")


class SmallerInputChecksTest(unittest.TestCase):
    """Issue 27's smaller Python items: each a clear InputError or TypeError."""

    def test_nan_trim_arguments_are_input_errors_not_trim_failures(self):
        for name in ("mass_kg", "sweep_deg", "altitude_ft", "mach", "drag_index"):
            arguments = dict(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=400)
            arguments[name] = float("nan")
            with self.assertRaises(f111sim.InputError) as raised:
                f111sim.trim(**arguments)
            self.assertEqual(raised.exception.field, name)

    def test_nan_pilot_input_is_refused(self):
        flight = f111sim.Flight(appendix_e_trim())
        with self.assertRaises(f111sim.InputError) as raised:
            flight.step(stick_lon=float("nan"))
        self.assertEqual(raised.exception.field, "stick_lon")
        self.assertEqual(flight.status, "flying")
        self.assertEqual(flight.steps, 0)

    def test_advance_to_a_past_time_is_refused(self):
        flight = f111sim.Flight(appendix_e_trim())
        flight.advance_to(1.0)
        with self.assertRaises(f111sim.InputError) as raised:
            flight.advance_to(0.5)
        self.assertEqual(raised.exception.field, "t_s")
        with self.assertRaises(f111sim.InputError):
            flight.advance_to(float("nan"))
        flight.advance_to(1.0)  # now: nothing to do, not an error

    def test_out_that_is_a_file_is_input_error(self):
        with tempfile.TemporaryDirectory() as folder:
            afile = pathlib.Path(folder) / "afile"
            afile.write_text("mine")
            with self.assertRaises(f111sim.InputError) as raised:
                f111sim.batch(small_matrix(), out=afile)
            self.assertEqual(raised.exception.field, "out")
            with self.assertRaises(f111sim.InputError):
                f111sim.run(APPENDIX_E, out=afile)
            self.assertEqual(afile.read_text(), "mine")

    def test_type_errors_name_the_public_function(self):
        with self.assertRaises(TypeError) as raised:
            f111sim.trim(mass_kg="heavy", sweep_deg=26, mach=0.7, altitude_ft=400)
        self.assertIn("f111sim.trim(", str(raised.exception))
        self.assertNotIn("_trim(", str(raised.exception))

    def test_run_out_is_a_folder_with_a_lifecycle(self):
        with tempfile.TemporaryDirectory() as folder:
            out = pathlib.Path(folder) / "o"
            result = f111sim.run(APPENDIX_E, out=out)
            summary = json.loads((out / "summary.json").read_text())
            self.assertEqual(summary["status"], "ok")
            self.assertEqual(summary["command"], result.summary["command"])
            self.assertIn("all.csv", (out / ".f111sim-manifest").read_text())
            # A folder another f111sim is writing is refused, naming its pid.
            scenario = load(APPENDIX_E)
            scenario["manoeuvres"][0]["duration_s"] = 600
            (pathlib.Path(folder) / "long.json").write_text(json.dumps(scenario))
            writer = subprocess.Popen([CLI, "run", str(pathlib.Path(folder) / "long.json"),
                                       "--out", str(out), "--realtime=1"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                for _ in range(100):
                    text = (out / "summary.json").read_text()
                    if '"running"' in text:
                        break
                    time.sleep(0.1)
                with self.assertRaisesRegex(f111sim.InputError, f"pid {writer.pid}"):
                    f111sim.run(APPENDIX_E, out=out)
            finally:
                writer.terminate()
                writer.wait()


class ThreadsTest(unittest.TestCase):
    def scenarios(self):
        out = []
        for mach, g in ((0.6, 3), (0.7, 2.5), (0.8, 3.5), (0.75, 2)):
            scenario = load(APPENDIX_E)
            scenario["trim"]["mach"] = mach
            scenario["manoeuvres"][0]["normal_accel_g"] = g
            out.append(scenario)
        return out

    def test_threads_give_identical_results_to_serial(self):
        scenarios = self.scenarios()
        serial = [f111sim.run(s) for s in scenarios]
        threaded = [None] * len(scenarios)

        def fly(i):
            threaded[i] = f111sim.run(scenarios[i])

        threads = [threading.Thread(target=fly, args=(i,)) for i in range(len(scenarios))]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        for one, other in zip(serial, threaded):
            for name in f111sim.ALL_COLUMNS:
                numpy.testing.assert_array_equal(one.columns[name], other.columns[name], name)
            self.assertEqual(one.end_states, other.end_states)


class InterruptTest(unittest.TestCase):
    def test_ctrl_c_interrupts_a_long_flight(self):
        scenario = load(APPENDIX_E)
        scenario["manoeuvres"][0]["duration_s"] = 20000  # minutes of flying
        timer = threading.Timer(0.3, _thread.interrupt_main)
        with tempfile.TemporaryDirectory() as folder:
            timer.start()
            try:
                with self.assertRaises(KeyboardInterrupt):
                    f111sim.run(scenario, out=folder)
            finally:
                timer.cancel()
            summary = load(os.path.join(folder, "summary.json"))
            self.assertEqual(summary["status"], "interrupted")
            self.assertEqual(summary["failure"]["kind"], "interrupted")
            self.assertLess(summary["failure"]["time_s"], 20000)
            with open(os.path.join(folder, "all.csv")) as file:
                self.assertGreater(len(file.readlines()), 2)



LEVEL_TURN = {"type": "level_turn", "direction": "right", "termination": "duration",
              "bank_duration_s": 18, "specification": "normal_accel", "normal_accel_g": 3,
              "delay_s": 2, "duration_s": 30}


def appendix_e_trim():
    return f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=400)


def constant_schedule_file(folder, name, replaced):
    """A grid schedule of constant gains: Table 6's at the Appendix E condition (summary.json's
    manoeuvre gains under "report"), with `replaced` put in their place."""
    report = f111sim.run(APPENDIX_E).summary["manoeuvres"][0]["gains"]
    units = {"alpha_proportional_per_deg": "stick/deg", "alpha_integral_per_deg_s": "stick/(deg s)",
             "alpha_alpha_rate_per_degps": "stick/(deg/s)", "altitude_proportional_per_m": "stick/m",
             "altitude_derivative_per_mps": "stick/(m/s)",
             "altitude_climb_angle_per_deg": "stick/deg",
             "climb_angle_proportional_per_deg": "stick/deg",
             "climb_angle_integral_per_deg_s": "stick/(deg s)",
             "climb_angle_climb_rate_per_degps": "stick/(deg/s)",
             "bank_proportional_per_deg": "stick/deg", "bank_integral_per_deg_s": "stick/(deg s)",
             "bank_derivative_per_degps": "stick/(deg/s)",
             "velocity_proportional_per_mps": "lever/(m/s)", "velocity_integral_per_m": "lever/m",
             "velocity_derivative_per_mps2": "lever/(m/s^2)"}
    tables = {gain: {"units": unit, "axes": [], "data": [replaced.get(gain, report[gain])]}
              for gain, unit in units.items()}
    document = {"format": "f111sim-tables/1", "variant": name,
                "metadata": {"gain_schedule": 1, "form": "grid"}, "tables": tables}
    path = os.path.join(folder, name + ".json")
    with open(path, "w") as file:
        json.dump(document, file)
    return path


class GainScheduleTest(unittest.TestCase):
    """Issue 26: the gains= argument of run() and Flight() (docs/gain_schedules.md)."""

    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="f111sim-gains-")
        cls.stiff = constant_schedule_file(cls.folder, "stiff",
                                           {"bank_proportional_per_deg": -0.05,
                                            "velocity_proportional_per_mps": 3.0})

    def test_report_is_the_scenarios_own_choice_bit_for_bit(self):
        default = f111sim.run(APPENDIX_E)
        report = f111sim.run(APPENDIX_E, gains="report")
        self.assertEqual(report.summary["controller_gains"]["name"], "report")
        for name in ("phi_deg", "an_g", "tas_mps", "stick_lat", "throttle"):
            self.assertTrue(numpy.array_equal(default.columns[name], report.columns[name]), name)

    def test_a_schedule_file_is_flown_recorded_and_equal_to_the_cli(self):
        result = f111sim.run(APPENDIX_E, gains=self.stiff)
        recorded = result.summary["controller_gains"]
        self.assertEqual(recorded["name"], "stiff")
        self.assertEqual(recorded["file"], os.path.abspath(self.stiff))
        self.assertTrue(recorded["hash"].startswith("fnv1a64:"))
        gains = result.summary["manoeuvres"][0]["gains"]
        self.assertEqual(gains["bank_proportional_per_deg"], -0.05)
        self.assertEqual(gains["velocity_proportional_per_mps"], 3.0)
        with tempfile.TemporaryDirectory() as out:
            cli("run", str(APPENDIX_E), "--gains", self.stiff, "--out", out)
            expected = load(os.path.join(out, "summary.json"))
        self.assertEqual(expected["controller_gains"], recorded)
        for want, got in zip(expected["manoeuvres"], result.summary["manoeuvres"]):
            assert_close_mapping(self, want["end_state"], got["end_state"], "end state")
        # Another schedule flies another flight: the stiffer bank loop overshoots less.
        report = f111sim.run(APPENDIX_E, gains="report")
        self.assertLess(max(result.columns["phi_deg"]), max(report.columns["phi_deg"]) - 1.0)

    def test_flight_takes_a_schedule(self):
        histories = {}
        for gains in ("report", self.stiff):
            flight = f111sim.Flight(appendix_e_trim(), gains=gains)
            flight.command(LEVEL_TURN)
            flight.advance_to(12.0)
            histories[gains] = flight.sample["phi_deg"]
        self.assertNotEqual(histories["report"], histories[self.stiff])

    def test_bad_choices_raise_input_error(self):
        with self.assertRaises(f111sim.InputError):
            f111sim.run(APPENDIX_E, gains=os.path.join(self.folder, "missing.json"))
        with self.assertRaises(f111sim.InputError):
            f111sim.Flight(appendix_e_trim(), gains=os.path.join(self.folder, "missing.json"))
        broken = os.path.join(self.folder, "broken.json")
        with open(broken, "w") as file:
            file.write('{"format": "f111sim-tables/1", "metadata": {"gain_schedule": 7}, '
                       '"tables": {}}')
        with self.assertRaises(f111sim.InputError):
            f111sim.run(APPENDIX_E, gains=broken)


class FlightTest(unittest.TestCase):
    def test_steps_from_a_trim_stay_trimmed(self):
        trimmed = appendix_e_trim()
        flight = f111sim.Flight(trimmed)
        self.assertEqual(flight.status, "flying")
        self.assertEqual(flight.step(), "flying")
        self.assertAlmostEqual(flight.time_s, flight.dt_s, delta=1e-12)
        flight.step(n=59)
        self.assertEqual(flight.steps, 60)
        self.assertAlmostEqual(flight.time_s, 1.0, delta=1e-9)
        self.assertAlmostEqual(math.degrees(flight.state["alpha_rad"]), trimmed.alpha_deg,
                               delta=1e-3)
        self.assertAlmostEqual(flight.sample["h_ft"], 400, delta=0.5)

    def test_pilot_inputs_fly_the_aircraft(self):
        flight = f111sim.Flight(appendix_e_trim())
        throttle = flight.inputs["throttle"]
        flight.step(n=60, stick_lon=-0.2)
        self.assertAlmostEqual(flight.inputs["stick_lon"], -0.2, delta=1e-12)
        self.assertAlmostEqual(flight.inputs["throttle"], throttle, delta=1e-12)
        self.assertGreater(flight.sample["an_g"], 1.2)  # aft stick pulls g
        self.assertGreater(flight.sample["h_ft"], 400)

    def test_command_a_scenario_manoeuvre_and_advance(self):
        flight = f111sim.Flight(appendix_e_trim())
        self.assertEqual(flight.command(LEVEL_TURN), "flying")
        flight.advance_to(12.0)
        self.assertAlmostEqual(flight.time_s, 12.0, delta=flight.dt_s / 2)
        flight.advance_to(35.0)
        self.assertTrue(flight.done)
        history = flight.history()
        self.assertEqual(list(history), list(f111sim.ALL_COLUMNS))
        self.assertFalse(history["t_s"].flags.writeable)
        self.assertEqual(len(flight.to_pandas()), len(history["t_s"]))

    def test_a_pullup_commanded_out_of_a_turn_rolls_out_by_default(self):
        """Issue 28: the axes a commanded manoeuvre does not fly are held
        (wings level, speed) unless the host asks for the report's held
        controls, with which the turn's lateral stick stays in."""
        turn = {"type": "level_turn", "direction": "right", "termination": "heading_change",
                "heading_change_deg": 90, "specification": "normal_accel",
                "normal_accel_g": 3, "delay_s": 0, "duration_s": 40}
        pullup = {"type": "pullup", "specification": "alpha_change", "alpha_change_deg": 2,
                  "alpha_rate_degps": 2, "hold_s": 0, "delay_s": 0, "duration_s": 20,
                  "throttle": {"mode": "constant_speed"}}
        outcomes = {}
        for axes in (None, "held_controls"):
            flight = (f111sim.Flight(appendix_e_trim()) if axes is None
                      else f111sim.Flight(appendix_e_trim(), unflown_axes=axes))
            flight.command(turn)
            flight.advance_to(10.0)
            self.assertGreater(flight.sample["phi_deg"], 60.0)
            flight.command(pullup)
            outcomes[axes] = (flight.advance_to(30.0), flight.sample["phi_deg"])
        self.assertEqual(outcomes[None][0], "flying")
        self.assertLess(abs(outcomes[None][1]), 2.0)
        self.assertEqual(outcomes["held_controls"][0], "ground_contact")

    def test_host_driven_history_is_the_cli_all_csv_bit_for_bit(self):
        """The same trim and level turn flown by a host stepping a Flight and by
        `f111sim run`: every value of every row, printed as all.csv prints it
        (%.10g, the C format; format_value matches it), is the CLI's text.
        Two differences are the interfaces', not the flight's: the CLI adds a
        last row at the manoeuvre's end (a host flight keeps flying, so has no
        end sample), and it prints the held lateral stick of the delay as -0
        where the host's is +0 (equal numbers, compared as numbers)."""
        scenario = load(APPENDIX_E)
        scenario["manoeuvres"] = [LEVEL_TURN]
        folder = tempfile.mkdtemp(prefix="f111sim-host-")
        path = os.path.join(folder, "level_turn.json")
        with open(path, "w") as file:
            json.dump(scenario, file)
        summary, rows, header = cli_run(path)
        flight = f111sim.Flight(appendix_e_trim())
        flight.command(LEVEL_TURN)
        while not flight.done:
            flight.advance_to(flight.time_s + 5.0)
        history = flight.history()
        self.assertEqual(list(history), header)
        self.assertEqual(len(history["t_s"]), len(rows) - 1)
        self.assertAlmostEqual(float(rows[-1][0]), summary["manoeuvres"][0]["end_time_s"],
                               delta=1e-8)
        for index, name in enumerate(header):
            for row, value in zip(rows, history[name]):
                text = "nan" if math.isnan(value) else "%.10g" % value
                expected = row[index]
                if expected.lower() == "nan":
                    expected = "nan"
                if expected == "-0" and value == 0.0:
                    continue
                self.assertEqual(text, expected, f"{name} at t = {row[0]} s")

    def test_command_with_a_typo_raises_with_its_pointer(self):
        flight = f111sim.Flight(appendix_e_trim())
        spec = dict(LEVEL_TURN, normal_accel_gg=3)
        with self.assertRaises(f111sim.InputError) as raised:
            flight.command(spec)
        self.assertEqual(raised.exception.field, "/normal_accel_gg")
        with self.assertRaises(f111sim.InputError) as raised:
            flight.command({"type": "level_trun"})
        self.assertIn('did you mean "level_turn"', str(raised.exception))

    def test_named_fields_fail_loudly_and_state_is_a_snapshot(self):
        flight = f111sim.Flight(appendix_e_trim())
        with self.assertRaisesRegex(KeyError, "did you mean alpha_rad"):
            flight.state["alpha_rd"]
        with self.assertRaises(KeyError):
            flight.sample["altitude"]
        vector = flight.state_vector
        self.assertFalse(vector.flags.writeable)
        self.assertEqual(len(vector), len(flight.state))
        before = vector.copy()
        flight.step(n=30, stick_lon=-0.1)
        numpy.testing.assert_array_equal(vector, before)  # not a view that changes
        self.assertEqual(list(flight.state.values())[0], flight.state_vector[0])

    def test_get_and_set_state_replay_bit_identically(self):
        flight = f111sim.Flight(appendix_e_trim())
        flight.command(LEVEL_TURN)
        flight.advance_to(5.0)
        snapshot = flight.get_state()
        flight.step(n=120)
        first = flight.state_vector.copy()
        flight.set_state(snapshot)
        self.assertAlmostEqual(flight.time_s, snapshot.time_s, delta=0)
        flight.step(n=120)
        numpy.testing.assert_array_equal(flight.state_vector, first)

    def test_flights_in_threads_equal_serial(self):
        trimmed = appendix_e_trim()

        def fly(g):
            flight = f111sim.Flight(trimmed)
            flight.command(dict(LEVEL_TURN, normal_accel_g=g))
            flight.advance_to(30.0)
            return flight.state_vector.copy()

        serial = [fly(g) for g in (2, 3)]
        threaded = [None, None]

        def worker(i, g):
            threaded[i] = fly(g)

        threads = [threading.Thread(target=worker, args=(i, g)) for i, g in enumerate((2, 3))]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        for one, other in zip(serial, threaded):
            numpy.testing.assert_array_equal(one, other)

    def test_ctrl_c_interrupts_a_long_advance(self):
        flight = f111sim.Flight(appendix_e_trim(), record=False)
        timer = threading.Timer(0.3, _thread.interrupt_main)
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                flight.advance_to(1e6)
        finally:
            timer.cancel()
        self.assertEqual(flight.status, "interrupted")
        self.assertLess(flight.time_s, 1e6)

    def test_flies_a_scenario_environment(self):
        westerly = {"wind": {"speed_mps": 20, "from_deg": 270}}
        still = f111sim.Flight(appendix_e_trim())
        windy = f111sim.Flight(appendix_e_trim(), environment=westerly)
        still.step(n=60)
        windy.step(n=60)
        self.assertAlmostEqual(windy.sample["ye_m"] - still.sample["ye_m"], 20.0, delta=1e-9)
        self.assertEqual(windy.sample["alpha_deg"], still.sample["alpha_deg"])
        self.assertAlmostEqual(windy.sample["wind_e_mps"], 20.0, delta=1e-12)
        turbulent = f111sim.Flight(appendix_e_trim(), environment={
            "turbulence": {"model": "dryden", "intensity": "moderate", "seed": 4}})
        turbulent.step(n=60)
        self.assertNotEqual(turbulent.sample["turb_w_mps"], 0.0)
        with self.assertRaises(f111sim.InputError) as raised:
            f111sim.Flight(appendix_e_trim(), environment={"wind": {"speed_mps": -1,
                                                                    "from_deg": 0}})
        self.assertEqual(raised.exception.field, "/environment/wind/speed_mps")

    def test_needs_a_trim_result(self):
        with self.assertRaises(TypeError):
            f111sim.Flight({"mach": 0.7})


if __name__ == "__main__":
    unittest.main()
