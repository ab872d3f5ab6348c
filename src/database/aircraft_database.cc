#include "f111/database/aircraft_database.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <utility>

#include "f111/airframe/aero_build_up.h"
#include "f111/airframe/airframe_geometry.h"
#include "f111/build_config.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/database/table_io.h"

namespace f111 {
namespace {

using K = AxisKind;

// How a table's values reach AeroCoefficients.
enum class UnitClass {
  kCoefficient,  // "1"
  kDerivative,   // "1/deg" (the report's static convention) or "1/rad"
};

struct ParameterSpec {
  std::string_view name;
  std::vector<AxisKind> axes;  // Table D1's independent variables
  UnitClass unit;
  double AeroCoefficients::*field;
  bool any_subset = false;  // Cyδa: dependencies lost in the report's OCR
};

// Table D1, in the order SweptDatabase::aero_ holds them.
const std::vector<ParameterSpec>& parameter_specs() {
  using C = AeroCoefficients;
  static const std::vector<ParameterSpec> specs = {
      {"Cdmin", {K::kSweepDeg, K::kMach}, UnitClass::kCoefficient, &C::drag_min},
      {"CLmin", {K::kSweepDeg, K::kMach}, UnitClass::kCoefficient, &C::lift_min_drag},
      {"CLbr", {K::kSweepDeg, K::kMach}, UnitClass::kCoefficient, &C::lift_break},
      {"Cdlb", {K::kSweepDeg, K::kMach}, UnitClass::kCoefficient, &C::drag_lower_bound},
      {"Cdls", {K::kSweepDeg, K::kMach}, UnitClass::kCoefficient, &C::drag_upper_bound},
      {"Tr",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg},
       UnitClass::kCoefficient,
       &C::trim_ratio},
      {"CL",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kElevatorDeg, K::kAlphaDeg},
       UnitClass::kCoefficient,
       &C::lift},
      {"CLalphadot", {K::kSweepDeg, K::kMach}, UnitClass::kDerivative, &C::lift_alphadot_per_rad},
      {"CLq",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::lift_q_per_rad},
      {"Cm0",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kElevatorDeg, K::kAlphaDeg},
       UnitClass::kCoefficient,
       &C::pitch},
      {"Cmalphadot",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::pitch_alphadot_per_rad},
      {"Cmq",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::pitch_q_per_rad},
      {"Cybeta",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg},
       UnitClass::kDerivative,
       &C::side_beta_per_rad},
      {"Cybetadot",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach},
       UnitClass::kDerivative,
       &C::side_betadot_per_rad},
      {"Cyp",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::side_p_per_rad},
      {"Cyr",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::side_r_per_rad},
      {"Cydeltaa",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg, K::kAileronDeg},
       UnitClass::kDerivative,
       &C::side_aileron_per_rad,
       true},
      {"Cydeltar",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::side_rudder_per_rad},
      {"Dydeltas",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kSpoilerDeg},
       UnitClass::kCoefficient,
       &C::side_spoiler},
      {"Clbeta",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg},
       UnitClass::kDerivative,
       &C::roll_beta_per_rad},
      {"Clp",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg},
       UnitClass::kDerivative,
       &C::roll_p_per_rad},
      {"Clr",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg},
       UnitClass::kDerivative,
       &C::roll_r_per_rad},
      {"Cldeltaa",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg, K::kAileronDeg},
       UnitClass::kDerivative,
       &C::roll_aileron_per_rad},
      {"Cldeltar",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::roll_rudder_per_rad},
      {"Dldeltas",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kSpoilerDeg},
       UnitClass::kCoefficient,
       &C::roll_spoiler},
      {"Cnbeta",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg},
       UnitClass::kDerivative,
       &C::yaw_beta_per_rad},
      {"Cnp",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::yaw_p_per_rad},
      {"Cnr",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg},
       UnitClass::kDerivative,
       &C::yaw_r_per_rad},
      {"Cndeltaa",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg, K::kAileronDeg},
       UnitClass::kDerivative,
       &C::yaw_aileron_per_rad},
      {"Cndeltar",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kRudderDeg},
       UnitClass::kDerivative,
       &C::yaw_rudder_per_rad},
      {"Dndeltas",
       {K::kSweepDeg, K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kSpoilerDeg},
       UnitClass::kCoefficient,
       &C::yaw_spoiler},
  };
  return specs;
}

