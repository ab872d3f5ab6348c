// Physical sanity of the open database (docs/database.md, "Sanity"): the
// signs and trends any conventional aircraft must show, checked on the
// committed files over the whole grid, not at hand-picked points.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "f111/airframe/airframe_geometry.h"
#include "f111/atmosphere/atmosphere.h"
#include "f111/common/units.h"
#include "f111/database/aircraft_database.h"
#include "f111/database/table_io.h"
#include "f111/io/table_json.h"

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

const std::vector<std::string> kVariants = {"windtunnel", "flighttest"};
const std::vector<double> kSweeps = {16.0, 26.0, 35.0, 45.0, 55.0, 72.5};

FlightCondition condition(double altitude_ft, double mach, double alpha_deg,
                          double elevator_deg = 0.0) {
  FlightCondition c;
  c.altitude_m = f111::ft_to_m(altitude_ft);
  c.mach = mach;
  c.alpha_rad = f111::deg_to_rad(alpha_deg);
  c.elevator_rad = f111::deg_to_rad(elevator_deg);
  return c;
}

AeroCoefficients at(const SweptDatabase& swept, const FlightCondition& c, double mass_kg) {
  LookupScratch scratch;
  AeroCoefficients out;
  swept.evaluate(c, swept.mass_properties(mass_kg), out, scratch);
  return out;
}

double lift_slope_per_deg(const SweptDatabase& swept, double altitude_ft, double mach) {
  const double low = at(swept, condition(altitude_ft, mach, 0.0), 30000.0).lift;
  const double high = at(swept, condition(altitude_ft, mach, 3.0), 30000.0).lift;
  return (high - low) / 3.0;
}

}  // namespace

TEST_CASE("Both variants and the shared files load with strict validation", "[database][sanity]") {
  for (const std::string& variant : kVariants) {
    const f111::DatabaseFiles files = f111::database_files(data_dir(), variant);
    const f111::TableSet aero = f111::load_table_set(files.aerodynamics);
    CHECK(aero.variant() == variant);
    CHECK(aero.size() == 31);  // every parameter of Table D1
    CHECK(table_metadata(aero).at("validated_mach_max").get<double>() == 0.9);
    CHECK_NOTHROW(AircraftDatabase::load(files));
  }
}

TEST_CASE("Static stability: Cm falls with alpha about the cg of every mass",
          "[database][sanity]") {
  // −dCm/dCL (the static margin about the actual cg) between 2 % and 60 % c̄.
  for (const std::string& variant : kVariants) {
    for (const double sweep : kSweeps) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      for (const double mass : {22600.0, 30000.0, 40800.0}) {
        for (const double mach : {0.3, 0.6, 0.8, 0.9}) {
          for (const double altitude : {1000.0, 20000.0, 40000.0}) {
            const AeroCoefficients low = at(swept, condition(altitude, mach, 1.0), mass);
            const AeroCoefficients high = at(swept, condition(altitude, mach, 5.0), mass);
            const double margin = -(high.pitch - low.pitch) / (high.lift - low.lift);
            INFO(variant << " sweep " << sweep << " mass " << mass << " M " << mach << " h "
                         << altitude << " margin " << margin);
            CHECK(high.pitch < low.pitch);
            CHECK(margin > 0.02);
            CHECK(margin < 0.60);
          }
        }
      }
    }
  }
}

