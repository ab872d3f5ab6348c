#include "f111/sim/flight.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "f111/aircraft/flight_report.h"
#include "f111/aircraft/state_vector.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/pilot_inputs.h"

namespace f111 {

struct FlightSnapshot::Data {
  const AircraftModel* model = nullptr;
  double dt_s = 0.0;
  EnvironmentOptions environment;  // the air the state's AirMassState belongs to
  Flight::Progress progress;
  std::unique_ptr<Manoeuvre> manoeuvre;
};

namespace {

constexpr double kWholeTolerance = 1e-9;

InputError option_error(std::string field, std::string value, std::string allowed,
                        std::string problem) {
  return InputError({.source = "flight options",
                     .field = std::move(field),
                     .value = std::move(value),
                     .allowed = std::move(allowed),
                     .problem = std::move(problem)});
}

void require_valid(const FlightOptions& options) {
  std::string why;
  if (std::optional<InputErrorDetail> problem = options.environment.problem()) {
    problem->source = "flight options";
    problem->field = "environment." + problem->field;
    throw InputError(*std::move(problem));
  }
  if (const auto& schedule = options.gain_schedule; schedule && !schedule->IsValid(&why)) {
    throw option_error("gain_schedule", schedule->identity.name, "a valid gain schedule", why);
  }
  if (!options.IsValid(&why)) {
    throw option_error("simulation_rate_hz / output_rate_hz / transfer_time_constant_s",
                       fmt::format("{:g} / {:g} / {:g}", options.simulation_rate_hz,
                                   options.output_rate_hz, options.transfer_time_constant_s),
                       fmt::format("a simulation rate of {:g} to {:g} Hz, an output rate that "
                                   "divides it, a time constant >= 0 s",
                                   kMinSimulationRate_hz, kMaxSimulationRate_hz),
                       why);
  }
}

// Valid options with the schedule in force: none given is Table 6.
FlightOptions validated(FlightOptions options) {
  require_valid(options);
  if (!options.gain_schedule) {
    options.gain_schedule = std::make_shared<const GainSchedule>(report_gain_schedule());
  }
  return options;
}

std::shared_ptr<const AircraftModel> require_model(std::shared_ptr<const AircraftModel> model) {
  if (!model) {
    throw InputError({.source = "flight",
                      .field = "model",
                      .value = "none",
                      .allowed = "an AircraftModel",
                      .problem = "no model"});
  }
  return model;
}

const AircraftState& converged_state(const TrimSummary& trim) {
  if (!trim.converged()) {
    throw InputError({.source = "flight",
                      .field = "trim",
                      .value = to_string(trim.status),
                      .allowed = "a converged trim",
                      .problem = trim.message});
  }
  return trim.state;
}

// The first state that is not a number, if any.
std::optional<std::size_t> first_non_finite(const AircraftState& state) {
  if (all_finite(state)) {
    return std::nullopt;
  }
  const AircraftStateVector v = pack(state);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      return static_cast<std::size_t>(i);
    }
  }
  return std::nullopt;
}

std::string ground_contact_reason(const AircraftState& state, const AircraftDerivative& d,
                                  double time_s) {
  const AirframeState& a = state.airframe;
  const double sink_mps = -d.rates.airframe.altitude_m;
  const double to_contact_s = sink_mps > 0.0 ? a.altitude_m / sink_mps : 0.0;
  return fmt::format(
      "ground contact at t = {:.3f} s: Xe {:.1f} m, Ye {:.1f} m, sink rate {:.1f} m/s "
      "({:.0f} ft/min), flight-path angle {:.1f} deg, bank {:.1f} deg, speed {:.1f} m/s",
      time_s + to_contact_s, a.xe_m, a.ye_m, sink_mps, m_to_ft(sink_mps) * 60.0,
      rad_to_deg(a.gammaw_rad), rad_to_deg(a.phi_rad), a.tas_mps);
}

