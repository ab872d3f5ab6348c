#include "f111/database/aircraft_database.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>

#include "axis_search.h"
#include "f111/airframe/aero_build_up.h"
#include "f111/airframe/airframe_geometry.h"
#include "f111/common/data_path.h"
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
constexpr std::size_t kMassTableCount = kInertiaTables.size() + kCentreTables.size();
// Where each of them goes, in that order.
constexpr std::array<double MassProperties::*, kMassTableCount> kMassFields = {
    &MassProperties::ixx_kgm2, &MassProperties::iyy_kgm2, &MassProperties::izz_kgm2,
    &MassProperties::ixz_kgm2, &MassProperties::xcg_m,    &MassProperties::zcg_m};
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
  // A negative fuel flow would make the mass rise as the engines burn.
  const std::span<const double> flow = set.at("fuel_flow").data();
  for (std::size_t i = 0; i < flow.size(); ++i) {
    if (!(flow[i] >= 0.0)) {
      fail(set, fmt::format("tables.fuel_flow.data[{}]", i), fmt::format("{:g}", flow[i]),
           "a fuel flow of 0 lb/h or more", "negative fuel flow");
    }
  }
}

// The inertia matrix must be positive definite at every breakpoint (eq.
// A5 divides by Ixx Izz - Ixz^2), checked here so that a bad table is a
// bad input naming the file before any output exists; tables of the same
// shape are compared point by point.
void check_inertia_definite(const TableSet& set) {
  for (const std::string_view name : {"Ixx", "Iyy", "Izz"}) {
    const std::span<const double> data = set.at(name).data();
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (!(data[i] > 0.0)) {
        fail(set, fmt::format("tables.{}.data[{}]", name, i), fmt::format("{:g}", data[i]),
             "a moment of inertia above 0 kg m^2", "the inertia matrix must be positive definite");
      }
    }
  }
  const std::span<const double> ixx = set.at("Ixx").data();
  const std::span<const double> izz = set.at("Izz").data();
  const std::span<const double> ixz = set.at("Ixz").data();
  if (ixx.size() != izz.size() || ixx.size() != ixz.size()) return;
  for (std::size_t i = 0; i < ixx.size(); ++i) {
    if (!(ixx[i] * izz[i] - ixz[i] * ixz[i] > 0.0)) {
      fail(set, fmt::format("tables.Ixz.data[{}]", i), fmt::format("{:g}", ixz[i]),
           fmt::format("|Ixz| below sqrt(Ixx Izz) = {:g} kg m^2", std::sqrt(ixx[i] * izz[i])),
           "the inertia matrix must be positive definite (Ixx Izz - Ixz^2 > 0)");
    }
  }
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
  check_inertia_definite(set);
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

// TableSet keeps its metadata as JSON text (table.h stays JSON-free).
nlohmann::json metadata_object(const TableSet& set, const char* key) {
  const nlohmann::json metadata = nlohmann::json::parse(set.metadata_json());
  const auto found = metadata.find(key);
  if (found == metadata.end()) {
    return nlohmann::json::object();
  }
  if (!found->is_object()) {
    fail(set, std::string("metadata.") + key, found->dump(), "an object", "bad metadata value");
  }
  return *found;
}

