#include "f111/sim/flight.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "f111/aircraft/flight_report.h"
#include "f111/aircraft/state_vector.h"
#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

constexpr double kWholeTolerance = 1e-9;

int steps_per_output(const FlightOptions& options) {
  return static_cast<int>(std::lround(options.simulation_rate_hz / options.output_rate_hz));
}

void require_valid(const FlightPlan& plan) {
  std::string why;
  if (!plan.options.IsValid(&why)) {
    throw InputError({.source = "flight options",
                      .field = "output_rate_hz / simulation_rate_hz",
                      .value = fmt::format("{:g} / {:g}", plan.options.output_rate_hz,
                                           plan.options.simulation_rate_hz),
                      .allowed = "an output rate that divides the simulation rate",
                      .problem = why});
  }
  if (!plan.database) {
    throw InputError({.source = "flight plan",
                      .field = "database",
                      .value = "none",
                      .allowed = "a loaded AircraftDatabase",
                      .problem = "no database"});
  }
}

// Divergence: the state stopped being numbers, or α left the tables.
void require_flyable(const AircraftModel& model, const AircraftState& state) {
  const AircraftStateVector v = pack(state);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw ComputationError(fmt::format("state {} is not finite: the flight diverged",
                                         state_name(static_cast<std::size_t>(i))));
    }
  }
  const TableRange alpha = model.database().alpha_range_deg();
  const double alpha_deg = rad_to_deg(state.airframe.alpha_rad);
  if (alpha_deg < alpha.min || alpha_deg > alpha.max) {
    throw ComputationError(
        fmt::format("angle of attack {:.2f} deg left the database's range ({:g} to {:g} deg)",
                    alpha_deg, alpha.min, alpha.max));
  }
}

struct Interrupted {};

struct Clock {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

class Flight {
 public:
  Flight(FlightPlan& plan, FlightObserver& observer)
      : plan_(plan),
        observer_(observer),
        model_(plan.database, plan.aircraft),
        dt_s_(1.0 / plan.options.simulation_rate_hz),
        output_every_(steps_per_output(plan.options)) {}

  FlightSummary run() {
    Clock clock;
    summary_.trim = trim(model_, plan_.trim);
    observer_.on_trim(summary_.trim);
    if (!summary_.trim.converged()) {
      fail(FlightStatus::kTrimFailed,
           fmt::format("trim failed ({}): {}", to_string(summary_.trim.status),
                       summary_.trim.message),
           0,
           make_sample(0.0, 0, summary_.trim.state, summary_.trim.inputs, summary_.trim.outputs,
                       {}));
      return finish(clock);
    }
    state_ = summary_.trim.state;
    inputs_ = summary_.trim.inputs;
    evaluate(model_, state_, inputs_, scratch_, derivative_);
    try {
      for (std::size_t m = 0; m < plan_.manoeuvres.size(); ++m) {
        fly_manoeuvre(static_cast<int>(m) + 1, *plan_.manoeuvres[m]);
      }
      emit(time_s_, static_cast<int>(plan_.manoeuvres.size()), {}, /*force=*/true);
    } catch (const ComputationError& error) {
      fail(FlightStatus::kDiverged, error.what(), current_manoeuvre_, last_sample_);
    } catch (const Interrupted&) {
      fail(FlightStatus::kInterrupted, "interrupted at the host's request", current_manoeuvre_,
           last_sample_);
    }
    return finish(clock);
  }