constexpr std::size_t kLiftIndex = 6;   // "CL" in parameter_specs()
constexpr std::size_t kPitchIndex = 9;  // "Cm0"

constexpr std::array<std::string_view, 4> kInertiaTables = {"Ixx", "Iyy", "Izz", "Ixz"};
constexpr std::array<std::string_view, 2> kCentreTables = {"xcg", "zcg"};
const std::vector<AxisKind> kEngineAxes = {K::kAltitudeFt, K::kMach, K::kThrottle};

std::string axis_list(const std::vector<AxisKind>& kinds) {
  std::string out;
  for (const AxisKind kind : kinds) {
    out += out.empty() ? "" : ", ";
    out += axis_name(kind);
  }
  return out;
}

std::vector<AxisKind> kinds_of(const Table& table) {
  std::vector<AxisKind> kinds;
  for (const TableAxis& axis : table.axes()) {
    kinds.push_back(axis.kind);
  }
  return kinds;
}

[[noreturn]] void fail(const TableSet& set, const std::string& field, std::string value,
                       std::string allowed, std::string problem) {
  throw InputError(InputErrorDetail{set.source(), field, std::move(value), std::move(allowed),
                                    std::move(problem)});
}

// Same independent variables (any order); with any_subset, a subset of them.
void check_axes(const TableSet& set, const Table& table, const std::vector<AxisKind>& required,
                bool any_subset) {
  std::vector<AxisKind> have = kinds_of(table);
  std::vector<AxisKind> want = required;
  std::sort(have.begin(), have.end());
  std::sort(want.begin(), want.end());
  const bool subset = std::includes(want.begin(), want.end(), have.begin(), have.end()) &&
                      std::adjacent_find(have.begin(), have.end()) == have.end();
  const bool ok = any_subset ? subset : have == want;
  if (!ok) {
    fail(set, fmt::format("tables.{}.axes", table.name()), axis_list(kinds_of(table)),
         (any_subset ? "a subset of " : "") + axis_list(required),
         "the table's independent variables are not those of Table D1 / Table 2");
  }
}

void check_units(const TableSet& set, const Table& table,
                 std::initializer_list<std::string_view> allowed) {
  for (const std::string_view unit : allowed) {
    if (table.units() == unit) {
      return;
    }
  }
  std::string list;
  for (const std::string_view unit : allowed) {
    list += list.empty() ? "" : ", ";
    list += fmt::format("\"{}\"", unit);
  }
  fail(set, fmt::format("tables.{}.units", table.name()), table.units(), list, "unexpected unit");
}

void validate_aerodynamics(const TableSet& set) {
  for (const ParameterSpec& spec : parameter_specs()) {
    const Table& table = set.at(spec.name);
    check_axes(set, table, spec.axes, spec.any_subset);
    if (spec.unit == UnitClass::kCoefficient) {
      check_units(set, table, {"1"});
    } else {
      check_units(set, table, {"1/deg", "1/rad"});
    }
  }
}

void validate_propulsion(const TableSet& set) {
  check_axes(set, set.at("thrust"), kEngineAxes, false);
  check_units(set, set.at("thrust"), {"lbf", "N"});
  check_axes(set, set.at("fuel_flow"), kEngineAxes, false);
  check_units(set, set.at("fuel_flow"), {"lb/h"});
}

void validate_mass(const TableSet& set) {
  const auto check_mass_axes = [&](const Table& table) {
    const bool swept = table.axis_index(K::kSweepDeg).has_value();
    check_axes(
        set, table,
        swept ? std::vector<AxisKind>{K::kSweepDeg, K::kMassKg} : std::vector<AxisKind>{K::kMassKg},
        false);
  };
  for (const std::string_view name : kInertiaTables) {
    check_mass_axes(set.at(name));
    check_units(set, set.at(name), {"kg m^2"});
  }
  for (const std::string_view name : kCentreTables) {
    check_mass_axes(set.at(name));
    check_units(set, set.at(name), {"m"});
  }
}

double metadata_number(const TableSet& set, const nlohmann::json& object, const char* key,
                       const std::string& field, double fallback) {
  const auto found = object.find(key);
  if (found == object.end()) {
    return fallback;
  }
  if (!found->is_number() || !std::isfinite(found->get<double>())) {
    fail(set, field + "." + key, found->dump(), "a finite number", "bad metadata value");
  }
  return found->get<double>();
}

