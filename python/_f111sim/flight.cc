#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "columns.h"
#include "f111/aircraft/state_vector.h"
#include "f111/common/data_path.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/pilot_inputs.h"
#include "f111/io/summary_json.h"
#include "f111/scenario/gain_schedule_file.h"
#include "f111/scenario/scenario.h"
#include "flight_journal.h"
#include "interrupt.h"
#include "trim.h"

namespace f111::python {
namespace {

using json = nlohmann::json;

// Collects the output-rate samples of a Flight and lets Python's signal
// handlers end a long call (interrupt.h); the poll is the current call's.
class FlightHost : public FlightObserver {
 public:
  void on_sample(const Sample& sample) override {
    if (record_) history_.add(sample);
  }
  bool stop_requested() override { return poll_ != nullptr && poll_->requested(); }
  void set_poll(InterruptPoll* poll) { poll_ = poll; }
  void set_record(bool record) { record_ = record; }
  ColumnCollector& history() { return history_; }

 private:
  InterruptPoll* poll_ = nullptr;
  bool record_ = true;
  ColumnCollector history_;
};

// A whole flight's state: the C++ snapshot while in this process (absent
// after unpickling) and the journal that rebuilds it anywhere.
struct PySnapshot {
  std::optional<FlightSnapshot> native;
  const AircraftModel* model = nullptr;  // of the flight it was taken from
  Journal journal;
  double time_s = 0.0;
};

constexpr const char* kSnapshotFormat = "f111sim-snapshot/1";

json state_json(const AircraftState& state) {
  const AircraftStateVector vector = pack(state);
  return json(std::vector<double>(vector.data(), vector.data() + vector.size()));
}

json inputs_json(const PilotInputs& inputs) {
  return {inputs.stick_lon, inputs.stick_lat, inputs.pedal, inputs.throttle_lever};
}

// The key without the start: what a flight's later calls depend on.
json setup_of(json key) {
  key.erase("state");
  key.erase("inputs");
  return key;
}

// A Flight and its host, kept together (the flight holds a pointer to the
// host, so neither moves), with its start (for reset and replays) and the
// journal of the calls since.
class PyFlight {
 public:
  // `setup`: the model's and options' part of the key (flight_setup()).
  PyFlight(std::shared_ptr<const AircraftModel> model, std::unique_ptr<Flight> flight, bool record,
           json setup)
      : model_(std::move(model)),
        flight_(std::move(flight)),
        host_(std::make_unique<FlightHost>()),
        start_state_(flight_->state()),
        start_inputs_(flight_->inputs()),
        start_(flight_->get_state()),
        key_(std::move(setup)) {
    key_["state"] = state_json(start_state_);
    key_["inputs"] = inputs_json(start_inputs_);
    journal_.key = key_;
    host_->set_record(record);
    flight_->set_observer(host_.get());
  }
  Flight& flight() { return *flight_; }
  const Flight& flight() const { return *flight_; }

  // Performs and records a host call without the GIL, Ctrl-C polled on the
  // main thread; after a handler raised, raises it here (the flight has
  // ended "interrupted", which the journal records).
  FlightStatus call(JournalEntry entry) {
    InterruptPoll poll(on_main_thread());
    host_->set_poll(&poll);
    const bool was_interrupted = flight_->status() == FlightStatus::kInterrupted;
    FlightStatus status = FlightStatus::kFlying;
    {
      py::gil_scoped_release release;
      try {
        status = perform(*flight_, entry);
      } catch (...) {
        host_->set_poll(nullptr);
        throw;
      }
    }
    host_->set_poll(nullptr);
    if (!was_interrupted && status == FlightStatus::kInterrupted) {
      entry.interrupted_at_step = flight_->steps();
    }
    journal_.add(std::move(entry));
    poll.raise_if_interrupted();
    return status;
  }

  PySnapshot snapshot() const {
    return {flight_->get_state(), &flight_->model(), journal_, flight_->time_s()};
  }

