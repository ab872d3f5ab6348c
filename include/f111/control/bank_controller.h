#pragma once

#include <optional>

#include "f111/control/controller_elements.h"
#include "f111/control/controller_gains.h"

// The bank angle controller (§3.2.4, Fig. 10): PID on the bank error,
//   δlat = sat(Kφp e + Kφi ∫e dt + Kφd ė, [-1, 1]),  e = φ_ref - φ in deg.
//
// The report gives this controller no anti-windup. Chosen here (see
// docs/controllers.md): the α controller's integrator limits (the integral
// term alone within ±1) together with conditional integration, which holds
// the integrator while the demand is saturated and the error would drive it
// further into saturation. A large bank step saturates the stick for a
// second or so, long enough to wind the bare integrator up into a visible
// overshoot.
//
// Optionally (BankGains::integrate_near_reference_only, not the report's),
// the integrator is also held while |e| > kBankIntegrationBand_deg: the
// PD flies the roll-in, the integrator only trims the steady bank. Without
// it a smooth eq. 29 roll-in to 70.5° overshoots by 3.8° with the stick
// unsaturated.

namespace f111 {

struct BankControllerInput {
  double bank_ref_rad = 0.0;
  double bank_rad = 0.0;         // φ (x7)
  double bank_rate_radps = 0.0;  // φ̇ (A16)
  // φ̇_ref from the generator; if absent the reference is differenced.
  std::optional<double> bank_ref_rate_radps;
};

class BankController {
 public:
  explicit BankController(const BankGains& gains);

  // The lateral stick (positive left). Throws InputError unless dt_s > 0.
  double step(const BankControllerInput& input, double dt_s);

  // A manoeuvre boundary: the reference history forgotten and the
  // integrator preloaded to hold `initial_stick_lat` at zero error.
  void reset(double initial_stick_lat = 0.0);

  const BankGains& gains() const { return gains_; }
  double integrator_deg_s() const { return integrator_.value(); }

 private:
  bool outside_integration_band(double error_deg) const;

  BankGains gains_;
  LimitedIntegrator integrator_;
  ReferenceRate reference_rate_;
};

}  // namespace f111