// metadata.empty_mass_kg, else the lightest breakpoint of the mass axis.
double read_empty_mass(const TableSet& set) {
  const Table& inertia = set.at(kInertiaTables.front());
  const TableAxis& mass_axis = inertia.axes()[*inertia.axis_index(K::kMassKg)];
  const double lightest_kg = mass_axis.breakpoints.front();
  const double empty_kg = metadata_number(set, nlohmann::json::parse(set.metadata_json()),
                                          "empty_mass_kg", "metadata", lightest_kg);
  if (!(empty_kg > 0.0)) {
    fail(set, "metadata.empty_mass_kg", fmt::format("{:g}", empty_kg), "a mass > 0 kg",
         "bad metadata value");
  }
  return empty_kg;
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

bool is_spoiler_field(double AeroCoefficients::*field) {
  return field == &AeroCoefficients::side_spoiler || field == &AeroCoefficients::roll_spoiler ||
         field == &AeroCoefficients::yaw_spoiler;
}

// Pool slots after the located ones, rewritten on every evaluation: CL's
// elevator at zero, and the low and high α faces of the CL and Cm0 cells.
constexpr std::size_t kDerivedSlotCount = 5;

// A stack interleaves its tables as one array with a table axis inserted
// before the last axis, so that the corners of the located cell sit at the
// same offsets in every table and one base index serves them all, while
// each table's two corners along the last axis stay adjacent.
//
// The blend below is Table::interpolate's, operation for operation (halves
// of the cell along axis D weighted 1 − f and f, down to the pairs along
// the last axis, each pair blended as one SIMD pair, then the pair), so
// that a stacked look-up returns exactly the number Table::interpolate
// returns for that table.
#if defined(__GNUC__)
// GCC/Clang vector extension: SSE2 on x86-64, NEON on AArch64, no flags.
using CellEdge = double __attribute__((vector_size(2 * sizeof(double))));

[[gnu::always_inline]] inline CellEdge load_edge(const double* p) {
  CellEdge edge;
  std::memcpy(&edge, p, sizeof edge);
  return edge;
}
#else
struct CellEdge {
  double low;
  double high;
  CellEdge operator+(const CellEdge& b) const { return {low + b.low, high + b.high}; }
  double operator[](int i) const { return i == 0 ? low : high; }
};
inline CellEdge operator*(double w, const CellEdge& e) { return {w * e.low, w * e.high}; }
inline CellEdge load_edge(const double* p) { return {p[0], p[1]}; }
#endif

// Inlined whole into each stack's loop, so that the cell stays in
// registers. lower[d] is 1 − upper[d], computed once per stack.
template <std::size_t D, std::size_t N>
[[gnu::always_inline]] inline CellEdge blend_cell(const double* cell, const std::size_t* strides,
                                                  const double* lower, const double* upper) {
  if constexpr (D + 1 == N) {
    return load_edge(cell);
  } else {
    return lower[D] * blend_cell<D + 1, N>(cell, strides, lower, upper) +
           upper[D] * blend_cell<D + 1, N>(cell + strides[D], strides, lower, upper);
  }
}

// The tables of a stack at one cell: its data, strides and table count.
struct StackView {
  const double* data;
  const std::size_t* strides;
  std::size_t table_stride;
  std::size_t count;
};

// Calls sink(k, value, edge) for the k-th table of the stack, edge being
// the pair along the last axis that value blends (meaningless for 0-D).
template <std::size_t N, typename Sink>
[[gnu::always_inline]] inline void interpolate_stacked(const StackView& stack,
                                                       const AxisPosition* pool,
                                                       const std::uint8_t* slots, Sink& sink) {
  std::array<double, N> upper{};
  std::array<double, N> lower{};
  std::size_t base = 0;
  for (std::size_t d = 0; d < N; ++d) {
    const AxisPosition& position = pool[slots[d]];
    base += position.index * stack.strides[d];
    upper[d] = position.fraction;
    lower[d] = 1.0 - upper[d];
  }
  const double* cell = stack.data + base;
  for (std::size_t k = 0; k < stack.count; ++k, cell += stack.table_stride) {
    if constexpr (N == 0) {
      sink(k, cell[0], CellEdge{cell[0], cell[0]});
    } else {
      const CellEdge edge = blend_cell<0, N>(cell, stack.strides, lower.data(), upper.data());
      sink(k, lower[N - 1] * edge[0] + upper[N - 1] * edge[1], edge);
    }
  }
}

template <typename Sink>
void interpolate_view(std::size_t dimensions, const StackView& view, const AxisPosition* pool,
                      const std::uint8_t* slots, Sink&& sink) {
  switch (dimensions) {
    case 0:
      return interpolate_stacked<0>(view, pool, slots, sink);
    case 1:
      return interpolate_stacked<1>(view, pool, slots, sink);
    case 2:
      return interpolate_stacked<2>(view, pool, slots, sink);
    case 3:
      return interpolate_stacked<3>(view, pool, slots, sink);
    case 4:
      return interpolate_stacked<4>(view, pool, slots, sink);
    case 5:
      return interpolate_stacked<5>(view, pool, slots, sink);
    default:
      return interpolate_stacked<6>(view, pool, slots, sink);
  }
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

std::filesystem::path default_database_directory() { return default_data_dir() / "database"; }

AircraftDatabase::AircraftDatabase(TableSet aerodynamics, TableSet propulsion,
                                   TableSet mass_properties)
    : aerodynamics_(std::move(aerodynamics)),
      propulsion_(std::move(propulsion)),
      mass_properties_(std::move(mass_properties)) {
  validate_aerodynamics(aerodynamics_);
  validate_propulsion(propulsion_);
  validate_mass(mass_properties_);
  moment_reference_ = read_moment_reference(aerodynamics_);
  empty_mass_kg_ = read_empty_mass(mass_properties_);
  source_ = aerodynamics_.source();
}

AircraftDatabase AircraftDatabase::load(const DatabaseFiles& files) {
  return AircraftDatabase(load_table_set(files.aerodynamics), load_table_set(files.propulsion),
                          load_table_set(files.mass_properties));
}

AircraftDatabase AircraftDatabase::load(const std::filesystem::path& directory,
                                        std::string_view variant) {
  AircraftDatabase database = load(database_files(directory, variant));
  database.source_ = directory.string();
  return database;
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

  // Each distinct (breakpoints, mirrored) axis gets one pool slot, located
  // once per evaluation however many tables read it.
  const auto add_entry = [](std::vector<SweptDatabase::Entry>& entries,
                            std::vector<SweptDatabase::Slot>& slots, std::size_t first_slot,
                            Table table, double scale) {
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
        SweptDatabase::Slot fresh;
        fresh.axis = axes[d];
        fresh.mirrored = mirrored;
        slots.push_back(std::move(fresh));
      }
      const std::size_t pool_slot = first_slot + slot;
      if (pool_slot < kMaxLookupAxes) {  // beyond: rejected below, before any look-up
        entry.slots[d] = static_cast<std::uint8_t>(pool_slot);
        entry.slot_mask |= std::uint64_t{1} << pool_slot;
      }
      if (axes[d].kind == K::kSpoilerDeg) {
        entry.odd_in_spoiler = mirrored;
      }
    }
    entries.push_back(std::move(entry));
  };

  if (parameter_specs().size() > SweptDatabase::kMaxEntries) {
    throw std::logic_error("aircraft database: more Table D1 parameters than kMaxEntries");
  }
  for (const ParameterSpec& spec : parameter_specs()) {
    const Table& table = aerodynamics_.at(spec.name);
    const double scale = table.units() == "1/deg" ? kDegPerRad : 1.0;
    add_entry(view.aero_, view.aero_slots_, 0, sliced_at_sweep(table, sweep_deg), scale);
    view.aero_.back().field = spec.field;
    view.aero_.back().locked_out = !view.spoilers_active_ && is_spoiler_field(spec.field);
  }
  const Table& thrust = propulsion_.at("thrust");
  view.thrust_to_N_ = thrust.units() == "lbf" ? kNewtonsPerPoundForce : 1.0;
  const std::size_t engine_first_slot = view.aero_slots_.size();
  add_entry(view.engine_, view.engine_slots_, engine_first_slot, thrust, 1.0);
  add_entry(view.engine_, view.engine_slots_, engine_first_slot, propulsion_.at("fuel_flow"), 1.0);
  const std::size_t pool_size =
      view.aero_slots_.size() + view.engine_slots_.size() + kDerivedSlotCount;
  if (pool_size > kMaxLookupAxes) {
    throw InputError(InputErrorDetail{
        aerodynamics_.source(), "tables (axes)",
        std::to_string(view.aero_slots_.size() + view.engine_slots_.size()),
        fmt::format("at most {} distinct breakpoint vectors", kMaxLookupAxes - kDerivedSlotCount),
        "too many distinct axes for LookupScratch"});
  }
  // Table 2: a pool of its own, located per call (mass_properties has no scratch).
  for (const std::string_view name : kInertiaTables) {
    add_entry(view.mass_, view.mass_slots_, 0,
              sliced_at_sweep(mass_properties_.at(name), sweep_deg), 1.0);
  }
  for (const std::string_view name : kCentreTables) {
    add_entry(view.mass_, view.mass_slots_, 0,
              sliced_at_sweep(mass_properties_.at(name), sweep_deg), 1.0);
  }
  for (std::vector<SweptDatabase::Slot>* slots :
       {&view.aero_slots_, &view.engine_slots_, &view.mass_slots_}) {
    for (SweptDatabase::Slot& slot : *slots) {
      const std::vector<double>& bp = slot.axis.breakpoints;
      slot.value = static_cast<std::uint8_t>(kind_slot(slot.axis.kind));
      slot.first_point = static_cast<std::uint32_t>(view.points_.size());
      slot.point_count = static_cast<std::uint32_t>(bp.size());
      view.points_.insert(view.points_.end(), bp.begin(), bp.end());
    }
  }
  view.aero_stacks_ = SweptDatabase::make_stacks(view.aero_);
  view.engine_stacks_ = SweptDatabase::make_stacks(view.engine_);
  view.mass_stacks_ = SweptDatabase::make_stacks(view.mass_);

  // Derived pool slots, after the located ones.
  auto next_slot = static_cast<std::uint8_t>(engine_first_slot + view.engine_slots_.size());
  const auto stack_of = [&](std::size_t entry) {
    std::size_t stack = 0;
    while (std::find(view.aero_stacks_[stack].members.begin(),
                     view.aero_stacks_[stack].members.end(),
                     entry) == view.aero_stacks_[stack].members.end()) {
      ++stack;
    }
    return stack;
  };
  const SweptDatabase::Entry& lift = view.aero_[kLiftIndex];
  const std::size_t elevator = *lift.table.axis_index(K::kElevatorDeg);
  view.lift_stack_ = stack_of(kLiftIndex);
  view.lift_elevator_zero_ = locate_unhinted(lift.table.axes()[elevator], 0.0);
  view.lift_elevator_zero_slot_ = next_slot++;
  view.lift_elevator_zero_slots_ = lift.slots;
  view.lift_elevator_zero_slots_[elevator] = view.lift_elevator_zero_slot_;
  const auto alpha_faces = [&](std::size_t entry) {
    SweptDatabase::AlphaFaces faces;
    faces.entry = entry;
    faces.stack = stack_of(entry);
    faces.alpha_axis = *view.aero_[entry].table.axis_index(K::kAlphaDeg);
    faces.from_edges = faces.alpha_axis + 1 == view.aero_[entry].table.dimensions();
    faces.alpha_slot = view.aero_[entry].slots[faces.alpha_axis];
    faces.low_slot = next_slot++;
    faces.high_slot = next_slot++;
    faces.low = view.aero_[entry].slots;
    faces.low[faces.alpha_axis] = faces.low_slot;
    faces.high = view.aero_[entry].slots;
    faces.high[faces.alpha_axis] = faces.high_slot;
    return faces;
  };
  view.lift_faces_ = alpha_faces(kLiftIndex);
  view.pitch_faces_ = alpha_faces(kPitchIndex);
  for (const SweptDatabase::AlphaFaces& faces : {view.lift_faces_, view.pitch_faces_}) {
    view.aero_stacks_[faces.stack].gives_faces |= faces.from_edges;
  }
  const std::vector<std::size_t>& lift_members = view.aero_stacks_[view.lift_stack_].members;
  view.lift_position_ = static_cast<std::size_t>(
      std::find(lift_members.begin(), lift_members.end(), kLiftIndex) - lift_members.begin());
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

std::vector<SweptDatabase::TableStack> SweptDatabase::make_stacks(
    const std::vector<Entry>& entries) {
  std::vector<TableStack> stacks;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& entry = entries[i];
    // Equal slots are equal breakpoint vectors, in the same axis order.
    auto stack = std::find_if(stacks.begin(), stacks.end(), [&](const TableStack& s) {
      return s.dimensions == entry.table.dimensions() && s.slots == entry.slots;
    });
    if (stack == stacks.end()) {
      TableStack fresh;
      fresh.dimensions = entry.table.dimensions();
      fresh.slots = entry.slots;
      stacks.push_back(std::move(fresh));
      stack = stacks.end() - 1;
    }
    stack->members.push_back(i);
  }
  for (TableStack& stack : stacks) {
    const Table& first = entries[stack.members.front()].table;
    const std::size_t n = stack.dimensions;
    const std::size_t count = stack.members.size();
    const std::size_t row = n == 0 ? 1 : first.axes()[n - 1].breakpoints.size();
    stack.table_stride = row;
    for (std::size_t d = 0; d < n; ++d) {
      stack.strides[d] = d + 1 == n ? 1 : first.stride(d) * count;
    }
    stack.data.resize(first.data().size() * count);
    for (std::size_t k = 0; k < count; ++k) {
      const std::span<const double> data = entries[stack.members[k]].table.data();
      for (std::size_t f = 0; f < data.size(); ++f) {
        stack.data[(f / row * count + k) * row + f % row] = data[f];
      }
    }
    for (const std::size_t m : stack.members) {
      stack.targets.push_back({entries[m].field, entries[m].scale, m});
      stack.scaled = stack.scaled || entries[m].scale != 1.0;
    }
    stack.slot_mask = entries[stack.members.front()].slot_mask;
    stack.odd_in_spoiler = entries[stack.members.front()].odd_in_spoiler;
    // Only the spoiler increments have a spoiler axis, so a stack is locked
    // out whole or not at all.
    stack.locked_out = std::all_of(stack.members.begin(), stack.members.end(),
                                   [&](std::size_t i) { return entries[i].locked_out; });
  }
  // By dimension, so that the kernel dispatch changes as seldom as possible.
  std::stable_sort(stacks.begin(), stacks.end(), [](const TableStack& a, const TableStack& b) {
    return a.dimensions < b.dimensions;
  });
  return stacks;
}