  void restore(const PySnapshot& snapshot) {
    if (snapshot.native && snapshot.model == &flight_->model()) {
      flight_->set_state(*snapshot.native);  // checks the rate and the air
      journal_ = snapshot.journal;
      // Its journal goes on here: still a replay of its start as long as
      // the calls that follow fly as they would have there.
      journal_.replayable = journal_.replayable && setup_of(snapshot.journal.key) == setup_of(key_);
      return;
    }
    restore_by_replay(snapshot);
  }

  void reset() {
    flight_->set_state(start_);
    journal_ = Journal{key_, {}, true};
    host_->history().clear();
  }

  py::dict history() const { return host_->history().copy_arrays(); }

 private:
  void restore_by_replay(const PySnapshot& snapshot) {
    if (!snapshot.journal.replayable) {
      throw_argument_error("Flight.set_state", "snapshot", "a snapshot of another model",
                           "a snapshot of this flight or of one with the same start, model "
                           "and options");
    }
    if (snapshot.journal.key != key_) {
      const std::string differs = first_difference(key_, snapshot.journal.key);
      throw InputError({.source = "f111sim.Flight.set_state",
                        .field = "snapshot",
                        .value = fmt::format("a flight whose {} differs", differs),
                        .allowed =
                            "a snapshot of a flight with this flight's start state and controls, "
                            "database, sweep, drag index and options (rate_hz, output_rate_hz, "
                            "unflown_axes, transfer_time_constant_s, environment, gains)",
                        .problem = "taken from another flight"});
    }
    auto replayed =
        std::make_unique<Flight>(model_, start_state_, start_inputs_, flight_->options());
    {
      py::gil_scoped_release release;
      replay(*replayed, snapshot.journal.entries);
    }
    if (replayed->time_s() != snapshot.time_s) {
      throw ComputationError(fmt::format(
          "f111sim.Flight.set_state: the snapshot's calls replayed to t = {} s, not its {} s",
          replayed->time_s(), snapshot.time_s));
    }
    flight_->set_state(replayed->get_state());
    journal_ = snapshot.journal;
  }

