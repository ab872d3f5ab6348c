#pragma once

// The aircraft database accessor (report Appendix D, Table D1, Table 2):
// every aerodynamic parameter, thrust and fuel flow at one flight condition
// in one allocation-free call, and the mass properties for a gross mass.
//
// AircraftDatabase is the const model: the three table files (aerodynamics of
// one variant, propulsion, mass properties), validated on construction.
// prepare() fixes the wing sweep for a run (report §2.2) by slicing every
// table once; the resulting SweptDatabase is what the aircraft model
// evaluates, with caller-owned LookupScratch (hints and out-of-range
// counters). Files are f111sim-tables/1 (docs/tables.md); the shipped ones
// are the open database of docs/database.md, and any user files with the
// same table names, axes and units drop in unchanged.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "f111/database/aero_data.h"
#include "f111/database/table.h"

namespace f111 {

// The aerodynamic databases of report §2.3: "windtunnel" (General Dynamics
// wind-tunnel data in the report, Appendix E's default) and "flighttest"
// (DSTO/ARDU flight-identified data).
inline constexpr std::array<std::string_view, 2> kAeroVariants = {"windtunnel", "flighttest"};

struct DatabaseFiles {
  std::filesystem::path aerodynamics;
  std::filesystem::path propulsion;
  std::filesystem::path mass_properties;
};

// The files of a variant in a data directory: aero_<variant>.json,
// propulsion.json and mass_properties.json. Throws InputError naming the
// allowed variants for any other name.
DatabaseFiles database_files(const std::filesystem::path& directory, std::string_view variant);

// data/database of the source tree if it exists, else the installed copy.
std::filesystem::path default_database_directory();

// The point the aerodynamic moments are referred to, from Table 2's datum
// (x aft, z down positive). Read from the aerodynamics file's metadata
// "moment_reference": {"x_m", "z_m"}; the shipped data use the datum itself.
struct MomentReference {
  double x_m = 0.0;
  double z_m = 0.0;
};

// The most distinct breakpoint vectors a database may use (one located
// position each per evaluation); the shipped database uses 14.
inline constexpr std::size_t kMaxLookupAxes = 64;

// Caller-owned working memory: one hint and one position per distinct axis,
// and the out-of-range counters of every clamped look-up (report them after
// a run with stats.report()). Never changes a result.
struct LookupScratch {
  std::array<std::uint32_t, kMaxLookupAxes> hints{};
  std::array<AxisPosition, kMaxLookupAxes> positions{};
  LookupStats stats;
};

class AircraftDatabase;

// The range of one table axis, in the axis unit.
struct TableRange {
  double min = 0.0;
  double max = 0.0;
};

// The database at one wing sweep. Cheap to copy; holds its own tables.
class SweptDatabase {
 public:
  double sweep_deg() const { return sweep_deg_; }
  const std::string& variant() const { return variant_; }
  // Spoilers supplement roll control only with the wings forward of 45°
  // (report §2.1); at Λ ≥ 45° every spoiler increment is zero.
  bool spoilers_active() const { return spoilers_active_; }
  const MomentReference& moment_reference() const { return moment_reference_; }
  // The α and δe ranges of the lift table (CL, Table D1): beyond them look-ups clamp.
  TableRange alpha_range_deg() const;
  TableRange elevator_range_deg() const;

  // Every Table D1 aerodynamic parameter at the condition, moments about the
  // moment reference. Static derivatives are converted to per radian.
  // No heap allocation (the first clamped look-up of a table allocates its
  // counter in scratch.stats).
  void evaluate(const FlightCondition& condition, AeroCoefficients& out,
                LookupScratch& scratch) const;

  // The same with the moments transferred to the cg of `mass` (report
  // Appendix D: corrections for cg position as fuel burns).
  void evaluate(const FlightCondition& condition, const MassProperties& mass, AeroCoefficients& out,
                LookupScratch& scratch) const;