bool same_wind(const SteadyWind& a, const SteadyWind& b) {
  return a.speed_mps == b.speed_mps && a.from_rad == b.from_rad && a.down_mps == b.down_mps;
}
bool same_shear(const WindShear& a, const WindShear& b) {
  return a.model == b.model && a.wind_20ft_mps == b.wind_20ft_mps && a.from_rad == b.from_rad;
}
bool same_gust(const DiscreteGust& a, const DiscreteGust& b) {
  return a.start_s == b.start_s && a.length_m == b.length_m && a.amplitude_mps == b.amplitude_mps &&
         a.axis == b.axis;
}
bool same_turbulence(const TurbulenceOptions& a, const TurbulenceOptions& b) {
  return a.spec == b.spec && a.intensity == b.intensity && a.sigma_u_mps == b.sigma_u_mps &&
         a.sigma_v_mps == b.sigma_v_mps && a.sigma_w_mps == b.sigma_w_mps &&
         a.length_u_m == b.length_u_m && a.length_v_m == b.length_v_m &&
         a.length_w_m == b.length_w_m && a.wind_20ft_mps == b.wind_20ft_mps && a.seed == b.seed;
}
template <class T, class Same>
bool same_optional(const std::optional<T>& a, const std::optional<T>& b, Same same) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

// A snapshot's air-mass state is only meaningful (and only sized) for the
// environment it was taken in.
bool same_environment(const EnvironmentOptions& a, const EnvironmentOptions& b) {
  return same_optional(a.wind, b.wind, same_wind) && same_optional(a.shear, b.shear, same_shear) &&
         std::equal(a.gusts.begin(), a.gusts.end(), b.gusts.begin(), b.gusts.end(), same_gust) &&
         same_optional(a.turbulence, b.turbulence, same_turbulence);
}

// The derivative at `state`: in still air by the report's equations (the
// same calls as before there was an environment), else in the air mass's
// motion at t_s.
void evaluate_in(const AircraftModel& model, const AirMass& air, const AirMassState& air_state,
                 double t_s, const AircraftState& state, const PilotInputs& inputs,
                 AircraftScratch& scratch, AircraftDerivative& out) {
  if (air.still()) {
    evaluate(model, state, inputs, scratch, out);
    return;
  }
  evaluate(model, state, inputs, motion_at(air, air_state, t_s, state.airframe.altitude_m), scratch,
           out);
}

// One RK4 step from t_s; in moving air each stage takes the air mass's
// motion at its own time and altitude.
AircraftState step_in(const AircraftModel& model, const AirMass& air, const AirMassState& air_state,
                      double t_s, double dt_s, const AircraftState& state,
                      const PilotInputs& inputs, AircraftScratch& scratch,
                      const AircraftOutputs& at_state) {
  if (air.still()) {
    return rk4_step(model, state, inputs, dt_s, scratch, at_state);
  }
  const AirMassMotionAt motion = [&air, &air_state](double stage_t_s, const AirframeState& x) {
    return motion_at(air, air_state, stage_t_s, x.altitude_m);
  };
  return rk4_step(model, state, inputs, t_s, dt_s, motion, scratch);
}

// step_in's state, or `state` itself with the reason when the model
// throws. Returned, not assigned, so that the step's result is built in
// place rather than copied over a default state.
AircraftState step_or_failure(const AircraftModel& model, const AirMass& air,
                              const AirMassState& air_state, double t_s, double dt_s,
                              const AircraftState& state, const PilotInputs& inputs,
                              AircraftScratch& scratch, const AircraftOutputs& at_state,
                              std::optional<std::string>& failure) {
  try {
    return step_in(model, air, air_state, t_s, dt_s, state, inputs, scratch, at_state);
  } catch (const ComputationError& error) {
    failure = error.what();
    return state;
  }
}

struct Clock {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

}  // namespace

