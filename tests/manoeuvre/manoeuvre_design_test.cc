// The design relations of §4 against hand-worked values and the physical
// identities they were reconstructed from.

#include "f111/manoeuvre/manoeuvre_design.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/manoeuvre/reference_filters.h"

namespace f111 {
namespace {

TEST_CASE("eq. 28: 3 g is a 70.53° bank, 4 g 75.52°, 2 g 60°", "[manoeuvre]") {
  CHECK(rad_to_deg(level_turn_bank_rad(3.0)) == Approx(70.5288).margin(1e-4));
  CHECK(rad_to_deg(level_turn_bank_rad(4.0)) == Approx(75.5225).margin(1e-4));
  CHECK(rad_to_deg(level_turn_bank_rad(2.0)) == Approx(60.0).margin(1e-9));
  CHECK(level_turn_normal_accel_g(level_turn_bank_rad(3.0)) == Approx(3.0));
  CHECK_THROWS_AS(level_turn_bank_rad(0.5), InputError);
}

TEST_CASE("eq. 32: ψ_rec for a 3 g roll-out at 237.7 m/s is 5.70°", "[manoeuvre]") {
  const double psi_rec = roll_out_heading_change_rad(level_turn_bank_rad(3.0), 237.7, 1.5);
  CHECK(rad_to_deg(psi_rec) == Approx(5.70).margin(0.005));
  // Odd in the bank, and 1/V.
  CHECK(roll_out_heading_change_rad(-level_turn_bank_rad(3.0), 237.7, 1.5) == Approx(-psi_rec));
  CHECK(roll_out_heading_change_rad(level_turn_bank_rad(3.0), 475.4, 1.5) == Approx(0.5 * psi_rec));
}

TEST_CASE("eq. 32 for a small bank is the linear (g/V) φ ∫(1 + ωn t)e^-ωn t dt = 2 g φ/(V ωn)",
          "[manoeuvre]") {
  const double bank = 1e-3;
  CHECK(roll_out_heading_change_rad(bank, 200.0, 1.5) ==
        Approx(2.0 * kGravity_mps2 * bank / (200.0 * 1.5)).epsilon(1e-6));
}

TEST_CASE("eq. 35: 1° of heading error gives 4.5° of bank, 10° gives 8.43°, never 9°",
          "[manoeuvre]") {
  CHECK(rad_to_deg(heading_bank_augmentation_rad(deg_to_rad(1.0))) == Approx(4.5).margin(5e-4));
  CHECK(rad_to_deg(heading_bank_augmentation_rad(deg_to_rad(10.0))) == Approx(8.43).margin(5e-3));
  CHECK(rad_to_deg(heading_bank_augmentation_rad(deg_to_rad(-10.0))) == Approx(-8.43).margin(5e-3));
  CHECK(rad_to_deg(heading_bank_augmentation_rad(deg_to_rad(1e6))) < 9.0);
  CHECK(rad_to_deg(heading_bank_augmentation_rad(deg_to_rad(1e6))) == Approx(9.0).margin(1e-4));
}

TEST_CASE("eq. 36: Table 13's α_trim 3.3° and α_ref 9.9° give the 3 g bank", "[manoeuvre]") {
  CHECK(alpha_turn_bank_rad(deg_to_rad(3.3), deg_to_rad(9.9)) ==
        Approx(level_turn_bank_rad(3.0)).epsilon(1e-12));
  CHECK(alpha_turn_bank_rad(deg_to_rad(3.3), deg_to_rad(3.0)) == 0.0);
  CHECK_THROWS_AS(alpha_turn_bank_rad(-0.01, 0.1), InputError);
}

TEST_CASE("eq. 38: Table 14's 4000 ft at 4 g gives ωn = 0.1771 rad/s", "[manoeuvre]") {
  const double dh = ft_to_m(4000.0);
  const double wn = altitude_filter_frequency_for_normal_accel_radps(1.3, 4.0, dh);
  CHECK(wn == Approx(0.1771).margin(5e-5));
  // The identity it comes from: the peak vertical acceleration of the
  // reference, ωn² Δh at the step, is K_an (a_n,max - 1) g.
  CHECK(critically_damped_step_acceleration(wn, 0.0) * dh ==
        Approx(1.3 * 3.0 * kGravity_mps2).epsilon(1e-12));
  // A descent with a_n,min: the same form with both signs negative.
  CHECK(altitude_filter_frequency_for_normal_accel_radps(1.3, 0.0, -dh) ==
        Approx(std::sqrt(1.3 * kGravity_mps2 / dh)));
  CHECK_THROWS_AS(altitude_filter_frequency_for_normal_accel_radps(1.3, 0.5, dh), InputError);
}

TEST_CASE("eq. 39: the peak climb rate of the reference is K_T times the excess-thrust rate",
          "[manoeuvre]") {
  const double k_t = 0.9, t_max = 180e3, t_trim = 45e3, v = 270.0, m = 30000.0;
  const double dh = ft_to_m(4000.0);
  const double wn = altitude_filter_frequency_for_thrust_radps(k_t, t_max, t_trim, v, m, dh);
  const double peak_climb_rate = critically_damped_step_rate(wn, 1.0 / wn) * dh;  // at t = 1/ωn
  CHECK(peak_climb_rate == Approx(k_t * v * (t_max - t_trim) / (m * kGravity_mps2)));
  CHECK_THROWS_AS(altitude_filter_frequency_for_thrust_radps(k_t, t_trim, t_max, v, m, dh),
                  InputError);
}

TEST_CASE("eq. 41: K_T by altitude band", "[manoeuvre]") {
  CHECK(thrust_factor(400.0) == 0.90);
  CHECK(thrust_factor(9999.0) == 0.90);
  CHECK(thrust_factor(10000.0) == 0.85);
  CHECK(thrust_factor(19999.0) == 0.85);
  CHECK(thrust_factor(20000.0) == 0.80);
  CHECK(thrust_factor(45000.0) == 0.80);
}

TEST_CASE("eq. 43: Table 15's climb to 20° at 257.7 m/s and 4 g gives ωn = 1.156 rad/s",
          "[manoeuvre]") {
  const double wn = climb_angle_filter_frequency_radps(1.3, 4.0, 257.7, deg_to_rad(20.0), 0.0);
  CHECK(wn == Approx(1.156).margin(5e-4));
  // The identity: V times the peak γ̇ (ωn Δγ / e) is K_an (a_n,max - 1) g.
  CHECK(257.7 * critically_damped_step_rate(wn, 1.0 / wn) * deg_to_rad(20.0) ==
        Approx(1.3 * 3.0 * kGravity_mps2));
  // Eq. 44: the dive to -25° at 0 g; and the level-outs.
  CHECK(climb_angle_filter_frequency_radps(1.3, 0.0, 257.7, deg_to_rad(-25.0), 0.0) ==
        Approx(1.3 * kGravity_mps2 / (std::exp(-1.0) * 257.7 * deg_to_rad(25.0))));
  CHECK(climb_angle_filter_frequency_radps(1.3, 0.0, 257.7, 0.0, deg_to_rad(20.0)) > 0.0);
  CHECK(climb_angle_filter_frequency_radps(1.3, 4.0, 257.7, 0.0, deg_to_rad(-25.0)) > 0.0);
  CHECK_THROWS_AS(climb_angle_filter_frequency_radps(1.3, 0.0, 257.7, deg_to_rad(20.0), 0.0),
                  InputError);
}

TEST_CASE("eqs. 45, 46: Δh_rec is 1339 ft from a 20° climb at 0 g, 694 ft from a 25° dive at 4 g",
          "[manoeuvre]") {
  CHECK(m_to_ft(recovery_altitude_change_m(257.7, deg_to_rad(20.0), 0.0)) ==
        Approx(1339.0).margin(1.0));
  CHECK(m_to_ft(recovery_altitude_change_m(257.7, deg_to_rad(-25.0), 4.0)) ==
        Approx(694.0).margin(1.0));
  // The circular arc: radius V² / (Δa g), height R (1 - cos γ0).
  const double radius = 257.7 * 257.7 / (3.0 * kGravity_mps2);
  CHECK(recovery_altitude_change_m(257.7, deg_to_rad(25.0), 4.0) ==
        Approx(radius * (1.0 - std::cos(deg_to_rad(25.0)))));
}

}  // namespace
}  // namespace f111