const nlohmann::json& metadata_object(const TableSet& set, const char* key) {
  static const nlohmann::json empty = nlohmann::json::object();
  const auto found = set.metadata().find(key);
  if (found == set.metadata().end()) {
    return empty;
  }
  if (!found->is_object()) {
    fail(set, std::string("metadata.") + key, found->dump(), "an object", "bad metadata value");
  }
  return *found;
}

MomentReference read_moment_reference(const TableSet& set) {
  const nlohmann::json& object = metadata_object(set, "moment_reference");
  return {metadata_number(set, object, "x_m", "metadata.moment_reference", 0.0),
          metadata_number(set, object, "z_m", "metadata.moment_reference", 0.0)};
}

Table sliced_at_sweep(const Table& table, double sweep_deg) {
  return table.axis_index(K::kSweepDeg) ? table.slice(K::kSweepDeg, sweep_deg) : table;
}

bool mirrored_kind(AxisKind kind) {
  return kind == K::kAileronDeg || kind == K::kRudderDeg || kind == K::kSpoilerDeg;
}

}  // namespace

DatabaseFiles database_files(const std::filesystem::path& directory, std::string_view variant) {
  if (std::find(kAeroVariants.begin(), kAeroVariants.end(), variant) == kAeroVariants.end()) {
    throw InputError(InputErrorDetail{"database", "variant", std::string(variant),
                                      "windtunnel, flighttest", "unknown aerodynamic database"});
  }
  return {directory / fmt::format("aero_{}.json", variant), directory / "propulsion.json",
          directory / "mass_properties.json"};
}

std::filesystem::path default_database_directory() {
  std::filesystem::path source = std::filesystem::path(build_config::kSourceDataDir) / "database";
  if (std::filesystem::exists(source)) {
    return source;
  }
  return std::filesystem::path(build_config::kInstalledDataDir) / "database";
}

AircraftDatabase::AircraftDatabase(TableSet aerodynamics, TableSet propulsion,
                                   TableSet mass_properties)
    : aerodynamics_(std::move(aerodynamics)),
      propulsion_(std::move(propulsion)),
      mass_properties_(std::move(mass_properties)) {
  validate_aerodynamics(aerodynamics_);
  validate_propulsion(propulsion_);
  validate_mass(mass_properties_);
  moment_reference_ = read_moment_reference(aerodynamics_);
}

AircraftDatabase AircraftDatabase::load(const DatabaseFiles& files) {
  return AircraftDatabase(load_table_set(files.aerodynamics), load_table_set(files.propulsion),
                          load_table_set(files.mass_properties));
}

AircraftDatabase AircraftDatabase::load(const std::filesystem::path& directory,
                                        std::string_view variant) {
  return load(database_files(directory, variant));
}

