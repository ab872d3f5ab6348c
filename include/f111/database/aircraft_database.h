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
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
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

// AircraftDatabase::source() of the built-in database.
inline constexpr std::string_view kBuiltinDatabaseSource = "built-in";

struct DatabaseFiles {
  std::filesystem::path aerodynamics;
  std::filesystem::path propulsion;
  std::filesystem::path mass_properties;
};

// The files of a variant in a data directory: aero_<variant>.json,
// propulsion.json and mass_properties.json. Throws InputError naming the
// allowed variants for any other name.
DatabaseFiles database_files(const std::filesystem::path& directory, std::string_view variant);

// default_data_dir() / "database" (common/data_path.h: F111_DATA_DIR, else
// share/f111sim relative to the library or the executable, as laid out in an
// install and in the build tree); throws InputError listing the paths tried
// if none is found (load_default_database falls back to builtin instead).
std::filesystem::path default_database_directory();

// The point the aerodynamic moments are referred to, from Table 2's datum
// (x aft, z down positive). Read from the aerodynamics file's metadata
// "moment_reference": {"x_m", "z_m"}; the shipped data use the datum itself.
struct MomentReference {
  double x_m = 0.0;
  double z_m = 0.0;
};

// The size of the pool of located axis positions: one per distinct
// breakpoint vector of a prepared database (located once per evaluation),
// plus five that the accessor derives from them. The shipped database
// locates 14 (11 aerodynamic, 3 engine) and derives 5.
inline constexpr std::size_t kMaxLookupAxes = 64;

// Caller-owned working memory: one hint and one position per distinct axis,
// and the out-of-range counters of every clamped look-up (report them after
// a run with stats.report()). Never changes a result: every position is
// written before it is read in the same evaluation.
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

