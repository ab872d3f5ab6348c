// The dive-and-climb reference flown by an ideal aircraft whose climb angle
// is the reference (ḣ = V sin γ_ref at constant V).

#include "f111/manoeuvre/dive_climb_reference.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/units.h"
#include "f111/manoeuvre/manoeuvre_design.h"

namespace f111 {
namespace {

constexpr double kDt_s = 1.0 / 60.0;

DiveClimbPlan table15_plan() {
  DiveClimbPlan plan;
  plan.sequence = DiveClimbSequence::kClimbDive;
  plan.gamma_min_rad = deg_to_rad(-25.0);
  plan.gamma_max_rad = deg_to_rad(20.0);
  plan.altitude_min_m = ft_to_m(20000.0);
  plan.altitude_max_m = ft_to_m(25000.0);
  plan.normal_accel_max_g = 4.0;
  plan.normal_accel_min_g = 0.0;
  plan.delay_s = 10.0;
  return plan;
}

TEST_CASE("Table 15 climb/dive with an ideal aircraft", "[manoeuvre]") {
  const double v = 257.7;
  const DiveClimbPlan plan = table15_plan();
  DiveClimbReference reference(plan, 0.0);
  double h = ft_to_m(15000.0);
  double h_peak = h;
  double h_trough = 1e9;
  double gamma_max_seen = 0.0;
  double gamma_min_seen = 0.0;
  int segment = -1;
  std::vector<double> switch_altitude_ft, switch_expected_ft, segment_wn;
  double max_accel_g = 0.0, min_accel_g = 0.0;
  double last_rate = 0.0;
  for (int k = 0; k * kDt_s < 120.0; ++k) {
    const double t = k * kDt_s;
    const ReferenceSample gamma = reference.step(t, kDt_s, h, v);
    if (reference.segment_index() != segment) {
      segment = reference.segment_index();
      segment_wn.push_back(reference.natural_frequency_radps());
      if (segment >= 1) {
        switch_altitude_ft.push_back(m_to_ft(h));
        const bool after_climb = segment == 1;
        const double bound = after_climb ? plan.altitude_max_m : plan.altitude_min_m;
        switch_expected_ft.push_back(
            m_to_ft(bound + (after_climb ? -1.0 : 1.0) * reference.recovery_altitude_m()));
      }
    }
    // Normal acceleration of the reference: cos γ + V γ̇ / g.
    const double an = std::cos(gamma.value) + v * gamma.rate / kGravity_mps2;
    if (t > plan.delay_s + kDt_s) {
      max_accel_g = std::max(max_accel_g, an);
      min_accel_g = std::min(min_accel_g, an);
    }
    last_rate = gamma.rate;
    gamma_max_seen = std::max(gamma_max_seen, gamma.value);
    gamma_min_seen = std::min(gamma_min_seen, gamma.value);
    h += v * std::sin(gamma.value) * kDt_s;
    h_peak = std::max(h_peak, h);
    if (segment >= 1) h_trough = std::min(h_trough, h);
  }
  REQUIRE(segment == 2);
  // First segment: eq. 43 from level at 257.7 m/s. The push-over from
  // 20° to -25° at 0 g (eq. 44) is slow, ωn = 0.171 rad/s, and the dive is
  // cut short by the pull-up before γ_min is quite reached.
  REQUIRE(segment_wn.size() == 3);
  CHECK(segment_wn[0] == Approx(1.156).margin(5e-4));
  CHECK(segment_wn[1] ==
        Approx(1.3 * kGravity_mps2 / (std::exp(-1.0) * v * deg_to_rad(45.0))).epsilon(1e-3));
  CHECK(rad_to_deg(gamma_max_seen) == Approx(20.0).margin(0.05));
  CHECK(rad_to_deg(gamma_min_seen) > -25.0);
  CHECK(rad_to_deg(gamma_min_seen) < -20.0);
  // Each switch comes Δh_rec (eqs. 45, 46) before the bound, within a step.
  REQUIRE(switch_altitude_ft.size() == 2);
  const double step_ft = m_to_ft(v * kDt_s);
  CHECK(switch_altitude_ft[0] == Approx(switch_expected_ft[0]).margin(step_ft));
  CHECK(switch_altitude_ft[1] == Approx(switch_expected_ft[1]).margin(step_ft));
  CHECK(25000.0 - switch_altitude_ft[0] == Approx(1339.0).margin(2.0));
  // The filtered transitions are not circular arcs: the bounds are met
  // within a fifth of Δh_rec.
  CHECK(m_to_ft(h_peak) == Approx(25000.0).margin(0.2 * 1339.0));
  CHECK(m_to_ft(h_trough) == Approx(20000.0).margin(0.2 * 694.0));
  // Eq. 43/44 with K_an = 1.3 overshoot the limits by that factor at most.
  CHECK(max_accel_g < 1.0 + 1.3 * 3.0 + 0.05);
  CHECK(min_accel_g > 1.0 - 1.3 * 1.0 - 0.05);
  CHECK(std::abs(last_rate) < 1e-3);
  WARN("ideal Table 15: peak " << m_to_ft(h_peak) << " ft, trough " << m_to_ft(h_trough)
                               << " ft, γ min " << rad_to_deg(gamma_min_seen) << "°, switches at "
                               << switch_altitude_ft[0] << " and " << switch_altitude_ft[1]
                               << " ft, a_n " << min_accel_g << " to " << max_accel_g << " g");
}

TEST_CASE("dive-and-climb segments for each sequence", "[manoeuvre]") {
  DiveClimbPlan plan = table15_plan();
  using Until = DiveClimbSegment::Until;
  plan.sequence = DiveClimbSequence::kDive;
  auto s = dive_climb_segments(plan);
  REQUIRE(s.size() == 2);
  CHECK(s[0].until == Until::kAltitudeBelow);
  CHECK(s[1].target_rad == 0.0);
  plan.sequence = DiveClimbSequence::kDiveClimb;
  s = dive_climb_segments(plan);
  REQUIRE(s.size() == 3);
  CHECK(s[0].target_rad == plan.gamma_min_rad);
  CHECK(s[1].target_rad == plan.gamma_max_rad);
  CHECK(s[2].until == Until::kEnd);
}

}  // namespace
}  // namespace f111