TEST_CASE("Directional stability, dihedral effect and damping have their signs",
          "[database][sanity]") {
  for (const std::string& variant : kVariants) {
    for (const double sweep : kSweeps) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      for (const double mach : {0.3, 0.6, 0.8, 0.9}) {
        for (const double altitude : {0.0, 20000.0, 40000.0}) {
          for (double alpha = -10.0; alpha <= 25.0; alpha += 2.5) {
            const AeroCoefficients a = at(swept, condition(altitude, mach, alpha), 30000.0);
            INFO(variant << " sweep " << sweep << " M " << mach << " h " << altitude << " alpha "
                         << alpha);
            // Damping everywhere the tables reach, including past the stall.
            CHECK(a.pitch_q_per_rad < 0.0);
            CHECK(a.roll_p_per_rad < 0.0);
            CHECK(a.yaw_r_per_rad < 0.0);
            CHECK(a.side_beta_per_rad < 0.0);
            if (alpha >= -5.0 && alpha <= 12.5) {
              CHECK(a.yaw_beta_per_rad > 0.0);
            }
            if (alpha >= 0.0 && alpha <= 15.0) {
              CHECK(a.roll_beta_per_rad < 0.0);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("Dihedral effect grows with lift and with sweep", "[database][sanity]") {
  const double altitude = 20000.0;
  for (const std::string& variant : kVariants) {
    double previous = 0.0;
    for (const double sweep : kSweeps) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      const double low = at(swept, condition(altitude, 0.6, 0.0), 30000.0).roll_beta_per_rad;
      const double high = at(swept, condition(altitude, 0.6, 8.0), 30000.0).roll_beta_per_rad;
      INFO(variant << " sweep " << sweep);
      CHECK(high < low);  // more negative with CL
      const double per_lift =
          (high - low) / (at(swept, condition(altitude, 0.6, 8.0), 30000.0).lift -
                          at(swept, condition(altitude, 0.6, 0.0), 30000.0).lift);
      CHECK(per_lift < previous);  // and more so with sweep
      previous = per_lift;
    }
  }
}

TEST_CASE("Lift slope falls with sweep and rises with Mach up to the drag rise",
          "[database][sanity]") {
  for (const std::string& variant : kVariants) {
    double previous = 1.0;
    for (const double sweep : kSweeps) {
      const double slope = lift_slope_per_deg(database(variant).prepare(sweep), 30000.0, 0.6);
      INFO(variant << " sweep " << sweep << " slope " << slope);
      CHECK(slope < previous);
      previous = slope;
    }
    for (const double sweep : {16.0, 26.0, 45.0}) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      double last = 0.0;
      for (const double mach : {0.2, 0.4, 0.6, 0.7, 0.8}) {
        const double slope = lift_slope_per_deg(swept, 40000.0, mach);
        INFO(variant << " sweep " << sweep << " M " << mach << " slope " << slope);
        CHECK(slope > last);
        last = slope;
      }
    }
  }
}

TEST_CASE("Flexibility: lift slope and stabilator power fall with dynamic pressure",
          "[database][sanity]") {
  // The altitude dependence of the tables is the static aeroelastic loss at
  // high q̄ (report Appendix D): same Mach, lower altitude, less lift per α.
  for (const std::string& variant : kVariants) {
    const SweptDatabase swept = database(variant).prepare(26.0);
    const double sea_level = lift_slope_per_deg(swept, 0.0, 0.8);
    const double high = lift_slope_per_deg(swept, 45000.0, 0.8);
    const auto elevator_power = [&](double altitude) {
      return at(swept, condition(altitude, 0.8, 2.0, 5.0), 30000.0).pitch -
             at(swept, condition(altitude, 0.8, 2.0, 0.0), 30000.0).pitch;
    };
    CHECK(sea_level < 0.97 * high);
    CHECK(sea_level > 0.75 * high);
    CHECK(elevator_power(0.0) < 0.0);
    CHECK(std::abs(elevator_power(0.0)) < 0.95 * std::abs(elevator_power(45000.0)));
  }
}

TEST_CASE("Stall: linear lift, then CLmax, then a break (not a straight line to 25 deg)",
          "[database][sanity]") {
  for (const std::string& variant : kVariants) {
    for (const double sweep : {16.0, 26.0, 35.0, 45.0}) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      for (const double mach : {0.3, 0.5}) {
        double cl_max = -1.0;
        double alpha_max = 0.0;
        for (double alpha = 0.0; alpha <= 25.0; alpha += 0.5) {
          const double cl = at(swept, condition(10000.0, mach, alpha), 30000.0).lift;
          if (cl > cl_max) {
            cl_max = cl;
            alpha_max = alpha;
          }
        }
        const double cl25 = at(swept, condition(10000.0, mach, 25.0), 30000.0).lift;
        const double slope = lift_slope_per_deg(swept, 10000.0, mach);
        const double cl6 = at(swept, condition(10000.0, mach, 6.0), 30000.0).lift;
        const double cl0 = at(swept, condition(10000.0, mach, 0.0), 30000.0).lift;
        INFO(variant << " sweep " << sweep << " M " << mach << " CLmax " << cl_max << " at "
                     << alpha_max << " CL(25) " << cl25);
        CHECK(cl_max > 0.8);
        CHECK(cl_max < 1.4);
        CHECK(alpha_max > 12.0);
        CHECK(alpha_max < 24.0);
        CHECK(cl25 < cl_max - 0.05);
        CHECK(std::abs(cl6 - cl0 - 6.0 * slope) < 0.03 * (cl6 - cl0));  // linear to 6°
      }
    }
  }
  // Report §2.1: M 0.3 at sea level, clean, wings forward, at 55 000 lb.
  const SweptDatabase forward = database("windtunnel").prepare(16.0);
  const double q = f111::dynamic_pressure_Pa(f111::standard_atmosphere(0.0), 0.3);
  const double needed =
      f111::lb_to_kg(55000.0) * f111::kGravity_mps2 / (q * f111::kF111WingArea_m2);
  double cl_max = 0.0;
  for (double alpha = 0.0; alpha <= 25.0; alpha += 0.5) {
    cl_max = std::max(cl_max, at(forward, condition(0.0, 0.3, alpha), 24950.0).lift);
  }
  CHECK(cl_max > 1.15 * needed);
}

TEST_CASE("Control signs follow the report's conventions", "[database][sanity]") {
  // δe > 0 nose down, δa > 0 rolls left, δr > 0 yaws left, δs > 0 rolls left (§4.6 of
  // EQUATIONS: the loop signs).
  for (const std::string& variant : kVariants) {
    for (const double sweep : kSweeps) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      FlightCondition c = condition(5000.0, 0.6, 4.0);
      const AeroCoefficients base = at(swept, c, 30000.0);
      c.elevator_rad = f111::deg_to_rad(5.0);
      const AeroCoefficients down = at(swept, c, 30000.0);
      CHECK(down.pitch < base.pitch);
      CHECK(down.lift > base.lift);
      CHECK(base.roll_aileron_per_rad < 0.0);
      CHECK(base.yaw_rudder_per_rad < 0.0);
      CHECK(base.side_rudder_per_rad > 0.0);
      CHECK(base.roll_rudder_per_rad > 0.0);
    }
  }
}

TEST_CASE("Roll control: modest adverse yaw, stabilator stall limits the secant",
          "[database][sanity]") {
  for (const std::string& variant : kVariants) {
    for (const double sweep : kSweeps) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      for (const double mach : {0.3, 0.6, 0.8, 0.9}) {
        for (const double altitude : {1000.0, 20000.0, 40000.0}) {
          for (double alpha = -5.0; alpha <= 15.0; alpha += 2.5) {
            FlightCondition c = condition(altitude, mach, alpha);
            double moment_10 = 0.0;
            for (const double aileron : {2.0, 10.0, 20.0, 30.0}) {
              c.aileron_rad = f111::deg_to_rad(aileron);
              const AeroCoefficients a = at(swept, c, 30000.0);
              INFO(variant << " sweep " << sweep << " M " << mach << " h " << altitude << " alpha "
                           << alpha << " da " << aileron);
              // Yaw from the halves' drag difference and lift tilt stays a
              // small fraction of the roll power: 10 % while the halves are
              // attached, 20 % once one is stalled and drags.
              const double yaw_fraction = aileron <= 10.0 ? 0.1 : 0.2;
              CHECK(std::abs(a.yaw_aileron_per_rad) <
                    yaw_fraction * std::abs(a.roll_aileron_per_rad));
              if (aileron == 10.0) {
                moment_10 = a.roll_aileron_per_rad * c.aileron_rad;
              }
              if (aileron == 30.0) {
                // Past the halves' stall (22 deg local) the secant falls
                // below its 10-deg value, yet the moment still exceeds the
                // 10-deg moment (no control reversal).
                const double moment_30 = a.roll_aileron_per_rad * c.aileron_rad;
                CHECK(a.roll_aileron_per_rad * f111::deg_to_rad(10.0) > moment_10 * 1.0001);
                CHECK(moment_30 < moment_10);
              }
            }
          }
        }
      }
    }
  }
}

TEST_CASE("Roll damping falls with sweep as the span shrinks", "[database][sanity]") {
  // Clp (on the fixed reference span) scales with the panels' span squared.
  for (const std::string& variant : kVariants) {
    double previous = -1.0;
    for (const double sweep : kSweeps) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      const double clp = at(swept, condition(20000.0, 0.6, 3.0), 30000.0).roll_p_per_rad;
      INFO(variant << " sweep " << sweep << " Clp " << clp);
      CHECK(clp > previous);
      previous = clp;
    }
  }
}