template <typename Sink>
void SweptDatabase::interpolate(const TableStack& stack, std::span<const AxisPosition> pool,
                                const Slots& slots, Sink&& sink) {
  const StackView view{stack.data.data(), stack.strides.data(), stack.table_stride,
                       stack.members.size()};
  interpolate_view(stack.dimensions, view, pool.data(), slots.data(), sink);
}

double SweptDatabase::interpolate_member(const TableStack& stack, std::size_t position,
                                         std::span<const AxisPosition> pool, const Slots& slots) {
  const StackView view{stack.data.data() + position * stack.table_stride, stack.strides.data(),
                       stack.table_stride, 1};
  double value = 0.0;
  interpolate_view(stack.dimensions, view, pool.data(), slots.data(),
                   [&](std::size_t /*k*/, double v, CellEdge /*edge*/) { value = v; });
  return value;
}

std::uint64_t SweptDatabase::locate_all(const std::vector<Slot>& slots, std::size_t first_slot,
                                        const AxisValues& values, LookupScratch& scratch) const {
  std::uint64_t clamped = 0;
  std::size_t s = first_slot;
  const double* points = points_.data();
  for (const Slot& slot : slots) {
    const double value = values[slot.value];
    const AxisPosition position =
        axis_search::locate(points + slot.first_point, slot.point_count,
                            slot.mirrored ? std::abs(value) : value, scratch.hints[s]);
    // Field by field, and the flags only when set: a wide copy of the
    // just-returned struct would read across its separately stored fields,
    // which stalls store-to-load forwarding on every look-up.
    AxisPosition& pooled = scratch.positions[s];
    pooled.index = position.index;
    pooled.fraction = position.fraction;
    pooled.below = false;
    pooled.above = false;
    if (position.clamped()) [[unlikely]] {
      pooled.below = position.below;
      pooled.above = position.above;
      clamped |= std::uint64_t{1} << s;
    }
    scratch.hints[s] = position.index;
    ++s;
  }
  return clamped;
}