const char* to_string(FlightStatus status) {
  switch (status) {
    case FlightStatus::kFlying:
      return "flying";
    case FlightStatus::kCompleted:
      return "completed";
    case FlightStatus::kTrimFailed:
      return "trim_failed";
    case FlightStatus::kManoeuvreRejected:
      return "manoeuvre_rejected";
    case FlightStatus::kGroundContact:
      return "ground_contact";
    case FlightStatus::kDiverged:
      return "diverged";
    case FlightStatus::kLeftDatabase:
      return "left_database";
    case FlightStatus::kFuelExhausted:
      return "fuel_exhausted";
    case FlightStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

bool FlightOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string text) {
    if (why != nullptr) {
      *why = std::move(text);
    }
    return false;
  };
  if (!(simulation_rate_hz >= kMinSimulationRate_hz &&
        simulation_rate_hz <= kMaxSimulationRate_hz)) {
    return fail(fmt::format(
        "simulation rate {:g} Hz outside {:g} to {:g} Hz: below {:g} Hz RK4 does not integrate "
        "the model stably (its fastest mode, about {:g} rad/s, needs |lambda| dt <= {:g}; see "
        "kMinSimulationRate_hz)",
        simulation_rate_hz, kMinSimulationRate_hz, kMaxSimulationRate_hz, kMinSimulationRate_hz,
        kFastestModeMagnitude_radps, kRk4StabilityLimit));
  }
  if (!(output_rate_hz > 0.0 && output_rate_hz <= simulation_rate_hz)) {
    return fail(fmt::format("output rate {:g} Hz must be in (0, {:g}] Hz", output_rate_hz,
                            simulation_rate_hz));
  }
  const double ratio = simulation_rate_hz / output_rate_hz;
  if (ratio > static_cast<double>(kMaxManoeuvreSteps)) {
    return fail(fmt::format("output rate {:g} Hz gives one sample in more than {} steps",
                            output_rate_hz, kMaxManoeuvreSteps));
  }
  if (std::abs(ratio - std::round(ratio)) > kWholeTolerance * ratio) {
    return fail(
        fmt::format("the simulation rate {:g} Hz is not a whole multiple of the output "
                    "rate {:g} Hz",
                    simulation_rate_hz, output_rate_hz));
  }
  if (!(transfer_time_constant_s >= 0.0) || !std::isfinite(transfer_time_constant_s)) {
    return fail(fmt::format("transfer time constant {:g} s must be finite and >= 0",
                            transfer_time_constant_s));
  }
  if (std::string environment_why; !environment.IsValid(&environment_why)) {
    return fail("environment: " + environment_why);
  }
  if (std::string schedule_why; gain_schedule && !gain_schedule->IsValid(&schedule_why)) {
    return fail("gain schedule " + gain_schedule->identity.name + ": " + schedule_why);
  }
  return true;
}

FlightOptions report_flight_options() {
  FlightOptions options;
  options.unflown_axes = UnflownAxes::kHeldControls;
  return options;
}

FlightSnapshot::FlightSnapshot() : data_(std::make_unique<Data>()) {}
FlightSnapshot::FlightSnapshot(const FlightSnapshot& other)
    : data_(std::make_unique<Data>(Data{
          other.data_->model, other.data_->dt_s, other.data_->environment, other.data_->progress,
          other.data_->manoeuvre ? other.data_->manoeuvre->clone() : nullptr})) {}
FlightSnapshot& FlightSnapshot::operator=(const FlightSnapshot& other) {
  if (this != &other) {
    FlightSnapshot copy(other);
    data_ = std::move(copy.data_);
  }
  return *this;
}
FlightSnapshot::FlightSnapshot(FlightSnapshot&&) noexcept = default;
FlightSnapshot& FlightSnapshot::operator=(FlightSnapshot&&) noexcept = default;
FlightSnapshot::~FlightSnapshot() = default;
double FlightSnapshot::time_s() const { return data_->progress.time_s; }
const AircraftState& FlightSnapshot::state() const { return data_->progress.state; }

Flight::Flight(std::shared_ptr<const AircraftModel> model, const AircraftState& state,
               const PilotInputs& inputs, FlightOptions options)
    : model_(require_model(std::move(model))),
      options_(validated(std::move(options))),
      dt_s_(1.0 / options_.simulation_rate_hz),
      air_mass_(options_.environment, dt_s_, model_->config().geometry.wing_span_m) {
  still_air_ = air_mass_.still();
  output_every_ = std::llround(options_.simulation_rate_hz / options_.output_rate_hz);
  empty_mass_kg_ = model_->full_database().empty_mass_kg();
  alpha_range_deg_ = model_->database().alpha_range_deg();
  reset(state, inputs, 0.0);
}

Flight::Flight(std::shared_ptr<const AircraftModel> model, const TrimSummary& trim,
               FlightOptions options)
    : Flight(std::move(model), converged_state(trim), trim.inputs, std::move(options)) {}

void Flight::reset(const AircraftState& state, const PilotInputs& inputs,
                   std::optional<double> time_s) {
  Progress fresh;
  fresh.state = state;
  fresh.inputs = inputs;
  fresh.time_s = time_s.value_or(p_.time_s);
  fresh.time_origin_s = fresh.time_s;
  fresh.air_mass = initial_air_mass_state(air_mass_);
  try {
    if (!air_mass_.still()) {
      advance(air_mass_, fresh.air_mass, fresh.time_s, state.airframe.tas_mps,
              state.airframe.altitude_m);
    }
    evaluate_in(*model_, air_mass_, fresh.air_mass, fresh.time_s, fresh.state, fresh.inputs,
                fresh.scratch, fresh.derivatives[0]);
  } catch (const ComputationError& error) {
    throw InputError({.source = "flight",
                      .field = "initial state",
                      .value = fmt::format("h {:.1f} m, V {:.1f} m/s", state.airframe.altitude_m,
                                           state.airframe.tas_mps),
                      .allowed = "a state inside the model's domain",
                      .problem = error.what()});
  }
  p_ = std::move(fresh);
  manoeuvre_.reset();
  defer_holds();
}

