// linearize, identify_modes, select_states and the flying qualities, each
// checked against an independent computation (docs/linearize.md).
#include "f111/aircraft/linearize.h"

#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "f111/aircraft/state_vector.h"
#include "f111/common/data_path.h"
#include "f111/common/units.h"
#include "f111/database/table_io.h"
#include "f111/trim/trim.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

using test::make_model;
using test::trimmed;
constexpr double kPi = std::numbers::pi;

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

// One input stepped through both models from the trim: for each named
// state, the peak of the nonlinear deviation and the worst linear error.
struct StepResponse {
  std::map<std::string, double> peak, error, linear_peak;
};

StepResponse step_both(const AircraftModel& model, const TrimSummary& trim,
                       const LinearModel& linear, int input, double step, double seconds,
                       const std::vector<std::string>& watched) {
  constexpr double kDt = 1.0 / 60.0;
  PilotInputs stepped = trim.inputs;
  double* const fields[] = {&stepped.stick_lon, &stepped.stick_lat, &stepped.pedal,
                            &stepped.throttle_lever};
  *fields[input] += step;  // written from PilotInputs' own fields, not linearize's mapping
  Eigen::VectorXd du = Eigen::VectorXd::Zero(4);
  du[input] = step;
  AircraftScratch scratch;
  AircraftState x = trim.state;
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(linear.a.rows());
  auto f = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
    return linear.a * z + linear.b * du;
  };
  StepResponse r;
  for (int k = 0; k < static_cast<int>(seconds * 60.0); ++k) {
    x = rk4_step(model, x, stepped, kDt, scratch);
    const Eigen::VectorXd k1 = f(dx), k2 = f(dx + 0.5 * kDt * k1), k3 = f(dx + 0.5 * kDt * k2),
                          k4 = f(dx + kDt * k3);
    dx += kDt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const Eigen::VectorXd nonlinear = deviation(linear, x, trim.state);
    for (const std::string& name : watched) {
      const Eigen::Index i = index_of(linear.state_names, name);
      r.peak[name] = std::max(r.peak[name], std::abs(nonlinear[i]));
      r.linear_peak[name] = std::max(r.linear_peak[name], std::abs(dx[i]));
      r.error[name] = std::max(r.error[name], std::abs(nonlinear[i] - dx[i]));
    }
  }
  return r;
}

