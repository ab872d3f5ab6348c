#include "test_flights.h"

#include <cmath>
#include <string>
#include <utility>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/environment/environment.h"

namespace f111::tune_detail {

namespace {

// Every test flight in turbulence meets the same gusts: a candidate is
// compared with Table 6 on one realisation.
constexpr std::uint64_t kTurbulenceSeed = 1998;

// Test flights sample every step: overshoot and chatter live between 10 Hz
// samples.
constexpr double kTestRate_hz = 60.0;

class TraceRecorder : public FlightObserver {
 public:
  explicit TraceRecorder(Trace& trace) : trace_(trace) {}
  void on_sample(const Sample& s) override {
    const AirframeState& a = s.state.airframe;
    trace_.t_s.push_back(s.time_s);
    trace_.phi_deg.push_back(rad_to_deg(a.phi_rad));
    trace_.phi_ref_deg.push_back(rad_to_deg(s.references.phi_rad));
    trace_.an_g.push_back(s.outputs.airframe.normal_accel_g);
    trace_.an_ref_g.push_back(s.references.normal_accel_g);
    trace_.tas_mps.push_back(a.tas_mps);
    trace_.tas_ref_mps.push_back(s.references.tas_mps);
    trace_.h_ft.push_back(m_to_ft(a.altitude_m));
    trace_.h_ref_ft.push_back(m_to_ft(s.references.altitude_m));
    trace_.alpha_deg.push_back(rad_to_deg(a.alpha_rad));
    trace_.alpha_ref_deg.push_back(rad_to_deg(s.references.alpha_rad));
    trace_.gamma_deg.push_back(rad_to_deg(a.gammaw_rad));
    trace_.gamma_ref_deg.push_back(rad_to_deg(s.references.gamma_rad));
    trace_.stick_lat.push_back(s.inputs.stick_lat);
    trace_.throttle.push_back(s.inputs.throttle_lever);
    trace_.stick_lon.push_back(s.inputs.stick_lon);
  }

 private:
  Trace& trace_;
};

FlightOptions test_options(const std::shared_ptr<const GainSchedule>& gains, bool turbulent) {
  // The report's controllers as the report flies them: the axes a test
  // manoeuvre does not fly keep their trimmed controls (Table 7).
  FlightOptions options = report_flight_options();
  options.simulation_rate_hz = kTestRate_hz;
  options.output_rate_hz = kTestRate_hz;
  options.gain_schedule = gains;
  if (turbulent) {
    TurbulenceOptions t;
    t.intensity = TurbulenceIntensity::kModerate;
    t.wind_20ft_mps = nominal_wind_20ft_mps(TurbulenceIntensity::kModerate);
    t.seed = kTurbulenceSeed;
    options.environment.turbulence = t;
  }
  return options;
}

Table constant(std::size_t index, double value) {
  return Table(std::string(scheduled_gain_names()[index]), "", {}, {value});
}

}  // namespace

std::shared_ptr<const GainSchedule> constant_schedule(
    const std::array<double, kScheduledGainCount>& gains, const GainScheduleStructure& structure) {
  auto s = std::make_shared<GainSchedule>();
  s->identity.name = "candidate";
  s->form = GainScheduleForm::kGrid;
  s->structure = structure;
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    s->gains.push_back(constant(i, gains[i]));
  }
  return s;
}

TestFlight fly_test(const std::shared_ptr<const AircraftModel>& model, const TrimSummary& trim,
                    const ManoeuvreSpec& spec, const std::shared_ptr<const GainSchedule>& gains,
                    bool turbulent) {
  TestFlight out;
  Flight flight(model, trim, test_options(gains, turbulent));
  TraceRecorder recorder(out.trace);
  flight.set_observer(&recorder);
  try {
    if (flight.command(spec, /*bumpless=*/false) != FlightStatus::kFlying) {
      return out;
    }
  } catch (const InputError&) {
    return out;  // the manoeuvre cannot be designed here: a failed test
  }
  while (!flight.done() && flight.step() == FlightStatus::kFlying) {
  }
  out.completed = flight.status() == FlightStatus::kFlying;
  return out;
}

TestFlight fly_open_loop_step(const std::shared_ptr<const AircraftModel>& model,
                              const TrimSummary& trim, StepInput input, double step,
                              double duration_s) {
  TestFlight out;
  Flight flight(model, trim, test_options(nullptr, false));
  TraceRecorder recorder(out.trace);
  flight.set_observer(&recorder);
  const PilotInputs held = trim.inputs;
  PilotInputs stepped = held;
  switch (input) {
    case StepInput::kStickLat:
      stepped.stick_lat += step;
      break;
    case StepInput::kThrottle:
      stepped.throttle_lever += step;
      break;
    case StepInput::kStickLon:
      stepped.stick_lon += step;
      break;
  }
  const double step_time_s = 1.0;
  const auto steps = static_cast<long>(std::lround((step_time_s + duration_s) * kTestRate_hz));
  for (long k = 0; k < steps; ++k) {
    const PilotInputs& now = flight.time_s() + 0.5 / kTestRate_hz < step_time_s ? held : stepped;
    if (flight.step(now) != FlightStatus::kFlying) {
      return out;
    }
  }
  out.completed = true;
  return out;
}

std::optional<double> feasible_turn_load_factor(const AircraftModel& model,
                                                const TrimCondition& level) {
  for (const double n : {4.0, 3.5, 3.0, 2.5, 2.0, 1.5}) {
    TrimCondition turn = level;
    turn.turn_load_factor = n;
    try {
      if (trim(model, turn).converged()) {
        return n;
      }
    } catch (const ComputationError&) {
      // iterations left the model's domain: not feasible at this n
    }
  }
  return std::nullopt;
}

}  // namespace f111::tune_detail
