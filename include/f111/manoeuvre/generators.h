#pragma once

// The ten discrete manoeuvre generators (report §4) and the general one
// (§5), one factory each;
// make_manoeuvre (specs.h) dispatches to them. Each generator follows Table
// 7's controller assignment, holds ManoeuvreStart::gains for the whole
// manoeuvre, and starts bumplessly: every reference starts at the
// aircraft's value, every filter at rest there, and every integrator is
// preloaded so that the first command equals ManoeuvreStart::inputs.
// Controls the manoeuvre does not fly (Table 7) are held at their start
// values. docs/manoeuvres.md describes each one.

#include <memory>
#include <optional>

#include "f111/manoeuvre/manoeuvre.h"
#include "f111/manoeuvre/specs.h"
#include "f111/manoeuvre/turn_reference.h"

namespace f111 {

// Choices the report leaves open for the turns, for comparison runs.
struct TurnOptions {
  HeadingIntegrand heading_integrand = HeadingIntegrand::kFilteredBank;
};

std::unique_ptr<Manoeuvre> make_throttle_step(const ThrottleStepSpec& spec);
std::unique_ptr<Manoeuvre> make_accel_decel(const AccelDecelSpec& spec);
std::unique_ptr<Manoeuvre> make_pushover_pullup(const PushOverPullUpSpec& spec);
std::unique_ptr<Manoeuvre> make_pullup(const PullUpSpec& spec);
std::unique_ptr<Manoeuvre> make_level_turn(const LevelTurnSpec& spec,
                                           const TurnOptions& options = {});
std::unique_ptr<Manoeuvre> make_alpha_turn(const AlphaTurnSpec& spec);
std::unique_ptr<Manoeuvre> make_altitude_change(const AltitudeChangeSpec& spec);
std::unique_ptr<Manoeuvre> make_dive_climb(const DiveClimbSpec& spec);
std::unique_ptr<Manoeuvre> make_altitude_change_turn(const AltitudeChangeTurnSpec& spec,
                                                     const TurnOptions& options = {});
std::unique_ptr<Manoeuvre> make_hook_turn(const HookTurnSpec& spec);

// The general manoeuvre (§5, Table 7) from its track: spec.track if
// loaded, else read_track(spec.track_file, spec.kind) (throws InputError for
// a bad file or a duration_s beyond the track). vbh: V, φ, h to the
// velocity, bank and altitude controllers; vban: V, φ and a_n (eq. 21
// through the α controller or eq. 20's stick); xyh: CartesianReference's V
// and φ (eqs. 50–66) with the track's h, and the eq. 67 stick limit.
std::unique_ptr<Manoeuvre> make_general(const GeneralSpec& spec);

// Eq. 48's lead-lag on the preliminary a_n reference,
//   a_n,ref(s) = (s/ω_lead + 1)/(s/ω_lag + 1) ã_n(s),  ω_lead = 3, ω_lag = 60 rad/s,
// which eq. 49's 60 Hz coefficients are the Tustin discretisation of.
inline constexpr double kNormalAccelLeadCorner_radps = 3.0;
inline constexpr double kNormalAccelLagCorner_radps = 60.0;

// y(k) = input_now x(k) + input_previous x(k-1) + output_previous y(k-1).
struct LeadLagCoefficients {
  double input_now = 0.0;
  double input_previous = 0.0;
  double output_previous = 0.0;
};

// Eq. 48 by Tustin at dt_s; at 1/60 s eq. 49's 13.6667, -13.0000, 0.3333.
// Throws InputError unless dt_s > 0.
LeadLagCoefficients normal_accel_lead_lag_coefficients(double dt_s);

// The eq. 48–49 filter, at rest at its first input.
class NormalAccelLeadLag {
 public:
  explicit NormalAccelLeadLag(double dt_s);
  void reset(double value);
  double step(double input);

 private:
  LeadLagCoefficients coefficients_;
  double previous_input_ = 0.0;
  double previous_output_ = 0.0;
};

// The altitude reference filter of eqs. 37–41 as designed at a start
// condition.
struct AltitudeFilterDesign {
  double normal_accel_frequency_radps = 0.0;     // eq. 38
  std::optional<double> thrust_frequency_radps;  // eq. 39: constant-speed climbs only
  double natural_frequency_radps = 0.0;          // the smaller
  double k_t = 0.0;                              // eq. 41 (or the spec's)
  double thrust_max_N = 0.0;                     // at the lever limit, start h and M
  double thrust_trim_N = 0.0;                    // at the start
};

struct AltitudeFilterRequest {
  double altitude_change_m = 0.0;
  double normal_accel_max_g = 4.0;
  double normal_accel_min_g = 0.0;
  double k_an = kDefaultNormalAccelFactor;
  std::optional<double> k_t;  // absent: eq. 41 at the start altitude
  bool constant_speed = true;
  double throttle_upper_limit = 15.0;
};

// Throws InputError when a constant-speed climb has no excess thrust.
AltitudeFilterDesign design_altitude_filter(const AltitudeFilterRequest& request,
                                            const ManoeuvreStart& start);

}  // namespace f111