ControllerGains Flight::gains_here() const {
  const AircraftOutputs& o = p_.derivative().outputs;
  const GainScheduleInputs inputs{
      GainScheduleCondition{model_->config().sweep_deg, o.mach,
                            m_to_ft(p_.state.airframe.altitude_m), o.dynamic_pressure_Pa},
      p_.state.airframe.mass_kg};
  return apply_gain_overrides(evaluate_gain_schedule(*options_.gain_schedule, inputs),
                              options_.gain_overrides);
}

ManoeuvreContext Flight::context() const {
  return ManoeuvreContext{*model_, p_.state, p_.derivative(),
                          static_cast<double>(p_.manoeuvre_step) * dt_s_, dt_s_};
}

void Flight::start_holds(const ManoeuvreAxes& flown) {
  if (options_.unflown_axes != UnflownAxes::kHoldWingsAndSpeed) {
    return;
  }
  p_.holds.start(ManoeuvreStart{*model_, p_.state, p_.derivative(), p_.inputs, gains_here(), dt_s_},
                 flown);
}

void Flight::defer_holds() {
  if (options_.unflown_axes != UnflownAxes::kHoldWingsAndSpeed) {
    return;
  }
  p_.holds = AxisHold{};
  p_.transfer = Transfer{};
  p_.holds_pending = true;
}

// The holds take over from the controls in force (the reset's, or the
// pilot's last) as smoothly as a commanded manoeuvre would.
void Flight::start_pending_holds() {
  p_.holds_pending = false;
  start_holds(ManoeuvreAxes{false, false, false});
  p_.transfer = Transfer{};
  p_.transfer.pending = options_.transfer_time_constant_s > 0.0;
}

FlightStatus Flight::command(const ManoeuvreSpec& spec, bool bumpless) {
  return command(make_manoeuvre(spec), bumpless);
}

FlightStatus Flight::command(std::unique_ptr<Manoeuvre> manoeuvre, bool bumpless) {
  if (!manoeuvre) {
    throw InputError({.source = "flight",
                      .field = "manoeuvre",
                      .value = "none",
                      .allowed = "a manoeuvre",
                      .problem = "nothing to command"});
  }
  if (p_.status != FlightStatus::kFlying) {
    return p_.status;
  }
  if (p_.manoeuvre_active) {
    end_manoeuvre();
  }
  return start_manoeuvre(std::move(manoeuvre), bumpless);
}

FlightStatus Flight::start_manoeuvre(std::unique_ptr<Manoeuvre> manoeuvre, bool bumpless) {
  ManoeuvreRecord record;
  record.index = static_cast<int>(p_.records.size()) + 1;
  record.type = manoeuvre->type();
  record.start_time_s = p_.time_s;
  record.gains = gains_here();  // scheduled at the start and then held (§3.3)
  p_.records.push_back(record);
  const std::string name = fmt::format("manoeuvre {} ({})", record.index, record.type);
  const double steps = std::round(manoeuvre->duration_s() / dt_s_);
  if (!(steps >= 0.0 && steps <= static_cast<double>(kMaxManoeuvreSteps))) {
    return fail(
        FlightStatus::kManoeuvreRejected,
        fmt::format("{}: duration_s = {:g} is not a duration the loop can count: at most "
                    "{} steps ({:.3g} s at {:g} Hz)",
                    name, manoeuvre->duration_s(), kMaxManoeuvreSteps,
                    static_cast<double>(kMaxManoeuvreSteps) * dt_s_, options_.simulation_rate_hz));
  }
  try {
    manoeuvre->start(
        ManoeuvreStart{*model_, p_.state, p_.derivative(), p_.inputs, record.gains, dt_s_});
  } catch (const std::exception& error) {
    // A design that cannot fly from this condition is an outcome of the
    // flight so far, not bad input: the flight ends here.
    return fail(FlightStatus::kManoeuvreRejected,
                fmt::format("{} cannot start at t = {:.3f} s: {}", name, p_.time_s, error.what()));
  }
  manoeuvre_ = std::move(manoeuvre);
  p_.manoeuvre_active = true;
  p_.manoeuvre_step = 0;
  // A manoeuvre of duration t_d is sampled t_d·rate times and its last
  // sample is the next one's first: the report's manoeuvres end at
  // t0 + t_d − Δt (Appendix E: 29.9833 s and 79.9667 s).
  p_.manoeuvre_steps = std::max<std::int64_t>(0, static_cast<std::int64_t>(steps) - 1);
  p_.holds_pending = false;
  start_holds(manoeuvre_->flown_axes());
  p_.transfer = Transfer{};
  p_.transfer.pending = bumpless && options_.transfer_time_constant_s > 0.0;
  if (observer_ != nullptr) {
    observer_->on_manoeuvre_start(p_.records.back());
  }
  if (p_.manoeuvre_steps == 0) {
    end_manoeuvre();
  }
  return p_.status;
}