  std::shared_ptr<const AircraftModel> model_;
  std::unique_ptr<Flight> flight_;
  std::unique_ptr<FlightHost> host_;
  AircraftState start_state_;
  PilotInputs start_inputs_;
  FlightSnapshot start_;
  json key_;
  Journal journal_;
};

// Within the controls' travel (f111/fcs/pilot_inputs.h): the library
// clamps, but a value outside is the caller's mistake, said as such.
void check_travel(const std::string& function, const char* name, double value, double min,
                  double max) {
  finite_argument(function, name, value);
  if (!(value >= min && value <= max)) {
    throw_argument_error(function, name, fmt::format("{:g}", value),
                         fmt::format("{:g} to {:g} (the control's travel)", min, max));
  }
}

PilotInputs checked_inputs(const std::string& function, const PilotInputs& inputs) {
  check_travel(function, "stick_lon", inputs.stick_lon, kStickLonFullAft, kStickLonFullForward);
  check_travel(function, "stick_lat", inputs.stick_lat, -kStickLatLimit, kStickLatLimit);
  check_travel(function, "pedal", inputs.pedal, -kPedalLimit, kPedalLimit);
  check_travel(function, "throttle", inputs.throttle_lever, kThrottleLeverMin, kThrottleLeverMax);
  return inputs;
}

PilotInputs pilot_inputs(const PilotInputs& in_force, std::optional<double> stick_lon,
                         std::optional<double> stick_lat, std::optional<double> pedal,
                         std::optional<double> throttle) {
  PilotInputs pilot = in_force;
  pilot.stick_lon = stick_lon.value_or(pilot.stick_lon);
  pilot.stick_lat = stick_lat.value_or(pilot.stick_lat);
  pilot.pedal = pedal.value_or(pilot.pedal);
  pilot.throttle_lever = throttle.value_or(pilot.throttle_lever);
  return pilot;
}

FlightStatus step(PyFlight& self, long count, std::optional<double> stick_lon,
                  std::optional<double> stick_lat, std::optional<double> pedal,
                  std::optional<double> throttle) {
  if (count < 1) throw_argument_error("Flight.step", "n", std::to_string(count), "1 or more");
  JournalEntry entry;
  entry.count = count;
  if (stick_lon || stick_lat || pedal || throttle) {
    // A NaN input would fly on to "diverged", blaming the aircraft.
    entry.kind = JournalEntry::Kind::kPilotStep;
    entry.pilot = checked_inputs(
        "Flight.step", pilot_inputs(self.flight().inputs(), stick_lon, stick_lat, pedal, throttle));
  }
  return self.call(std::move(entry));
}

FlightStatus advance_to(PyFlight& self, double t_s) {
  // A time already passed cannot be advanced to: silently doing nothing
  // hid the caller's mistake.
  const double now_s = self.flight().time_s();
  if (!std::isfinite(t_s) || t_s < now_s - 0.5 * self.flight().dt_s()) {
    throw_argument_error("Flight.advance_to", "t_s", fmt::format("{}", t_s),
                         fmt::format("a finite time not before the flight's {} s", now_s));
  }
  JournalEntry entry;
  entry.kind = JournalEntry::Kind::kAdvance;
  entry.t_s = t_s;
  return self.call(std::move(entry));
}

// The same JSON as a scenario's manoeuvre entry (docs/scenarios.md), read
// and checked by the scenario component (a typo raises before anything is
// flown); a general manoeuvre's track_file is relative to the working
// folder.
FlightStatus command(PyFlight& self, py::handle spec, bool bumpless) {
  const json entry_json = to_json_value(spec);
  read_manoeuvre_command(entry_json, kDictSource);
  JournalEntry entry;
  entry.kind = JournalEntry::Kind::kCommand;
  entry.spec = entry_json.dump();
  entry.bumpless = bumpless;
  return self.call(std::move(entry));
}

py::dict state_dict(const AircraftState& state) {
  const AircraftStateVector vector = pack(state);
  py::dict out;
  for (std::size_t i = 0; i < kAircraftStateCount; ++i) {
    out[py::str(std::string(state_name(i)))] = vector(static_cast<Eigen::Index>(i));
  }
  return out;
}

py::dict sample_dict(const Sample& sample) {
  py::dict out;
  for (const Column& column : all_columns()) {
    out[py::str(std::string(column.name))] = column.value(sample);
  }
  return out;
}

py::array state_vector(const AircraftState& state) {
  const AircraftStateVector vector = pack(state);
  return owning_array(std::vector<double>(vector.data(), vector.data() + vector.size()));
}

py::dict inputs_dict(const PilotInputs& inputs) {
  py::dict out;
  out["stick_lon"] = inputs.stick_lon;
  out["stick_lat"] = inputs.stick_lat;
  out["pedal"] = inputs.pedal;
  out["throttle"] = inputs.throttle_lever;
  return out;
}

// A number of from_state's state or inputs; anything else is a TypeError
// naming it.
double number(py::handle value, const std::string& name) {
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
        py::hasattr(value, "__float__"))) {
    throw py::type_error("f111sim.Flight.from_state(): " + name + " must be a number, got " +
                         std::string(py::repr(value)));
  }
  return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
}