// Counts a clamped look-up with the requested (signed, unmirrored) values.
void SweptDatabase::record_clamped(const Entry& entry, const AxisValues& values,
                                   LookupScratch& scratch) const {
  const std::size_t dims = std::min(entry.table.dimensions(), kMaxTableDimensions);
  std::array<AxisPosition, kMaxTableDimensions> positions{};
  std::array<double, kMaxTableDimensions> requested{};
  for (std::size_t d = 0; d < dims; ++d) {
    positions[d] = scratch.positions[entry.slots[d]];
    requested[d] = values[kind_slot(entry.table.axes()[d].kind)];
  }
  scratch.stats.record(entry.table, std::span<const AxisPosition>(positions.data(), dims),
                       std::span<const double>(requested.data(), dims));
}

void SweptDatabase::record_clamped(const TableStack& stack, const std::vector<Entry>& entries,
                                   const AxisValues& values, LookupScratch& scratch) const {
  for (const std::size_t m : stack.members) {
    record_clamped(entries[m], values, scratch);
  }
}

namespace {

std::array<double, kAxisKindCount> condition_values(const FlightCondition& c) {
  std::array<double, kAxisKindCount> values{};
  values[kind_slot(K::kAltitudeFt)] = m_to_ft(c.altitude_m);
  values[kind_slot(K::kMach)] = c.mach;
  values[kind_slot(K::kAlphaDeg)] = rad_to_deg(c.alpha_rad);
  values[kind_slot(K::kElevatorDeg)] = rad_to_deg(c.elevator_rad);
  values[kind_slot(K::kAileronDeg)] = rad_to_deg(c.aileron_rad);
  values[kind_slot(K::kRudderDeg)] = rad_to_deg(c.rudder_rad);
  values[kind_slot(K::kSpoilerDeg)] = rad_to_deg(c.spoiler_rad);
  values[kind_slot(K::kThrottle)] = c.throttle_lagged;
  return values;
}

}  // namespace

