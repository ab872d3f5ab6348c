// The C API (include/f111sim.h) over f111::Flight, trim and the database:
// versions, errors, databases, trims and flights. Snapshots are in
// c_api_snapshot.cc, the column and state tables in c_api_columns.cc.

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "c_api_internal.h"
#include "f111/common/units.h"
#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "f111/version.h"

static_assert(F111SIM_C_VERSION_MAJOR == F111SIM_VERSION_MAJOR &&
                  F111SIM_C_VERSION_MINOR == F111SIM_VERSION_MINOR &&
                  F111SIM_C_VERSION_PATCH == F111SIM_VERSION_PATCH,
              "include/f111sim.h's version macros must follow project(VERSION) in CMakeLists.txt");

namespace f111::c_api {
namespace {

// The one piece of mutable global state the API has: each thread's last
// error, so that threads flying their own flights do not see each other's.
thread_local std::string t_last_error;

// Maps the C++ enums onto the C ones by name, so that a reordering of
// either is caught by the switch's completeness warning.
int flight_status_code(FlightStatus status) {
  switch (status) {
    case FlightStatus::kFlying:
      return F111SIM_FLYING;
    case FlightStatus::kCompleted:
      return F111SIM_COMPLETED;
    case FlightStatus::kTrimFailed:
      return F111SIM_TRIM_FAILED;
    case FlightStatus::kManoeuvreRejected:
      return F111SIM_MANOEUVRE_REJECTED;
    case FlightStatus::kGroundContact:
      return F111SIM_GROUND_CONTACT;
    case FlightStatus::kDiverged:
      return F111SIM_DIVERGED;
    case FlightStatus::kLeftDatabase:
      return F111SIM_LEFT_DATABASE;
    case FlightStatus::kFuelExhausted:
      return F111SIM_FUEL_EXHAUSTED;
    case FlightStatus::kInterrupted:
      return F111SIM_INTERRUPTED;
  }
  return F111SIM_DIVERGED;
}

int trim_status_code(TrimStatus status) {
  switch (status) {
    case TrimStatus::kConverged:
      return F111SIM_TRIM_CONVERGED;
    case TrimStatus::kOutOfRange:
      return F111SIM_TRIM_OUT_OF_RANGE;
    case TrimStatus::kInsufficientThrust:
      return F111SIM_TRIM_INSUFFICIENT_THRUST;
    case TrimStatus::kLiftLimit:
      return F111SIM_TRIM_LIFT_LIMIT;
    case TrimStatus::kElevatorLimit:
      return F111SIM_TRIM_ELEVATOR_LIMIT;
    case TrimStatus::kNoConvergence:
      return F111SIM_TRIM_NO_CONVERGENCE;
    case TrimStatus::kStickAtStop:
      return F111SIM_TRIM_STICK_AT_STOP;
    case TrimStatus::kPedalAtStop:
      return F111SIM_TRIM_PEDAL_AT_STOP;
  }
  return F111SIM_TRIM_NO_CONVERGENCE;
}

std::optional<double> given(double value) {
  return std::isnan(value) ? std::nullopt : std::optional<double>(value);
}

std::optional<double> given_deg(double value_deg) {
  return std::isnan(value_deg) ? std::nullopt : std::optional<double>(deg_to_rad(value_deg));
}

void require_finite(double value, const char* field) {
  if (!std::isfinite(value)) {
    fail(F111SIM_ERROR_INVALID_ARGUMENT, std::string("f111sim_trim: condition.") + field + " = " +
                                             std::to_string(value) + ": must be a finite number");
  }
}

TrimCondition trim_condition(const f111sim_trim_condition& c) {
  if (c.struct_size < sizeof(f111sim_trim_condition)) {
    fail(F111SIM_ERROR_INVALID_ARGUMENT,
         "f111sim_trim: condition.struct_size = " + std::to_string(c.struct_size) +
             ": set it with f111sim_trim_condition_init (expected at least " +
             std::to_string(sizeof(f111sim_trim_condition)) + ")");
  }
  require_finite(c.mass_kg, "mass_kg");
  require_finite(c.sweep_deg, "sweep_deg");
  require_finite(c.altitude_ft, "altitude_ft");
  require_finite(c.drag_index, "drag_index");
  require_finite(c.heading_deg, "heading_deg");
  require_finite(c.gamma_deg, "gamma_deg");
  if (std::isnan(c.mach) == std::isnan(c.tas_mps)) {
    fail(F111SIM_ERROR_INVALID_ARGUMENT,
         std::string("f111sim_trim: condition.mach and condition.tas_mps: ") +
             (std::isnan(c.mach) ? "neither is given" : "both are given") +
             "; give exactly one (the other NaN)");
  }
  TrimCondition condition;
  condition.mass_kg = c.mass_kg;
  condition.altitude_ft = c.altitude_ft;
  condition.mach = given(c.mach);
  condition.tas_mps = given(c.tas_mps);
  condition.heading_rad = deg_to_rad(c.heading_deg);
  condition.turn_load_factor = given(c.turn_g);
  condition.turn_rate_radps = given_deg(c.turn_rate_degps);
  condition.bank_rad = given_deg(c.bank_deg);
  condition.pullup_load_factor = given(c.pullup_g);
  condition.gamma_rad = deg_to_rad(c.gamma_deg);
  condition.sideslip_rad = given_deg(c.sideslip_deg);
  const int motions = (condition.turn_load_factor ? 1 : 0) + (condition.turn_rate_radps ? 1 : 0) +
                      (condition.bank_rad ? 1 : 0) + (condition.pullup_load_factor ? 1 : 0) +
                      (condition.sideslip_rad ? 1 : 0);
  if (motions > 1) {
    fail(F111SIM_ERROR_INVALID_ARGUMENT,
         "f111sim_trim: condition: " + std::to_string(motions) +
             " of turn_g, turn_rate_degps, bank_deg, pullup_g, sideslip_deg are given; at most "
             "one (the others NaN)");
  }
  return condition;
}

FlightOptions flight_options(const f111sim_flight_options* given_options) {
  FlightOptions options;
  if (given_options == nullptr) return options;
  if (given_options->struct_size < sizeof(f111sim_flight_options)) {
    fail(F111SIM_ERROR_INVALID_ARGUMENT, "f111sim_flight_from_trim: options->struct_size = " +
                                             std::to_string(given_options->struct_size) +
                                             ": set it with f111sim_flight_options_init");
  }
  options.simulation_rate_hz = given_options->simulation_rate_hz;
  options.output_rate_hz = given_options->output_rate_hz;
  options.unflown_axes = given_options->hold_wings_and_speed != 0 ? UnflownAxes::kHoldWingsAndSpeed
                                                                  : UnflownAxes::kHeldControls;
  options.transfer_time_constant_s = given_options->transfer_time_constant_s;
  return options;
}

// The status a host sees: the flight's, or "completed" once a scenario's
// manoeuvres are all flown.
int flight_status(const f111sim_flight& f) {
  if (f.completed && f.flight->status() == FlightStatus::kFlying) return F111SIM_COMPLETED;
  return flight_status_code(f.flight->status());
}

void put_status(const f111sim_flight& f, int* status) {
  if (status != nullptr) *status = flight_status(f);
}

// Starts the scenario's next manoeuvre once the one flying is done (the
// report's sequencing, as fly() does); marks the flight completed after
// the last. False when nothing is left to fly.
bool advance_sequence(f111sim_flight& f) {
  if (!f.sequence_active || f.completed) return !f.completed;
  if (!f.flight->done()) return true;
  if (f.next_in_sequence < f.sequence.size()) {
    f.flight->command(f.sequence[f.next_in_sequence++]->clone(), /*bumpless=*/false);
    return f.flight->status() == FlightStatus::kFlying;
  }
  f.completed = true;
  return false;
}

void end_sequence(f111sim_flight& f) {
  f.sequence_active = false;
  f.completed = false;
}

void require_count(int64_t count, const char* function) {
  if (count < 1 || count > kMaxManoeuvreSteps) {
    fail(F111SIM_ERROR_INVALID_ARGUMENT,
         std::string(function) + ": count = " + std::to_string(count) + ": allowed 1 to " +
             std::to_string(kMaxManoeuvreSteps));
  }
}

ManoeuvreSpec read_command(const char* text) {
  const std::filesystem::path source = "<manoeuvre JSON>";
  nlohmann::json entry;
  try {
    entry = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    fail(F111SIM_ERROR_INPUT,
         std::string("f111sim_flight_command_json: not JSON: ") + error.what());
  }
  return read_manoeuvre_command(entry, source);
}

}  // namespace

void set_last_error(std::string text) { t_last_error = std::move(text); }
void clear_last_error() { t_last_error.clear(); }

}  // namespace f111::c_api

