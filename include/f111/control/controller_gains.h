#pragma once

#include <optional>

// The gains of the five state-variable controllers (§3.2) and their default
// schedule, Table 6 (§3.3). The gains keep the report's numbers, with the
// unit each applies to named in its field: the controllers work on angles
// in degrees, altitude in metres and speed in m/s, and convert the
// library's SI radian measurements at their inputs. docs/controllers.md
// records how the damaged Table 6 was read, and why the altitude gains are
// per metre although the report's altitude h is in feet.
//
// The schedule is evaluated once, for the flight condition at the start of
// a manoeuvre, and the gains are then held for the whole manoeuvre (§3.3).
// After trim the report's program let the user replace any controller's
// gains (§6.4, Appendix E "CONTROL CONSTANTS SELECTION"): that is
// ControllerGainOverrides, applied over the schedule.

namespace f111 {

// Angle of attack (Fig. 7): PI on the α error plus α̇ feedback.
struct AlphaGains {
  double proportional_per_deg = 0.0;  // Kαp, stick per deg of error
  double integral_per_deg_s = 0.0;    // Kαi, stick per deg·s of integrated error
  double alpha_rate_per_degps = 0.0;  // Kαd, stick per deg/s of α̇
};

// Altitude (Fig. 8): PD on the altitude error plus climb-angle feedback.
// Per metre: read per foot, Table 6's gains give a loop that is unstable
// below about 30 kPa and a 3 g turn droop of 19 ft where the report shows
// about 60 ft (docs/controllers.md).
struct AltitudeGains {
  double proportional_per_m = 0.0;   // Khp, stick per m of error
  double derivative_per_mps = 0.0;   // Khd, stick per m/s of error rate
  double climb_angle_per_deg = 0.0;  // Khγ, stick per deg of γ
  // Not the report's: add eq. 20's steady stick for the reference bank's
  // level-turn load factor, so that a turn's stick need not come from an
  // altitude error (docs/controllers.md, "Turn stick feed-forward"). Off
  // in the schedule; a scenario turns it on through gain_overrides.
  bool turn_stick_feedforward = false;
  // Not the report's: the feed-forward reads the reference bank this far
  // ahead (φ_ref + t_lead φ̇_ref), so that the stick leads the aircraft's
  // normal-acceleration lag (§5.2's "typical lag ... 0.6 s") instead of the
  // PD making up a droop after it. 0 reads φ_ref itself.
  double turn_feedforward_lead_s = 0.0;
  // Not the report's: in the altitude-holding turns (§4.5 level turn,
  // §4.10 hook turn) the stick is bounded by eq. 67 at the reference bank's
  // level-turn load factor plus this margin, so that the altitude loop does
  // not over-pull the turn while it recovers the roll-in droop. 0 is off.
  double turn_normal_accel_margin_g = 0.0;
  // Not the report's: add eq. 20's stick for the normal acceleration the
  // altitude reference's own acceleration asks for (ḧ_ref / g, from the
  // generator's ḣ_ref), so that a climb's pull-up starts with the
  // reference instead of after an altitude error has built up.
  bool climb_feedforward = false;
  // Not the report's: the climb-angle term reads γ − γ_ref, γ_ref =
  // asin(ḣ_ref / V), instead of γ. The report's Khγ γ is a damping term
  // that, in a steady climb, must be balanced by an altitude error of
  // Khγ γ / Khp (about 10 ft per degree of climb with Table 6's ratio), so
  // the aircraft trails an altitude change's reference by 100 ft and more;
  // on the reference's γ the term still damps and no longer asks for that
  // error (docs/controllers.md, "Climb-angle reference").
  bool climb_angle_reference = false;
  // Not the report's: in an altitude change (§4.7, §4.9) the stick limits
  // of eqs. 25 / 47 are set for a_n,max + k (a_n,max − a_n) and a_n,min +
  // k (a_n,min − a_n), a_n measured, instead of for a_n,max and a_n,min.
  // Eq. 20's stick is where a_n settles only once the pitch CAS's series
  // trim integrator has caught up, seconds after the stick reaches it, so
  // with k = 0 the aircraft creeps towards a_n,max while eq. 37's reference
  // (K_an = 1.3: 30 % more than a_n,max allows at first) draws away; k > 0
  // drives a_n to the limit and holds it there (docs/controllers.md,
  // "Normal-acceleration limit feedback"). 0 is the report's.
  double normal_accel_limit_feedback = 0.0;
};

// Climb angle (Fig. 9): PI on the γ error plus γ̇ feedback.
struct ClimbAngleGains {
  double proportional_per_deg = 0.0;  // Kγp
  double integral_per_deg_s = 0.0;    // Kγi
  double climb_rate_per_degps = 0.0;  // Kγd, on γ̇
};

// Bank angle (Fig. 10): PID on the bank error. Lateral stick is positive
// left, so a positive (right) error needs negative gains.
struct BankGains {
  double proportional_per_deg = 0.0;  // Kφp
  double integral_per_deg_s = 0.0;    // Kφi
  double derivative_per_degps = 0.0;  // Kφd
  // Not the report's: integrate only while |φ_ref − φ| is within
  // kBankIntegrationBand_deg, so that the integrator trims the steady bank
  // error and does not charge on the roll-in lag (docs/controllers.md,
  // "Bank integrator during the roll-in"). Off in the schedule: switched on,
  // the Table 12 4 g turn overshoots to 5.2 g through eq. 35 unless the bank
  // reference is held to §3.2.2's 75.5°.
  bool integrate_near_reference_only = false;
};

// The band of that rule: wide enough to hold the PD-only steady error of a
// 4 g turn (about 0.05 holding stick / |Kφp| = 2°), narrow enough to leave
// out the roll-in lag (up to 9° in the Appendix E turn).
inline constexpr double kBankIntegrationBand_deg = 2.0;

// True airspeed (Fig. 11): PID on the speed error to a throttle lever
// demand (lever units 1..15).
struct VelocityGains {
  double proportional_per_mps = 0.0;  // KVp, lever per m/s of error
  double integral_per_m = 0.0;        // KVi, lever per m of integrated error
  double derivative_per_mps2 = 0.0;   // KVd, lever per m/s² of error rate
  // Not the report's: in the manoeuvres that climb or dive at a constant
  // speed (§4.7–4.9) the lever also moves, ahead of the PID, by the
  // increment that gives the thrust m g (sin γ_ref − sin γ0) the reference's
  // climb asks for, read from the engine's steady thrust at the start
  // condition and led by the engine lag (docs/controllers.md, "Climb thrust
  // feed-forward"). The PID then only corrects what the estimate misses.
  bool climb_thrust_feedforward = false;
  // Not the report's: in a speed change (§4.2) the lever also moves, ahead
  // of the PID, by the increment that gives the thrust m V̇_ref the
  // reference's acceleration asks for (led by the engine lag) plus the drag
  // gained since the start, read from the same thrust map
  // (docs/controllers.md, "Speed-change thrust feed-forward").
  bool speed_change_thrust_feedforward = false;
  // Not the report's: in the turns that hold altitude and speed (§4.5,
  // §4.10) the lever also moves, ahead of the PID, by the increment for the
  // drag gained since the start, the turn's induced drag, from the same map
  // (docs/controllers.md, "Turn thrust feed-forward").
  bool turn_thrust_feedforward = false;
};

struct ControllerGains {
  AlphaGains alpha;
  AltitudeGains altitude;
  ClimbAngleGains climb_angle;
  BankGains bank;
  VelocityGains velocity;
};

// Table 6, unscheduled entries.
inline constexpr AlphaGains kTable6AlphaGains = {-0.306, -1.358, 0.086};
inline constexpr double kTable6AltitudeProportional_per_m = -0.004;  // for q̄ > q̂
inline constexpr double kTable6AltitudeDerivative_per_mps = -0.0104;
inline constexpr double kTable6AltitudeClimbAngle_per_deg = 0.012;  // for q̄ > q̂
inline constexpr double kTable6BankProportional_per_deg = -0.025;
inline constexpr double kTable6BankIntegralMach_per_deg_s = -0.004;  // Kφi = this / M
inline constexpr double kTable6BankDerivative_per_degps = -0.01;
inline constexpr VelocityGains kTable6VelocityGains = {0.5, 0.2, 0.0001};

// Table 6's dynamic-pressure threshold q̂ = 522 Λ Pa (Λ in degrees): below
// it the airframe is more sluggish and the altitude gains scale by q̄/q̂.
inline constexpr double kAltitudeGainThreshold_Pa_per_deg = 522.0;

// The flight condition the schedule reads: Table 6's criteria and formulas
// use Λ in degrees, M, h in thousands of feet and q̄ in Pa.
struct GainScheduleCondition {
  double sweep_deg = 26.0;
  double mach = 0.7;
  double altitude_ft = 400.0;
  double dynamic_pressure_Pa = 0.0;
};

// q̂ = 522 Λ (Table 6).
double altitude_gain_threshold_Pa(double sweep_deg);

// Table 6's criterion for the two climb-angle branches:
// Λ < 35° and M > 0.49 + 0.01 Λ.
bool climb_angle_high_speed_branch(double sweep_deg, double mach);

// The default gains of Table 6 at a flight condition. Throws InputError
// for a sweep outside 16..72.5°, a Mach number or dynamic pressure that is
// not finite and positive, or a non-finite altitude.
ControllerGains schedule_controller_gains(const GainScheduleCondition& condition);
ControllerGains schedule_controller_gains(double sweep_deg, double mach, double altitude_ft,
                                          double dynamic_pressure_Pa);

// Per-gain replacements; an empty optional keeps the scheduled value.
struct AlphaGainOverrides {
  std::optional<double> proportional_per_deg;
  std::optional<double> integral_per_deg_s;
  std::optional<double> alpha_rate_per_degps;
};
struct AltitudeGainOverrides {
  std::optional<double> proportional_per_m;
  std::optional<double> derivative_per_mps;
  std::optional<double> climb_angle_per_deg;
  bool turn_stick_feedforward = false;  // a switch, not a gain: false keeps the report's law
};
struct ClimbAngleGainOverrides {
  std::optional<double> proportional_per_deg;
  std::optional<double> integral_per_deg_s;
  std::optional<double> climb_rate_per_degps;
};
struct BankGainOverrides {
  std::optional<double> proportional_per_deg;
  std::optional<double> integral_per_deg_s;
  std::optional<double> derivative_per_degps;
  bool integrate_near_reference_only = false;  // a switch: false keeps the report's PID
};
struct VelocityGainOverrides {
  std::optional<double> proportional_per_mps;
  std::optional<double> integral_per_m;
  std::optional<double> derivative_per_mps2;
};

struct ControllerGainOverrides {
  AlphaGainOverrides alpha;
  AltitudeGainOverrides altitude;
  ClimbAngleGainOverrides climb_angle;
  BankGainOverrides bank;
  VelocityGainOverrides velocity;
};

// The scheduled gains with every present override put in their place.
// Throws InputError for a non-finite override.
ControllerGains apply_gain_overrides(const ControllerGains& scheduled,
                                     const ControllerGainOverrides& overrides);

}  // namespace f111