// A state given as a mapping of every name of Flight.state, or as a
// sequence in its order (Flight.state_vector).
AircraftState state_argument(py::handle state) {
  const std::string function = "Flight.from_state";
  AircraftStateVector vector;
  if (py::isinstance<py::dict>(state) || py::hasattr(state, "keys")) {
    const py::dict given(py::reinterpret_borrow<py::object>(state));
    for (const auto& [key, value] : given) {
      const auto name = py::str(key).cast<std::string>();
      bool known = false;
      for (std::size_t i = 0; i < kAircraftStateCount; ++i) known = known || state_name(i) == name;
      if (!known) {
        throw_argument_error(function, "state", name,
                             "the names of Flight.state (alpha_rad, ..., mass_kg, x15, ...)");
      }
    }
    for (std::size_t i = 0; i < kAircraftStateCount; ++i) {
      const std::string name(state_name(i));
      if (!given.contains(name)) {
        throw_argument_error(function, "state", "no " + name, "every name of Flight.state");
      }
      vector(static_cast<Eigen::Index>(i)) =
          finite_argument(function, name.c_str(), number(given[name.c_str()], name));
    }
    return unpack(vector);
  }
  if (!py::isinstance<py::sequence>(state) && !py::hasattr(state, "__array__")) {
    throw py::type_error(
        "f111sim.Flight.from_state(): state must be a mapping or a sequence of "
        "numbers, got " +
        std::string(py::repr(state)));
  }
  std::vector<double> values;
  for (py::handle value : state) values.push_back(number(value, "state"));
  if (values.size() != kAircraftStateCount) {
    throw_argument_error(
        function, "state", fmt::format("{} values", values.size()),
        fmt::format("{} values in the order of Flight.state, or a mapping", kAircraftStateCount));
  }
  for (std::size_t i = 0; i < kAircraftStateCount; ++i) {
    const std::string name(state_name(i));
    vector(static_cast<Eigen::Index>(i)) = finite_argument(function, name.c_str(), values[i]);
  }
  return unpack(vector);
}

// The controls as Flight.inputs names them, every one given.
PilotInputs inputs_argument(const py::dict& inputs) {
  const std::string function = "Flight.from_state";
  for (const auto& [key, value] : inputs) {
    const auto name = py::str(key).cast<std::string>();
    if (name != "stick_lon" && name != "stick_lat" && name != "pedal" && name != "throttle") {
      throw_argument_error(function, "inputs", name, "stick_lon, stick_lat, pedal, throttle");
    }
  }
  auto get = [&](const char* name) {
    if (!inputs.contains(name)) {
      throw_argument_error(function, "inputs", std::string("no ") + name,
                           "stick_lon, stick_lat, pedal and throttle, each given");
    }
    return number(inputs[name], name);
  };
  PilotInputs out;
  out.stick_lon = get("stick_lon");
  out.stick_lat = get("stick_lat");
  out.pedal = get("pedal");
  out.throttle_lever = get("throttle");
  return checked_inputs(function, out);
}

// A scenario's "environment" object given as a dict (docs/scenarios.md).
EnvironmentOptions read_environment_dict(const json& environment) {
  if (environment.is_null()) return {};
  std::vector<ScenarioProblem> problems;
  EnvironmentOptions read = read_environment(environment, "/environment", problems);
  if (!problems.empty()) throw ScenarioError(kDictSource, std::move(problems));
  return read;
}

// "report" (Table 6, the C++ FlightOptions default), "tuned" (the shipped
// data folder's schedule for the trim's database) or a schedule file.
std::shared_ptr<const GainSchedule> flight_gain_schedule(const std::string& gains,
                                                         const AircraftModel& model) {
  const GainScheduleField field{"f111sim.Flight", "gains"};
  if (gains == kReportGainSchedule) {
    return resolve_gain_schedule(gains, {}, model.database().variant(), {}, field);
  }
  const std::filesystem::path data =
      gains == kTunedGainSchedule ? default_data_dir() : std::filesystem::path{};
  return resolve_gain_schedule(gains, data, model.database().variant(),
                               std::filesystem::current_path(), field);
}

// The keyword options of Flight() and Flight.from_state().
struct FlightArguments {
  double rate_hz = 60.0;
  double output_rate_hz = 10.0;
  std::string unflown_axes;
  double transfer_time_constant_s = 1.0;
  bool record = true;
  json environment;
  std::string gains;
};