  // Net thrust of both engines (N, T = 4.448 T~) and fuel flow (lb/h).
  PropulsionOutput propulsion(double altitude_m, double mach, double throttle_lagged,
                              LookupScratch& scratch) const;

  // Table 2 at a gross mass (clamped to the table's mass range).
  MassProperties mass_properties(double mass_kg) const;

 private:
  friend class AircraftDatabase;

  // A table sliced at the run's sweep, with the scratch slot of each axis.
  struct Entry {
    Table table;
    std::array<std::uint8_t, kMaxTableDimensions> slots{};
    double scale = 1.0;           // to the AeroCoefficients unit (per deg -> per rad)
    bool odd_in_spoiler = false;  // increments mirrored for negative deflection
  };
  // One distinct breakpoint vector and how its value is taken.
  struct Slot {
    TableAxis axis;
    // Even/odd tables stored for non-negative deflections only: the axis
    // starts at 0 and the look-up uses |value|.
    bool mirrored = false;
  };
  struct SlopeCell {
    double lift_per_rad = 0.0;
    double pitch_per_rad = 0.0;
  };

  SweptDatabase() = default;
  void locate_all(const std::vector<Slot>& slots, std::size_t offset,
                  const std::array<double, kAxisKindCount>& values, LookupScratch& scratch) const;
  double lookup(const Entry& entry, std::size_t offset,
                const std::array<double, kAxisKindCount>& values, LookupScratch& scratch) const;
  // dCL/dα and dCm0/dα of the located cell, per rad.
  SlopeCell alpha_slopes(const LookupScratch& scratch) const;
  void transfer_to_cg(const MassProperties& mass, double alpha_rad, const SlopeCell& slopes,
                      AeroCoefficients& out) const;

  double sweep_deg_ = 0.0;
  std::string variant_;
  bool spoilers_active_ = false;
  MomentReference moment_reference_;
  double reference_chord_m_ = 0.0;
  double reference_span_m_ = 0.0;
  std::vector<Entry> aero_;          // in the order of the parameter list in the .cc
  std::vector<Slot> aero_slots_;     // scratch slots 0 .. n-1
  std::vector<Entry> engine_;        // thrust, fuel flow
  std::vector<Slot> engine_slots_;   // scratch slots after the aerodynamic ones
  std::vector<Table> mass_;          // Ixx, Iyy, Izz, Ixz, xcg, zcg
  AxisPosition lift_elevator_zero_;  // CL's elevator axis at δe = 0
  double thrust_to_N_ = 1.0;
};

class AircraftDatabase {
 public:
  // Validates the sets: every Table D1 parameter and Table 2 quantity
  // present, with exactly its independent variables (Cyδa: any of sweep,
  // altitude, Mach, α, δe, δa, its dependencies being lost in the report's
  // OCR) and a known unit. Throws InputError naming the file, table and problem.
  AircraftDatabase(TableSet aerodynamics, TableSet propulsion, TableSet mass_properties);

  static AircraftDatabase load(const DatabaseFiles& files);
  // database_files(directory, variant), then load.
  static AircraftDatabase load(const std::filesystem::path& directory, std::string_view variant);

  const TableSet& aerodynamics() const { return aerodynamics_; }
  const TableSet& propulsion() const { return propulsion_; }
  const TableSet& mass_properties() const { return mass_properties_; }
  const MomentReference& moment_reference() const { return moment_reference_; }
  // The aerodynamics file's "variant" ("windtunnel", "flighttest" or a user's name).
  const std::string& variant() const { return aerodynamics_.variant(); }

  // Slices every table at the sweep. Throws InputError if the sweep lies
  // outside a table's sweep axis.
  SweptDatabase prepare(double sweep_deg) const;

 private:
  TableSet aerodynamics_;
  TableSet propulsion_;
  TableSet mass_properties_;
  MomentReference moment_reference_;
};

}  // namespace f111