TEST_CASE(
    "lateral, pedal and throttle steps: B's columns drive the states the nonlinear model moves") {
  const AircraftModel model = make_model("windtunnel", 26.0, 0.0, /*burn_fuel=*/false);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 10000.0);
  const LinearModel linear = linearize(model, trim.state, trim.inputs);
  REQUIRE(linear.input_names ==
          std::vector<std::string>{"stick_lon", "stick_lat", "pedal", "throttle_lever"});
  const std::vector<std::string> lateral = {"p_radps", "r_radps", "beta_rad", "phi_rad"};
  const std::vector<std::string> longitudinal = {"alpha_rad", "q_radps", "tas_mps", "theta_rad"};
  std::vector<std::string> all = lateral;
  all.insert(all.end(), longitudinal.begin(), longitudinal.end());
  struct Case {
    const char* name;
    int input;
    double step;
    double seconds;
    const std::vector<std::string>& driven;
    const std::vector<std::string>& untouched;
  };
  // Steps small enough that second-order terms stay ~1 % of the response:
  // 1 % of the pedal travel (±1) and 0.2 of the 1..15 throttle lever, but
  // only 0.01 % of the lateral stick, whose roll-rate demand is quadratic
  // about neutral (eq. C3, zero slope): the linear model sees only the
  // aileron feed (C4), and the quadratic term's share of the response grows
  // with the step (measured: 40 % at a 1 % step).
  const Case cases[] = {{"stick_lat", 1, 1e-4, 3.0, lateral, longitudinal},
                        {"pedal", 2, 0.01, 3.0, lateral, longitudinal},
                        {"throttle_lever", 3, 0.2, 5.0, longitudinal, lateral}};
  std::map<std::string, StepResponse> responses;
  for (const Case& c : cases) {
    const StepResponse r = step_both(model, trim, linear, c.input, c.step, c.seconds, all);
    responses[c.name] = r;
    for (const std::string& s : c.driven) {
      INFO(c.name << " step, " << s << ": nonlinear peak " << r.peak.at(s) << ", linear error "
                  << r.error.at(s));
      CHECK(r.error.at(s) < 0.03 * r.peak.at(s));
    }
    // A symmetric trim decouples the blocks: the inputs of one block leave
    // the other's states at rest in the linear model, and the nonlinear one
    // moves them only at second order.
    double driven_scale = 0.0;
    for (const std::string& s : c.driven) {
      driven_scale = std::max(driven_scale, r.peak.at(s));
    }
    for (const std::string& s : c.untouched) {
      INFO(c.name << " step must not drive " << s << " (linear " << r.linear_peak.at(s)
                  << ", nonlinear " << r.peak.at(s) << ")");
      CHECK(r.linear_peak.at(s) < 1e-6 * driven_scale);
      CHECK(r.peak.at(s) < 0.03 * driven_scale);
    }
  }
  // Lateral stick rolls the aircraft, pedal yaws it: the first's roll rate
  // dominates its yaw rate; the pedal moves sideslip more than the stick
  // does per roll rate.
  const StepResponse& stick = responses.at("stick_lat");
  const StepResponse& pedal = responses.at("pedal");
  REQUIRE(stick.peak.at("p_radps") > 1e-6);
  REQUIRE(pedal.peak.at("beta_rad") > 1e-5);
  CHECK(stick.peak.at("p_radps") > 3.0 * stick.peak.at("r_radps"));
  CHECK(pedal.peak.at("beta_rad") / pedal.peak.at("p_radps") >
        3.0 * stick.peak.at("beta_rad") / stick.peak.at("p_radps"));
  CHECK(responses.at("throttle_lever").peak.at("tas_mps") > 0.05);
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
  // The rigid-body set is the full A's rigid-body block, read here by name,
  // with the actuator columns as its inputs (surface = 20 x degrees, D1).
  const LinearModel rigid = select_states(full, StateSet::kRigidBody);
  const std::vector<std::string> rigid_states = {"alpha_rad", "beta_rad",  "tas_mps",
                                                 "p_radps",   "q_radps",   "r_radps",
                                                 "phi_rad",   "theta_rad", "altitude_m"};
  REQUIRE(rigid.state_names == rigid_states);
  const std::pair<const char*, double> actuators[] = {{"x24", 180.0 / kPi / 20.0},
                                                      {"x36", 180.0 / kPi / 20.0},
                                                      {"x49", 180.0 / kPi / 20.0},
                                                      {"x50", 180.0 / kPi / 20.0},
                                                      {"x51", 1.0}};
  for (std::size_t r = 0; r < rigid_states.size(); ++r) {
    const Eigen::Index fr = index_of(full.state_names, rigid_states[r]);
    for (std::size_t c = 0; c < rigid_states.size(); ++c) {
      CHECK(rigid.a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) ==
            full.a(fr, index_of(full.state_names, rigid_states[c])));
    }
    for (std::size_t k = 0; k < std::size(actuators); ++k) {
      INFO(rigid_states[r] << " by " << actuators[k].first);
      CHECK(rigid.b(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) ==
            Approx(full.a(fr, index_of(full.state_names, actuators[k].first)) * actuators[k].second)
                .epsilon(1e-14));
    }
  }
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

TEST_CASE(
    "identify_modes names the Dutch roll by sideslip and yaw rate, not a roll–spiral oscillation") {
  // A lateral model with two oscillations: a Dutch roll in (β, r) coupled to
  // a yaw-damper lag x48, which takes a third of its participation from β,
  // and a coupled roll–spiral oscillation in (p, φ), half of it in p.
  LinearModel m;
  m.state_names = {"beta_rad", "p_radps", "r_radps", "phi_rad", "x48"};
  m.a = Eigen::MatrixXd::Zero(5, 5);
  enum { kBeta, kP, kR, kPhi, kLag };
  m.a(kBeta, kBeta) = -0.2;
  m.a(kBeta, kR) = -1.0;
  m.a(kR, kBeta) = 4.0;
  m.a(kR, kR) = -0.3;
  m.a(kR, kLag) = -1.0;
  m.a(kLag, kR) = 3.0;
  m.a(kLag, kLag) = -2.0;
  m.a(kP, kP) = -0.5;
  m.a(kP, kPhi) = -2.0;
  m.a(kPhi, kP) = 1.0;
  // Independent: the oscillatory root of the (β, r, x48) block alone.
  Eigen::Matrix3d yaw_block;
  yaw_block << m.a(kBeta, kBeta), m.a(kBeta, kR), m.a(kBeta, kLag), m.a(kR, kBeta), m.a(kR, kR),
      m.a(kR, kLag), m.a(kLag, kBeta), m.a(kLag, kR), m.a(kLag, kLag);
  std::complex<double> dutch_roll;
  const Eigen::EigenSolver<Eigen::Matrix3d> yaw(yaw_block, false);
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (yaw.eigenvalues()[i].imag() > 0.0) {
      dutch_roll = yaw.eigenvalues()[i];
    }
  }
  REQUIRE(dutch_roll.imag() > 1.0);
  const AircraftModes modes = identify_modes(m);
  REQUIRE(modes.dutch_roll.found);
  CHECK(std::abs(modes.dutch_roll.eigenvalue - dutch_roll) < 1e-9);
  // The roll–spiral pair (−0.25 ± 1.39j) is not the Dutch roll; with |φ/β|
  // zero in the Dutch roll's eigenvector.
  CHECK(modes.dutch_roll.roll_to_sideslip_ratio < 1e-9);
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

