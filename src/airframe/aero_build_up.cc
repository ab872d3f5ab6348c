#include "f111/airframe/aero_build_up.h"

#include <fmt/format.h>

#include "f111/common/error.h"

namespace f111 {
namespace {

void require_ordered_polar(const AeroCoefficients& aero) {
  if (aero.lift_min_drag < aero.lift_break && aero.lift_break < kPolarEndLift) {
    return;
  }
  throw InputError(
      InputErrorDetail{"aerodynamic coefficients", "lift_break (CLbr)",
                       fmt::format("{} with CLmin = {}", aero.lift_break, aero.lift_min_drag),
                       fmt::format("CLmin < CLbr < {}", kPolarEndLift),
                       "the bilinear drag polar (D13-D16) needs its break between CLmin and 0.9"});
}

void require_positive_airspeed(double tas_mps) {
  if (!(tas_mps > 0.0)) {
    throw ComputationError(
        fmt::format("aerodynamic build-up: true airspeed {} m/s is not positive", tas_mps));
  }
}

}  // namespace

double lift_dependent_drag(double lift_elevator_zero, const AeroCoefficients& aero) {
  require_ordered_polar(aero);
  const double lift_min = aero.lift_min_drag;
  const double lift_break = aero.lift_break;
  if (lift_elevator_zero <= lift_break) {
    const double slope_a = aero.drag_lower_bound / (lift_break - lift_min);  // D14
    const double root = (lift_elevator_zero - lift_min) * slope_a;           // D13
    return root * root;
  }
  const double slope_b =
      (aero.drag_upper_bound - aero.drag_lower_bound) / (kPolarEndLift - lift_break);       // D16
  const double root = aero.drag_lower_bound + (lift_elevator_zero - lift_break) * slope_b;  // D15
  return root * root;
}

DragBreakdown drag_breakdown(const AeroCoefficients& aero, double weapons_drag_index) {
  DragBreakdown drag;
  drag.minimum = aero.drag_min;
  drag.lift_dependent = lift_dependent_drag(aero.lift_elevator_zero, aero);
  // D12: the tail's share of the lift times the trim ratio.
  drag.trim = (aero.lift - aero.lift_elevator_zero) * aero.trim_ratio;
  drag.weapons = kWeaponsDragPerIndex * weapons_drag_index;
  drag.total = drag.minimum + drag.lift_dependent + drag.trim + drag.weapons;
  return drag;
}

UnsteadyAeroSlopes unsteady_aero_slopes(const AeroCoefficients& aero, double tas_mps,
                                        const AirframeGeometry& geometry) {
  require_positive_airspeed(tas_mps);
  const double pitch_scale_s = geometry.mean_chord_m / (2.0 * tas_mps);
  const double lateral_scale_s = geometry.wing_span_m / (2.0 * tas_mps);
  return UnsteadyAeroSlopes{-aero.lift_alphadot_per_rad * pitch_scale_s,
                            aero.pitch_alphadot_per_rad * pitch_scale_s,
                            aero.side_betadot_per_rad * lateral_scale_s};
}

AeroForceMomentCoefficients with_unsteady_terms(const AeroForceMomentCoefficients& quasi_steady,
                                                const UnsteadyAeroSlopes& slopes,
                                                double alpha_dot_radps, double beta_dot_radps) {
  const double z_force = quasi_steady.z_force + slopes.z_force_per_alpha_dot_s * alpha_dot_radps;
  return {.x_force = quasi_steady.x_force,
          .y_force = quasi_steady.y_force + slopes.y_force_per_beta_dot_s * beta_dot_radps,
          .z_force = z_force,
          .rolling_moment = quasi_steady.rolling_moment,
          .pitching_moment = quasi_steady.pitching_moment +
                             slopes.pitching_moment_per_alpha_dot_s * alpha_dot_radps,
          .yawing_moment = quasi_steady.yawing_moment,
          .lift = -z_force,
          .drag = quasi_steady.drag};
}

AeroForceMomentCoefficients aero_build_up(const AeroCoefficients& aero,
                                          const SurfaceDeflections& surfaces,
                                          const AeroMotion& motion, double weapons_drag_index,
                                          const AirframeGeometry& geometry) {
  require_positive_airspeed(motion.tas_mps);
  // Rate derivatives are per radian of p b/2V, q c̄/2V, α̇ c̄/2V, β̇ b/2V.
  const double p_hat = motion.p_radps * geometry.wing_span_m / (2.0 * motion.tas_mps);
  const double r_hat = motion.r_radps * geometry.wing_span_m / (2.0 * motion.tas_mps);
  const double q_hat = motion.q_radps * geometry.mean_chord_m / (2.0 * motion.tas_mps);
  const double beta = motion.beta_rad;
  const double aileron = surfaces.aileron_rad;
  const double rudder = surfaces.rudder_rad;
  // The α̇ and β̇ terms come last in each sum, as with_unsteady_terms adds them.
  const UnsteadyAeroSlopes slopes = unsteady_aero_slopes(aero, motion.tas_mps, geometry);
  const double z_force = -aero.lift - aero.lift_q_per_rad * q_hat +
                         slopes.z_force_per_alpha_dot_s * motion.alpha_dot_radps;  // D8

  // Built in one initialisation, the drag in place: copying the drag
  // breakdown right after it was stored would stall store forwarding.
  AeroForceMomentCoefficients c{
      .x_force = 0.0,  // set from the drag below
      .y_force = aero.side_beta_per_rad * beta + aero.side_p_per_rad * p_hat +
                 aero.side_r_per_rad * r_hat + aero.side_aileron_per_rad * aileron +
                 aero.side_rudder_per_rad * rudder + aero.side_spoiler +
                 slopes.y_force_per_beta_dot_s * motion.beta_dot_radps,  // D7
      .z_force = z_force,
      .rolling_moment = aero.roll_beta_per_rad * beta + aero.roll_p_per_rad * p_hat +
                        aero.roll_r_per_rad * r_hat + aero.roll_aileron_per_rad * aileron +
                        aero.roll_rudder_per_rad * rudder + aero.roll_spoiler,  // D9
      .pitching_moment = aero.pitch + aero.pitch_q_per_rad * q_hat +
                         slopes.pitching_moment_per_alpha_dot_s * motion.alpha_dot_radps,  // D10
      .yawing_moment = aero.yaw_beta_per_rad * beta + aero.yaw_p_per_rad * p_hat +
                       aero.yaw_r_per_rad * r_hat + aero.yaw_aileron_per_rad * aileron +
                       aero.yaw_rudder_per_rad * rudder + aero.yaw_spoiler,  // D11
      .lift = -z_force,
      .drag = drag_breakdown(aero, weapons_drag_index)};
  c.x_force = -c.drag.total;  // D6
  return c;
}

}  // namespace f111