void SweptDatabase::evaluate_tables(const FlightCondition& condition, AeroCoefficients& out,
                                    LookupScratch& scratch, FaceValues* faces) const {
  const AxisValues values = condition_values(condition);
  const std::uint64_t clamped = locate_all(aero_slots_, 0, values, scratch);
  // Odd increments are stored for δs >= 0 only (a mirrored axis).
  const double spoiler_sign = values[kind_slot(K::kSpoilerDeg)] < 0.0 ? -1.0 : 1.0;
  for (const TableStack& stack : aero_stacks_) {
    const Target* targets = stack.targets.data();
    if (stack.locked_out) [[unlikely]] {
      for (std::size_t k = 0; k < stack.members.size(); ++k) {
        out.*(targets[k].field) = 0.0;
      }
      continue;
    }
    if ((stack.slot_mask & clamped) != 0) [[unlikely]] {
      record_clamped(stack, aero_, values, scratch);
    }
    // value * sign * scale, each factor skipped where it is exactly 1
    // (x * 1 is x, bit for bit).
    const bool odd = stack.odd_in_spoiler;
    const bool scaled = stack.scaled;
    const auto store = [&](std::size_t k, double value) {
      double v = value;
      if (odd) {
        v = v * spoiler_sign;
      }
      if (scaled) {
        v = v * targets[k].scale;
      }
      out.*(targets[k].field) = v;
    };
    if (faces != nullptr && stack.gives_faces) {
      interpolate(stack, scratch.positions, stack.slots,
                  [&](std::size_t k, double value, CellEdge edge) {
                    store(k, value);
                    faces->low[targets[k].entry] = edge[0];
                    faces->high[targets[k].entry] = edge[1];
                  });
    } else {
      interpolate(stack, scratch.positions, stack.slots,
                  [&](std::size_t k, double value, CellEdge /*edge*/) { store(k, value); });
    }
  }
  // CL(Λ, h, M, 0, α) for D12–D16: the same cell with the elevator at zero.
  scratch.positions[lift_elevator_zero_slot_] = lift_elevator_zero_;
  out.lift_elevator_zero = interpolate_member(aero_stacks_[lift_stack_], lift_position_,
                                              scratch.positions, lift_elevator_zero_slots_) *
                           aero_[kLiftIndex].scale;
}