FlightOptions flight_options(const FlightArguments& a, const AircraftModel& model) {
  FlightOptions options;
  options.environment = read_environment_dict(a.environment);
  options.simulation_rate_hz = finite_argument("Flight", "rate_hz", a.rate_hz);
  options.output_rate_hz = finite_argument("Flight", "output_rate_hz", a.output_rate_hz);
  options.transfer_time_constant_s =
      finite_argument("Flight", "transfer_time_constant_s", a.transfer_time_constant_s);
  if (a.unflown_axes == "held_controls") {
    options.unflown_axes = UnflownAxes::kHeldControls;
  } else if (a.unflown_axes == "hold_wings_and_speed") {
    options.unflown_axes = UnflownAxes::kHoldWingsAndSpeed;
  } else {
    throw_argument_error("Flight", "unflown_axes", a.unflown_axes,
                         "\"held_controls\" or \"hold_wings_and_speed\"");
  }
  options.gain_schedule = flight_gain_schedule(a.gains, model);
  return options;
}

// The model's and options' part of a flight's key.
json flight_setup(const AircraftModel& model, const FlightArguments& a,
                  const FlightOptions& options) {
  const GainScheduleIdentity& gains = options.gain_schedule->identity;
  return {{"database", model.full_database().variant()},
          {"sweep_deg", model.config().sweep_deg},
          {"drag_index", model.config().weapons_drag_index},
          {"rate_hz", options.simulation_rate_hz},
          {"output_rate_hz", options.output_rate_hz},
          {"unflown_axes", a.unflown_axes},
          {"transfer_time_constant_s", options.transfer_time_constant_s},
          {"environment", a.environment},
          {"gains", {{"name", gains.name}, {"hash", gains.hash}}}};
}

FlightArguments flight_arguments(double rate_hz, double output_rate_hz,
                                 const std::string& unflown_axes, double transfer_time_constant_s,
                                 bool record, py::handle environment, const std::string& gains) {
  return {rate_hz,
          output_rate_hz,
          unflown_axes,
          transfer_time_constant_s,
          record,
          environment.is_none() ? json(nullptr) : to_json_value(environment, "/environment"),
          gains};
}

std::unique_ptr<PyFlight> flight_from_trim(const TrimmedAircraft& trimmed,
                                           const FlightArguments& arguments) {
  FlightOptions options = flight_options(arguments, *trimmed.model);
  json setup = flight_setup(*trimmed.model, arguments, options);
  auto flight = std::make_unique<Flight>(trimmed.model, trimmed.summary, std::move(options));
  return std::make_unique<PyFlight>(trimmed.model, std::move(flight), arguments.record,
                                    std::move(setup));
}

// What the loop would end the flight for at its first step (Flight::
// check_next): a start that is not a flight is the caller's bad input.
void require_flyable(const AircraftModel& model, const AircraftState& state) {
  const std::string function = "Flight.from_state";
  const TableRange alpha = model.database().alpha_range_deg();
  const double alpha_deg = rad_to_deg(state.airframe.alpha_rad);
  if (!(alpha_deg >= alpha.min && alpha_deg <= alpha.max)) {
    throw_argument_error(function, "alpha_rad", fmt::format("{:g}", state.airframe.alpha_rad),
                         fmt::format("the database's angle of attack range, {:g} to {:g} deg",
                                     alpha.min, alpha.max));
  }
  const double empty_kg = model.full_database().empty_mass_kg();
  if (!(state.airframe.mass_kg > empty_kg)) {
    throw_argument_error(function, "mass_kg", fmt::format("{:g}", state.airframe.mass_kg),
                         fmt::format("more than the empty mass, {:g} kg", empty_kg));
  }
  if (!(state.airframe.altitude_m > 0.0)) {
    throw_argument_error(function, "altitude_m", fmt::format("{:g}", state.airframe.altitude_m),
                         "above the ground (> 0 m)");
  }
}

