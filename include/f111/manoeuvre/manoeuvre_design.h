#pragma once

// The design relations of the discrete manoeuvres (report §4): how the
// generators turn the user's parameters into bank angles, filter natural
// frequencies, heading predictions and switching altitudes. Every function
// is SI and radians; docs/manoeuvres.md records how each damaged equation
// was read.

namespace f111 {

// Eq. 35's authority: 0.1 rd deg of bank per rad of arctan, at most 9°.
inline constexpr double kHeadingAugmentationGain = 0.1;

// Eq. 41's K_T by altitude (ft) and its bands.
inline constexpr double kThrustFactorLow = 0.90;     // h < 10 000 ft
inline constexpr double kThrustFactorMiddle = 0.85;  // 10 000 <= h < 20 000 ft
inline constexpr double kThrustFactorHigh = 0.80;    // h >= 20 000 ft
inline constexpr double kThrustFactorLowTop_ft = 10000.0;
inline constexpr double kThrustFactorMiddleTop_ft = 20000.0;

// Eq. 28: the steady bank magnitude of a level turn at a_n,ss g,
// arccos(1 / a_n). Throws InputError unless a_n >= 1.
double level_turn_bank_rad(double normal_accel_g);

// The normal acceleration of a level turn at bank φ, 1 / cos φ.
double level_turn_normal_accel_g(double bank_rad);

// The turn rate of a coordinated level turn, ψ̇ = (g / V) tan φ (the
// integrand of eqs. 31 and 32).
double coordinated_turn_rate_radps(double bank_rad, double tas_mps);

// Eq. 32: the heading gained while the bank reference decays from φ_ss to
// wings level through eq. 29's filter, ∫0^∞ (g/V) tan(φ_ss (1 + ωn t)
// e^(-ωn t)) dt, by composite Simpson quadrature. The sign follows φ_ss.
double roll_out_heading_change_rad(double bank_ss_rad, double tas_mps,
                                   double natural_frequency_radps);

// Eq. 35's bank increment for a heading error ψ_ref - ψ (rad):
// 0.1 rd arctan(error in degrees) deg; 4.5° for 1°, 8.43° for 10°.
double heading_bank_augmentation_rad(double heading_error_rad);

// Eq. 36: the bank for which the α turn's α_ref / α_trim approximates the
// turn's normal acceleration, arccos(α_trim / α_ref); zero while
// α_ref <= α_trim. Throws InputError unless α_trim > 0.
double alpha_turn_bank_rad(double trim_alpha_rad, double alpha_ref_rad);

// Eq. 38: the altitude filter's natural frequency for which the peak
// vertical acceleration ωn² Δh (at the step) is K_an (a_n,lim - 1) g:
// ωn = sqrt(K_an (a_n,lim - 1) g / Δh), Δh in m. a_n,lim is a_n,max for a
// climb, a_n,min for a descent. Throws InputError unless the ratio is > 0.
double altitude_filter_frequency_for_normal_accel_radps(double k_an, double normal_accel_limit_g,
                                                        double altitude_change_m);

// Eq. 39: the natural frequency for which the peak climb rate ωn Δh / e
// equals K_T times the excess-thrust climb rate V (T_max - T_trim) / (m g):
// ωn = K_T (T_max - T_trim) e V / (m g Δh). Throws InputError unless
// every argument is positive (T_max > T_trim, Δh > 0).
double altitude_filter_frequency_for_thrust_radps(double k_t, double thrust_max_N,
                                                  double thrust_trim_N, double tas_mps,
                                                  double mass_kg, double altitude_change_m);

// Eq. 41.
double thrust_factor(double altitude_ft);

// Eqs. 43, 44: the climb-angle filter's natural frequency for which the
// peak γ̇ = ωn Δγ / e gives K_an (a_n,lim - 1) g of normal acceleration:
// ωn = K_an (a_n,lim - 1) g / (e⁻¹ V (γ_target - γ_0)). a_n,lim is a_n,max
// for an increase of γ, a_n,min for a decrease. Throws InputError unless the
// result is finite and > 0.
double climb_angle_filter_frequency_radps(double k_an, double normal_accel_limit_g, double tas_mps,
                                          double gamma_target_rad, double gamma_start_rad);

// Eqs. 45, 46: the altitude gained (push-over from a climb, a_n,min < 1) or
// lost (pull-up from a dive, a_n,max > 1) while γ returns from γ_0 to level
// on a circular arc of radius V² / (|a_n,lim - 1| g):
// Δh_rec = V² (1 - cos γ_0) / (|a_n,lim - 1| g), m, >= 0.
double recovery_altitude_change_m(double tas_mps, double gamma_rad, double normal_accel_limit_g);

}  // namespace f111