void SweptDatabase::evaluate(const FlightCondition& condition, AeroCoefficients& out,
                             LookupScratch& scratch) const {
  evaluate_tables(condition, out, scratch, nullptr);
}

// The slope of the multilinear interpolant along α in the located cell: the
// difference of the cell's two α faces over the cell width. A face is the
// interpolation with α's fraction at 0 or 1, which is exactly the value the
// last blend weights by 1 (up to the sign of a zero).
SweptDatabase::SlopeCell SweptDatabase::alpha_slopes(LookupScratch& scratch,
                                                     FaceValues& faces) const {
  const auto interpolate_faces = [&](const AlphaFaces& alpha_faces) {
    const AxisPosition& alpha = scratch.positions[alpha_faces.alpha_slot];
    for (const std::uint8_t face : {alpha_faces.low_slot, alpha_faces.high_slot}) {
      AxisPosition& position = scratch.positions[face];
      position.index = alpha.index;
      position.fraction = face == alpha_faces.low_slot ? 0.0 : 1.0;
    }
    const TableStack& stack = aero_stacks_[alpha_faces.stack];
    interpolate(stack, scratch.positions, alpha_faces.low,
                [&](std::size_t k, double value, CellEdge /*edge*/) {
                  faces.low[stack.members[k]] = value;
                });
    interpolate(stack, scratch.positions, alpha_faces.high,
                [&](std::size_t k, double value, CellEdge /*edge*/) {
                  faces.high[stack.members[k]] = value;
                });
  };
  const auto slope = [&](const AlphaFaces& alpha_faces) {
    const Entry& entry = aero_[alpha_faces.entry];
    const std::vector<double>& bp = entry.table.axes()[alpha_faces.alpha_axis].breakpoints;
    const std::uint32_t i = scratch.positions[alpha_faces.alpha_slot].index;
    return (faces.high[alpha_faces.entry] - faces.low[alpha_faces.entry]) / (bp[i + 1] - bp[i]) *
           kDegPerRad * entry.scale;
  };
  if (!lift_faces_.from_edges) {
    interpolate_faces(lift_faces_);
  }
  // One pass over a shared stack gives both.
  if (!pitch_faces_.from_edges && pitch_faces_.stack != lift_faces_.stack) {
    interpolate_faces(pitch_faces_);
  }
  return {slope(lift_faces_), slope(pitch_faces_)};
}

