#pragma once

// The simulation loop (report §6.1) in two layers.
//
// `Flight` is the one flight loop: a steppable simulation of one aircraft
// that a host clocks (Drake's Simulator over a Context, JSBSim's
// FGFDMExec::Run()). It starts from a trim or any state, flies the active
// manoeuvre at the simulation rate with RK4, takes manoeuvres on command at
// any time (gains rescheduled at the start, §3.3), or one step at a time
// under an external pilot, and reports how the flight stands as a status,
// not an exception: ground contact, divergence, α out of the tables, fuel
// exhausted. A failure latches: the last good state is kept and every
// further step returns the same status until reset().
//
// `fly()` is the report's program on top of it: trim, then a sequence of
// manoeuvres, each starting from the state the previous one ended in.
// Samples go to an observer at the output rate; everything recorded up to a
// failure is kept.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/units.h"
#include "f111/control/controller_gains.h"
#include "f111/control/gain_schedule.h"
#include "f111/database/table.h"
#include "f111/environment/environment.h"
#include "f111/io/sample.h"
#include "f111/manoeuvre/axis_hold.h"
#include "f111/manoeuvre/manoeuvre.h"
#include "f111/manoeuvre/specs.h"
#include "f111/trim/trim.h"

namespace f111 {

// The slowest simulation rate RK4 integrates the model at. The model with
// its FCS has fast real closed-loop modes at −126 to −149 rad/s over the
// envelope (linearised at Λ 16–72.5°, M 0.4–1.2, 400–40 000 ft; the test
// "the rate floor covers the fastest mode of the model over the envelope"
// recomputes them). RK4 is stable for λ·Δt on the negative real axis down
// to −2.785, so the fastest needs Δt ≤ 2.785 / 149 s, i.e. at least 53.5 Hz:
// at 50 Hz Appendix E flies with its ailerons 30° off the 100 Hz run, at
// 40 Hz the pitch rate diverges. The floor is the report's own 60 Hz, a
// 12 % margin over that bound.
inline constexpr double kRk4StabilityLimit = 2.785;
inline constexpr double kFastestModeMagnitude_radps = 149.0;
inline constexpr double kMinSimulationRate_hz = 60.0;
inline constexpr double kMaxSimulationRate_hz = 1000.0;

// The longest manoeuvre (and advance_to span) the loop counts, in steps:
// about 193 days at 60 Hz. Longer is refused rather than flown as nothing.
inline constexpr std::int64_t kMaxManoeuvreSteps = 1'000'000'000;

// What holds the controls a manoeuvre does not fly (Table 7: "held at
// their start values").
enum class UnflownAxes {
  kHeldControls,      // the report: the stick or lever stays where it was (fly(), scenarios)
  kHoldWingsAndSpeed  // a host's default: φ controller to wings level, V controller to the
                      // start speed, and with no manoeuvre the altitude too
};

struct FlightOptions {
  double simulation_rate_hz = 60.0;
  double output_rate_hz = 10.0;  // simulation_rate_hz / output_rate_hz must be whole
  // A host that commands a pull-up out of a 70° turn means the pull-up, not
  // a spiral: with the report's held controls the lateral stick of the turn
  // stays in and the aircraft meets the ground within seconds
  // (docs/embedding.md). So a Flight holds wings and speed unless told
  // otherwise; fly() and scenario runs (FlightPlan) keep the report's
  // held controls.
  UnflownAxes unflown_axes = UnflownAxes::kHoldWingsAndSpeed;
  // A manoeuvre commanded by a host (Flight::command) starts from the
  // controls in force: the difference between them and the new manoeuvre's
  // first command decays with this time constant, so stick, pedal and lever
  // stay continuous even where the report's controller has no integrator to
  // preload (the altitude controller is PD). 0 switches it off.
  double transfer_time_constant_s = 1.0;
  // The gain schedule each manoeuvre's gains come from (§3.3;
  // docs/gain_schedules.md); null is the report's Table 6. The scenario
  // layer resolves "report", "tuned" or a file into one.
  std::shared_ptr<const GainSchedule> gain_schedule;
  ControllerGainOverrides gain_overrides;
  // The air the flight flies through (docs/environment.md); none is the
  // report's still air, flown by exactly the report's equations.
  EnvironmentOptions environment;
  bool IsValid(std::string* why) const;
};

// FlightOptions as the report's program flies: unflown axes keep their
// controls (UnflownAxes::kHeldControls), everything else the default.
FlightOptions report_flight_options();

// How a flight stands. Everything but kFlying ends it; each end other
// than a completed plan is reported as a FlightFailure, not thrown.
enum class FlightStatus {
  kFlying,
  kCompleted,          // the plan's manoeuvres are all flown (fly())
  kTrimFailed,         // no equilibrium for the initial condition
  kManoeuvreRejected,  // a manoeuvre could not be designed at its start condition
  kGroundContact,      // the altitude reached zero
  kDiverged,           // the state stopped being numbers or left the model's domain
  kLeftDatabase,       // α left the aerodynamic tables
  kFuelExhausted,      // the mass reached the empty mass
  kInterrupted,        // the host asked the flight to stop
};

// "flying", "completed", "trim_failed", "manoeuvre_rejected",
// "ground_contact", "diverged", "left_database", "fuel_exhausted",
// "interrupted".
const char* to_string(FlightStatus status);

struct ManoeuvreRecord {
  int index = 0;  // 1-based, in command order
  std::string type;
  double start_time_s = 0.0;
  double end_time_s = 0.0;
  ControllerGains gains;  // as scheduled at the start, with overrides
  Sample end;             // the state the manoeuvre ended in
  bool ended = false;     // false while it flies, or when it could not start
};

struct FlightFailure {
  FlightStatus status = FlightStatus::kDiverged;
  std::string reason;
  double time_s = 0.0;
  int manoeuvre = 0;
  Sample state;  // the last good state
};

// Receives the flight as it is flown; every method has a default that does
// nothing.
class FlightObserver {
 public:
  virtual ~FlightObserver() = default;
  virtual void on_trim(const TrimSummary& /*trim*/) {}
  virtual void on_manoeuvre_start(const ManoeuvreRecord& /*record*/) {}
  // At the output rate: the state at the start of a step with the controls
  // decided for it and the references they track.
  virtual void on_sample(const Sample& /*sample*/) {}
  virtual void on_progress(double /*time_s*/, const ManoeuvreRecord& /*current*/) {}
  virtual void on_manoeuvre_end(const ManoeuvreRecord& /*record*/) {}
  virtual void on_failure(const FlightFailure& /*failure*/) {}
  // Polled once a step: true ends the flight with FlightStatus::kInterrupted
  // (e.g. a signal handler's flag), the outputs so far kept.
  virtual bool stop_requested() { return false; }
};

// Everything that changes while flying, for checkpoints and branches:
// time, aircraft, controls, the active manoeuvre with every controller,
// filter and reference inside it, the holds and the transfer, the status.
// Copyable; restoring one and stepping gives bit-identical results.
class FlightSnapshot {
 public:
  FlightSnapshot();
  FlightSnapshot(const FlightSnapshot& other);
  FlightSnapshot& operator=(const FlightSnapshot& other);
  FlightSnapshot(FlightSnapshot&&) noexcept;
  FlightSnapshot& operator=(FlightSnapshot&&) noexcept;
  ~FlightSnapshot();