TEST_CASE("Spoilers act only with the wings forward of 45 deg", "[database][sanity]") {
  for (const std::string& variant : kVariants) {
    for (const double sweep : {16.0, 26.0, 35.0, 44.0, 45.0, 55.0, 72.5}) {
      const SweptDatabase swept = database(variant).prepare(sweep);
      FlightCondition c = condition(5000.0, 0.6, 4.0);
      c.spoiler_rad = f111::deg_to_rad(30.0);
      const AeroCoefficients left = at(swept, c, 30000.0);
      c.spoiler_rad = -c.spoiler_rad;
      const AeroCoefficients right = at(swept, c, 30000.0);
      INFO(variant << " sweep " << sweep);
      CHECK(swept.spoilers_active() == (sweep < 45.0));
      if (sweep < 45.0) {
        CHECK(left.roll_spoiler < -0.003);
        CHECK(left.yaw_spoiler < 0.0);  // proverse: the up-spoiler wing drags back
        CHECK(right.roll_spoiler == Approx(-left.roll_spoiler));
      } else {
        CHECK(left.roll_spoiler == 0.0);
        CHECK(left.yaw_spoiler == 0.0);
        CHECK(left.side_spoiler == 0.0);
      }
    }
  }
}

TEST_CASE("Drag: flat subsonic, rising through M 0.85-0.95, later with sweep",
          "[database][sanity]") {
  for (const std::string& variant : kVariants) {
    LookupScratch scratch;
    AeroCoefficients a;
    const auto cdmin = [&](double sweep, double mach) {
      database(variant).prepare(sweep).evaluate(condition(20000.0, mach, 2.0), a, scratch);
      return a.drag_min;
    };
    for (const double sweep : kSweeps) {
      INFO(variant << " sweep " << sweep);
      CHECK(std::abs(cdmin(sweep, 0.6) / cdmin(sweep, 0.2) - 1.0) < 0.05);
      CHECK(cdmin(sweep, 0.95) > cdmin(sweep, 0.85));
      CHECK(cdmin(sweep, 1.1) > cdmin(sweep, 0.95));
    }
    CHECK(cdmin(26.0, 0.9) - cdmin(26.0, 0.6) > 0.005);
    CHECK(cdmin(45.0, 0.85) - cdmin(45.0, 0.6) < cdmin(26.0, 0.85) - cdmin(26.0, 0.6));
    CHECK(cdmin(72.5, 0.9) - cdmin(72.5, 0.6) < cdmin(45.0, 0.9) - cdmin(45.0, 0.6));
  }
}

