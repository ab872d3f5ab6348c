// linearize, identify_modes, select_states and the flying qualities, each
// checked against an independent computation (docs/linearize.md).
#include "f111/aircraft/linearize.h"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>

#include "f111/aircraft/state_vector.h"
#include "f111/common/units.h"
#include "f111/trim/trim.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

using test::make_model;
using test::trimmed;

Eigen::Index index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  REQUIRE(it != names.end());
  return static_cast<Eigen::Index>(it - names.begin());
}

// The linear model's state vector of an aircraft state: its retained
// states in order, less the reference.
Eigen::VectorXd deviation(const LinearModel& linear, const AircraftState& x,
                          const AircraftState& x0) {
  const AircraftStateVector d = pack(x) - pack(x0);
  Eigen::VectorXd out(static_cast<Eigen::Index>(linear.state_names.size()));
  for (std::size_t i = 0; i < kAircraftStateCount; ++i) {
    const auto it = std::find(linear.state_names.begin(), linear.state_names.end(), state_name(i));
    if (it != linear.state_names.end()) {
      out[it - linear.state_names.begin()] = d[static_cast<Eigen::Index>(i)];
    }
  }
  return out;
}

TEST_CASE("a small stick step: the nonlinear and the linear model agree over the first seconds") {
  const AircraftModel model = make_model("windtunnel", 26.0, 0.0, /*burn_fuel=*/false);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 10000.0);
  const LinearModel linear = linearize(model, trim.state, trim.inputs);
  constexpr double kStep = -0.01;  // 1 % aft stick
  constexpr double kDt = 1.0 / 60.0;
  PilotInputs stepped = trim.inputs;
  stepped.stick_lon += kStep;
  Eigen::VectorXd du = Eigen::VectorXd::Zero(4);
  du[0] = kStep;
  AircraftScratch scratch;
  AircraftState x = trim.state;
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(linear.a.rows());
  auto f = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
    return linear.a * z + linear.b * du;
  };
  const Eigen::Index alpha = index_of(linear.state_names, "alpha_rad");
  const Eigen::Index q = index_of(linear.state_names, "q_radps");
  double peak_q = 0.0, worst_q = 0.0, peak_alpha = 0.0, worst_alpha = 0.0, worst_an = 0.0,
         peak_an = 0.0;
  for (int step = 0; step < 3 * 60; ++step) {
    x = rk4_step(model, x, stepped, kDt, scratch);
    const Eigen::VectorXd k1 = f(dx), k2 = f(dx + 0.5 * kDt * k1), k3 = f(dx + 0.5 * kDt * k2),
                          k4 = f(dx + kDt * k3);
    dx += kDt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const Eigen::VectorXd nonlinear = deviation(linear, x, trim.state);
    AircraftDerivative derivative;
    evaluate(model, x, stepped, scratch, derivative);
    const double an_nonlinear =
        path_load_factor_g(derivative.outputs) - path_load_factor_g(trim.outputs);
    const double an_linear = (linear.c * dx + linear.d * du)[0];
    peak_q = std::max(peak_q, std::abs(nonlinear[q]));
    worst_q = std::max(worst_q, std::abs(nonlinear[q] - dx[q]));
    peak_alpha = std::max(peak_alpha, std::abs(nonlinear[alpha]));
    worst_alpha = std::max(worst_alpha, std::abs(nonlinear[alpha] - dx[alpha]));
    peak_an = std::max(peak_an, std::abs(an_nonlinear));
    worst_an = std::max(worst_an, std::abs(an_nonlinear - an_linear));
  }
  INFO("peak q " << peak_q << " rad/s (error " << worst_q << "), peak alpha " << peak_alpha
                 << " rad (error " << worst_alpha << "), peak an " << peak_an << " g (error "
                 << worst_an << ")");
  REQUIRE(peak_q > 1e-3);  // the step did something
  // A 1 % step: second-order terms are about 1 % of the response.
  CHECK(worst_q < 0.02 * peak_q);
  CHECK(worst_alpha < 0.02 * peak_alpha);
  CHECK(worst_an < 0.02 * peak_an);
}

TEST_CASE("the named modes are eigenvalues of the printed A, and match identify_modes") {
  const AircraftModel model = make_model("flighttest", 26.0);
  const TrimSummary trim = trimmed(model, 22600.0, 0.6, 1000.0);
  const LinearModel full = linearize(model, trim.state, trim.inputs);
  for (StateSet set :
       {StateSet::kFull, StateSet::kRigidBody, StateSet::kLongitudinal, StateSet::kLateral}) {
    const LinearModel printed = select_states(full, set);
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(printed.a, false);
    for (const ModeSummary& m : summarize_modes(identify_modes(printed))) {
      if (!m.found) {
        continue;
      }
      double nearest = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i) {
        nearest = std::min(nearest, std::abs(solver.eigenvalues()[i] - m.eigenvalue));
      }
      INFO(to_string(set) << " " << m.name);
      CHECK(nearest < 1e-9 * std::max(1.0, std::abs(m.eigenvalue)));
    }
  }
  // The rigid-body set is today's bare airframe: the same modes, bit for bit.
  const AircraftModes today = identify_modes(bare_airframe(full));
  const AircraftModes printed = identify_modes(select_states(full, StateSet::kRigidBody));
  CHECK(printed.short_period.eigenvalue == today.short_period.eigenvalue);
  CHECK(printed.dutch_roll.eigenvalue == today.dutch_roll.eigenvalue);
  CHECK(printed.roll.eigenvalue == today.roll.eigenvalue);
  CHECK(printed.spiral.eigenvalue == today.spiral.eigenvalue);
  CHECK(printed.phugoid.eigenvalue == today.phugoid.eigenvalue);
  // Longitudinal and lateral blocks each find their own modes only.
  const AircraftModes lon = identify_modes(select_states(full, StateSet::kLongitudinal));
  CHECK(lon.short_period.found);
  CHECK(lon.phugoid.found);
  CHECK_FALSE(lon.dutch_roll.found);
  const AircraftModes lat = identify_modes(select_states(full, StateSet::kLateral));
  CHECK(lat.dutch_roll.found);
  CHECK(lat.roll.found);
  CHECK(lat.spiral.found);
  CHECK_FALSE(lat.short_period.found);
}