  double time_s() const;
  const AircraftState& state() const;

 private:
  friend class Flight;
  struct Data;
  std::unique_ptr<Data> data_;
};

class Flight {
 public:
  // From any state (position and heading are in AircraftState) with the
  // controls in force. Throws InputError for invalid options, a null model
  // or a state the model cannot evaluate.
  Flight(std::shared_ptr<const AircraftModel> model, const AircraftState& state,
         const PilotInputs& inputs, FlightOptions options = {});
  // From a converged trim; throws InputError, with the trim's reason,
  // otherwise.
  Flight(std::shared_ptr<const AircraftModel> model, const TrimSummary& trim,
         FlightOptions options = {});

  // Not owned; receives samples at the output rate, manoeuvre starts and
  // ends, failures, and is asked whether to stop. nullptr for none.
  void set_observer(FlightObserver* observer) { observer_ = observer; }

  // Starts a manoeuvre now from the current state with the gains scheduled
  // at this condition (§3.3). Ends the active one. The axes it does not fly
  // are held as FlightOptions::unflown_axes says (by default wings level and
  // the speed at this instant). With `bumpless` the controls stay
  // continuous (FlightOptions::transfer_time_constant_s); without it the
  // manoeuvre's own start applies (the report's sequencing).
  // A design that cannot fly from here (e.g. an altitude band already
  // passed) ends the flight with kManoeuvreRejected; an invalid spec throws
  // InputError. Returns the status.
  FlightStatus command(const ManoeuvreSpec& spec, bool bumpless = true);
  FlightStatus command(std::unique_ptr<Manoeuvre> manoeuvre, bool bumpless = true);