void Flight::end_manoeuvre() {
  ManoeuvreRecord& record = p_.records.back();
  record.end_time_s = p_.time_s;
  record.end = sample();
  record.ended = true;
  p_.manoeuvre_active = false;
  // No manoeuvre flies any axis now: nothing is referenced.
  p_.references = ManoeuvreReferences{};
  p_.transfer = Transfer{};
  start_holds(ManoeuvreAxes{false, false, false});
  // The holds take over from the manoeuvre's controls as smoothly as a
  // commanded manoeuvre would.
  p_.transfer.pending = options_.unflown_axes == UnflownAxes::kHoldWingsAndSpeed &&
                        options_.transfer_time_constant_s > 0.0;
  if (observer_ != nullptr) {
    observer_->on_manoeuvre_end(record);
  }
}

bool Flight::done() const { return !p_.manoeuvre_active; }

void Flight::apply_transfer(ManoeuvreCommand& command) {
  Transfer& t = p_.transfer;
  if (t.pending) {
    // The difference the switch would make, carried and then washed out.
    t.offset.stick_lon = p_.inputs.stick_lon - command.inputs.stick_lon;
    t.offset.stick_lat = p_.inputs.stick_lat - command.inputs.stick_lat;
    t.offset.pedal = p_.inputs.pedal - command.inputs.pedal;
    t.offset.throttle_lever = p_.inputs.throttle_lever - command.inputs.throttle_lever;
    t.decay = std::exp(-dt_s_ / options_.transfer_time_constant_s);
    t.pending = false;
    t.active = true;
  } else if (t.active) {
    t.offset.stick_lon *= t.decay;
    t.offset.stick_lat *= t.decay;
    t.offset.pedal *= t.decay;
    t.offset.throttle_lever *= t.decay;
  }
  if (t.active) {
    command.inputs.stick_lon += t.offset.stick_lon;
    command.inputs.stick_lat += t.offset.stick_lat;
    command.inputs.pedal += t.offset.pedal;
    command.inputs.throttle_lever += t.offset.throttle_lever;
    command.inputs = clamp_pilot_inputs(command.inputs);
  }
}

ManoeuvreCommand Flight::decide_controls() {
  ManoeuvreCommand command{p_.inputs, {}};
  if (p_.manoeuvre_active) {
    command = manoeuvre_->step(context());
  } else if (p_.holds_pending) {
    start_pending_holds();
  }
  if (options_.unflown_axes == UnflownAxes::kHoldWingsAndSpeed) {
    p_.holds.apply(context(), command);
  }
  apply_transfer(command);
  return command;
}

FlightStatus Flight::step() {
  if (p_.status != FlightStatus::kFlying) {
    return p_.status;
  }
  ManoeuvreCommand command;
  try {
    command = decide_controls();
  } catch (const ComputationError& error) {
    return fail(FlightStatus::kDiverged, error.what());
  }
  return integrate(command);
}

FlightStatus Flight::step(const PilotInputs& pilot) {
  if (p_.status != FlightStatus::kFlying) {
    return p_.status;
  }
  if (p_.manoeuvre_active) {
    end_manoeuvre();  // the pilot took over
  }
  // The holds wait for the pilot to let go.
  defer_holds();
  return integrate(ManoeuvreCommand{clamp_pilot_inputs(pilot), {}});
}

