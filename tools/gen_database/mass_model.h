#pragma once

// Mass properties of the open F-111C model (report Table 2) from a
// component build-up: point masses with their own inertia (slender rods and
// cylinders), wing panels and wing fuel rotating with sweep, and a fuel
// burn sequence. Every number is an estimate; docs/database.md lists them
// with their reasoning and the resulting radii of gyration.

#include <array>
#include <cmath>

#include "geometry.h"

namespace f111::gen {

// A component in fuselage stations (m aft of the nose) and waterlines (m
// below the fuselage reference line). Symmetric pairs have lateral > 0 and
// carry the mass of both sides.
struct MassItem {
  double mass_kg = 0.0;
  double station_m = 0.0;
  double lateral_m = 0.0;
  double waterline_m = 0.0;
  // Inertia of the item about its own centre, body axes.
  double own_ixx = 0.0;
  double own_iyy = 0.0;
  double own_izz = 0.0;
};

// A slender body along x: length along the axis, radius across.
inline MassItem fuselage_item(double mass_kg, double station_m, double waterline_m, double length_m,
                              double radius_m, double lateral_m = 0.0) {
  const double along = mass_kg * length_m * length_m / 12.0;
  const double across = mass_kg * radius_m * radius_m / 2.0;
  return {mass_kg,
          station_m,
          lateral_m,
          waterline_m,
          across,
          along + across / 2.0,
          along + across / 2.0};
}

// Empty aircraft with crew, oil and unusable fuel: 22 300 kg.
struct EmptyAircraft {
  static constexpr double kForwardFuselage_kg = 3800.0;  // crew module, avionics, radar, nose gear
  static constexpr double kCentreFuselage_kg = 6100.0;   // carry-through box, glove, main gear, bay
  static constexpr double kAftFuselage_kg = 2300.0;
  static constexpr double kEngines_kg = 3800.0;    // 2 × TF30-P-3 with accessories
  static constexpr double kEquipment_kg = 2340.0;  // distributed systems
  static constexpr double kStabilators_kg = 760.0;
  static constexpr double kFin_kg = 500.0;
  static constexpr double kWingPanels_kg = 2700.0;   // both outer panels with slats, flaps, pylons
  static constexpr double kWingPanelRadius_m = 3.4;  // panel centroid from the pivot
  static constexpr double kPanelMassLineOffset_deg = 3.0;  // mass line swept 3° less than the LE
};

struct FuelTanks {
  static constexpr double kForward_kg = 6000.0;
  static constexpr double kForwardStation_m = 8.6;
  static constexpr double kForwardWaterline_m = -0.2;
  static constexpr double kAft_kg = 8500.0;
  static constexpr double kAftStation_m = 13.2;
  static constexpr double kAftWaterline_m = -0.3;
  static constexpr double kWing_kg = 4000.0;  // both wings, used first
  static constexpr double kWingRadius_m = 3.0;
  static constexpr double kWingTankLength_m = 5.5;
};

inline constexpr double kEmptyMass_kg =
    EmptyAircraft::kForwardFuselage_kg + EmptyAircraft::kCentreFuselage_kg +
    EmptyAircraft::kAftFuselage_kg + EmptyAircraft::kEngines_kg + EmptyAircraft::kEquipment_kg +
    EmptyAircraft::kStabilators_kg + EmptyAircraft::kFin_kg + EmptyAircraft::kWingPanels_kg;
inline constexpr double kFuelCapacity_kg =
    FuelTanks::kForward_kg + FuelTanks::kAft_kg + FuelTanks::kWing_kg;
inline constexpr double kMinMass_kg = 22600.0;  // report §2.1
inline constexpr double kMaxMass_kg = 40800.0;

// A rod of mass m and length L from the pivot region, centre at radius r
// along a line swept back by sweep_deg from the lateral axis.
inline MassItem swept_rod(double mass_kg, double radius_m, double length_m, double sweep_deg,
                          double waterline_m) {
  const double sweep = deg_to_rad(sweep_deg);
  const double rod = mass_kg * length_m * length_m / 12.0;
  const double spanwise = std::cos(sweep);
  const double chordwise = std::sin(sweep);
  return {mass_kg,
          kPivotStation_m + radius_m * chordwise,
          kPivotSemiSpan_m + radius_m * spanwise,
          waterline_m,
          rod * spanwise * spanwise,
          rod * chordwise * chordwise,
          rod};
}

inline std::array<MassItem, 8> empty_items(double sweep_deg) {
  using E = EmptyAircraft;
  const double mass_line = sweep_deg - E::kPanelMassLineOffset_deg;
  // Each half's mass at its area centroid (geometry.h).
  MassItem stabilators{E::kStabilators_kg,           kTailStation_m,
                       tail_half_moments().mean_y_m, kTailWaterline_m,
                       E::kStabilators_kg * 1.0,     E::kStabilators_kg * 0.8,
                       E::kStabilators_kg * 1.8};
  // A plate 3.0 m high with a 3.7 m mean chord.
  const MassItem fin{E::kFin_kg,
                     18.2,
                     0.0,
                     kFinWaterline_m,
                     E::kFin_kg * 3.0 * 3.0 / 12.0,
                     E::kFin_kg * (3.0 * 3.0 + 3.7 * 3.7) / 12.0,
                     E::kFin_kg * 3.7 * 3.7 / 12.0};
  return {fuselage_item(E::kForwardFuselage_kg, 5.0, 0.2, 8.0, 0.9),
          fuselage_item(E::kCentreFuselage_kg, 11.0, 0.3, 6.0, 1.1),
          fuselage_item(E::kAftFuselage_kg, 16.5, 0.0, 5.0, 0.9),
          fuselage_item(E::kEngines_kg, 15.5, 0.2, 6.1, 0.6, 0.75),
          fuselage_item(E::kEquipment_kg, 10.5, 0.2, 12.0, 1.0),
          stabilators,
          fin,
          swept_rod(E::kWingPanels_kg, E::kWingPanelRadius_m, kPanelLength_m, mass_line,
                    kWingWaterline_m)};
}

// Fuel on board for a gross mass: wing tanks empty first, then the two
// fuselage groups in proportion to their capacity (the fuel system keeps the
// fuselage fuel centroid fixed).
inline std::array<MassItem, 3> fuel_items(double mass_kg, double sweep_deg) {
  using F = FuelTanks;
  const double fuel = std::clamp(mass_kg - kEmptyMass_kg, 0.0, kFuelCapacity_kg);
  const double fuselage_capacity = F::kForward_kg + F::kAft_kg;
  const double fuselage_fuel = std::min(fuel, fuselage_capacity);
  const double wing_fuel = fuel - fuselage_fuel;
  const double forward = fuselage_fuel * F::kForward_kg / fuselage_capacity;
  const double aft = fuselage_fuel - forward;
  return {fuselage_item(forward, F::kForwardStation_m, F::kForwardWaterline_m, 3.5, 0.9),
          fuselage_item(aft, F::kAftStation_m, F::kAftWaterline_m, 4.0, 1.0),
          swept_rod(wing_fuel, F::kWingRadius_m, F::kWingTankLength_m,
                    sweep_deg - EmptyAircraft::kPanelMassLineOffset_deg, kWingWaterline_m)};
}

// Table 2 about the cg, body axes, with the cg position in fuselage
// stations and waterlines.
struct ComponentTotals {
  double mass_kg = 0.0;
  double station_m = 0.0;
  double waterline_m = 0.0;
  double ixx = 0.0;
  double iyy = 0.0;
  double izz = 0.0;
  double ixz = 0.0;  // ∫ x z dm, x forward, z down
};

template <typename Items>
void accumulate_first_moments(const Items& items, ComponentTotals& totals) {
  for (const MassItem& item : items) {
    totals.mass_kg += item.mass_kg;
    totals.station_m += item.mass_kg * item.station_m;
    totals.waterline_m += item.mass_kg * item.waterline_m;
  }
}

template <typename Items>
void accumulate_inertia(const Items& items, ComponentTotals& totals) {
  for (const MassItem& item : items) {
    const double x = -(item.station_m - totals.station_m);  // forward positive
    const double y = item.lateral_m;
    const double z = item.waterline_m - totals.waterline_m;
    totals.ixx += item.own_ixx + item.mass_kg * (y * y + z * z);
    totals.iyy += item.own_iyy + item.mass_kg * (x * x + z * z);
    totals.izz += item.own_izz + item.mass_kg * (x * x + y * y);
    totals.ixz += item.mass_kg * x * z;
  }
}

inline ComponentTotals aircraft_totals(double mass_kg, double sweep_deg) {
  const auto empty = empty_items(sweep_deg);
  const auto fuel = fuel_items(mass_kg, sweep_deg);
  ComponentTotals totals;
  accumulate_first_moments(empty, totals);
  accumulate_first_moments(fuel, totals);
  totals.station_m /= totals.mass_kg;
  totals.waterline_m /= totals.mass_kg;
  accumulate_inertia(empty, totals);
  accumulate_inertia(fuel, totals);
  return totals;
}

// The datum of the database: the cg of the Appendix E configuration. The
// aerodynamic moments are referred to it and Table 2's x_cg, z_cg are
// measured from it (aft and down positive).
inline constexpr double kDatumMass_kg = 30000.0;
inline constexpr double kDatumSweep_deg = 26.0;

struct Datum {
  double station_m = 0.0;
  double waterline_m = 0.0;
};

inline Datum datum() {
  const ComponentTotals at = aircraft_totals(kDatumMass_kg, kDatumSweep_deg);
  return {at.station_m, at.waterline_m};
}

}  // namespace f111::gen