  // One step with the active manoeuvre (or, with none, the controls in
  // force and the unflown-axes policy).
  FlightStatus step();
  // One step under an external pilot; ends the active manoeuvre (the pilot
  // took over). The inputs are clamped to their travel.
  FlightStatus step(const PilotInputs& pilot);
  // Steps until time_s() reaches t_s (to within half a step) or the flight
  // ends.
  FlightStatus advance_to(double t_s);

  // True with no active manoeuvre, or when it has flown its duration.
  bool done() const;
  double time_s() const { return p_.time_s; }
  std::int64_t steps() const { return p_.step; }
  double dt_s() const { return dt_s_; }
  const AircraftState& state() const { return p_.state; }
  const PilotInputs& inputs() const { return p_.inputs; }
  // Evaluated at state() with inputs().
  const AircraftOutputs& outputs() const { return p_.derivative().outputs; }
  const AircraftDerivative& derivative() const { return p_.derivative(); }
  const ManoeuvreReferences& references() const { return p_.references; }
  // The current instant as an output row.
  Sample sample() const;
  FlightStatus status() const { return p_.status; }
  // Why the flight ended, when it did not complete (status() not kFlying).
  const std::optional<FlightFailure>& failure() const { return p_.failure; }
  // Every manoeuvre commanded so far; the active one's end is not yet set.
  const std::vector<ManoeuvreRecord>& manoeuvres() const { return p_.records; }
  const AircraftModel& model() const { return *model_; }
  const FlightOptions& options() const { return options_; }
  // Table look-ups clamped at the database's edges so far.
  std::vector<OutOfRangeCount> out_of_range_lookups() const;
  // The air mass's definition (options, step, wing span) and its state now:
  // the Dryden parameters in use are air_mass_state().dryden.
  const AirMass& air_mass() const { return air_mass_; }
  const AirMassState& air_mass_state() const { return p_.air_mass; }
  // True when no hold of an unflown axis carries state: held controls, or
  // holds that start only at the next step() (after reset() or the pilot's
  // steps). Such a flight is its state, controls and time alone.
  bool holds_at_rest() const {
    return options_.unflown_axes == UnflownAxes::kHeldControls || p_.holds_pending;
  }

  // Publishes the current instant to the observer unless this step's
  // sample went out already (the last row of a run).
  void publish_sample();
  // Ends the flight at the host's request (kInterrupted).
  void interrupt(const std::string& reason);

  FlightSnapshot get_state() const;
  void set_state(const FlightSnapshot& snapshot);
  // A new start at a state: no manoeuvre, status flying, time kept unless
  // given.
  void reset(const AircraftState& state, const PilotInputs& inputs,
             std::optional<double> time_s = std::nullopt);

 private:
  friend class FlightSnapshot;
  struct Transfer {
    PilotInputs offset;    // controls in force − the new manoeuvre's first command
    double decay = 0.0;    // per step, exp(−Δt/τ)
    bool pending = false;  // set at a bumpless command, taken at its first step
    bool active = false;
  };
  // Everything that changes while flying except the manoeuvre itself.
  struct Progress {
    AircraftScratch scratch;
    AircraftState state;
    PilotInputs inputs;
    // The evaluation at the state and the next step's, which becomes current
    // once it is good (no copy on the step path).
    std::array<AircraftDerivative, 2> derivatives;
    int current = 0;
    // The air mass over the coming step [time_s, time_s + Δt]: advanced
    // once per step, as soon as the step before ends (at the state it ended
    // in), so that the evaluation at time_s and the first RK4 stage agree.
    AirMassState air_mass;
    const AircraftDerivative& derivative() const { return derivatives[current]; }
    ManoeuvreReferences references;
    double time_s = 0.0;
    double time_origin_s = 0.0;  // time_s = time_origin_s + step·Δt
    std::int64_t step = 0;
    std::int64_t last_published_step = -1;
    std::int64_t manoeuvre_step = 0;
    std::int64_t manoeuvre_steps = 0;  // t_d·rate − 1 (the report's sequencing)
    bool manoeuvre_active = false;
    std::vector<ManoeuvreRecord> records;
    AxisHold holds;
    // With UnflownAxes::kHoldWingsAndSpeed after reset() or the pilot's
    // steps: the holds start at the next step(), from the state and
    // controls then, so that they carry nothing of an earlier instant.
    bool holds_pending = false;
    Transfer transfer;
    FlightStatus status = FlightStatus::kFlying;
    std::optional<FlightFailure> failure;
  };