SweptDatabase AircraftDatabase::prepare(double sweep_deg) const {
  SweptDatabase view;
  view.sweep_deg_ = sweep_deg;
  view.variant_ = aerodynamics_.variant();
  view.spoilers_active_ = sweep_deg < 45.0;
  view.moment_reference_ = moment_reference_;
  const nlohmann::json& reference = metadata_object(aerodynamics_, "reference");
  view.reference_chord_m_ =
      metadata_number(aerodynamics_, reference, "chord_m", "metadata.reference", kF111MeanChord_m);
  view.reference_span_m_ =
      metadata_number(aerodynamics_, reference, "span_m", "metadata.reference", kF111WingSpan_m);

  const auto add_entry = [](std::vector<SweptDatabase::Entry>& entries,
                            std::vector<SweptDatabase::Slot>& slots, Table table, double scale) {
    SweptDatabase::Entry entry{std::move(table)};
    entry.scale = scale;
    const std::vector<TableAxis>& axes = entry.table.axes();
    for (std::size_t d = 0; d < axes.size(); ++d) {
      const bool mirrored = mirrored_kind(axes[d].kind) && axes[d].breakpoints.front() >= 0.0;
      std::size_t slot = 0;
      while (slot < slots.size() &&
             !(slots[slot].axis == axes[d] && slots[slot].mirrored == mirrored)) {
        ++slot;
      }
      if (slot == slots.size()) {
        slots.push_back({axes[d], mirrored});
      }
      entry.slots[d] = static_cast<std::uint8_t>(slot);
      if (axes[d].kind == K::kSpoilerDeg) {
        entry.odd_in_spoiler = mirrored;
      }
    }
    entries.push_back(std::move(entry));
  };

  for (const ParameterSpec& spec : parameter_specs()) {
    const Table& table = aerodynamics_.at(spec.name);
    const double scale = table.units() == "1/deg" ? kDegPerRad : 1.0;
    add_entry(view.aero_, view.aero_slots_, sliced_at_sweep(table, sweep_deg), scale);
  }
  const Table& thrust = propulsion_.at("thrust");
  view.thrust_to_N_ = thrust.units() == "lbf" ? kNewtonsPerPoundForce : 1.0;
  add_entry(view.engine_, view.engine_slots_, thrust, 1.0);
  add_entry(view.engine_, view.engine_slots_, propulsion_.at("fuel_flow"), 1.0);
  if (view.aero_slots_.size() + view.engine_slots_.size() > kMaxLookupAxes) {
    throw InputError(
        InputErrorDetail{aerodynamics_.source(), "tables (axes)",
                         std::to_string(view.aero_slots_.size() + view.engine_slots_.size()),
                         fmt::format("at most {} distinct breakpoint vectors", kMaxLookupAxes),
                         "too many distinct axes for LookupScratch"});
  }
  for (const std::string_view name : kInertiaTables) {
    view.mass_.push_back(sliced_at_sweep(mass_properties_.at(name), sweep_deg));
  }
  for (const std::string_view name : kCentreTables) {
    view.mass_.push_back(sliced_at_sweep(mass_properties_.at(name), sweep_deg));
  }

  const Table& lift = view.aero_[kLiftIndex].table;
  const std::size_t elevator = *lift.axis_index(K::kElevatorDeg);
  view.lift_elevator_zero_ = locate_unhinted(lift.axes()[elevator], 0.0);
  return view;
}

namespace {

TableRange axis_range(const Table& table, AxisKind kind) {
  const std::vector<double>& bp = table.axes()[*table.axis_index(kind)].breakpoints;
  return {bp.front(), bp.back()};
}

}  // namespace

TableRange SweptDatabase::alpha_range_deg() const {
  return axis_range(aero_[kLiftIndex].table, K::kAlphaDeg);
}

TableRange SweptDatabase::elevator_range_deg() const {
  return axis_range(aero_[kLiftIndex].table, K::kElevatorDeg);
}

void SweptDatabase::locate_all(const std::vector<Slot>& slots, std::size_t offset,
                               const std::array<double, kAxisKindCount>& values,
                               LookupScratch& scratch) const {
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Slot& slot = slots[i];
    double value = values[static_cast<std::size_t>(slot.axis.kind)];
    if (slot.mirrored) {
      value = std::abs(value);
    }
    AxisPosition& position = scratch.positions[offset + i];
    position = locate(slot.axis, value, scratch.hints[offset + i]);
    scratch.hints[offset + i] = position.index;
  }
}

double SweptDatabase::lookup(const Entry& entry, std::size_t offset,
                             const std::array<double, kAxisKindCount>& values,
                             LookupScratch& scratch) const {
  const std::size_t dims = std::min(entry.table.dimensions(), kMaxTableDimensions);
  std::array<AxisPosition, kMaxTableDimensions> positions{};
  bool clamped = false;
  for (std::size_t d = 0; d < dims; ++d) {
    positions[d] = scratch.positions[offset + entry.slots[d]];
    clamped = clamped || positions[d].clamped();
  }
  double value = entry.table.interpolate(std::span<const AxisPosition>(positions.data(), dims));
  if (clamped) {
    std::array<double, kMaxTableDimensions> requested{};
    for (std::size_t d = 0; d < dims; ++d) {
      requested[d] = values[static_cast<std::size_t>(entry.table.axes()[d].kind)];
    }
    scratch.stats.record(entry.table, std::span<const AxisPosition>(positions.data(), dims),
                         std::span<const double>(requested.data(), dims));
  }
  if (entry.odd_in_spoiler && values[static_cast<std::size_t>(K::kSpoilerDeg)] < 0.0) {
    value = -value;
  }
  return value * entry.scale;
}