TEST_CASE("Thrust: monotone within each throttle segment, jumps between, lapse with altitude",
          "[database][sanity]") {
  const SweptDatabase swept = database("windtunnel").prepare(26.0);
  const std::vector<std::pair<double, double>> segments = {
      {1.0, 5.0}, {6.0, 7.0}, {8.0, 9.0}, {10.0, 11.0}, {12.0, 13.0}, {14.0, 15.0}};
  LookupScratch scratch;
  for (double altitude = 0.0; altitude <= 65000.0; altitude += 5000.0) {
    for (double mach = 0.0; mach <= 1.2001; mach += 0.1) {
      const double h = f111::ft_to_m(altitude);
      const auto thrust = [&](double x) { return swept.propulsion(h, mach, x, scratch).thrust_N; };
      const auto fuel = [&](double x) {
        return swept.propulsion(h, mach, x, scratch).fuel_flow_lbph;
      };
      INFO("h " << altitude << " M " << mach);
      for (const auto& [from, to] : segments) {
        for (double x = from; x < to - 1e-9; x += 0.125) {
          CHECK(thrust(x + 0.125) > thrust(x));
        }
      }
      for (const double top : {5.0, 7.0, 9.0, 11.0, 13.0}) {
        CHECK(thrust(top + 1.0) > thrust(top));  // lighting the next ring
      }
      for (double x = 1.0; x < 15.0; x += 0.25) {
        CHECK(fuel(x) > 0.0);
        CHECK(fuel(x + 0.25) > fuel(x));
      }
      // Up to M 0.9: above it, at low level, the ram temperature passes the
      // theta break and the engine is temperature-limited, so thrust rises
      // with altitude at first (docs/database.md, "Propulsion").
      if (altitude >= 5000.0 && mach <= 0.9001) {
        const double below = f111::ft_to_m(altitude - 5000.0);
        CHECK(thrust(5.0) < swept.propulsion(below, mach, 5.0, scratch).thrust_N);
        CHECK(thrust(15.0) < swept.propulsion(below, mach, 15.0, scratch).thrust_N);
      }
    }
  }
  // TSFC at military and maximum afterburner, sea-level static: 0.6–0.9 and 2.3–2.9 per hour.
  const f111::PropulsionOutput mil = swept.propulsion(0.0, 0.0, 5.0, scratch);
  const f111::PropulsionOutput max = swept.propulsion(0.0, 0.0, 15.0, scratch);
  const double tsfc_mil = mil.fuel_flow_lbph / (mil.thrust_N / f111::kNewtonsPerPoundForce);
  const double tsfc_max = max.fuel_flow_lbph / (max.thrust_N / f111::kNewtonsPerPoundForce);
  CHECK(tsfc_mil > 0.6);
  CHECK(tsfc_mil < 0.9);
  CHECK(tsfc_max > 2.3);
  CHECK(tsfc_max < 2.9);
}

