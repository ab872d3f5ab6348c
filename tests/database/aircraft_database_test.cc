// The database accessor: that one evaluate() call returns exactly what the
// individual tables give (shared axis positions, unit conversion, mirrored
// deflections, the spoiler lock-out, the cg transfer), and that a user's own
// files drop in and are validated strictly.
#include "f111/database/aircraft_database.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "f111/airframe/aero_build_up.h"
#include "f111/airframe/airframe_geometry.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/database/table_io.h"

namespace {

using f111::AeroCoefficients;
using f111::AircraftDatabase;
using f111::AxisKind;
using f111::FlightCondition;
using f111::LookupScratch;
using f111::SweptDatabase;
using f111::Table;
using f111::TableSet;

std::filesystem::path data_dir() {
  return std::filesystem::path(F111_TEST_SOURCE_DIR) / "data/database";
}

const AircraftDatabase& windtunnel() {
  static const AircraftDatabase db = AircraftDatabase::load(data_dir(), "windtunnel");
  return db;
}

// A deterministic spread of conditions inside (and on the edges of) the grids.
struct Lcg {
  std::uint64_t state = 12345;
  double uniform(double low, double high) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return low + (high - low) * static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

FlightCondition random_condition(Lcg& rng) {
  FlightCondition c;
  c.altitude_m = f111::ft_to_m(rng.uniform(0.0, 65000.0));
  c.mach = rng.uniform(0.2, 1.2);
  c.alpha_rad = f111::deg_to_rad(rng.uniform(-10.0, 25.0));
  c.elevator_rad = f111::deg_to_rad(rng.uniform(-25.0, 15.0));
  c.aileron_rad = f111::deg_to_rad(rng.uniform(-20.0, 20.0));
  c.rudder_rad = f111::deg_to_rad(rng.uniform(-30.0, 30.0));
  c.spoiler_rad = f111::deg_to_rad(rng.uniform(-45.0, 45.0));
  c.throttle_lagged = rng.uniform(1.0, 15.0);
  return c;
}

// The value a table holds for a condition, looked up on its own.
double direct(const Table& table, const FlightCondition& c) {
  std::vector<double> values;
  for (const f111::TableAxis& axis : table.axes()) {
    switch (axis.kind) {
      case AxisKind::kAltitudeFt:
        values.push_back(f111::m_to_ft(c.altitude_m));
        break;
      case AxisKind::kMach:
        values.push_back(c.mach);
        break;
      case AxisKind::kAlphaDeg:
        values.push_back(f111::rad_to_deg(c.alpha_rad));
        break;
      case AxisKind::kElevatorDeg:
        values.push_back(f111::rad_to_deg(c.elevator_rad));
        break;
      case AxisKind::kAileronDeg:
        values.push_back(std::abs(f111::rad_to_deg(c.aileron_rad)));
        break;
      case AxisKind::kRudderDeg:
        values.push_back(std::abs(f111::rad_to_deg(c.rudder_rad)));
        break;
      case AxisKind::kSpoilerDeg:
        values.push_back(std::abs(f111::rad_to_deg(c.spoiler_rad)));
        break;
      default:
        FAIL("unexpected axis");
    }
  }
  return table.lookup(values);
}

struct Field {
  const char* table;
  double AeroCoefficients::*member;
  double scale;  // per deg in the file -> per rad
  bool odd_in_spoiler;
};

const std::vector<Field>& fields() {
  using C = AeroCoefficients;
  const double d = f111::kDegPerRad;
  static const std::vector<Field> list = {
      {"Cdmin", &C::drag_min, 1, false},
      {"CLmin", &C::lift_min_drag, 1, false},
      {"CLbr", &C::lift_break, 1, false},
      {"Cdlb", &C::drag_lower_bound, 1, false},
      {"Cdls", &C::drag_upper_bound, 1, false},
      {"Tr", &C::trim_ratio, 1, false},
      {"CL", &C::lift, 1, false},
      {"CLalphadot", &C::lift_alphadot_per_rad, 1, false},
      {"CLq", &C::lift_q_per_rad, 1, false},
      {"Cm0", &C::pitch, 1, false},
      {"Cmalphadot", &C::pitch_alphadot_per_rad, 1, false},
      {"Cmq", &C::pitch_q_per_rad, 1, false},
      {"Cybeta", &C::side_beta_per_rad, d, false},
      {"Cybetadot", &C::side_betadot_per_rad, 1, false},
      {"Cyp", &C::side_p_per_rad, 1, false},
      {"Cyr", &C::side_r_per_rad, 1, false},
      {"Cydeltaa", &C::side_aileron_per_rad, d, false},
      {"Cydeltar", &C::side_rudder_per_rad, d, false},
      {"Dydeltas", &C::side_spoiler, 1, true},
      {"Clbeta", &C::roll_beta_per_rad, d, false},
      {"Clp", &C::roll_p_per_rad, 1, false},
      {"Clr", &C::roll_r_per_rad, 1, false},
      {"Cldeltaa", &C::roll_aileron_per_rad, d, false},
      {"Cldeltar", &C::roll_rudder_per_rad, d, false},
      {"Dldeltas", &C::roll_spoiler, 1, true},
      {"Cnbeta", &C::yaw_beta_per_rad, d, false},
      {"Cnp", &C::yaw_p_per_rad, 1, false},
      {"Cnr", &C::yaw_r_per_rad, 1, false},
      {"Cndeltaa", &C::yaw_aileron_per_rad, d, false},
      {"Cndeltar", &C::yaw_rudder_per_rad, d, false},
      {"Dndeltas", &C::yaw_spoiler, 1, true},
  };
  return list;
}

TableSet replaced(const TableSet& set, const std::string& name, Table table) {
  TableSet out(set.source());
  out.set_variant(set.variant());
  out.set_description(set.description());
  out.set_provenance(set.provenance());
  out.set_metadata_json(set.metadata_json());
  for (const auto& [key, value] : set.tables()) {
    if (key != name) {
      out.add(value);
    }
  }
  out.add(std::move(table));
  return out;
}

TableSet without(const TableSet& set, const std::string& name) {
  TableSet out(set.source());
  for (const auto& [key, value] : set.tables()) {
    if (key != name) {
      out.add(value);
    }
  }
  return out;
}

Table scaled(const Table& table, double factor, std::string units) {
  std::vector<double> data(table.data().begin(), table.data().end());
  for (double& v : data) {
    v *= factor;
  }
  return Table(table.name(), std::move(units), table.axes(), std::move(data), table.description());
}

}  // namespace

TEST_CASE("database_files names the variant files and rejects unknown variants",
          "[database][accessor]") {
  const f111::DatabaseFiles files = f111::database_files("/x", "flighttest");
  CHECK(files.aerodynamics == std::filesystem::path("/x/aero_flighttest.json"));
  CHECK(files.propulsion == std::filesystem::path("/x/propulsion.json"));
  CHECK(files.mass_properties == std::filesystem::path("/x/mass_properties.json"));
  try {
    f111::database_files(data_dir(), "flight-test");
    FAIL("accepted an unknown variant");
  } catch (const f111::InputError& error) {
    const std::string message = error.what();
    CHECK(message.find("flight-test") != std::string::npos);
    CHECK(message.find("windtunnel, flighttest") != std::string::npos);
  }
  CHECK_THROWS_AS(AircraftDatabase::load("/nonexistent/dir", "windtunnel"), f111::InputError);
}

TEST_CASE("evaluate returns every table's own value, converted to per radian",
          "[database][accessor]") {
  Lcg rng;
  for (const double sweep : {16.0, 30.0, 44.95, 50.0, 72.5}) {
    const SweptDatabase swept = windtunnel().prepare(sweep);
    LookupScratch scratch;
    for (int i = 0; i < 300; ++i) {
      const FlightCondition c = random_condition(rng);
      AeroCoefficients out;
      swept.evaluate(c, out, scratch);
      for (const Field& f : fields()) {
        const Table table =
            windtunnel().aerodynamics().at(f.table).slice(AxisKind::kSweepDeg, sweep);
        double expected = direct(table, c) * f.scale;
        if (f.odd_in_spoiler) {
          expected = sweep < 45.0 ? (c.spoiler_rad < 0.0 ? -expected : expected) : 0.0;
        }
        INFO(f.table << " sweep " << sweep << " sample " << i);
        // Bit for bit: the stacked pass evaluates each table's expression
        // tree of Table::interpolate, and the factors are applied in the
        // same order (value * sign * scale).
        CHECK(out.*(f.member) == expected);
      }
      // CL with the elevator at zero (D12–D16).
      FlightCondition zero = c;
      zero.elevator_rad = 0.0;
      CHECK(out.lift_elevator_zero ==
            direct(windtunnel().aerodynamics().at("CL").slice(AxisKind::kSweepDeg, sweep), zero));
    }
  }
}

TEST_CASE("Look-ups outside the grids clamp and are counted in the scratch",
          "[database][accessor]") {
  const SweptDatabase swept = windtunnel().prepare(26.0);
  LookupScratch scratch;
  FlightCondition c;
  c.mach = 0.6;
  c.alpha_rad = f111::deg_to_rad(40.0);
  AeroCoefficients far;
  swept.evaluate(c, far, scratch);
  CHECK(scratch.stats.clamped_lookups("CL") == 1);
  CHECK(scratch.stats.clamped_lookups() > 20);
  c.alpha_rad = f111::deg_to_rad(25.0);
  AeroCoefficients edge;
  LookupScratch fresh;
  swept.evaluate(c, edge, fresh);
  CHECK(fresh.stats.empty());
  CHECK(far.lift == edge.lift);
  swept.propulsion(0.0, 0.5, 16.0, scratch);
  CHECK(scratch.stats.clamped_lookups("thrust") == 1);
  CHECK(swept.alpha_range_deg().min == -10.0);
  CHECK(swept.alpha_range_deg().max == 25.0);
  CHECK(swept.elevator_range_deg().min == -25.0);
  CHECK(swept.elevator_range_deg().max == 15.0);
}

TEST_CASE("Propulsion converts lbf to N and reads lb/h, mass properties follow the tables",
          "[database][accessor]") {
  const SweptDatabase swept = windtunnel().prepare(26.0);
  LookupScratch scratch;
  const f111::PropulsionOutput p = swept.propulsion(f111::ft_to_m(10000.0), 0.7, 3.5, scratch);
  const Table& thrust = windtunnel().propulsion().at("thrust");
  const Table& fuel = windtunnel().propulsion().at("fuel_flow");
  const std::vector<double> at{10000.0, 0.7, 3.5};
  CHECK(p.thrust_N == Approx(4.448 * thrust.lookup(at)).epsilon(1e-12));
  CHECK(p.fuel_flow_lbph == Approx(fuel.lookup(at)).epsilon(1e-12));

  const Table ixx = windtunnel().mass_properties().at("Ixx").slice(AxisKind::kSweepDeg, 26.0);
  const Table xcg = windtunnel().mass_properties().at("xcg").slice(AxisKind::kSweepDeg, 26.0);
  for (const double mass : {22600.0, 27000.0, 36800.0, 40800.0}) {
    const f111::MassProperties m = swept.mass_properties(mass);
    CHECK(m.ixx_kgm2 == Approx(ixx.lookup(std::vector<double>{mass})));
    CHECK(m.xcg_m == Approx(xcg.lookup(std::vector<double>{mass})).margin(1e-12));
  }
  // Clamped at the ends of the mass range.
  CHECK(swept.mass_properties(20000.0).ixx_kgm2 == swept.mass_properties(22600.0).ixx_kgm2);
}

TEST_CASE("Propulsion and mass properties equal their tables bit for bit, in any order of calls",
          "[database][accessor]") {
  // mass_properties keeps a cell hint between calls and propulsion the
  // scratch's: neither may change a result, whatever the previous call
  // was (fuel burning slowly, jumps across the table, values off the
  // ends), and a copy of the database keeps working on its own.
  const Table& thrust = windtunnel().propulsion().at("thrust");
  const Table& fuel = windtunnel().propulsion().at("fuel_flow");
  for (const double sweep : {16.0, 26.0, 72.5}) {
    const SweptDatabase original = windtunnel().prepare(sweep);
    const SweptDatabase copy = original;  // NOLINT(performance-unnecessary-copy-initialization)
    std::vector<Table> mass_tables;
    for (const char* name : {"Ixx", "Iyy", "Izz", "Ixz", "xcg", "zcg"}) {
      mass_tables.push_back(
          windtunnel().mass_properties().at(name).slice(AxisKind::kSweepDeg, sweep));
    }
    Lcg rng;
    LookupScratch scratch;
    double mass = 30000.0;
    for (int i = 0; i < 2000; ++i) {
      // Mostly small steps, sometimes a jump, sometimes off the table.
      mass = i % 50 == 0 ? rng.uniform(15000.0, 50000.0) : mass - rng.uniform(0.0, 40.0);
      const SweptDatabase& swept = i % 3 == 0 ? copy : original;
      const f111::MassProperties m = swept.mass_properties(mass);
      const std::vector<double> at_mass{mass};
      INFO("sweep " << sweep << " mass " << mass);
      CHECK(m.mass_kg == mass);
      CHECK(m.ixx_kgm2 == mass_tables[0].lookup(at_mass));
      CHECK(m.iyy_kgm2 == mass_tables[1].lookup(at_mass));
      CHECK(m.izz_kgm2 == mass_tables[2].lookup(at_mass));
      CHECK(m.ixz_kgm2 == mass_tables[3].lookup(at_mass));
      CHECK(m.xcg_m == mass_tables[4].lookup(at_mass));
      CHECK(m.zcg_m == mass_tables[5].lookup(at_mass));

      const double altitude_ft = rng.uniform(-1000.0, 70000.0);
      const double mach = rng.uniform(0.0, 2.8);
      const double throttle = rng.uniform(0.5, 16.0);
      const f111::PropulsionOutput p =
          swept.propulsion(f111::ft_to_m(altitude_ft), mach, throttle, scratch);
      const std::vector<double> at{f111::m_to_ft(f111::ft_to_m(altitude_ft)), mach, throttle};
      CHECK(p.thrust_N == thrust.lookup(at) * f111::kNewtonsPerPoundForce);
      CHECK(p.fuel_flow_lbph == fuel.lookup(at));
    }
  }
}

TEST_CASE("Moments transfer to the cg as a rigid body", "[database][accessor]") {
  // The forces act at the moment reference; moved to a cg dx aft and dz
  // below it: Cm gains (dx/c)(CL cos α + CD sin α) + (dz/c)(CD cos α − CL sin α),
  // Cn gains (dx/b) Cy, Cl gains (dz/b) Cy (hand derivation in docs/database.md).
  const SweptDatabase swept = windtunnel().prepare(26.0);
  LookupScratch scratch;
  FlightCondition c;
  c.altitude_m = f111::ft_to_m(5000.0);
  c.mach = 0.7;
  c.alpha_rad = f111::deg_to_rad(5.0);
  c.elevator_rad = f111::deg_to_rad(-2.0);
  AeroCoefficients ref;
  swept.evaluate(c, ref, scratch);
  f111::MassProperties mass = swept.mass_properties(30000.0);
  mass.xcg_m = 0.3;
  mass.zcg_m = 0.1;
  AeroCoefficients cg;
  swept.evaluate(c, mass, cg, scratch);
  const double chord = f111::kF111MeanChord_m;
  const double span = f111::kF111WingSpan_m;
  const double drag = f111::drag_breakdown(ref, 0.0).total;
  const double ca = std::cos(c.alpha_rad);
  const double sa = std::sin(c.alpha_rad);
  CHECK(cg.pitch == Approx(ref.pitch + 0.3 / chord * (ref.lift * ca + drag * sa) +
                           0.1 / chord * (drag * ca - ref.lift * sa)));
  CHECK(cg.yaw_beta_per_rad == Approx(ref.yaw_beta_per_rad + 0.3 / span * ref.side_beta_per_rad));
  CHECK(cg.roll_beta_per_rad == Approx(ref.roll_beta_per_rad + 0.1 / span * ref.side_beta_per_rad));
  CHECK(cg.yaw_rudder_per_rad ==
        Approx(ref.yaw_rudder_per_rad + 0.3 / span * ref.side_rudder_per_rad));
  CHECK(cg.lift == ref.lift);
  // CLq loses 2 (dx/c) CLα: the reference point ahead of the cg sees less α when pitching up.
  FlightCondition up = c;
  up.alpha_rad += f111::deg_to_rad(0.5);
  AeroCoefficients ahead;
  swept.evaluate(up, ahead, scratch);
  const double lift_slope = (ahead.lift - ref.lift) / f111::deg_to_rad(0.5);
  CHECK(cg.lift_q_per_rad ==
        Approx(ref.lift_q_per_rad - 2.0 * 0.3 / chord * lift_slope).epsilon(1e-3));
  // An aft cg is less stable.
  FlightCondition above = c;
  above.alpha_rad += f111::deg_to_rad(1.0);
  AeroCoefficients cg_above;
  swept.evaluate(above, mass, cg_above, scratch);
  AeroCoefficients ref_above;
  swept.evaluate(above, ref_above, scratch);
  CHECK((cg_above.pitch - cg.pitch) > (ref_above.pitch - ref.pitch));
}

TEST_CASE("A user's own files drop in: same names, axes and units", "[database][accessor]") {
  const std::filesystem::path dir =
      std::filesystem::path(F111_TEST_BINARY_DIR) / "database_user_files";
  std::filesystem::create_directories(dir);
  const f111::DatabaseFiles shipped = f111::database_files(data_dir(), "windtunnel");
  TableSet aero = f111::load_table_set(shipped.aerodynamics);
  aero.set_variant("my-measured-data");
  const Table doubled = scaled(aero.at("CL"), 2.0, "1");
  // Cyβ given per radian instead of per degree: the accessor reads the unit.
  const Table per_rad = scaled(aero.at("Cybeta"), f111::kDegPerRad, "1/rad");
  aero = replaced(replaced(aero, "CL", doubled), "Cybeta", per_rad);
  const f111::DatabaseFiles mine{dir / "my_aero.json", shipped.propulsion, shipped.mass_properties};
  f111::save_table_set(aero, mine.aerodynamics);

  const AircraftDatabase user = AircraftDatabase::load(mine);
  CHECK(user.variant() == "my-measured-data");
  const SweptDatabase a = user.prepare(26.0);
  const SweptDatabase b = windtunnel().prepare(26.0);
  LookupScratch scratch;
  FlightCondition c;
  c.altitude_m = 1000.0;
  c.mach = 0.65;
  c.alpha_rad = 0.07;
  AeroCoefficients ours;
  AeroCoefficients theirs;
  a.evaluate(c, theirs, scratch);
  b.evaluate(c, ours, scratch);
  CHECK(theirs.lift == Approx(2.0 * ours.lift));
  CHECK(theirs.side_beta_per_rad == Approx(ours.side_beta_per_rad));
  CHECK(theirs.pitch == ours.pitch);
}

TEST_CASE("Validation names the file, the table and the problem", "[database][accessor]") {
  const f111::DatabaseFiles files = f111::database_files(data_dir(), "windtunnel");
  const TableSet aero = f111::load_table_set(files.aerodynamics);
  const TableSet engine = f111::load_table_set(files.propulsion);
  const TableSet mass = f111::load_table_set(files.mass_properties);
  const auto message_of = [](auto&& make) {
    try {
      make();
    } catch (const f111::InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };

  const std::string missing =
      message_of([&] { AircraftDatabase(without(aero, "Cnr"), engine, mass); });
  CHECK(missing.find("Cnr") != std::string::npos);

  // Clβ without its elevator axis (Table D1: Λ, h, M, α, δe).
  const Table& clb = aero.at("Clbeta");
  const Table reduced = clb.slice(AxisKind::kElevatorDeg, 0.0);
  const std::string axes =
      message_of([&] { AircraftDatabase(replaced(aero, "Clbeta", reduced), engine, mass); });
  CHECK(axes.find("Clbeta") != std::string::npos);
  CHECK(axes.find("elevator_deg") != std::string::npos);

  const std::string units = message_of([&] {
    AircraftDatabase(replaced(aero, "Cnbeta", scaled(aero.at("Cnbeta"), 1.0, "1")), engine, mass);
  });
  CHECK(units.find("Cnbeta") != std::string::npos);
  CHECK(units.find("1/deg") != std::string::npos);

  // Cyδa may use any subset of its candidate variables.
  const Table cyda = aero.at("Cydeltaa").slice(AxisKind::kAltitudeFt, 0.0);
  CHECK_NOTHROW(AircraftDatabase(replaced(aero, "Cydeltaa", cyda), engine, mass));

  CHECK_THROWS_AS(windtunnel().prepare(80.0), f111::InputError);
  CHECK_THROWS_AS(windtunnel().prepare(10.0), f111::InputError);
}