FlightStatus Flight::advance_to(double t_s) {
  const double steps = std::ceil((t_s - p_.time_s) / dt_s_ - 0.5);
  if (!std::isfinite(t_s) || steps > static_cast<double>(kMaxManoeuvreSteps)) {
    throw InputError(
        {.source = "flight",
         .field = "advance_to t_s",
         .value = fmt::format("{:g}", t_s),
         .allowed = fmt::format("a finite time at most {} steps ahead", kMaxManoeuvreSteps),
         .problem = "too far"});
  }
  for (double k = 0.0; k < steps && p_.status == FlightStatus::kFlying; k += 1.0) {
    step();
  }
  return p_.status;
}

FlightStatus Flight::integrate(const ManoeuvreCommand& command) {
  p_.inputs = command.inputs;
  p_.references = command.references;
  // The row of this instant: the state, the controls decided for the
  // coming step and their references (the state's outputs do not depend on
  // this step's inputs except through the inputs themselves).
  if (should_output()) {
    if (observer_ != nullptr) {
      observer_->on_sample(sample());
      if (p_.manoeuvre_active) {
        observer_->on_progress(p_.time_s, p_.records.back());
      }
    }
    p_.last_published_step = p_.step;
  }
  if (observer_ != nullptr && observer_->stop_requested()) {
    return fail(FlightStatus::kInterrupted, "interrupted at the host's request");
  }
  // derivatives[current] holds the outputs at p_.state (evaluated after the
  // previous step, or at reset): a still-air step's first stage reuses them.
  std::optional<std::string> step_failure;
  const AircraftState next =
      step_or_failure(*model_, air_mass_, p_.air_mass, p_.time_s, dt_s_, p_.state, p_.inputs,
                      p_.scratch, p_.derivatives[p_.current].outputs, step_failure);
  if (step_failure) {
    return classify_step_failure(p_.state, *step_failure);
  }
  if (const FlightStatus verdict = check_next(next); verdict != FlightStatus::kFlying) {
    return verdict;
  }
  const double next_time_s = p_.time_origin_s + static_cast<double>(p_.step + 1) * dt_s_;
  AircraftDerivative& spare = p_.derivatives[1 - p_.current];
  try {
    if (still_air_) {
      evaluate(*model_, next, p_.inputs, p_.scratch, spare);
    } else {
      // The air over the next step, from the state this one ended in; kept
      // only if the evaluation there succeeds (a failure keeps the last good
      // state, air included).
      AirMassState next_air = p_.air_mass;
      advance(air_mass_, next_air, next_time_s, next.airframe.tas_mps, next.airframe.altitude_m);
      evaluate_in(*model_, air_mass_, next_air, next_time_s, next, p_.inputs, p_.scratch, spare);
      p_.air_mass = std::move(next_air);
    }
  } catch (const ComputationError& error) {
    return classify_step_failure(next, error.what());
  }
  p_.state = next;
  p_.current = 1 - p_.current;
  ++p_.step;
  ++p_.manoeuvre_step;
  p_.time_s = next_time_s;
  if (p_.manoeuvre_active && p_.manoeuvre_step >= p_.manoeuvre_steps) {
    end_manoeuvre();
  }
  return p_.status;
}

FlightStatus Flight::check_next(const AircraftState& next) {
  if (const auto bad = first_non_finite(next)) {
    return fail(FlightStatus::kDiverged,
                fmt::format("state {} is not finite: the flight diverged", state_name(*bad)));
  }
  if (next.airframe.altitude_m <= 0.0) {
    return fail(FlightStatus::kGroundContact,
                ground_contact_reason(p_.state, p_.derivative(), p_.time_s));
  }
  const TableRange& alpha = alpha_range_deg_;
  const double alpha_deg = rad_to_deg(next.airframe.alpha_rad);
  if (alpha_deg < alpha.min || alpha_deg > alpha.max) {
    return fail(
        FlightStatus::kLeftDatabase,
        fmt::format("angle of attack {:.2f} deg left the database's range ({:g} to {:g} deg)",
                    alpha_deg, alpha.min, alpha.max));
  }
  if (next.airframe.mass_kg <= empty_mass_kg_) {
    return fail(FlightStatus::kFuelExhausted,
                fmt::format("fuel exhausted at t = {:.3f} s: the mass reached the empty mass "
                            "{:g} kg (the mass properties' empty_mass_kg)",
                            p_.time_s + dt_s_, empty_mass_kg_));
  }
  return FlightStatus::kFlying;
}