// The database at one wing sweep. Holds its own tables (a few hundred kB).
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

  using AxisValues = std::array<double, kAxisKindCount>;  // indexed by kind_slot
  // The most tables of one file that an evaluation interpolates (Table D1 has 31).
  static constexpr std::size_t kMaxEntries = 32;
  using Slots = std::array<std::uint8_t, kMaxTableDimensions>;

  // A table sliced at the run's sweep, with the pool slot (index into
  // LookupScratch::positions) of each axis.
  struct Entry {
    Table table;
    Slots slots{};
    std::uint64_t slot_mask = 0;  // bit s set if an axis reads pool slot s
    // Where the value goes (aerodynamic tables only).
    double AeroCoefficients::*field = nullptr;
    double scale = 1.0;           // to the AeroCoefficients unit (per deg -> per rad)
    bool odd_in_spoiler = false;  // increments mirrored for negative deflection
    bool locked_out = false;      // a spoiler increment with Λ >= 45°: always zero
  };

  // The last cell found on an axis that is located without scratch (the
  // mass axis): a hint only, as LookupScratch::hints (the result never
  // depends on it). Relaxed-atomic so that concurrent const callers stay
  // safe; copied with the database.
  class CellHint {
   public:
    CellHint() = default;
    CellHint(const CellHint& other) : cell_(other.get()) {}
    CellHint& operator=(const CellHint& other) {
      set(other.get());
      return *this;
    }
    ~CellHint() = default;
    std::uint32_t get() const { return cell_.load(std::memory_order_relaxed); }
    void set(std::uint32_t cell) const { cell_.store(cell, std::memory_order_relaxed); }

   private:
    mutable std::atomic<std::uint32_t> cell_{0};
  };

  // One distinct breakpoint vector and how its value is taken.
  struct Slot {
    TableAxis axis;
    // Even/odd tables stored for non-negative deflections only: the axis
    // starts at 0 and the look-up uses |value|.
    bool mirrored = false;
    std::uint8_t value = 0;  // kind_slot of its variable in AxisValues
    // The breakpoints' copy in points_, read by the per-evaluation pass
    // without the vector's indirection.
    std::uint32_t first_point = 0;
    std::uint32_t point_count = 0;
    CellHint hint;  // mass slots only
  };
  // Where a stack member's value goes (aerodynamic tables only) and the
  // factor to its unit.
  struct Target {
    double AeroCoefficients::*field = nullptr;
    double scale = 1.0;
    std::size_t entry = 0;  // index in the stack's entries
  };
  // Entries with the same axes, their data interleaved so that one pass
  // over the located cell interpolates all of them (see the .cc).
  struct TableStack {
    std::size_t dimensions = 0;
    Slots slots{};
    std::array<std::size_t, kMaxTableDimensions> strides{};
    std::size_t table_stride = 1;      // from one table's row to the next one's
    std::vector<std::size_t> members;  // the entry index of each stacked table
    std::vector<Target> targets;       // by position in the stack
    bool scaled = false;               // some member's scale is not 1
    std::vector<double> data;
    std::uint64_t slot_mask = 0;  // the members' (equal) slot masks
    bool odd_in_spoiler = false;  // the members' (equal) spoiler mirroring
    bool locked_out = false;      // every member is locked out: nothing to interpolate
    bool gives_faces = false;     // holds CL or Cm0 with α last: its pass gives the α faces
  };
  // The two faces of the located cell across α, for CL's (or Cm0's) slope.
  // With α the stack's last axis they are the pair that the stack's own pass
  // blends last; otherwise two more passes read α's position with fraction
  // 0 and 1 from two derived pool slots.
  struct AlphaFaces {
    std::size_t entry = 0;  // index in aero_
    std::size_t stack = 0;  // index in aero_stacks_
    std::size_t alpha_axis = 0;
    bool from_edges = false;  // α is the stack's last axis
    std::uint8_t alpha_slot = 0;
    std::uint8_t low_slot = 0;
    std::uint8_t high_slot = 0;
    Slots low{};   // the stack's slots with α replaced by low_slot
    Slots high{};  // ... by high_slot
  };
  // Face values by entry index.
  struct FaceValues {
    std::array<double, kMaxEntries> low;
    std::array<double, kMaxEntries> high;
  };
  struct SlopeCell {
    double lift_per_rad = 0.0;
    double pitch_per_rad = 0.0;
  };

  SweptDatabase() = default;
  // Groups entries with the same axes into stacks.
  static std::vector<TableStack> make_stacks(const std::vector<Entry>& entries);
  // Interpolates every table of the stack at the cell located in
  // pool[slots[d]] and hands the k-th table's value to sink(k, value, edge),
  // edge holding the two values along the last axis that value blends.
  template <typename Sink>
  static void interpolate(const TableStack& stack, std::span<const AxisPosition> pool,
                          const Slots& slots, Sink&& sink);
  // The value of the table at one position of the stack only.
  static double interpolate_member(const TableStack& stack, std::size_t position,
                                   std::span<const AxisPosition> pool, const Slots& slots);
  // Locates every slot's variable into the pool; returns the mask of the
  // slots that were clamped.
  std::uint64_t locate_all(const std::vector<Slot>& slots, std::size_t first_slot,
                           const AxisValues& values, LookupScratch& scratch) const;
  void record_clamped(const Entry& entry, const AxisValues& values, LookupScratch& scratch) const;
  // Records every member of the stack, one of whose slots is clamped.
  void record_clamped(const TableStack& stack, const std::vector<Entry>& entries,
                      const AxisValues& values, LookupScratch& scratch) const;
  // The Table D1 parameters and CL at δe = 0; leaves the α position in the
  // pool and, with faces, the α faces that the passes give for free.
  void evaluate_tables(const FlightCondition& condition, AeroCoefficients& out,
                       LookupScratch& scratch, FaceValues* faces) const;
  // dCL/dα and dCm0/dα of the located cell, per rad.
  SlopeCell alpha_slopes(LookupScratch& scratch, FaceValues& faces) const;
  void transfer_to_cg(const MassProperties& mass, double alpha_rad, const SlopeCell& slopes,
                      AeroCoefficients& out) const;

  double sweep_deg_ = 0.0;
  std::string variant_;
  bool spoilers_active_ = false;
  MomentReference moment_reference_;
  double reference_chord_m_ = 0.0;
  double reference_span_m_ = 0.0;
  std::vector<double> points_;           // every slot's breakpoints, back to back
  std::vector<Entry> aero_;              // in the order of the parameter list in the .cc
  std::vector<Slot> aero_slots_;         // pool slots 0 .. n-1
  std::vector<TableStack> aero_stacks_;  // every entry of aero_ in exactly one
  std::vector<Entry> engine_;            // thrust, fuel flow
  std::vector<Slot> engine_slots_;       // pool slots after the aerodynamic ones
  std::vector<TableStack> engine_stacks_;
  std::vector<Entry> mass_;       // Ixx, Iyy, Izz, Ixz, xcg, zcg
  std::vector<Slot> mass_slots_;  // located per call, not pooled
  std::vector<TableStack> mass_stacks_;
  // CL at δe = 0 (D12–D16): CL's stack with the elevator read from a
  // derived pool slot holding the fixed position of δe = 0.
  std::size_t lift_stack_ = 0;
  std::size_t lift_position_ = 0;  // CL's position in its stack
  AxisPosition lift_elevator_zero_;
  std::uint8_t lift_elevator_zero_slot_ = 0;
  Slots lift_elevator_zero_slots_{};
  AlphaFaces lift_faces_;
  AlphaFaces pitch_faces_;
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
  // The shipped database compiled into the library (docs/embedding.md, "The
  // built-in database"): "windtunnel" or "flighttest" (kAeroVariants), the
  // tables of data/database as they were when the library was built, so that
  // a host trims with no data folder at all. Equal, table for table, to
  // load(<shipped data>/database, name). Throws InputError naming the
  // allowed names for any other name.
  static AircraftDatabase builtin(std::string_view name);

  const TableSet& aerodynamics() const { return aerodynamics_; }
  const TableSet& propulsion() const { return propulsion_; }
  const TableSet& mass_properties() const { return mass_properties_; }
  const MomentReference& moment_reference() const { return moment_reference_; }
  // The aircraft without fuel: the mass properties' metadata.empty_mass_kg,
  // else the lightest mass their tables hold. Fuel burns down to it (A36).
  double empty_mass_kg() const { return empty_mass_kg_; }
  // The aerodynamics file's "variant" ("windtunnel", "flighttest" or a user's name).
  const std::string& variant() const { return aerodynamics_.variant(); }
  // Where the tables came from, for notes and summaries: kBuiltinDatabaseSource
  // for builtin(), the folder for load(directory, variant), else the
  // aerodynamics file.
  const std::string& source() const { return source_; }
  bool is_builtin() const { return source_ == kBuiltinDatabaseSource; }

  // Slices every table at the sweep. Throws InputError if the sweep lies
  // outside a table's sweep axis.
  SweptDatabase prepare(double sweep_deg) const;

 private:
  TableSet aerodynamics_;
  TableSet propulsion_;
  TableSet mass_properties_;
  MomentReference moment_reference_;
  double empty_mass_kg_ = 0.0;
  std::string source_;
};

// `variant` where the caller names no folder: from default_database_directory()
// when a data folder is found (F111_DATA_DIR, the installed share/f111sim),
// else the built-in copy, AircraftDatabase::builtin(variant); source() says
// which. An F111_DATA_DIR naming no folder is still an InputError.
AircraftDatabase load_default_database(std::string_view variant);

}  // namespace f111
