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
#include "f111/io/summary_json.h"
#include "f111/scenario/gain_schedule_file.h"
#include "f111/scenario/scenario.h"
#include "interrupt.h"
#include "trim.h"

namespace f111::python {
namespace {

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

// A Flight and its host, kept together (the flight holds a pointer to the
// host, so neither moves).
class PyFlight {
 public:
  PyFlight(const TrimmedAircraft& trimmed, FlightOptions options, bool record)
      : flight_(std::make_unique<Flight>(trimmed.model, trimmed.summary, options)),
        host_(std::make_unique<FlightHost>()) {
    host_->set_record(record);
    flight_->set_observer(host_.get());
  }
  Flight& flight() { return *flight_; }
  const Flight& flight() const { return *flight_; }

  // Runs `fly` without the GIL, Ctrl-C polled on the main thread; after a
  // handler raised, raises it here (the flight has ended "interrupted").
  template <typename Fly>
  FlightStatus without_gil(Fly fly) {
    InterruptPoll poll(on_main_thread());
    host_->set_poll(&poll);
    FlightStatus status = FlightStatus::kFlying;
    {
      py::gil_scoped_release release;
      status = fly(*flight_);
    }
    host_->set_poll(nullptr);
    poll.raise_if_interrupted();
    return status;
  }
  py::dict history() const { return host_->history().copy_arrays(); }

 private:
  std::unique_ptr<Flight> flight_;
  std::unique_ptr<FlightHost> host_;
};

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
  for (const auto& [name, value] :
       {std::pair{"stick_lon", stick_lon}, std::pair{"stick_lat", stick_lat},
        std::pair{"pedal", pedal}, std::pair{"throttle", throttle}}) {
    // A NaN input would fly on to "diverged", blaming the aircraft.
    if (value && !std::isfinite(*value)) {
      throw_argument_error("Flight.step", name, fmt::format("{}", *value), "a finite number");
    }
  }
  const bool piloted = stick_lon || stick_lat || pedal || throttle;
  const PilotInputs pilot =
      pilot_inputs(self.flight().inputs(), stick_lon, stick_lat, pedal, throttle);
  return self.without_gil([&](Flight& flight) {
    FlightStatus status = flight.status();
    for (long k = 0; k < count && flight.status() == FlightStatus::kFlying; ++k) {
      status = piloted ? flight.step(pilot) : flight.step();
    }
    return status;
  });
}

// The same JSON as a scenario's manoeuvre entry (docs/scenarios.md),
// read and checked by the scenario component; a general manoeuvre's
// track_file is relative to the working folder.
ManoeuvreSpec read_command(py::handle spec) {
  return read_manoeuvre_command(to_json_value(spec), kDictSource);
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

// A scenario's "environment" object given as a dict (docs/scenarios.md).
EnvironmentOptions read_environment_dict(py::handle environment) {
  if (environment.is_none()) return {};
  std::vector<ScenarioProblem> problems;
  EnvironmentOptions read = read_environment(to_json_value(environment), "/environment", problems);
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

FlightOptions flight_options(double rate_hz, double output_rate_hz, const std::string& unflown_axes,
                             double transfer_time_constant_s, py::handle environment) {
  FlightOptions options;
  options.environment = read_environment_dict(environment);
  options.simulation_rate_hz = rate_hz;
  options.output_rate_hz = output_rate_hz;
  options.transfer_time_constant_s = transfer_time_constant_s;
  if (unflown_axes == "held_controls") {
    options.unflown_axes = UnflownAxes::kHeldControls;
  } else if (unflown_axes == "hold_wings_and_speed") {
    options.unflown_axes = UnflownAxes::kHoldWingsAndSpeed;
  } else {
    throw_argument_error("Flight", "unflown_axes", unflown_axes,
                         "\"held_controls\" or \"hold_wings_and_speed\"");
  }
  return options;
}

void bind_flight_queries(py::class_<PyFlight>& flight) {
  flight.def_property_readonly("time_s", [](const PyFlight& f) { return f.flight().time_s(); })
      .def_property_readonly("steps", [](const PyFlight& f) { return f.flight().steps(); })
      .def_property_readonly("dt_s", [](const PyFlight& f) { return f.flight().dt_s(); })
      .def_property_readonly("done", [](const PyFlight& f) { return f.flight().done(); })
      .def_property_readonly("status",
                             [](const PyFlight& f) { return to_string(f.flight().status()); })
      .def_property_readonly("failure",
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
                             })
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
  py::class_<FlightSnapshot>(module, "FlightSnapshot",
                             "A whole flight's state (Flight.get_state); set_state restores it "
                             "and stepping on gives bit-identical results.")
      .def_property_readonly("time_s", &FlightSnapshot::time_s);
  py::class_<PyFlight> flight(module, "_Flight");
  flight
      .def(py::init([](const TrimmedAircraft& trimmed, double rate_hz, double output_rate_hz,
                       const std::string& unflown_axes, double transfer_time_constant_s,
                       bool record, py::object environment, const std::string& gains) {
             FlightOptions options = flight_options(rate_hz, output_rate_hz, unflown_axes,
                                                    transfer_time_constant_s, environment);
             options.gain_schedule = flight_gain_schedule(gains, *trimmed.model);
             return std::make_unique<PyFlight>(trimmed, std::move(options), record);
           }),
           py::arg("trim"), py::kw_only(), py::arg("rate_hz"), py::arg("output_rate_hz"),
           py::arg("unflown_axes"), py::arg("transfer_time_constant_s"), py::arg("record"),
           py::arg("environment") = py::none(), py::arg("gains") = "report")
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
           [](PyFlight& self, double t_s) {
             // A time already passed cannot be advanced to: silently doing
             // nothing hid the caller's mistake.
             const double now_s = self.flight().time_s();
             if (!std::isfinite(t_s) || t_s < now_s - 0.5 * self.flight().dt_s()) {
               throw_argument_error(
                   "Flight.advance_to", "t_s", fmt::format("{}", t_s),
                   fmt::format("a finite time not before the flight's {} s", now_s));
             }
             return std::string(
                 to_string(self.without_gil([t_s](Flight& f) { return f.advance_to(t_s); })));
           })
      .def("command",
           [](PyFlight& self, py::handle spec, bool bumpless) {
             const ManoeuvreSpec read = read_command(spec);
             return std::string(
                 to_string(self.without_gil([&](Flight& f) { return f.command(read, bumpless); })));
           })
      .def("get_state", [](const PyFlight& f) { return f.flight().get_state(); })
      .def("set_state",
           [](PyFlight& f, const FlightSnapshot& snapshot) { f.flight().set_state(snapshot); });
  bind_flight_queries(flight);
}

}  // namespace f111::python