FlightStatus Flight::classify_step_failure(const AircraftState& from, const std::string& what) {
  // The RK4 stages look ahead up to a step: one that dips below the
  // atmosphere's floor while descending is the aircraft meeting the ground.
  const double climb_rate_mps = p_.derivative().rates.airframe.altitude_m;
  if (from.airframe.altitude_m + 1.5 * climb_rate_mps * dt_s_ <= 0.0 && climb_rate_mps < 0.0) {
    return fail(FlightStatus::kGroundContact,
                ground_contact_reason(p_.state, p_.derivative(), p_.time_s));
  }
  return fail(FlightStatus::kDiverged, what);
}

FlightStatus Flight::fail(FlightStatus status, std::string reason) {
  p_.status = status;
  p_.failure = FlightFailure{status, std::move(reason), p_.time_s,
                             static_cast<int>(p_.records.size()), sample()};
  if (observer_ != nullptr) {
    observer_->on_failure(*p_.failure);
  }
  return status;
}

void Flight::interrupt(const std::string& reason) {
  if (p_.status == FlightStatus::kFlying) {
    fail(FlightStatus::kInterrupted, reason);
  }
}

Sample Flight::sample() const {
  Sample s = make_sample(p_.time_s, static_cast<int>(p_.records.size()), p_.state, p_.inputs,
                         p_.derivative().outputs, p_.references);
  if (!still_air_) {
    const TurbulenceSample turbulence = turbulence_at(air_mass_, p_.air_mass, p_.time_s);
    s.turbulence_mps = turbulence.velocity_mps;
    s.turbulence_rates_radps = turbulence.rates_radps;
  }
  return s;
}

void Flight::publish_sample() {
  if (p_.last_published_step == p_.step) {
    return;
  }
  if (observer_ != nullptr) {
    observer_->on_sample(sample());
  }
  p_.last_published_step = p_.step;
}

std::vector<OutOfRangeCount> Flight::out_of_range_lookups() const {
  return p_.scratch.lookup.stats.entries();
}

FlightSnapshot Flight::get_state() const {
  FlightSnapshot snapshot;
  snapshot.data_->model = model_.get();
  snapshot.data_->dt_s = dt_s_;
  snapshot.data_->environment = options_.environment;
  snapshot.data_->progress = p_;
  snapshot.data_->manoeuvre = manoeuvre_ ? manoeuvre_->clone() : nullptr;
  return snapshot;
}

void Flight::set_state(const FlightSnapshot& snapshot) {
  const FlightSnapshot::Data& d = *snapshot.data_;
  if (d.model != model_.get() || d.dt_s != dt_s_) {
    throw InputError({.source = "flight",
                      .field = "snapshot",
                      .value = fmt::format("model {}, dt {:g} s",
                                           d.model == model_.get() ? "same" : "other", d.dt_s),
                      .allowed = "a snapshot of a flight of the same model at the same rate",
                      .problem = "taken from another flight"});
  }
  if (!same_environment(d.environment, options_.environment)) {
    throw InputError({.source = "flight",
                      .field = "snapshot",
                      .value = "another environment",
                      .allowed = "a snapshot of a flight in the same environment (FlightOptions)",
                      .problem = "its air-mass state belongs to other air"});
  }
  p_ = d.progress;
  manoeuvre_ = d.manoeuvre ? d.manoeuvre->clone() : nullptr;
}