std::unique_ptr<PyFlight> flight_from_state(py::handle state, const py::dict& inputs,
                                            py::handle database, py::handle data_dir,
                                            double sweep_deg, double drag_index,
                                            const FlightArguments& arguments) {
  const AircraftState start = state_argument(state);
  const PilotInputs controls = inputs_argument(inputs);
  const LoadedDatabase loaded = database_argument("Flight.from_state", database, data_dir);
  auto model = make_model("Flight.from_state", loaded, sweep_deg, drag_index);
  require_flyable(*model, start);
  FlightOptions options = flight_options(arguments, *model);
  json setup = flight_setup(*model, arguments, options);
  auto flight = std::make_unique<Flight>(model, start, controls, std::move(options));
  return std::make_unique<PyFlight>(model, std::move(flight), arguments.record, std::move(setup));
}

void bind_snapshot(py::module_& module) {
  py::class_<PySnapshot>(
      module, "FlightSnapshot",
      "A whole flight's state (Flight.get_state): Flight.set_state restores it and stepping on "
      "gives bit-identical results. It pickles and deep-copies; a pickled one holds the flight's "
      "start and every call since, and restores on a flight with the same start, model and "
      "options (in any process) by replaying them (docs/python.md).")
      .def_readonly("time_s", &PySnapshot::time_s, "The flight's time when it was taken, s.")
      .def(
          "__copy__", [](const PySnapshot& s) { return PySnapshot(s); },
          "A copy (snapshots are values).")
      .def(
          "__deepcopy__", [](const PySnapshot& s, py::handle /*memo*/) { return PySnapshot(s); },
          py::arg("memo"), "A copy (the C++ snapshot copied whole).")
      .def(py::pickle(
          [](const PySnapshot& s) {
            if (!s.journal.replayable) {
              throw_argument_error(
                  "FlightSnapshot", "pickle", "a snapshot whose history began on another flight",
                  "a snapshot of a flight whose calls replay from its start (a snapshot of a "
                  "flight with other options was restored on it)");
            }
            const json state = {
                {"format", kSnapshotFormat}, {"time_s", s.time_s}, {"journal", to_json(s.journal)}};
            return py::make_tuple(state.dump());
          },
          [](const py::tuple& state) {
            json parsed;
            try {
              parsed = json::parse(state[0].cast<std::string>());
            } catch (const json::exception& error) {
              throw InputError({.source = "f111sim.FlightSnapshot",
                                .field = "pickled state",
                                .value = error.what(),
                                .allowed = "bytes written by pickling an f111sim.FlightSnapshot",
                                .problem = "not a snapshot"});
            }
            if (parsed.value("format", "") != kSnapshotFormat) {
              throw InputError({.source = "f111sim.FlightSnapshot",
                                .field = "format",
                                .value = parsed.value("format", std::string("(none)")),
                                .allowed = kSnapshotFormat,
                                .problem = "written by another version"});
            }
            PySnapshot snapshot;
            snapshot.journal = journal_from_json(parsed.at("journal"));
            snapshot.time_s = parsed.at("time_s").get<double>();
            return snapshot;
          }));
}