using f111::c_api::fail;
using f111::c_api::guarded;
using f111::c_api::require;

extern "C" {

const char* f111sim_version(void) { return F111SIM_C_VERSION_STRING; }
int f111sim_version_number(void) { return F111SIM_C_VERSION_NUMBER; }
int f111sim_abi_version(void) { return F111SIM_C_ABI_VERSION; }

const char* f111sim_last_error(void) { return f111::c_api::t_last_error.c_str(); }

const char* f111sim_result_name(int result) {
  switch (result) {
    case F111SIM_OK:
      return "ok";
    case F111SIM_ERROR_INVALID_ARGUMENT:
      return "invalid_argument";
    case F111SIM_ERROR_INPUT:
      return "input";
    case F111SIM_ERROR_TRIM_FAILED:
      return "trim_failed";
    case F111SIM_ERROR_BUFFER_TOO_SMALL:
      return "buffer_too_small";
    case F111SIM_ERROR_UNSUPPORTED:
      return "unsupported";
    case F111SIM_ERROR_OUT_OF_MEMORY:
      return "out_of_memory";
    case F111SIM_ERROR_INTERNAL:
      return "internal";
    default:
      return "unknown";
  }
}

const char* f111sim_flight_status_name(int status) {
  for (auto s : {f111::FlightStatus::kFlying, f111::FlightStatus::kCompleted,
                 f111::FlightStatus::kTrimFailed, f111::FlightStatus::kManoeuvreRejected,
                 f111::FlightStatus::kGroundContact, f111::FlightStatus::kDiverged,
                 f111::FlightStatus::kLeftDatabase, f111::FlightStatus::kFuelExhausted,
                 f111::FlightStatus::kInterrupted}) {
    if (f111::c_api::flight_status_code(s) == status) return f111::to_string(s);
  }
  return "unknown";
}

const char* f111sim_trim_status_name(int status) {
  for (auto s : {f111::TrimStatus::kConverged, f111::TrimStatus::kOutOfRange,
                 f111::TrimStatus::kInsufficientThrust, f111::TrimStatus::kLiftLimit,
                 f111::TrimStatus::kElevatorLimit, f111::TrimStatus::kNoConvergence,
                 f111::TrimStatus::kStickAtStop, f111::TrimStatus::kPedalAtStop}) {
    if (f111::c_api::trim_status_code(s) == status) return f111::to_string(s);
  }
  return "unknown";
}

int f111sim_database_load(const char* data_dir, const char* variant, f111sim_database** out) {
  return guarded("f111sim_database_load", [&] {
    require(out, "f111sim_database_load", "out");
    *out = nullptr;
    require(variant, "f111sim_database_load", "variant");
    const bool named = data_dir != nullptr && *data_dir != '\0';
    auto handle = std::make_unique<f111sim_database>();
    // No folder named: the look-up, else the built-in copy (issue 28).
    handle->database = std::make_shared<const f111::AircraftDatabase>(
        named ? f111::AircraftDatabase::load(std::filesystem::path(data_dir) / "database", variant)
              : f111::load_default_database(variant));
    handle->variant = variant;
    *out = handle.release();
    return F111SIM_OK;
  });
}

void f111sim_database_free(f111sim_database* database) { delete database; }

void f111sim_trim_condition_init(f111sim_trim_condition* condition) {
  if (condition == nullptr) return;
  const double none = std::numeric_limits<double>::quiet_NaN();
  *condition = f111sim_trim_condition{};
  condition->struct_size = sizeof(f111sim_trim_condition);
  condition->mass_kg = 30000.0;
  condition->sweep_deg = 26.0;
  condition->altitude_ft = 400.0;
  condition->mach = 0.7;
  condition->tas_mps = none;
  condition->drag_index = 0.0;
  condition->heading_deg = 0.0;
  condition->turn_g = none;
  condition->turn_rate_degps = none;
  condition->bank_deg = none;
  condition->pullup_g = none;
  condition->gamma_deg = 0.0;
  condition->sideslip_deg = none;
}

int f111sim_trim(const f111sim_database* database, const f111sim_trim_condition* condition,
                 f111sim_trim_result** out) {
  return guarded("f111sim_trim", [&] {
    require(out, "f111sim_trim", "out");
    *out = nullptr;
    const f111sim_database& db = require(database, "f111sim_trim", "database");
    const f111::TrimCondition trim_condition =
        f111::c_api::trim_condition(require(condition, "f111sim_trim", "condition"));
    f111::AircraftConfig config;
    config.sweep_deg = condition->sweep_deg;
    config.weapons_drag_index = condition->drag_index;
    auto handle = std::make_unique<f111sim_trim_result>();
    handle->model = std::make_shared<const f111::AircraftModel>(db.database, config);
    handle->summary = f111::trim(*handle->model, trim_condition);
    handle->report = handle->summary.BriefReport();
    const bool converged = handle->summary.converged();
    std::string why = std::string("f111sim_trim: ") + f111::to_string(handle->summary.status) +
                      ": " + handle->summary.message;
    *out = handle.release();
    if (!converged) fail(F111SIM_ERROR_TRIM_FAILED, std::move(why));
    return F111SIM_OK;
  });
}

void f111sim_trim_free(f111sim_trim_result* trim) { delete trim; }

int f111sim_trim_get_status(const f111sim_trim_result* trim, int* status) {
  return guarded("f111sim_trim_get_status", [&] {
    const f111sim_trim_result& t = require(trim, "f111sim_trim_get_status", "trim");
    require(status, "f111sim_trim_get_status", "status") =
        f111::c_api::trim_status_code(t.summary.status);
    return F111SIM_OK;
  });
}

const char* f111sim_trim_message(const f111sim_trim_result* trim) {
  if (trim == nullptr || trim->summary.converged()) return "";
  return trim->summary.message.c_str();
}

const char* f111sim_trim_report(const f111sim_trim_result* trim) {
  return trim == nullptr ? "" : trim->report.c_str();
}

int f111sim_trim_controls(const f111sim_trim_result* trim, f111sim_controls* controls) {
  return guarded("f111sim_trim_controls", [&] {
    const f111sim_trim_result& t = require(trim, "f111sim_trim_controls", "trim");
    const f111::PilotInputs& u = t.summary.inputs;
    require(controls, "f111sim_trim_controls", "controls") =
        f111sim_controls{u.stick_lon, u.stick_lat, u.pedal, u.throttle_lever};
    return F111SIM_OK;
  });
}

int f111sim_trim_column(const f111sim_trim_result* trim, const char* name, double* value) {
  return guarded("f111sim_trim_column", [&] {
    const f111sim_trim_result& t = require(trim, "f111sim_trim_column", "trim");
    require(name, "f111sim_trim_column", "name");
    double& result = require(value, "f111sim_trim_column", "value");
    size_t index = 0;
    if (f111sim_column_index(name, &index) != F111SIM_OK) {
      fail(F111SIM_ERROR_INVALID_ARGUMENT, std::string("f111sim_trim_column: ") +
                                               f111sim_last_error() + " (see f111sim_column_name)");
    }
    const f111::Sample sample = f111::make_sample(0.0, 0, t.summary.state, t.summary.inputs,
                                                  t.summary.outputs, f111::ManoeuvreReferences{});
    result = f111::all_columns()[index].value(sample);
    return F111SIM_OK;
  });
}

void f111sim_flight_options_init(f111sim_flight_options* options) {
  if (options == nullptr) return;
  const f111::FlightOptions defaults;
  *options = f111sim_flight_options{};
  options->struct_size = sizeof(f111sim_flight_options);
  options->simulation_rate_hz = defaults.simulation_rate_hz;
  options->output_rate_hz = defaults.output_rate_hz;
  options->hold_wings_and_speed = defaults.unflown_axes == f111::UnflownAxes::kHoldWingsAndSpeed;
  options->transfer_time_constant_s = defaults.transfer_time_constant_s;
}

int f111sim_flight_from_trim(const f111sim_trim_result* trim, const f111sim_flight_options* options,
                             f111sim_flight** out) {
  return guarded("f111sim_flight_from_trim", [&] {
    require(out, "f111sim_flight_from_trim", "out");
    *out = nullptr;
    const f111sim_trim_result& t = require(trim, "f111sim_flight_from_trim", "trim");
    if (!t.summary.converged()) {
      fail(F111SIM_ERROR_TRIM_FAILED, std::string("f111sim_flight_from_trim: the trim did not "
                                                  "converge (") +
                                          f111::to_string(t.summary.status) +
                                          "): " + t.summary.message);
    }
    auto handle = std::make_unique<f111sim_flight>();
    handle->flight =
        std::make_unique<f111::Flight>(t.model, t.summary, f111::c_api::flight_options(options));
    *out = handle.release();
    return F111SIM_OK;
  });
}

int f111sim_flight_from_scenario(const char* scenario_file, const char* data_dir,
                                 f111sim_flight** out) {
  return guarded("f111sim_flight_from_scenario", [&] {
    require(out, "f111sim_flight_from_scenario", "out");
    *out = nullptr;
    require(scenario_file, "f111sim_flight_from_scenario", "scenario_file");
    const f111::Scenario scenario = f111::load_scenario(scenario_file);
    f111::FlightPlan plan = f111::make_flight_plan(
        scenario, data_dir == nullptr ? std::filesystem::path() : std::filesystem::path(data_dir));
    auto model = std::make_shared<const f111::AircraftModel>(plan.database, plan.aircraft);
    const f111::TrimSummary trimmed = f111::trim(*model, plan.trim);
    if (!trimmed.converged()) {
      fail(F111SIM_ERROR_TRIM_FAILED,
           std::string("f111sim_flight_from_scenario: ") + scenario_file + ": the trim failed (" +
               f111::to_string(trimmed.status) + "): " + trimmed.message);
    }
    f111::FlightOptions options = plan.options;
    options.gain_overrides = plan.gain_overrides;
    auto handle = std::make_unique<f111sim_flight>();
    handle->flight = std::make_unique<f111::Flight>(model, trimmed, options);
    handle->sequence = std::move(plan.manoeuvres);
    handle->sequence_active = true;
    handle->manoeuvre_commanded = !handle->sequence.empty();
    f111::c_api::advance_sequence(*handle);
    *out = handle.release();
    return F111SIM_OK;
  });
}

void f111sim_flight_free(f111sim_flight* flight) { delete flight; }

int f111sim_flight_step(f111sim_flight* flight, int64_t count, int* status) {
  return guarded("f111sim_flight_step", [&] {
    f111sim_flight& f = require(flight, "f111sim_flight_step", "flight");
    f111::c_api::require_count(count, "f111sim_flight_step");
    for (int64_t k = 0; k < count && f.flight->status() == f111::FlightStatus::kFlying; ++k) {
      if (!f111::c_api::advance_sequence(f)) break;
      if (f.flight->status() != f111::FlightStatus::kFlying) break;
      f.flight->step();
    }
    if (f.sequence_active) f111::c_api::advance_sequence(f);
    f111::c_api::put_status(f, status);
    return F111SIM_OK;
  });
}

int f111sim_flight_step_pilot(f111sim_flight* flight, const f111sim_controls* controls,
                              int64_t count, int* status) {
  return guarded("f111sim_flight_step_pilot", [&] {
    f111sim_flight& f = require(flight, "f111sim_flight_step_pilot", "flight");
    const f111sim_controls& c = require(controls, "f111sim_flight_step_pilot", "controls");
    f111::c_api::require_count(count, "f111sim_flight_step_pilot");
    for (double value : {c.stick_lon, c.stick_lat, c.pedal, c.throttle}) {
      if (!std::isfinite(value)) {
        fail(F111SIM_ERROR_INVALID_ARGUMENT,
             "f111sim_flight_step_pilot: controls = {" + std::to_string(c.stick_lon) + ", " +
                 std::to_string(c.stick_lat) + ", " + std::to_string(c.pedal) + ", " +
                 std::to_string(c.throttle) + "}: every control must be a finite number");
      }
    }
    f111::PilotInputs pilot;
    pilot.stick_lon = c.stick_lon;
    pilot.stick_lat = c.stick_lat;
    pilot.pedal = c.pedal;
    pilot.throttle_lever = c.throttle;
    f111::c_api::end_sequence(f);
    f.manoeuvre_commanded = false;
    for (int64_t k = 0; k < count && f.flight->step(pilot) == f111::FlightStatus::kFlying; ++k) {
    }
    f111::c_api::put_status(f, status);
    return F111SIM_OK;
  });
}

int f111sim_flight_command_json(f111sim_flight* flight, const char* manoeuvre_json, int bumpless,
                                int* status) {
  return guarded("f111sim_flight_command_json", [&] {
    f111sim_flight& f = require(flight, "f111sim_flight_command_json", "flight");
    require(manoeuvre_json, "f111sim_flight_command_json", "manoeuvre_json");
    const f111::ManoeuvreSpec spec = f111::c_api::read_command(manoeuvre_json);
    f111::c_api::end_sequence(f);
    f.manoeuvre_commanded = true;
    f.flight->command(spec, bumpless != 0);
    f111::c_api::put_status(f, status);
    return F111SIM_OK;
  });
}

int f111sim_flight_advance_to(f111sim_flight* flight, double t_s, int* status) {
  return guarded("f111sim_flight_advance_to", [&] {
    f111sim_flight& f = require(flight, "f111sim_flight_advance_to", "flight");
    if (!f.sequence_active) {
      f.flight->advance_to(t_s);
    } else {
      // The scenario's sequence is advanced between steps, so step one at a
      // time to the same count advance_to would take.
      const double steps = std::ceil((t_s - f.flight->time_s()) / f.flight->dt_s() - 0.5);
      if (!std::isfinite(t_s) || steps > static_cast<double>(f111::kMaxManoeuvreSteps)) {
        f.flight->advance_to(t_s);  // refuses it with the flight's own message
      }
      for (double k = 0.0; k < steps && f111::c_api::flight_status(f) == F111SIM_FLYING; k += 1.0) {
        f111sim_flight_step(flight, 1, nullptr);
      }
    }
    f111::c_api::put_status(f, status);
    return F111SIM_OK;
  });
}

int f111sim_flight_get_status(const f111sim_flight* flight, int* status) {
  return guarded("f111sim_flight_get_status", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_get_status", "flight");
    require(status, "f111sim_flight_get_status", "status") = f111::c_api::flight_status(f);
    return F111SIM_OK;
  });
}