namespace {

// The environment part of a summary, known before the flight.
FlightSummary summary_of_environment(const FlightPlan& plan) {
  FlightSummary summary;
  summary.gain_schedule = plan.options.gain_schedule ? plan.options.gain_schedule->identity
                                                     : report_gain_schedule().identity;
  summary.environment = plan.options.environment;
  if (const auto& turbulence = summary.environment.turbulence) {
    summary.turbulence_at_trim = dryden_parameters(*turbulence, ft_to_m(plan.trim.altitude_ft));
  }
  return summary;
}

FlightSummary trim_failure(FlightSummary summary, TrimSummary trim, FlightObserver& observer,
                           const Clock& clock) {
  summary.trim = std::move(trim);
  summary.failure = FlightFailure{
      FlightStatus::kTrimFailed,
      fmt::format("trim failed ({}): {}", to_string(summary.trim.status), summary.trim.message),
      0.0, 0,
      make_sample(0.0, 0, summary.trim.state, summary.trim.inputs, summary.trim.outputs, {})};
  observer.on_failure(*summary.failure);
  summary.wall_time_s = clock.seconds();
  return summary;
}

// A trim whose iterations leave the model's domain (e.g. a drag index so
// large that no finite α balances it) is a trim that cannot be found, not
// a crash of the run.
TrimSummary trim_or_diagnose(const AircraftModel& model, const TrimCondition& condition) {
  try {
    return trim(model, condition);
  } catch (const ComputationError& error) {
    TrimSummary failed;
    failed.status = TrimStatus::kNoConvergence;
    failed.condition = condition;
    failed.message = fmt::format("the iterations left the model's domain: {}", error.what());
    return failed;
  }
}

// The plan's own model when it was built for this database and
// configuration; otherwise a new one.
std::shared_ptr<const AircraftModel> model_for(const FlightPlan& plan) {
  if (plan.model && plan.model->built_for(*plan.database, plan.aircraft)) {
    return plan.model;
  }
  return std::make_shared<const AircraftModel>(plan.database, plan.aircraft);
}

void require_database(const FlightPlan& plan) {
  if (!plan.database) {
    throw InputError({.source = "flight plan",
                      .field = "database",
                      .value = "none",
                      .allowed = "a loaded AircraftDatabase",
                      .problem = "no database"});
  }
}

}  // namespace

FlightSummary fly(FlightPlan& plan, FlightObserver& observer) {
  FlightOptions options = plan.options;
  options.gain_overrides = plan.gain_overrides;
  require_valid(options);
  require_database(plan);
  const Clock clock;
  const std::shared_ptr<const AircraftModel> model = model_for(plan);
  TrimSummary trimmed = trim_or_diagnose(*model, plan.trim);
  observer.on_trim(trimmed);
  if (!trimmed.converged()) {
    return trim_failure(summary_of_environment(plan), std::move(trimmed), observer, clock);
  }
  Flight flight(model, trimmed, options);
  flight.set_observer(&observer);
  // The report's sequencing: each manoeuvre starts as its generator
  // defines, from the state the previous one ended in.
  for (const std::unique_ptr<Manoeuvre>& manoeuvre : plan.manoeuvres) {
    flight.command(manoeuvre->clone(), /*bumpless=*/false);
    while (!flight.done() && flight.step() == FlightStatus::kFlying) {
    }
    if (flight.status() != FlightStatus::kFlying) {
      break;
    }
  }
  if (flight.status() == FlightStatus::kFlying) {
    flight.publish_sample();
  }
  FlightSummary summary = summary_of_environment(plan);
  summary.trim = std::move(trimmed);
  summary.failure = flight.failure();
  for (const ManoeuvreRecord& record : flight.manoeuvres()) {
    if (record.ended) {
      summary.manoeuvres.push_back(record);
    }
  }
  summary.out_of_range_lookups = flight.out_of_range_lookups();
  summary.steps = static_cast<long>(flight.steps());
  summary.wall_time_s = clock.seconds();
  return summary;
}

std::string flight_condition_report(const Sample& sample, UnitSystem units) {
  return flight_condition_block(sample.state, sample.inputs, sample.outputs, units);
}

std::string FlightSummary::BriefReport() const {
  std::string out;
  if (failure) {
    out += fmt::format("Flight FAILED at {:.3f} s (manoeuvre {}): {}\n", failure->time_s,
                       failure->manoeuvre, failure->reason);
  } else {
    out += fmt::format("Flight completed: {} manoeuvres, {:.3f} s simulated in {:.2f} s\n",
                       manoeuvres.size(), manoeuvres.empty() ? 0.0 : manoeuvres.back().end_time_s,
                       wall_time_s);
  }
  std::uint64_t clamped = 0;
  for (const OutOfRangeCount& c : out_of_range_lookups) {
    clamped += c.below + c.above;
  }
  if (clamped > 0) {
    out += fmt::format(
        "  {} table look-ups were clamped at the database's edges (see summary.json)\n", clamped);
  }
  return out;
}

std::string FlightSummary::FullReport(UnitSystem units) const {
  std::string out = trim.BriefReport(units);
  for (const ManoeuvreRecord& m : manoeuvres) {
    out += fmt::format("Manoeuvre {} ({}) completed by flight time {:.4f} s\n", m.index, m.type,
                       m.end_time_s);
    out += flight_condition_report(m.end, units);
  }
  return out + BriefReport();
}

}  // namespace f111