TEST_CASE("bare-airframe inputs are the actuator columns of the full A, per radian") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 10000.0);
  const LinearModel full = linearize(model, trim.state, trim.inputs);
  const LinearModel bare = select_states(full, StateSet::kRigidBody);
  REQUIRE(bare.input_names.front() == "elevator_rad");
  // Independent: the pitch acceleration of a 1 mrad elevator change.
  AircraftScratch scratch;
  AircraftState plus = trim.state;
  AircraftState minus = trim.state;
  const double h_rad = 1e-4;
  plus.fcs.x24 += rad_to_deg(h_rad) / 20.0;  // δe = 20 x24 degrees (D1)
  minus.fcs.x24 -= rad_to_deg(h_rad) / 20.0;
  const double q_dot_per_rad = (derivatives(model, plus, trim.inputs, scratch).airframe.q_radps -
                                derivatives(model, minus, trim.inputs, scratch).airframe.q_radps) /
                               (2.0 * h_rad);
  CHECK(bare.b(index_of(bare.state_names, "q_radps"), 0) == Approx(q_dot_per_rad).epsilon(1e-4));
  REQUIRE(bare.output_names.front() == "an_g");
  CHECK(bare.c.rows() == 8);
  CHECK(bare.c(0, index_of(bare.state_names, "alpha_rad")) > 5.0);  // n/α, g per rad
}

Mode mode_of(double wn, double zeta) {
  Mode m;
  m.found = true;
  m.natural_frequency_radps = wn;
  m.damping_ratio = zeta;
  m.eigenvalue = {-zeta * wn, wn * std::sqrt(std::max(0.0, 1.0 - zeta * zeta))};
  return m;
}

Mode real_mode(double lambda) {
  Mode m;
  m.found = true;
  m.eigenvalue = {lambda, 0.0};
  m.natural_frequency_radps = std::abs(lambda);
  m.damping_ratio = lambda < 0.0 ? 1.0 : -1.0;
  return m;
}

int level_of(const FlyingQualities& q, const std::string& criterion) {
  for (const FlyingQualityCheck& c : q.checks) {
    if (c.criterion == criterion) {
      return c.level;
    }
  }
  FAIL("no criterion " << criterion);
  return -1;
}

TEST_CASE("MIL-F-8785C Class IV levels at the table limits") {
  AircraftModes modes;
  modes.short_period = mode_of(3.0, 0.5);
  modes.phugoid = mode_of(0.07, 0.03);
  modes.dutch_roll = mode_of(2.0, 0.1);
  modes.roll = real_mode(-1.0 / 1.2);              // τr 1.2 s
  modes.spiral = real_mode(std::log(2.0) / 10.0);  // doubles in 10 s
  const FlyingQualities a = assess_flying_qualities(modes, 20.0, FlightPhaseCategory::kA);
  CHECK(a.cap_per_g_s2 == Approx(9.0 / 20.0));
  CHECK(level_of(a, "control_anticipation_parameter") == 1);  // 0.28..3.6
  CHECK(level_of(a, "short_period_damping") == 1);            // Table IV 0.35..1.30
  CHECK(level_of(a, "phugoid_damping") == 2);                 // 0.04 > ζ >= 0
  CHECK(level_of(a, "dutch_roll_damping") == 2);              // Table VI, ζ < 0.19
  CHECK(level_of(a, "roll_time_constant") == 2);              // Table IX: 1.0 < τ <= 1.4
  CHECK(level_of(a, "spiral_time_to_double") == 2);           // Table VIII: 8 <= T2 < 12
  const FlyingQualities b = assess_flying_qualities(modes, 20.0, FlightPhaseCategory::kB);
  CHECK(level_of(b, "dutch_roll_damping") == 1);  // Category B: ζ >= 0.08, ζωn >= 0.15
  CHECK(level_of(b, "roll_time_constant") == 1);  // Category B: τ <= 1.4
  modes.short_period = mode_of(3.0, 0.1);
  CHECK(level_of(assess_flying_qualities(modes, 20.0, FlightPhaseCategory::kC),
                 "short_period_damping") == 4);  // below Level 3's 0.15
}

}  // namespace
}  // namespace f111