namespace {

std::array<double, kAxisKindCount> condition_values(const FlightCondition& c) {
  std::array<double, kAxisKindCount> values{};
  values[static_cast<std::size_t>(K::kAltitudeFt)] = m_to_ft(c.altitude_m);
  values[static_cast<std::size_t>(K::kMach)] = c.mach;
  values[static_cast<std::size_t>(K::kAlphaDeg)] = rad_to_deg(c.alpha_rad);
  values[static_cast<std::size_t>(K::kElevatorDeg)] = rad_to_deg(c.elevator_rad);
  values[static_cast<std::size_t>(K::kAileronDeg)] = rad_to_deg(c.aileron_rad);
  values[static_cast<std::size_t>(K::kRudderDeg)] = rad_to_deg(c.rudder_rad);
  values[static_cast<std::size_t>(K::kSpoilerDeg)] = rad_to_deg(c.spoiler_rad);
  values[static_cast<std::size_t>(K::kThrottle)] = c.throttle_lagged;
  return values;
}

bool is_spoiler_field(double AeroCoefficients::*field) {
  return field == &AeroCoefficients::side_spoiler || field == &AeroCoefficients::roll_spoiler ||
         field == &AeroCoefficients::yaw_spoiler;
}

}  // namespace

void SweptDatabase::evaluate(const FlightCondition& condition, AeroCoefficients& out,
                             LookupScratch& scratch) const {
  const std::array<double, kAxisKindCount> values = condition_values(condition);
  locate_all(aero_slots_, 0, values, scratch);
  const std::vector<ParameterSpec>& specs = parameter_specs();
  for (std::size_t i = 0; i < aero_.size(); ++i) {
    const bool locked_out = !spoilers_active_ && is_spoiler_field(specs[i].field);
    out.*(specs[i].field) = locked_out ? 0.0 : lookup(aero_[i], 0, values, scratch);
  }
  // CL(Λ, h, M, 0, α) for D12–D16: the same cell with the elevator at zero.
  const Entry& lift = aero_[kLiftIndex];
  const std::size_t dims = std::min(lift.table.dimensions(), kMaxTableDimensions);
  const std::size_t elevator = *lift.table.axis_index(K::kElevatorDeg);
  std::array<AxisPosition, kMaxTableDimensions> positions{};
  for (std::size_t d = 0; d < dims; ++d) {
    positions[d] = d == elevator ? lift_elevator_zero_ : scratch.positions[lift.slots[d]];
  }
  out.lift_elevator_zero =
      lift.table.interpolate(std::span<const AxisPosition>(positions.data(), dims)) * lift.scale;
}

SweptDatabase::SlopeCell SweptDatabase::alpha_slopes(const LookupScratch& scratch) const {
  // The slope of the multilinear interpolant along α in the current cell.
  const auto slope = [&](const Entry& entry) {
    const std::size_t dims = std::min(entry.table.dimensions(), kMaxTableDimensions);
    const std::size_t alpha = *entry.table.axis_index(K::kAlphaDeg);
    std::array<AxisPosition, kMaxTableDimensions> positions{};
    for (std::size_t d = 0; d < dims; ++d) {
      positions[d] = scratch.positions[entry.slots[d]];
    }
    const std::span<const AxisPosition> span(positions.data(), dims);
    positions[alpha].fraction = 0.0;
    const double low = entry.table.interpolate(span);
    positions[alpha].fraction = 1.0;
    const double high = entry.table.interpolate(span);
    const std::vector<double>& bp = entry.table.axes()[alpha].breakpoints;
    const std::uint32_t i = positions[alpha].index;
    return (high - low) / (bp[i + 1] - bp[i]) * kDegPerRad * entry.scale;
  };
  return {slope(aero_[kLiftIndex]), slope(aero_[kPitchIndex])};
}

void SweptDatabase::evaluate(const FlightCondition& condition, const MassProperties& mass,
                             AeroCoefficients& out, LookupScratch& scratch) const {
  evaluate(condition, out, scratch);
  transfer_to_cg(mass, condition.alpha_rad, alpha_slopes(scratch), out);
}

