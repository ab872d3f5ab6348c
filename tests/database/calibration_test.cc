// Calibration of the open database against the numbers the report prints
// (docs/database.md, "Calibration"). The trim here is a small Newton solve
// of the three level-flight equations (A3, A5, A7 with θ = α, q = 0, β = 0):
//   q̄ S CL + T sin α = n m g,   T cos α = q̄ S CD,   Cm = 0 about the cg,
// written against the accessor alone, so these tests check the committed
// files independently of the simulator's trim.
#include <fmt/format.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "f111/airframe/aero_build_up.h"
#include "f111/airframe/airframe_geometry.h"
#include "f111/atmosphere/atmosphere.h"
#include "f111/common/units.h"
#include "f111/database/aircraft_database.h"
#include "f111/fcs/gain_schedule.h"
#include "f111/fcs/gearing.h"

namespace {

using f111::AeroCoefficients;
using f111::AircraftDatabase;
using f111::FlightCondition;
using f111::LookupScratch;
using f111::SweptDatabase;

std::filesystem::path data_dir() {
  return std::filesystem::path(F111_TEST_SOURCE_DIR) / "data/database";
}

const AircraftDatabase& database(const std::string& variant) {
  static const AircraftDatabase windtunnel = AircraftDatabase::load(data_dir(), "windtunnel");
  static const AircraftDatabase flighttest = AircraftDatabase::load(data_dir(), "flighttest");
  return variant == "windtunnel" ? windtunnel : flighttest;
}

struct FlightPoint {
  double mass_kg = 30000.0;
  double sweep_deg = 26.0;
  double altitude_ft = 400.0;
  double mach = 0.7;
  double load_factor = 1.0;
  // Steady pitch rate as a multiple of g/V: n − 1 for a pull-up at the
  // bottom of the loop, n − 1/n for a level turn.
  double pitch_rate_g_per_v = 0.0;
  double weapons_drag_index = 0.0;
};

struct Trim {
  double alpha_deg = 0.0;
  double elevator_deg = 0.0;
  double throttle = 0.0;
  double thrust_N = 0.0;
  double fuel_flow_lbph = 0.0;
  double lift = 0.0;
  double drag = 0.0;
  double dynamic_pressure_Pa = 0.0;
  double tas_mps = 0.0;
  bool converged = false;
};

struct Residual {
  std::array<double, 3> r{};
  AeroCoefficients aero;
  f111::PropulsionOutput engine;
  double drag = 0.0;
  double lift = 0.0;
};

class MiniTrim {
 public:
  MiniTrim(const std::string& variant, const FlightPoint& point)
      : swept_(database(variant).prepare(point.sweep_deg)), point_(point) {
    air_ = f111::standard_atmosphere(point.altitude_ft);
    q_ = f111::dynamic_pressure_Pa(air_, point.mach);
    v_ = f111::true_airspeed_mps(air_, point.mach);
    mass_ = swept_.mass_properties(point.mass_kg);
  }

  const SweptDatabase& swept() const { return swept_; }

  // Residuals scaled to coefficients: lift, drag and pitching moment.
  Residual residual(double alpha_deg, double elevator_deg, double throttle) {
    Residual out;
    FlightCondition c;
    c.altitude_m = f111::ft_to_m(point_.altitude_ft);
    c.mach = point_.mach;
    c.alpha_rad = f111::deg_to_rad(alpha_deg);
    c.elevator_rad = f111::deg_to_rad(elevator_deg);
    c.throttle_lagged = throttle;
    swept_.evaluate(c, mass_, out.aero, scratch_);
    out.engine = swept_.propulsion(c.altitude_m, c.mach, throttle, scratch_);
    const double qs = q_ * f111::kF111WingArea_m2;
    const double q_hat_c =
        point_.pitch_rate_g_per_v * f111::kGravity_mps2 / v_ * f111::kF111MeanChord_m / (2.0 * v_);
    out.lift = out.aero.lift + out.aero.lift_q_per_rad * q_hat_c;
    out.drag = f111::drag_breakdown(out.aero, point_.weapons_drag_index).total;
    const double a = c.alpha_rad;
    out.r[0] = out.lift + out.engine.thrust_N * std::sin(a) / qs -
               point_.load_factor * point_.mass_kg * f111::kGravity_mps2 / qs;
    out.r[1] = out.engine.thrust_N * std::cos(a) / qs - out.drag;
    out.r[2] = out.aero.pitch + out.aero.pitch_q_per_rad * q_hat_c;
    return out;
  }