void bind_flight_queries(py::class_<PyFlight>& flight) {
  flight
      .def_property_readonly(
          "time_s", [](const PyFlight& f) { return f.flight().time_s(); }, "Time, s.")
      .def_property_readonly(
          "steps", [](const PyFlight& f) { return f.flight().steps(); }, "Steps flown.")
      .def_property_readonly(
          "dt_s", [](const PyFlight& f) { return f.flight().dt_s(); }, "The step, s.")
      .def_property_readonly(
          "done", [](const PyFlight& f) { return f.flight().done(); },
          "No active manoeuvre, or it has flown its duration.")
      .def_property_readonly(
          "status", [](const PyFlight& f) { return to_string(f.flight().status()); },
          "The FlightStatus name.")
      .def_property_readonly(
          "failure",
          [](const PyFlight& f) -> py::object {
            const auto& failure = f.flight().failure();
            if (!failure) return py::none();
            py::dict out;
            out["kind"] = to_string(failure->status);
            out["reason"] = failure->reason;
            out["time_s"] = failure->time_s;
            out["manoeuvre"] = failure->manoeuvre;
            out["state"] = sample_dict(failure->state);
            return out;
          },
          "Why the flight ended (a dict), or None.")
      .def_property_readonly("_state",
                             [](const PyFlight& f) { return state_dict(f.flight().state()); })
      .def_property_readonly("_state_vector",
                             [](const PyFlight& f) { return state_vector(f.flight().state()); })
      .def_property_readonly("_sample",
                             [](const PyFlight& f) { return sample_dict(f.flight().sample()); })
      .def_property_readonly("_inputs",
                             [](const PyFlight& f) { return inputs_dict(f.flight().inputs()); })
      .def("_history", &PyFlight::history);
}

}  // namespace

void bind_flight(py::module_& module) {
  bind_snapshot(module);
  py::class_<PyFlight> flight(module, "_Flight",
                              "The native f111::Flight under f111sim.Flight (use that).");
  flight
      .def(py::init([](const TrimmedAircraft& trimmed, double rate_hz, double output_rate_hz,
                       const std::string& unflown_axes, double transfer_time_constant_s,
                       bool record, py::handle environment, const std::string& gains) {
             return flight_from_trim(
                 trimmed, flight_arguments(rate_hz, output_rate_hz, unflown_axes,
                                           transfer_time_constant_s, record, environment, gains));
           }),
           py::arg("trim"), py::kw_only(), py::arg("rate_hz"), py::arg("output_rate_hz"),
           py::arg("unflown_axes"), py::arg("transfer_time_constant_s"), py::arg("record"),
           py::arg("environment") = py::none(), py::arg("gains") = "report")
      .def_static(
          "from_state",
          [](py::handle state, const py::dict& inputs, py::handle database, py::handle data_dir,
             double sweep_deg, double drag_index, double rate_hz, double output_rate_hz,
             const std::string& unflown_axes, double transfer_time_constant_s, bool record,
             py::handle environment, const std::string& gains) {
            return flight_from_state(
                state, inputs, database, data_dir, sweep_deg, drag_index,
                flight_arguments(rate_hz, output_rate_hz, unflown_axes, transfer_time_constant_s,
                                 record, environment, gains));
          },
          py::arg("state"), py::arg("inputs"), py::kw_only(), py::arg("database"),
          py::arg("data_dir"), py::arg("sweep_deg"), py::arg("drag_index"), py::arg("rate_hz"),
          py::arg("output_rate_hz"), py::arg("unflown_axes"), py::arg("transfer_time_constant_s"),
          py::arg("record"), py::arg("environment"), py::arg("gains"))
      .def(
          "step",
          [](PyFlight& self, long count, std::optional<double> stick_lon,
             std::optional<double> stick_lat, std::optional<double> pedal,
             std::optional<double> throttle) {
            return std::string(to_string(step(self, count, stick_lon, stick_lat, pedal, throttle)));
          },
          py::arg("n"), py::kw_only(), py::arg("stick_lon"), py::arg("stick_lat"), py::arg("pedal"),
          py::arg("throttle"))
      .def("advance_to",
           [](PyFlight& self, double t_s) { return std::string(to_string(advance_to(self, t_s))); })
      .def("command",
           [](PyFlight& self, py::handle spec, bool bumpless) {
             return std::string(to_string(command(self, spec, bumpless)));
           })
      .def("get_state", &PyFlight::snapshot)
      .def("set_state", &PyFlight::restore)
      .def("reset", &PyFlight::reset);
  bind_flight_queries(flight);
}

}  // namespace f111::python
