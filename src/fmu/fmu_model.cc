#include "fmu_model.h"

#include <cstdint>
#include <cstdio>
#include <string_view>

#include "f111sim.h"

namespace f111::fmu {
namespace {

Variable parameter(std::string name, Parameter slot, double start, std::string unit,
                   std::string description) {
  Variable v;
  v.name = std::move(name);
  v.value_reference = static_cast<unsigned>(slot);
  v.causality = Causality::kParameter;
  v.start = start;
  v.unit = std::move(unit);
  v.description = std::move(description);
  v.slot = slot;
  return v;
}

Variable input(std::string name, Input slot, std::string description) {
  Variable v;
  v.name = std::move(name);
  v.value_reference = kFirstInputReference + static_cast<unsigned>(slot);
  v.causality = Causality::kInput;
  v.description = std::move(description);
  v.slot = slot;
  return v;
}

// The unit of an all.csv column from its name's unit suffix; empty where
// the name carries none the UnitDefinitions know.
std::string column_unit(std::string_view name) {
  struct Suffix {
    std::string_view suffix;
    std::string_view unit;
  };
  static constexpr Suffix kSuffixes[] = {
      {"_radps2", "rad/s2"}, {"_radps", "rad/s"}, {"_rad", "rad"}, {"_degps", "deg/s"},
      {"_deg", "deg"},       {"_mps2", "m/s2"},   {"_mps", "m/s"}, {"_kgps", "kg/s"},
      {"_kg", "kg"},         {"_ft", "ft"},       {"_Pa", "Pa"},   {"_N", "N"},
      {"_K", "K"},           {"_m", "m"},         {"_s", "s"},
  };
  for (const Suffix& s : kSuffixes) {
    if (name.size() > s.suffix.size() && name.ends_with(s.suffix)) return std::string(s.unit);
  }
  return {};
}

std::vector<Variable> make_variables() {
  std::vector<Variable> out = {
      parameter("mass_kg", kMass, 30000.0, "kg", "Trim mass, 22600 to 40800 kg"),
      parameter("sweep_deg", kSweep, 26.0, "deg", "Wing sweep, 16 to 72.5 deg"),
      parameter("mach", kMach, 0.7, "",
                "Trim Mach number, up to 2.5 (0 when the speed is tas_mps)"),
      parameter("tas_mps", kTas, 0.0, "m/s",
                "Trim true airspeed (0: the speed is mach; exactly one of the two is nonzero)"),
      parameter("altitude_ft", kAltitude, 400.0, "ft", "Trim altitude, 10 to 50000 ft"),
      parameter("drag_index", kDragIndex, 0.0, "", "Weapons drag index, >= 0 (Cdw = 1e-4 x index)"),
      parameter("heading_deg", kHeading, 0.0, "deg", "Heading of the trimmed flight"),
      parameter("turn_g", kTurnG, 0.0, "", "Steady level turn at this load factor (0: none)"),
      parameter("turn_rate_degps", kTurnRate, 0.0, "deg/s", "Steady turn at this rate (0: none)"),
      parameter("bank_deg", kBank, 0.0, "deg", "Steady turn at this bank (0: none)"),
      parameter("pullup_g", kPullupG, 0.0, "", "Wings-level pull-up at this load factor (0: none)"),
      parameter("gamma_deg", kGamma, 0.0, "deg", "Steady climb angle (0: level)"),
      parameter("sideslip_deg", kSideslip, 0.0, "deg", "Steady-heading sideslip (0: none)"),
      parameter("simulation_rate_hz", kSimulationRate, 60.0, "Hz",
                "Integration rate, 60 to 1000 Hz; the communication step is a multiple of its "
                "period"),
  };
  Variable database;
  database.name = "database";
  database.value_reference = kDatabaseReference;
  database.type = Type::kString;
  database.causality = Causality::kParameter;
  database.start_string = kDefaultDatabase;
  database.description =
      "Database variant in the FMU's resources/database/ (windtunnel, flighttest)";
  out.push_back(database);
  out.push_back(input("stick_lon", kStickLon, "Longitudinal stick u2, -1 (full aft) to 0.64"));
  out.push_back(input("stick_lat", kStickLat, "Lateral stick u3, -1 to 1, positive left"));
  out.push_back(input("pedal", kPedal, "Rudder pedal u4, -1 to 1, positive left"));
  out.push_back(input("throttle", kThrottle, "Throttle lever u1, 1 to 15"));
  Variable status;
  status.name = "flight_status";
  status.value_reference = kStatusReference;
  status.type = Type::kInteger;
  status.causality = Causality::kOutput;
  status.description =
      "0 flying; 4 ground contact, 5 diverged, 6 left the database, 7 fuel exhausted "
      "(f111sim_flight_status)";
  out.push_back(status);
  // Nine all.csv columns share a name with a parameter or an input
  // (tas_mps, mach, mass_kg, heading_deg, gamma_deg and the four controls):
  // FMI needs unique names, and the inputs and trim parameters keep theirs,
  // so those outputs are "<column>_out" (the flight's own speed, Mach,
  // heading and climb angle, the mass as fuel burns, the controls in force
  // after clamping).
  auto taken = [&out](const std::string& name) {
    for (const Variable& v : out) {
      if (v.name == name) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < f111sim_column_count(); ++i) {
    Variable column;
    const std::string column_name = f111sim_column_name(i);
    column.name = taken(column_name) ? column_name + "_out" : column_name;
    column.value_reference = kFirstColumnReference + static_cast<unsigned>(i);
    column.causality = Causality::kOutput;
    column.unit = column_unit(column_name);
    column.description = "all.csv column " + column_name;
    column.slot = i;
    out.push_back(column);
  }
  return out;
}

// FNV-1a, 64 bits, from a seed.
std::uint64_t fnv1a(std::string_view text, std::uint64_t hash) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string make_guid() {
  std::string signature = f111sim_version();
  for (const Variable& v : variables()) {
    signature += '|' + v.name + ':' + std::to_string(v.value_reference) + ':' +
                 std::to_string(static_cast<int>(v.type)) + ':' +
                 std::to_string(static_cast<int>(v.causality));
  }
  const std::uint64_t high = fnv1a(signature, 0xcbf29ce484222325ULL);
  const std::uint64_t low = fnv1a(signature, high ^ 0x9e3779b97f4a7c15ULL);
  char text[40];
  std::snprintf(text, sizeof(text), "{%08x-%04x-%04x-%04x-%012llx}",
                static_cast<unsigned>(high >> 32), static_cast<unsigned>((high >> 16) & 0xffff),
                static_cast<unsigned>(high & 0xffff), static_cast<unsigned>(low >> 48),
                static_cast<unsigned long long>(low & 0xffffffffffffULL));
  return text;
}

}  // namespace

const std::vector<Variable>& variables() {
  static const std::vector<Variable> table = make_variables();
  return table;
}

const Variable* find_variable(unsigned value_reference, Type type) {
  for (const Variable& v : variables()) {
    if (v.value_reference == value_reference && v.type == type) return &v;
  }
  return nullptr;
}

const std::string& guid() {
  static const std::string text = make_guid();
  return text;
}

}  // namespace f111::fmu