  // Newton with a forward-difference Jacobian; free_throttle = false holds
  // the throttle and drops the drag equation (manoeuvre envelope checks).
  Trim solve(double throttle_guess = 3.0, bool free_throttle = true) {
    double x[3] = {3.0, 0.0, throttle_guess};
    const int n = free_throttle ? 3 : 2;
    Trim t;
    for (int iteration = 0; iteration < 40; ++iteration) {
      const Residual base = residual(x[0], x[1], x[2]);
      double norm = 0.0;
      for (int i = 0; i < n; ++i) {
        norm = std::max(norm, std::abs(base.r[static_cast<std::size_t>(eq(i, free_throttle))]));
      }
      if (norm < 1e-10) {
        t.converged = true;
        break;
      }
      double j[3][3] = {};
      const double h[3] = {1e-4, 1e-4, 1e-4};
      for (int k = 0; k < n; ++k) {
        double xp[3] = {x[0], x[1], x[2]};
        xp[k] += h[k];
        const Residual plus = residual(xp[0], xp[1], xp[2]);
        for (int i = 0; i < n; ++i) {
          const auto e = static_cast<std::size_t>(eq(i, free_throttle));
          j[i][k] = (plus.r[e] - base.r[e]) / h[k];
        }
      }
      double b[3] = {};
      for (int i = 0; i < n; ++i) {
        b[i] = -base.r[static_cast<std::size_t>(eq(i, free_throttle))];
      }
      solve_linear(j, b, n);
      for (int k = 0; k < n; ++k) {
        x[k] += b[k];
      }
    }
    const Residual end = residual(x[0], x[1], x[2]);
    t.alpha_deg = x[0];
    t.elevator_deg = x[1];
    t.throttle = x[2];
    t.thrust_N = end.engine.thrust_N;
    t.fuel_flow_lbph = end.engine.fuel_flow_lbph;
    t.lift = end.lift;
    t.drag = end.drag;
    t.dynamic_pressure_Pa = q_;
    t.tas_mps = v_;
    return t;
  }

  // Drag at a given lift state (α, δe) for the thrust checks.
  double drag_N(const Trim& t) const { return t.drag * q_ * f111::kF111WingArea_m2; }
  double tas_mps() const { return v_; }

 private:
  static int eq(int i, bool free_throttle) { return free_throttle ? i : (i == 0 ? 0 : 2); }

  static void solve_linear(double a[3][3], double b[3], int n) {
    for (int col = 0; col < n; ++col) {
      int pivot = col;
      for (int row = col + 1; row < n; ++row) {
        if (std::abs(a[row][col]) > std::abs(a[pivot][col])) {
          pivot = row;
        }
      }
      for (int k = 0; k < n; ++k) {
        std::swap(a[col][k], a[pivot][k]);
      }
      std::swap(b[col], b[pivot]);
      for (int row = col + 1; row < n; ++row) {
        const double factor = a[row][col] / a[col][col];
        for (int k = col; k < n; ++k) {
          a[row][k] -= factor * a[col][k];
        }
        b[row] -= factor * b[col];
      }
    }
    for (int row = n - 1; row >= 0; --row) {
      for (int k = row + 1; k < n; ++k) {
        b[row] -= a[row][k] * b[k];
      }
      b[row] /= a[row][row];
    }
  }