TEST_CASE("Mass properties: physical inertia tensor, cg moves aft with sweep",
          "[database][sanity]") {
  for (const double sweep : kSweeps) {
    const SweptDatabase swept = database("windtunnel").prepare(sweep);
    double last_ixx = 0.0;
    for (double mass = 22600.0; mass <= 40800.0; mass += 1400.0) {
      const f111::MassProperties m = swept.mass_properties(mass);
      INFO("sweep " << sweep << " mass " << mass);
      CHECK(m.mass_kg == mass);
      CHECK(m.ixx_kgm2 > 0.0);
      // Triangle inequalities of any rigid body, and a positive-definite x–z block (A11).
      CHECK(m.ixx_kgm2 + m.iyy_kgm2 >= m.izz_kgm2);
      CHECK(m.iyy_kgm2 + m.izz_kgm2 >= m.ixx_kgm2);
      CHECK(m.ixx_kgm2 + m.izz_kgm2 >= m.iyy_kgm2);
      CHECK(m.ixx_kgm2 * m.izz_kgm2 - m.ixz_kgm2 * m.ixz_kgm2 > 0.0);
      CHECK(m.ixx_kgm2 > last_ixx);
      last_ixx = m.ixx_kgm2;
      CHECK(std::abs(m.xcg_m) < 0.5);
      CHECK(std::abs(m.zcg_m) < 0.2);
    }
  }
  for (const double mass : {22600.0, 30000.0, 40800.0}) {
    CHECK(database("windtunnel").prepare(72.5).mass_properties(mass).xcg_m >
          database("windtunnel").prepare(16.0).mass_properties(mass).xcg_m + 0.1);
  }
  // The datum is the Appendix E cg.
  const f111::MassProperties datum = database("windtunnel").prepare(26.0).mass_properties(30000.0);
  CHECK(datum.xcg_m == Approx(0.0).margin(1e-6));
  CHECK(datum.zcg_m == Approx(0.0).margin(1e-6));
}