// The limits transcribed here, independently of the data file, from
// MIL-F-8785C as reproduced in Nelson, Flight Stability and Automatic
// Control (docs/flying_qualities.md): Class IV, categories A, B, C, levels
// 1, 2, 3. A cell the specification leaves open is absent from the file.
std::map<std::string, double> transcription() {
  std::map<std::string, double> t;
  const char* cat = "ABC";
  auto put = [&](const std::string& criterion, const char* bound, int k, int level, double v) {
    t[criterion + "_" + bound + "_cat" + cat[k] + "_level" + std::to_string(level)] = v;
  };
  const double cap_min[3][3] = {{0.28, 0.16, 0.16}, {0.085, 0.038, 0.038}, {0.16, 0.096, 0.096}};
  const double sp_zeta_min[3][3] = {{0.35, 0.25, 0.15}, {0.30, 0.20, 0.15}, {0.35, 0.25, 0.15}};
  const double sp_zeta_max[3][2] = {{1.30, 2.00}, {2.00, 2.00}, {1.30, 2.00}};
  const double dr_zeta[3] = {0.19, 0.08, 0.08};
  const double dr_zeta_omega[3] = {0.35, 0.15, 0.15};
  const double dr_omega[3] = {1.0, 0.4, 1.0};
  const double roll_max[3][3] = {{1.0, 1.4, 10.0}, {1.4, 3.0, 10.0}, {1.0, 1.4, 10.0}};
  const double spiral_min[3][3] = {{12.0, 12.0, 4.0}, {20.0, 12.0, 4.0}, {20.0, 12.0, 4.0}};
  for (int k = 0; k < 3; ++k) {
    for (int level = 1; level <= 3; ++level) {
      const int i = level - 1;
      put("cap", "min", k, level, cap_min[k][i]);
      if (level < 3) {
        put("cap", "max", k, level, level == 1 ? 3.6 : 10.0);
        put("short_period_damping", "max", k, level, sp_zeta_max[k][i]);
      }
      put("short_period_damping", "min", k, level, sp_zeta_min[k][i]);
      put("dutch_roll_damping", "min", k, level, level == 1 ? dr_zeta[k] : level == 2 ? 0.02 : 0.0);
      if (level < 3) {
        put("dutch_roll_zeta_omega", "min", k, level, level == 1 ? dr_zeta_omega[k] : 0.05);
      }
      put("dutch_roll_frequency", "min", k, level, level == 1 ? dr_omega[k] : 0.4);
      put("roll_time_constant", "max", k, level, roll_max[k][i]);
      put("spiral_time_to_double", "min", k, level, spiral_min[k][i]);
    }
  }
  // Figures 1 and 3: Class IV minimum ωsp; Category B (Figure 2) sets none.
  put("short_period_frequency", "min", 0, 1, 1.0);
  put("short_period_frequency", "min", 0, 2, 0.6);
  put("short_period_frequency", "min", 2, 1, 0.87);
  put("short_period_frequency", "min", 2, 2, 0.6);
  t["phugoid_damping_min_level1"] = 0.04;
  t["phugoid_damping_min_level2"] = 0.0;
  t["phugoid_time_to_double_min_level3"] = 55.0;
  t["dutch_roll_phi_beta_threshold"] = 20.0;
  t["dutch_roll_phi_beta_slope_level1"] = 0.014;
  t["dutch_roll_phi_beta_slope_level2"] = 0.009;
  t["dutch_roll_phi_beta_slope_level3"] = 0.005;
  return t;
}