// Rigid transfer of forces and moments from the moment reference to the cg,
// x aft and z down of the reference by dx, dz: the reference point moves
// with the rates (Δα = −2 (dx/c̄) q̂, Δβ = 2 (dx/b) r̂ + 2 (dz/b) p̂) and the
// forces acting there add moments about the cg.
void SweptDatabase::transfer_to_cg(const MassProperties& mass, double alpha_rad,
                                   const SlopeCell& slopes, AeroCoefficients& out) const {
  const double c = reference_chord_m_;
  const double b = reference_span_m_;
  const double ex = (mass.xcg_m - moment_reference_.x_m) / c;
  const double ez = (mass.zcg_m - moment_reference_.z_m) / c;
  const double lx = (mass.xcg_m - moment_reference_.x_m) / b;
  const double lz = (mass.zcg_m - moment_reference_.z_m) / b;
  const AeroCoefficients ref = out;
  const double drag = drag_breakdown(ref, 0.0).total;
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);

  out.pitch = ref.pitch + ex * (ref.lift * ca + drag * sa) + ez * (drag * ca - ref.lift * sa);
  out.lift_q_per_rad = ref.lift_q_per_rad - 2.0 * ex * slopes.lift_per_rad;
  out.pitch_q_per_rad =
      ref.pitch_q_per_rad - 2.0 * ex * slopes.pitch_per_rad + ex * out.lift_q_per_rad;
  out.pitch_alphadot_per_rad = ref.pitch_alphadot_per_rad + ex * ref.lift_alphadot_per_rad;

  out.roll_beta_per_rad = ref.roll_beta_per_rad + lz * ref.side_beta_per_rad;
  out.yaw_beta_per_rad = ref.yaw_beta_per_rad + lx * ref.side_beta_per_rad;
  out.side_p_per_rad = ref.side_p_per_rad + 2.0 * lz * ref.side_beta_per_rad;
  out.side_r_per_rad = ref.side_r_per_rad + 2.0 * lx * ref.side_beta_per_rad;
  out.roll_p_per_rad =
      ref.roll_p_per_rad + 2.0 * lz * ref.roll_beta_per_rad + lz * out.side_p_per_rad;
  out.roll_r_per_rad =
      ref.roll_r_per_rad + 2.0 * lx * ref.roll_beta_per_rad + lz * out.side_r_per_rad;
  out.yaw_p_per_rad = ref.yaw_p_per_rad + 2.0 * lz * ref.yaw_beta_per_rad + lx * out.side_p_per_rad;
  out.yaw_r_per_rad = ref.yaw_r_per_rad + 2.0 * lx * ref.yaw_beta_per_rad + lx * out.side_r_per_rad;
  out.roll_aileron_per_rad = ref.roll_aileron_per_rad + lz * ref.side_aileron_per_rad;
  out.yaw_aileron_per_rad = ref.yaw_aileron_per_rad + lx * ref.side_aileron_per_rad;
  out.roll_rudder_per_rad = ref.roll_rudder_per_rad + lz * ref.side_rudder_per_rad;
  out.yaw_rudder_per_rad = ref.yaw_rudder_per_rad + lx * ref.side_rudder_per_rad;
  out.roll_spoiler = ref.roll_spoiler + lz * ref.side_spoiler;
  out.yaw_spoiler = ref.yaw_spoiler + lx * ref.side_spoiler;
}

PropulsionOutput SweptDatabase::propulsion(double altitude_m, double mach, double throttle_lagged,
                                           LookupScratch& scratch) const {
  std::array<double, kAxisKindCount> values{};
  values[static_cast<std::size_t>(K::kAltitudeFt)] = m_to_ft(altitude_m);
  values[static_cast<std::size_t>(K::kMach)] = mach;
  values[static_cast<std::size_t>(K::kThrottle)] = throttle_lagged;
  const std::size_t offset = aero_slots_.size();
  locate_all(engine_slots_, offset, values, scratch);
  return {lookup(engine_[0], offset, values, scratch) * thrust_to_N_,
          lookup(engine_[1], offset, values, scratch)};
}

MassProperties SweptDatabase::mass_properties(double mass_kg) const {
  const auto at = [&](std::size_t i) {
    const Table& table = mass_[i];
    const AxisPosition position = locate_unhinted(table.axes()[0], mass_kg);
    return table.interpolate(std::span<const AxisPosition>(&position, 1));
  };
  MassProperties m;
  m.mass_kg = mass_kg;
  m.ixx_kgm2 = at(0);
  m.iyy_kgm2 = at(1);
  m.izz_kgm2 = at(2);
  m.ixz_kgm2 = at(3);
  m.xcg_m = at(4);
  m.zcg_m = at(5);
  return m;
}

}  // namespace f111