void SweptDatabase::evaluate(const FlightCondition& condition, const MassProperties& mass,
                             AeroCoefficients& out, LookupScratch& scratch) const {
  FaceValues faces;
  evaluate_tables(condition, out, scratch, &faces);
  transfer_to_cg(mass, condition.alpha_rad, alpha_slopes(scratch, faces), out);
}

// Rigid transfer of forces and moments from the moment reference to the cg,
// x aft and z down of the reference by dx, dz: the reference point moves
// with the rates (Δα = −2 (dx/c̄) q̂, Δβ = 2 (dx/b) r̂ + 2 (dz/b) p̂) and the
// forces acting there add moments about the cg. Updated in place; Clβ and
// Cnβ are kept from before the transfer for the rate terms that use them.
void SweptDatabase::transfer_to_cg(const MassProperties& mass, double alpha_rad,
                                   const SlopeCell& slopes, AeroCoefficients& out) const {
  const double c = reference_chord_m_;
  const double b = reference_span_m_;
  const double ex = (mass.xcg_m - moment_reference_.x_m) / c;
  const double ez = (mass.zcg_m - moment_reference_.z_m) / c;
  const double lx = (mass.xcg_m - moment_reference_.x_m) / b;
  const double lz = (mass.zcg_m - moment_reference_.z_m) / b;
  const double drag = drag_breakdown(out, 0.0).total;
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  const double roll_beta = out.roll_beta_per_rad;
  const double yaw_beta = out.yaw_beta_per_rad;

  out.pitch = out.pitch + ex * (out.lift * ca + drag * sa) + ez * (drag * ca - out.lift * sa);
  out.lift_q_per_rad = out.lift_q_per_rad - 2.0 * ex * slopes.lift_per_rad;
  out.pitch_q_per_rad =
      out.pitch_q_per_rad - 2.0 * ex * slopes.pitch_per_rad + ex * out.lift_q_per_rad;
  out.pitch_alphadot_per_rad = out.pitch_alphadot_per_rad + ex * out.lift_alphadot_per_rad;

  out.roll_beta_per_rad = out.roll_beta_per_rad + lz * out.side_beta_per_rad;
  out.yaw_beta_per_rad = out.yaw_beta_per_rad + lx * out.side_beta_per_rad;
  out.side_p_per_rad = out.side_p_per_rad + 2.0 * lz * out.side_beta_per_rad;
  out.side_r_per_rad = out.side_r_per_rad + 2.0 * lx * out.side_beta_per_rad;
  out.roll_p_per_rad = out.roll_p_per_rad + 2.0 * lz * roll_beta + lz * out.side_p_per_rad;
  out.roll_r_per_rad = out.roll_r_per_rad + 2.0 * lx * roll_beta + lz * out.side_r_per_rad;
  out.yaw_p_per_rad = out.yaw_p_per_rad + 2.0 * lz * yaw_beta + lx * out.side_p_per_rad;
  out.yaw_r_per_rad = out.yaw_r_per_rad + 2.0 * lx * yaw_beta + lx * out.side_r_per_rad;
  out.roll_aileron_per_rad = out.roll_aileron_per_rad + lz * out.side_aileron_per_rad;
  out.yaw_aileron_per_rad = out.yaw_aileron_per_rad + lx * out.side_aileron_per_rad;
  out.roll_rudder_per_rad = out.roll_rudder_per_rad + lz * out.side_rudder_per_rad;
  out.yaw_rudder_per_rad = out.yaw_rudder_per_rad + lx * out.side_rudder_per_rad;
  out.roll_spoiler = out.roll_spoiler + lz * out.side_spoiler;
  out.yaw_spoiler = out.yaw_spoiler + lx * out.side_spoiler;
}