std::filesystem::path limits_file() { return flying_quality_limits_file(default_data_dir()); }

TEST_CASE("the MIL-F-8785C limits file: every cell against an independent transcription, cited") {
  const std::map<std::string, double> expected = transcription();
  const TableSet set = load_table_set(limits_file());
  std::vector<std::string> names = set.names();
  std::vector<std::string> expected_names;
  for (const auto& [name, value] : expected) {
    expected_names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  CHECK(names == expected_names);
  for (const auto& [name, value] : expected) {
    INFO(name);
    REQUIRE(set.contains(name));
    const Table& t = set.at(name);
    CHECK(t.dimensions() == 0);
    CHECK(t.data()[0] == value);
    // Each cell cites the specification's paragraph (3.x.x...).
    CHECK_THAT(t.description(), Catch::Contains("MIL-F-8785C") && Catch::Contains(" 3."));
  }
}

// The loaded limits, read back through the assessment at each cell's edge:
// the file's values are what assess_flying_qualities applies.
TEST_CASE("MIL-F-8785C Class IV levels at the table limits") {
  const FlyingQualityLimits limits = load_flying_quality_limits(limits_file());
  AircraftModes modes;
  modes.short_period = mode_of(3.0, 0.5);
  modes.phugoid = mode_of(0.07, 0.03);
  modes.dutch_roll = mode_of(2.0, 0.1);
  modes.roll = real_mode(-1.0 / 1.2);              // τr 1.2 s
  modes.spiral = real_mode(std::log(2.0) / 10.0);  // doubles in 10 s
  const auto level = [&](FlightPhaseCategory c, const std::string& criterion) {
    return level_of(assess_flying_qualities(modes, 20.0, c, limits), criterion);
  };
  const FlyingQualities a = assess_flying_qualities(modes, 20.0, FlightPhaseCategory::kA, limits);
  CHECK(a.cap_per_g_s2 == Approx(9.0 / 20.0));
  CHECK(level_of(a, "control_anticipation_parameter") == 1);  // 0.28..3.6
  CHECK(level_of(a, "short_period_damping") == 1);            // Table IV 0.35..1.30
  CHECK(level_of(a, "phugoid_damping") == 2);                 // 0.04 > ζ >= 0
  CHECK(level_of(a, "dutch_roll_damping") == 2);              // Table VI, ζ < 0.19
  CHECK(level_of(a, "roll_time_constant") == 2);              // 1.0 < τ <= 1.4
  // Table VIII: 12 s for Levels 1 and 2, 4 s for Level 3.
  CHECK(level_of(a, "spiral_time_to_double") == 3);
  modes.spiral = real_mode(std::log(2.0) / 12.5);
  CHECK(level(FlightPhaseCategory::kA, "spiral_time_to_double") == 1);
  CHECK(level(FlightPhaseCategory::kB, "spiral_time_to_double") == 2);  // 12 <= T2 < 20
  modes.spiral = real_mode(std::log(2.0) / 3.0);
  CHECK(level(FlightPhaseCategory::kC, "spiral_time_to_double") == 4);
  CHECK(level(FlightPhaseCategory::kB, "dutch_roll_damping") == 1);  // ζ >= 0.08, ζωn >= 0.15
  CHECK(level(FlightPhaseCategory::kB, "roll_time_constant") == 1);  // Category B: τ <= 1.4
  modes.roll = real_mode(-1.0 / 2.0);
  CHECK(level(FlightPhaseCategory::kB, "roll_time_constant") == 2);  // 1.4 < τ <= 3.0
  CHECK(level(FlightPhaseCategory::kC, "roll_time_constant") == 3);  // 1.4 < τ <= 10
  // Table VI Level 3: ζ >= 0 (no ζωn minimum) with ωn >= 0.4.
  modes.dutch_roll = mode_of(1.0, 0.01);
  CHECK(level(FlightPhaseCategory::kA, "dutch_roll_damping") == 3);
  modes.dutch_roll = mode_of(0.3, 0.05);  // ωn below 0.4
  CHECK(level(FlightPhaseCategory::kA, "dutch_roll_damping") == 4);
  modes.short_period = mode_of(3.0, 0.1);
  CHECK(level(FlightPhaseCategory::kC, "short_period_damping") == 4);  // below Level 3's 0.15
}

TEST_CASE("the ωn²|φ/β| rule raises the Dutch roll's ζωn minima above 20 (rad/s)²") {
  const FlyingQualityLimits limits = load_flying_quality_limits(limits_file());
  AircraftModes modes;
  modes.dutch_roll = mode_of(2.0, 0.3);  // ζωn 0.6: Level 1 in Category A
  const auto level = [&](double phi_beta) {
    modes.dutch_roll.roll_to_sideslip_ratio = phi_beta;
    return level_of(assess_flying_qualities(modes, 20.0, FlightPhaseCategory::kA, limits),
                    "dutch_roll_damping");
  };
  CHECK(level(0.0) == 1);
  CHECK(level(5.0) == 1);   // ωn²|φ/β| = 20: no increase
  CHECK(level(10.0) == 2);  // 40: 0.35 + 0.014·20 = 0.63 > 0.6; 0.05 + 0.009·20 = 0.23
  CHECK(level(8.0) == 1);   // 32: 0.35 + 0.014·12 = 0.518 <= 0.6
  CHECK(level(30.0) == 3);  // 120: L2 0.05 + 0.009·100 = 0.95; L3 0.005·100 = 0.5 (from 0)
  CHECK(level(70.0) == 4);  // 280: L3 0.005·260 = 1.3 > 0.6
}

TEST_CASE("the Dutch roll's |φ/β| is its eigenvector's, and a limits file is read strictly") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 10000.0);
  const LinearModel lateral =
      select_states(linearize(model, trim.state, trim.inputs), StateSet::kLateral);
  const AircraftModes modes = identify_modes(lateral);
  REQUIRE(modes.dutch_roll.found);
  // Independent: (A − λI) v = 0 solved for v with β = 1.
  const Eigen::MatrixXcd shifted =
      lateral.a.cast<std::complex<double>>() -
      modes.dutch_roll.eigenvalue * Eigen::MatrixXcd::Identity(lateral.a.rows(), lateral.a.cols());
  const Eigen::Index beta = index_of(lateral.state_names, "beta_rad");
  const Eigen::Index phi = index_of(lateral.state_names, "phi_rad");
  Eigen::MatrixXcd reduced(shifted.rows(), shifted.cols() - 1);
  Eigen::Index column = 0;
  for (Eigen::Index c = 0; c < shifted.cols(); ++c) {
    if (c != beta) {
      reduced.col(column++) = shifted.col(c);
    }
  }
  const Eigen::VectorXcd rest = reduced.colPivHouseholderQr().solve(-shifted.col(beta));
  const Eigen::Index phi_in_rest = phi > beta ? phi - 1 : phi;
  CHECK(modes.dutch_roll.roll_to_sideslip_ratio ==
        Approx(std::abs(rest[phi_in_rest])).epsilon(1e-6));
  CHECK(modes.dutch_roll.roll_to_sideslip_ratio > 0.0);

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("f111_limits_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& tables) {
    const std::filesystem::path file = dir / "limits.json";
    std::ofstream(file) << R"({"format": "f111sim-tables/1", "tables": {)" << tables << "}}";
    return file;
  };
  const std::string scalars =
      R"("phugoid_damping_min_level1": {"units": "1", "axes": [], "data": [0.04]},
         "phugoid_damping_min_level2": {"units": "1", "axes": [], "data": [0]},
         "phugoid_time_to_double_min_level3": {"units": "s", "axes": [], "data": [55]},
         "dutch_roll_phi_beta_threshold": {"units": "1", "axes": [], "data": [20]},
         "dutch_roll_phi_beta_slope_level1": {"units": "s", "axes": [], "data": [0.014]},
         "dutch_roll_phi_beta_slope_level2": {"units": "s", "axes": [], "data": [0.009]},
         "dutch_roll_phi_beta_slope_level3": {"units": "s", "axes": [], "data": [0.005]})";
  CHECK(load_flying_quality_limits(write(scalars)).phugoid_time_to_double_min_s == 55.0);
  CHECK_THROWS_WITH(
      load_flying_quality_limits(write(
          scalars +
          R"(, "spiral_time_to_dubble_min_catA_level1": {"units": "s", "axes": [], "data": [12]})")),
      Catch::Contains("limits.json") && Catch::Contains("spiral_time_to_dubble_min_catA_level1"));
  CHECK_THROWS_WITH(load_flying_quality_limits(write(
                        R"("cap_min_catA_level1": {"units": "1", "axes": [], "data": [0.28]})")),
                    Catch::Contains("phugoid_damping_min_level1"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace f111
