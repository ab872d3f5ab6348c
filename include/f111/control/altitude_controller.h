#pragma once

#include <optional>

#include "f111/control/controller_elements.h"
#include "f111/control/controller_gains.h"

// The altitude controller (§3.2.2, Fig. 8): PD on the altitude error plus
// climb-angle feedback, amplified for the bank angle,
//   δlon = sat(min(1/cos φ_ref, 4) (Khp e + Khd ė + Khγ γ), [-1, 0.64])
// with e = h_ref - h in metres, ė in m/s and γ in degrees (the unit choice
// is argued in docs/controllers.md). No integrator, so no anti-windup
// (§3.2.2); the price is a steady droop in turns, e.g. about 16 m (52 ft)
// in a 2 g level turn, where the stick of eq. 20 must come from the error.
// An optional feed-forward of that stick (not in the report) removes it.

namespace f111 {

// The report validated the 1/cos φ_ref amplification up to a 75.5° (4 g)
// reference bank and caps it there (§3.2.2).
inline constexpr double kAltitudeBankCompensationMax = 4.0;

// min(1/cos φ_ref, 4); 4 also for |φ_ref| >= 90°, where 1/cos is not a gain.
double altitude_bank_compensation(double bank_ref_rad);

struct AltitudeControllerInput {
  double altitude_ref_m = 0.0;
  double altitude_m = 0.0;
  double climb_rate_mps = 0.0;   // ḣ, the model's altitude rate (A30)
  double climb_angle_rad = 0.0;  // γ (x53)
  double bank_ref_rad = 0.0;     // φ_ref, not the aircraft's bank (§3.2.2)
  // ḣ_ref from the generator; if absent the reference is differenced.
  std::optional<double> climb_rate_ref_mps;
  // V, for the turn stick feed-forward (eq. 20) and the climb-angle
  // reference (asin(ḣ_ref / V)) only.
  double tas_mps = 0.0;
};

// The climb angle of a reference climb rate at a speed, asin(ḣ_ref / V),
// the ratio clamped to [-1, 1]; 0 for a speed that is not positive.
double reference_climb_angle_rad(double climb_rate_ref_mps, double tas_mps);

// The turn stick feed-forward (AltitudeGains::turn_stick_feedforward):
// eq. 20's stick for the load factor cos γ / cos φ_ref that holds a level
// turn at the reference bank, with 1/cos φ_ref capped as the bank
// compensation (4 g). Zero for a wings-level reference.
double turn_stick_feedforward(double bank_ref_rad, double climb_angle_rad, double tas_mps);

class AltitudeController {
 public:
  explicit AltitudeController(const AltitudeGains& gains);

  // Throws InputError unless dt_s > 0.
  double step(const AltitudeControllerInput& input, double dt_s, const StickLonBounds& bounds = {});

  // A manoeuvre boundary: forgets the previous reference sample.
  void reset();

  const AltitudeGains& gains() const { return gains_; }

 private:
  // φ_ref + t_lead φ̇_ref, φ̇_ref the backward difference (zero on the
  // first sample after a reset, as the reference rates).
  double led_bank_ref_rad(double bank_ref_rad, double dt_s);
  // AltitudeGains::climb_feedforward: eq. 20's stick for ḧ_ref / g, ḧ_ref
  // the backward difference of ḣ_ref (zero on the first sample).
  double climb_stick_feedforward(double climb_rate_ref_mps, const AltitudeControllerInput& input,
                                 double dt_s);

  AltitudeGains gains_;
  ReferenceRate reference_rate_;
  std::optional<double> previous_bank_ref_rad_;
  std::optional<double> previous_climb_rate_ref_mps_;
};

}  // namespace f111