const char* f111sim_flight_failure(const f111sim_flight* flight) {
  if (flight == nullptr || !flight->flight->failure()) return "";
  const f111::FlightFailure& failure = *flight->flight->failure();
  // Kept in the handle so that the pointer outlives this call.
  std::string& text = flight->failure_text;
  text = std::string(f111::to_string(failure.status)) + " at " + std::to_string(failure.time_s) +
         " s: " + failure.reason;
  return text.c_str();
}

int f111sim_flight_time(const f111sim_flight* flight, double* time_s) {
  return guarded("f111sim_flight_time", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_time", "flight");
    require(time_s, "f111sim_flight_time", "time_s") = f.flight->time_s();
    return F111SIM_OK;
  });
}

int f111sim_flight_dt(const f111sim_flight* flight, double* dt_s) {
  return guarded("f111sim_flight_dt", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_dt", "flight");
    require(dt_s, "f111sim_flight_dt", "dt_s") = f.flight->dt_s();
    return F111SIM_OK;
  });
}

int f111sim_flight_step_count(const f111sim_flight* flight, int64_t* steps) {
  return guarded("f111sim_flight_step_count", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_step_count", "flight");
    require(steps, "f111sim_flight_step_count", "steps") = f.flight->steps();
    return F111SIM_OK;
  });
}

int f111sim_flight_done(const f111sim_flight* flight, int* done) {
  return guarded("f111sim_flight_done", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_done", "flight");
    const bool sequence_left = f.sequence_active && f.next_in_sequence < f.sequence.size();
    require(done, "f111sim_flight_done", "done") = f.flight->done() && !sequence_left ? 1 : 0;
    return F111SIM_OK;
  });
}

int f111sim_flight_controls(const f111sim_flight* flight, f111sim_controls* controls) {
  return guarded("f111sim_flight_controls", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_controls", "flight");
    const f111::PilotInputs& u = f.flight->inputs();
    require(controls, "f111sim_flight_controls", "controls") =
        f111sim_controls{u.stick_lon, u.stick_lat, u.pedal, u.throttle_lever};
    return F111SIM_OK;
  });
}

}  // extern "C"