 private:
  void fly_manoeuvre(int index, Manoeuvre& manoeuvre) {
    current_manoeuvre_ = index;
    ManoeuvreRecord record;
    record.index = index;
    record.type = manoeuvre.type();
    record.start_time_s = time_s_;
    const AircraftOutputs& o = derivative_.outputs;
    // Gains scheduled at the start of each manoeuvre and then held (§3.3).
    record.gains = apply_gain_overrides(
        schedule_controller_gains(plan_.aircraft.sweep_deg, o.mach,
                                  m_to_ft(state_.airframe.altitude_m), o.dynamic_pressure_Pa),
        plan_.gain_overrides);
    manoeuvre.start(ManoeuvreStart{model_, state_, derivative_, inputs_, record.gains, dt_s_});
    observer_.on_manoeuvre_start(record);

    // A manoeuvre of duration t_d is sampled t_d·rate times and its last
    // sample is the next one's first: the report's manoeuvres end at
    // t0 + t_d − Δt (Appendix E: 29.9833 s and 79.9667 s).
    const long samples = std::lround(manoeuvre.duration_s() / dt_s_);
    for (long k = 0; k + 1 < samples; ++k) {
      const ManoeuvreContext context{model_, state_, derivative_, static_cast<double>(k) * dt_s_,
                                     dt_s_};
      const ManoeuvreCommand command = manoeuvre.step(context);
      inputs_ = command.inputs;
      // The sample's columns do not depend on this step's inputs except
      // through the inputs themselves, so the evaluation at this state made
      // after the last step serves.
      emit(time_s_, index, command.references, false);
      if (step_ % output_every_ == 0) {
        observer_.on_progress(time_s_, record);
      }
      if (observer_.stop_requested()) {
        throw Interrupted{};
      }
      state_ = rk4_step(model_, state_, inputs_, dt_s_, scratch_);
      require_flyable(model_, state_);
      ++step_;
      time_s_ = static_cast<double>(step_) * dt_s_;
      evaluate(model_, state_, inputs_, scratch_, derivative_);
      last_references_ = command.references;
    }
    record.end_time_s = time_s_;
    record.end =
        make_sample(time_s_, index, state_, inputs_, derivative_.outputs, last_references_);
    last_sample_ = record.end;
    summary_.manoeuvres.push_back(record);
    observer_.on_manoeuvre_end(record);
  }

  void emit(double time_s, int manoeuvre, const ManoeuvreReferences& references, bool force) {
    last_sample_ = make_sample(time_s, manoeuvre, state_, inputs_, derivative_.outputs, references);
    if (force || step_ % output_every_ == 0) {
      if (force && last_emitted_step_ == step_) {
        return;
      }
      observer_.on_sample(last_sample_);
      last_emitted_step_ = step_;
    }
  }

  void fail(FlightStatus status, const std::string& reason, int manoeuvre, const Sample& state) {
    summary_.failure = FlightFailure{status, reason, state.time_s, manoeuvre, state};
    observer_.on_failure(*summary_.failure);
  }

  FlightSummary finish(const Clock& clock) {
    summary_.steps = step_;
    summary_.out_of_range_lookups = scratch_.lookup.stats.entries();
    summary_.wall_time_s = clock.seconds();
    return std::move(summary_);
  }

  FlightPlan& plan_;
  FlightObserver& observer_;
  AircraftModel model_;
  double dt_s_;
  int output_every_;
  AircraftScratch scratch_;
  AircraftState state_;
  PilotInputs inputs_;
  AircraftDerivative derivative_;
  ManoeuvreReferences last_references_;
  Sample last_sample_;
  FlightSummary summary_;
  double time_s_ = 0.0;
  long step_ = 0;
  long last_emitted_step_ = -1;
  int current_manoeuvre_ = 0;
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
  if (!(simulation_rate_hz >= 10.0 && simulation_rate_hz <= 1000.0)) {
    return fail(fmt::format("simulation rate {:g} Hz outside 10 to 1000 Hz", simulation_rate_hz));
  }
  if (!(output_rate_hz > 0.0 && output_rate_hz <= simulation_rate_hz)) {
    return fail(fmt::format("output rate {:g} Hz must be in (0, {:g}] Hz", output_rate_hz,
                            simulation_rate_hz));
  }
  const double ratio = simulation_rate_hz / output_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > kWholeTolerance * ratio) {
    return fail(
        fmt::format("the simulation rate {:g} Hz is not a whole multiple of the output "
                    "rate {:g} Hz",
                    simulation_rate_hz, output_rate_hz));
  }
  return true;
}

FlightSummary fly(FlightPlan& plan, FlightObserver& observer) {
  require_valid(plan);
  Flight flight(plan, observer);
  return flight.run();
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