  SweptDatabase swept_;
  FlightPoint point_;
  f111::AtmosphereSample air_;
  double q_ = 0.0;
  double v_ = 0.0;
  f111::MassProperties mass_;
  LookupScratch scratch_;
};

void print_row(const char* what, double target, double ours, const char* unit) {
  fmt::print("  {:<28} target {:>12.5f}  ours {:>12.5f} {}  (diff {:+.5f})\n", what, target, ours,
             unit, ours - target);
}

// The α at which the trimmed lift (Cm = 0 about the cg, δe free) is zero, by
// bisection on the trimmed lift line.
double trimmed_zero_lift_alpha(const std::string& variant, const FlightPoint& point) {
  MiniTrim trim(variant, point);
  const auto trimmed_lift = [&](double alpha_deg) {
    double low = -25.0;
    double high = 15.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (low + high);
      (trim.residual(alpha_deg, mid, 3.0).r[2] > 0.0 ? low : high) = mid;
    }
    return trim.residual(alpha_deg, 0.5 * (low + high), 3.0).aero.lift;
  };
  double low = -5.0;
  double high = 3.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (trimmed_lift(mid) < 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace

TEST_CASE("calibration consistency: Appendix E trim, wind tunnel, 30 000 kg, 26 deg, M 0.7, 400 ft",
          "[database][calibration]") {
  // Appendix E prints α = 2.35325°, δe = 0.60120°, T = 40 120.492 N at a
  // lagged throttle of 3.08215; derived: q̄ = 34 225.8 Pa, CL = 0.16728,
  // CD = 0.022921 (EQUATIONS §10.1). The generator is fitted to this trim
  // (tools/gen_database/calibration.h), so this checks that the committed
  // data are what was fitted, not that the model predicts it. Tolerances are
  // about three times the errors measured at c5875b5: α +0.0030°, δe
  // −0.018°, T −8.8 N, lever −0.0037, CL and CD to 1e-5 (issue 14).
  MiniTrim trim("windtunnel", FlightPoint{});
  const Trim t = trim.solve();
  REQUIRE(t.converged);
  fmt::print("Appendix E trim (windtunnel, 30000 kg, 26 deg, M0.7, 400 ft):\n");
  print_row("alpha (deg)", 2.35325, t.alpha_deg, "");
  print_row("elevator (deg)", 0.60120, t.elevator_deg, "");
  print_row("thrust (N)", 40120.492, t.thrust_N, "");
  print_row("lagged throttle", 3.08215, t.throttle, "");
  print_row("CL", 0.16728, t.lift, "");
  print_row("CD", 0.022921, t.drag, "");
  print_row("dynamic pressure (Pa)", 34225.8, t.dynamic_pressure_Pa, "");
  CHECK(t.dynamic_pressure_Pa == Approx(34225.8).epsilon(1e-5));
  CHECK(std::abs(t.alpha_deg - 2.35325) < 0.01);
  CHECK(std::abs(t.elevator_deg - 0.60120) < 0.05);
  CHECK(std::abs(t.thrust_N - 40120.492) < 30.0);
  CHECK(std::abs(t.throttle - 3.08215) < 0.012);
  CHECK(t.lift == Approx(0.16728).epsilon(1e-3));
  CHECK(t.drag == Approx(0.022921).epsilon(2e-3));
}

TEST_CASE("predictive: Appendix E end states as near-trims", "[database][calibration]") {
  // Not fitted: the generator sees only the Appendix E trim at 400 ft, so
  // this predicts the report's two end states from the database alone.
  // Manoeuvre 1 ends wings-level (φ 0.5°) at 395.8 ft, V 237.746 m/s;
  // manoeuvre 2 at 240?.8 ft (one digit illegible; 2395.8 ft is used, 5 to
  // 14 ft lower than printed moves α by under 0.001°), V 237.748 m/s. Both
  // are close to level trims (docs/fidelity.md). Measured at c5875b5: α
  // +0.026° / +0.024°, δe −0.041° / +0.032°, T −538 N / −85 N (the report's
  // first end still carries 538 N of the turn's thrust: not a trim), lever
  // +0.010 / +0.069. Bounds from physics: 0.1° of α is 4 % of the trim lift,
  // 0.2° of δe the pitch trim's resolution, 3 % of thrust the first end's
  // distance from a trim, 0.1 of lever 800 N on our deck. Mass: 30 000 kg less the fuel burnt; the
  // burn is estimated from our own fuel flow (a 100 kg error moves α by
  // only 0.01°).
  struct End {
    const char* name;
    double altitude_ft, tas_mps, elapsed_s, alpha_deg, elevator_deg, thrust_N, throttle;
  };
  const End ends[] = {
      {"manoeuvre 1 end", 395.8, 237.746, 29.9833, 2.32650, 0.62699, 40656.422, 3.06828},
      {"manoeuvre 2 end", 2395.8, 237.748, 79.9667, 2.45942, 0.51638, 38030.055, 3.05732}};
  MiniTrim start("windtunnel", FlightPoint{});
  const Trim t0 = start.solve();
  for (const End& e : ends) {
    const f111::AtmosphereSample air = f111::standard_atmosphere(e.altitude_ft);
    FlightPoint p;
    p.altitude_ft = e.altitude_ft;
    p.mach = f111::mach_number(air, e.tas_mps);
    p.mass_kg = 30000.0 - t0.fuel_flow_lbph / f111::kPoundsPerHourPerKgPerSecond * e.elapsed_s;
    MiniTrim trim("windtunnel", p);
    const Trim t = trim.solve();
    REQUIRE(t.converged);
    fmt::print("Appendix E {} (windtunnel, {:.0f} kg, M{:.4f}, {:.1f} ft):\n", e.name, p.mass_kg,
               p.mach, e.altitude_ft);
    print_row("alpha (deg)", e.alpha_deg, t.alpha_deg, "");
    print_row("elevator (deg)", e.elevator_deg, t.elevator_deg, "");
    print_row("thrust (N)", e.thrust_N, t.thrust_N, "");
    print_row("throttle", e.throttle, t.throttle, "");
    CHECK(std::abs(t.alpha_deg - e.alpha_deg) < 0.1);
    CHECK(std::abs(t.elevator_deg - e.elevator_deg) < 0.2);
    CHECK(std::abs(t.thrust_N - e.thrust_N) < 0.03 * e.thrust_N);
    CHECK(std::abs(t.throttle - e.throttle) < 0.1);
  }
}

TEST_CASE(
    "calibration consistency: Table 13 trim, flight test, 25 000 kg, 26 deg, M 0.6, 10 000 ft",
    "[database][calibration]") {
  // Table 13: α_trim = 3.3°; eq. 21 uses α_zl = −0.6°, and α_ref = 9.9°
  // gives a steady 2.7 g, i.e. the trimmed lift line through (−0.6°, 0).
  // The generator is fitted to α_trim and α_zl: tolerances about three
  // times the errors measured at c5875b5 (+0.0018°, +0.0039°). The 2.7 g
  // turn is predictive: eq. 21 is a straight lift line, which the report
  // calls an approximation, so it is bounded by 0.6° (0.25 g of lift).
  FlightPoint p;
  p.mass_kg = 25000.0;
  p.mach = 0.6;
  p.altitude_ft = 10000.0;
  MiniTrim trim("flighttest", p);
  const Trim t = trim.solve();
  REQUIRE(t.converged);
  const double zero_lift = trimmed_zero_lift_alpha("flighttest", p);
  fmt::print("Table 13 trim (flighttest, 25000 kg, 26 deg, M0.6, 10000 ft):\n");
  print_row("alpha (deg)", 3.3, t.alpha_deg, "");
  print_row("trimmed zero-lift alpha (deg)", -0.6, zero_lift, "");
  fmt::print("  elevator {:.3f} deg, throttle {:.3f}, thrust {:.0f} N\n", t.elevator_deg,
             t.throttle, t.thrust_N);
  CHECK(std::abs(t.alpha_deg - 3.3) < 0.006);
  CHECK(std::abs(zero_lift - -0.6) < 0.012);

  // Eq. 21 at 9.9°: the load factor of a steady turn at the trim speed.
  FlightPoint turn = p;
  turn.load_factor = 2.7;
  turn.pitch_rate_g_per_v = 2.7 - 1.0 / 2.7;
  MiniTrim turning("flighttest", turn);
  const Trim tt = turning.solve(3.0, false);
  REQUIRE(tt.converged);
  print_row("alpha for 2.7 g turn (deg)", 9.9, tt.alpha_deg, "");
  CHECK(std::abs(tt.alpha_deg - 9.9) < 0.6);
}

TEST_CASE("Envelope: 4 g pull-ups and level turns at M 0.8 low level", "[database][calibration]") {
  // Tables 11, 12, 16 and 19: 4 g at M 0.8, 200–1000 ft, Λ 35–45°. The lift
  // must stay below CLmax and the stabilator inside −25..+15°.
  for (const char* variant : {"windtunnel", "flighttest"}) {
    for (const double sweep : {35.0, 45.0}) {
      for (const double mass : {25000.0, 30000.0}) {
        for (const bool turn : {false, true}) {
          FlightPoint p;
          p.mass_kg = mass;
          p.sweep_deg = sweep;
          p.altitude_ft = 1000.0;
          p.mach = 0.8;
          p.load_factor = 4.0;
          p.pitch_rate_g_per_v = turn ? 4.0 - 0.25 : 3.0;
          MiniTrim trim(variant, p);
          const Trim t = trim.solve(15.0, false);
          REQUIRE(t.converged);
          // CLmax at this sweep and Mach (δe of the manoeuvre, 0.5° steps).
          double cl_max = 0.0;
          for (double a = 0.0; a <= 25.0; a += 0.5) {
            cl_max = std::max(cl_max, trim.residual(a, t.elevator_deg, 15.0).aero.lift);
          }
          fmt::print(
              "  {} {:>10} sweep {:.0f} mass {:.0f}: alpha {:.2f} deg, elevator {:.2f} deg, "
              "CL {:.3f} (CLmax {:.3f})\n",
              turn ? "4 g turn   " : "4 g pull-up", variant, sweep, mass, t.alpha_deg,
              t.elevator_deg, t.lift, cl_max);
          CHECK(t.lift < 0.85 * cl_max);
          CHECK(t.elevator_deg > -20.0);
          CHECK(t.elevator_deg < 10.0);
        }
      }
    }
  }
}

TEST_CASE("Envelope: the Table 19 case study's 4 g pull-ups at 200 ft, sweep 45 deg",
          "[database][calibration]") {
  // 60 000 and 80 000 lb at 480, 540 and 600 kn (M 0.727, 0.817, 0.908).
  for (const char* variant : {"windtunnel", "flighttest"}) {
    for (const double mass_lb : {60000.0, 80000.0}) {
      for (const double knots : {480.0, 540.0, 600.0}) {
        const f111::AtmosphereSample air = f111::standard_atmosphere(200.0);
        FlightPoint p;
        p.mass_kg = f111::lb_to_kg(mass_lb);
        p.sweep_deg = 45.0;
        p.altitude_ft = 200.0;
        p.mach = f111::mach_number(air, f111::kn_to_mps(knots));
        p.load_factor = 4.0;
        p.pitch_rate_g_per_v = 3.0;
        MiniTrim trim(variant, p);
        const Trim t = trim.solve(15.0, false);
        REQUIRE(t.converged);
        double cl_max = 0.0;
        for (double a = 0.0; a <= 25.0; a += 0.5) {
          cl_max = std::max(cl_max, trim.residual(a, t.elevator_deg, 15.0).aero.lift);
        }
        fmt::print(
            "  Table 19 {:>10} {:.0f} lb {:.0f} kn (M{:.3f}): alpha {:.2f} deg, elevator "
            "{:.2f} deg, CL {:.3f} (CLmax {:.3f})\n",
            variant, mass_lb, knots, p.mach, t.alpha_deg, t.elevator_deg, t.lift, cl_max);
        CHECK(t.lift < 0.9 * cl_max);
        CHECK(t.elevator_deg > -20.0);
      }
    }
  }
}

TEST_CASE("Envelope: Table 9 acceleration possible, idle deceleration not followed",
          "[database][calibration]") {
  // Table 9: flight test, 25 000 kg, Λ 45°, M 0.8, 25 000 ft, ±10 % of
  // V_trim = 247.6 m/s over 17 s each way: ±1.459 m/s².
  const double ramp = 0.10 * 247.6 / 17.0;
  for (const double mach : {0.8, 0.84, 0.88}) {
    FlightPoint p;
    p.mass_kg = 25000.0;
    p.sweep_deg = 45.0;
    p.altitude_ft = 25000.0;
    p.mach = mach;
    MiniTrim trim("flighttest", p);
    const Trim t = trim.solve(5.0, false);  // 1 g lift and pitch balance
    REQUIRE(t.converged);
    const double drag = trim.drag_N(t);
    const f111::SweptDatabase& swept = trim.swept();
    LookupScratch scratch;
    const double h = f111::ft_to_m(25000.0);
    const double max_ab = swept.propulsion(h, mach, 15.0, scratch).thrust_N;
    const double idle = swept.propulsion(h, mach, 1.0, scratch).thrust_N;
    const double accel = (max_ab - drag) / p.mass_kg;
    const double decel = (drag - idle) / p.mass_kg;
    fmt::print(
        "  Table 9 M{:.2f}: drag {:.0f} N, max AB {:.0f} N, idle {:.0f} N: "
        "accel {:.2f} m/s^2, idle decel {:.2f} m/s^2 (ramp {:.3f})\n",
        mach, drag, max_ab, idle, accel, decel, ramp);
    CHECK(accel > ramp);
    CHECK(decel < ramp);
  }
}

TEST_CASE("Envelope: constant-speed climbs of Tables 14-16 have excess thrust",
          "[database][calibration]") {
  struct Climb {
    const char* table;
    double mass_kg, sweep_deg, altitude_ft;
  };
  const Climb climbs[] = {
      {"Table 14", 30000.0, 50.0, 1000.0},  {"Table 14", 30000.0, 50.0, 5000.0},
      {"Table 15", 25000.0, 45.0, 15000.0}, {"Table 15", 25000.0, 45.0, 25000.0},
      {"Table 16", 30000.0, 45.0, 400.0},   {"Table 16", 30000.0, 45.0, 5000.0}};
  for (const Climb& c : climbs) {
    FlightPoint p;
    p.mass_kg = c.mass_kg;
    p.sweep_deg = c.sweep_deg;
    p.altitude_ft = c.altitude_ft;
    p.mach = 0.8;
    MiniTrim trim("flighttest", p);
    const Trim t = trim.solve(15.0, false);
    REQUIRE(t.converged);
    LookupScratch scratch;
    const double thrust =
        trim.swept().propulsion(f111::ft_to_m(c.altitude_ft), 0.8, 15.0, scratch).thrust_N;
    const double excess = (thrust - trim.drag_N(t)) / (c.mass_kg * f111::kGravity_mps2);
    fmt::print(
        "  {} {:.0f} kg sweep {:.0f} at {:.0f} ft: sustained climb angle at max AB "
        "{:.1f} deg\n",
        c.table, c.mass_kg, c.sweep_deg, c.altitude_ft,
        f111::rad_to_deg(std::asin(std::min(1.0, excess))));
    // A 4000 ft climb at constant speed needs a sustained climb, with margin.
    CHECK(excess > std::sin(f111::deg_to_rad(10.0)));
  }
}

// Calibration consistency: the jet model is fitted to these two ratings
// (propulsion_model.h); 1e-4 is the fit's solver tolerance.
TEST_CASE("calibration consistency: static sea-level ratings of report section 2.1",
          "[database][calibration]") {
  const SweptDatabase swept = database("windtunnel").prepare(26.0);
  LookupScratch scratch;
  const double military = swept.propulsion(0.0, 0.0, 5.0, scratch).thrust_N;
  const double maximum = swept.propulsion(0.0, 0.0, 15.0, scratch).thrust_N;
  fmt::print("  static sea level: military {:.0f} lbf, max AB {:.0f} lbf\n",
             military / f111::kNewtonsPerPoundForce, maximum / f111::kNewtonsPerPoundForce);
  CHECK(military == Approx(f111::lbf_to_N(17700.0)).epsilon(1e-4));
  CHECK(maximum == Approx(f111::lbf_to_N(34100.0)).epsilon(1e-4));
}

// §2.2.3: full lateral stick demands 160 deg/s (C6) with 8 deg of direct
// differential stabilator (C7) and 45 deg of spoiler forward of 45 deg (C8).
// The roll CAS has no integrator and every element in its path has unit DC
// gain (lag, notches, damper servo, actuator, inverse model), so in a steady
// roll δa = u8 + |Gr| (160 − |p|). With β = r = 0 the rolling-moment balance
// Clδa(δa) δa + Dlδs + Clp p b/2V = 0 then fixes |p|; solved by bisection
// (the moment falls as |p| rises and the error closes).
double steady_full_stick_roll_degps(const MiniTrim& mini, const Trim& t, const FlightPoint& point) {
  const double altitude_ft = point.altitude_ft;
  const double mach = point.mach;
  const f111::MassProperties mass = mini.swept().mass_properties(point.mass_kg);
  const double gain = std::abs(f111::roll_gain(mach, f111::ft_to_m(altitude_ft)));
  const double demand = f111::roll_rate_demand_degps(1.0);
  const double direct = f111::aileron_demand_deg(1.0);
  FlightCondition c;
  c.altitude_m = f111::ft_to_m(altitude_ft);
  c.mach = mach;
  c.alpha_rad = f111::deg_to_rad(t.alpha_deg);
  c.elevator_rad = f111::deg_to_rad(t.elevator_deg);
  c.spoiler_rad =
      mini.swept().spoilers_active() ? f111::deg_to_rad(f111::spoiler_demand_deg(1.0)) : 0.0;
  LookupScratch scratch;
  const auto excess_rate = [&](double roll_degps) {
    c.aileron_rad = f111::deg_to_rad(direct + gain * (demand - roll_degps));
    AeroCoefficients a;
    mini.swept().evaluate(c, mass, a, scratch);
    const double control = a.roll_aileron_per_rad * c.aileron_rad + a.roll_spoiler;
    const double balance_hat = -control / a.roll_p_per_rad;  // p b / 2V, left roll < 0
    return roll_degps -
           f111::rad_to_deg(std::abs(balance_hat) * 2.0 * t.tas_mps / f111::kF111WingSpan_m);
  };
  double low = 0.0;
  double high = 400.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (excess_rate(mid) < 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

TEST_CASE("Roll authority: full lateral stick reaches the 160 deg/s demand within 20 %",
          "[database][calibration]") {
  // The four conditions of the aircraft model's roll test; 16 deg (wings
  // fully spread, the largest roll damping) is printed for information.
  struct RollPoint {
    double sweep_deg;
    double mach;
    double altitude_ft;
    bool asserted;
  };
  for (const RollPoint r : {RollPoint{16.0, 0.6, 1000.0, false}, RollPoint{26.0, 0.7, 400.0, true},
                            RollPoint{35.0, 0.8, 5000.0, true}, RollPoint{45.0, 0.8, 1000.0, true},
                            RollPoint{55.0, 0.8, 10000.0, true}}) {
    FlightPoint point;
    point.mass_kg = 25000.0;
    point.sweep_deg = r.sweep_deg;
    point.altitude_ft = r.altitude_ft;
    point.mach = r.mach;
    MiniTrim mini("flighttest", point);
    const Trim t = mini.solve();
    REQUIRE(t.converged);
    const double roll = steady_full_stick_roll_degps(mini, t, point);
    fmt::print(
        "  steady full-stick roll (flight test, 25 000 kg) at {:g} deg M{:.1f} {:g} ft: "
        "{:.1f} deg/s (demand 160){}\n",
        r.sweep_deg, r.mach, r.altitude_ft, roll, r.asserted ? "" : ", for information");
    if (r.asserted) {
      CHECK(roll == Approx(160.0).epsilon(0.2));
    }
  }
}