  FlightStatus start_manoeuvre(std::unique_ptr<Manoeuvre> manoeuvre, bool bumpless);
  ManoeuvreCommand decide_controls();
  void apply_transfer(ManoeuvreCommand& command);
  FlightStatus integrate(const ManoeuvreCommand& command);
  void end_manoeuvre();
  FlightStatus fail(FlightStatus status, std::string reason);
  FlightStatus check_next(const AircraftState& next);
  FlightStatus classify_step_failure(const AircraftState& from, const std::string& what);
  ControllerGains gains_here() const;
  void start_holds(const ManoeuvreAxes& flown);
  void defer_holds();
  void start_pending_holds();
  ManoeuvreContext context() const;
  bool should_output() const { return p_.step % output_every_ == 0; }

  std::shared_ptr<const AircraftModel> model_;
  FlightOptions options_;
  double dt_s_ = 1.0 / 60.0;
  AirMass air_mass_;
  bool still_air_ = true;  // air_mass_.still(), asked every step
  std::int64_t output_every_ = 1;
  double empty_mass_kg_ = 0.0;
  TableRange alpha_range_deg_;  // the database's α range, checked every step
  FlightObserver* observer_ = nullptr;
  Progress p_;
  std::unique_ptr<Manoeuvre> manoeuvre_;
};

// fly(): the report's program.
struct FlightPlan {
  std::shared_ptr<const AircraftDatabase> database;
  AircraftConfig aircraft;
  // Optional: a model already built from `database` for `aircraft`, shared
  // by many flights (a batch keeps one per thread and configuration; the
  // model is const, so sharing changes no result). fly() builds its own
  // when this is empty or was built for another database or configuration.
  std::shared_ptr<const AircraftModel> model;
  TrimCondition trim;
  ControllerGainOverrides gain_overrides;
  std::vector<std::unique_ptr<Manoeuvre>> manoeuvres;
  // The report's sequencing keeps the controls a manoeuvre does not fly
  // (Table 7), which the report's tables were flown with.
  FlightOptions options = report_flight_options();
};

struct FlightSummary {
  bool ok() const { return !failure.has_value(); }
  std::optional<FlightFailure> failure;
  TrimSummary trim;
  // The schedule the manoeuvres' gains came from (FlightOptions::gain_schedule).
  GainScheduleIdentity gain_schedule;
  std::vector<ManoeuvreRecord> manoeuvres;
  std::vector<OutOfRangeCount> out_of_range_lookups;
  long steps = 0;
  double wall_time_s = 0.0;
  // The air flown through (FlightPlan::options.environment), and with
  // turbulence the Dryden σ and scale lengths at the trim altitude (they
  // follow the altitude during the flight; the start's are reported).
  EnvironmentOptions environment;
  std::optional<DrydenParameters> turbulence_at_trim;

  std::string BriefReport() const;
  // The trim, each manoeuvre's flight-condition block and the brief report,
  // in the console units.
  std::string FullReport(UnitSystem units = UnitSystem::kSI) const;
};

// Flies the plan on a Flight: trims, then each manoeuvre in turn with the
// report's sequencing (a manoeuvre of duration t_d ends at t0 + t_d − Δt
// and its last sample is the next one's first). Throws InputError only for
// invalid options or plan; a trim that cannot be found or a flight that
// ends early is reported in the summary (failure) rather than thrown.
FlightSummary fly(FlightPlan& plan, FlightObserver& observer);

// The report's end-of-manoeuvre flight-condition block for a sample, in the
// console units (§UNITS: British prints thrust lbf, velocity kn, Xe/Ye nmi).
std::string flight_condition_report(const Sample& sample, UnitSystem units = UnitSystem::kSI);

}  // namespace f111