PropulsionOutput SweptDatabase::propulsion(double altitude_m, double mach, double throttle_lagged,
                                           LookupScratch& scratch) const {
  AxisValues values{};
  values[kind_slot(K::kAltitudeFt)] = m_to_ft(altitude_m);
  values[kind_slot(K::kMach)] = mach;
  values[kind_slot(K::kThrottle)] = throttle_lagged;
  const std::uint64_t clamped = locate_all(engine_slots_, aero_slots_.size(), values, scratch);
  std::array<double, 2> engine{};  // thrust (table unit), fuel flow
  for (const TableStack& stack : engine_stacks_) {
    if ((stack.slot_mask & clamped) != 0) [[unlikely]] {
      record_clamped(stack, engine_, values, scratch);
    }
    interpolate(stack, scratch.positions, stack.slots,
                [&](std::size_t k, double value, CellEdge /*edge*/) {
                  const std::size_t m = stack.members[k];
                  engine[m] = value * engine_[m].scale;
                });
  }
  return {engine[0] * thrust_to_N_, engine[1]};
}

MassProperties SweptDatabase::mass_properties(double mass_kg) const {
  // Table 2's schedules are 1-D in mass once the sweep is fixed; each stack
  // (normally one for all six) locates its mass axis once.
  MassProperties m;
  m.mass_kg = mass_kg;
  for (const TableStack& stack : mass_stacks_) {
    AxisPosition position;
    if (stack.dimensions != 0) {
      const Slot& slot = mass_slots_[stack.slots[0]];
      const std::uint32_t hint = slot.hint.get();
      position =
          axis_search::locate(points_.data() + slot.first_point, slot.point_count, mass_kg, hint);
      // Written only when the cell changes (rarely: fuel burns slowly), so
      // that threads sharing one model do not contend for the line.
      if (position.index != hint) {
        slot.hint.set(position.index);
      }
    }
    interpolate(stack, std::span<const AxisPosition>(&position, 1), Slots{},
                [&](std::size_t k, double value, CellEdge /*edge*/) {
                  m.*kMassFields[stack.members[k]] = value;
                });
  }
  return m;
}

}  // namespace f111
