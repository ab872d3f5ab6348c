#pragma once

// N-dimensional tables with multilinear interpolation: the storage and
// look-up engine of the aerodynamic and propulsion database (report §6.3,
// Appendix D, Table D1: up to six independent variables per parameter).
//
// Edge policy: a look-up never extrapolates. A value outside an axis is
// clamped to the end breakpoint, flagged in its AxisPosition and, when the
// caller passes a LookupStats, counted there. See docs/tables.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace f111 {

// The independent variables of Table D1, each with its unit in the name.
// Mass is there for the Table 2 mass-property schedules.
enum class AxisKind : std::uint8_t {
  kSweepDeg,
  kAltitudeFt,
  kMach,
  kAlphaDeg,
  kElevatorDeg,
  kAileronDeg,
  kRudderDeg,
  kSpoilerDeg,
  kThrottle,
  kMassKg,
};

inline constexpr std::size_t kAxisKindCount = 10;

// Every axis kind, in enum order (for iteration in tests and tools).
inline constexpr std::array<AxisKind, kAxisKindCount> kAllAxisKinds = {
    AxisKind::kSweepDeg,    AxisKind::kAltitudeFt, AxisKind::kMach,      AxisKind::kAlphaDeg,
    AxisKind::kElevatorDeg, AxisKind::kAileronDeg, AxisKind::kRudderDeg, AxisKind::kSpoilerDeg,
    AxisKind::kThrottle,    AxisKind::kMassKg};

// JSON name, e.g. "altitude_ft".
std::string_view axis_name(AxisKind kind);
// Unit string an axis may state in a file, e.g. "ft"; "1" for Mach.
std::string_view axis_units(AxisKind kind);
std::optional<AxisKind> axis_from_name(std::string_view name);

// The report's tables have at most six independent variables (Table D1).
inline constexpr std::size_t kMaxTableDimensions = 6;

// One independent variable: at least two strictly increasing, finite
// breakpoints. A parameter that does not depend on a variable simply has no
// axis for it (a constant is a 0-D table), so one-point axes are not needed
// and are rejected.
struct TableAxis {
  AxisKind kind;
  std::vector<double> breakpoints;
};

// Where a value falls on an axis: the cell [breakpoints[index],
// breakpoints[index + 1]] and the fraction across it, in [0, 1]. Values
// outside the axis are clamped (fraction 0 at index 0, or fraction 1 at the
// last cell) and flagged. A NaN value gives a NaN fraction (flags false), so
// that the look-up result is NaN and the caller's divergence check sees it.
struct AxisPosition {
  std::uint32_t index = 0;
  double fraction = 0.0;
  bool below = false;
  bool above = false;

  bool clamped() const { return below || above; }
};

// Locates a value on a valid axis. hint is the index found last time:
// values move slowly between time steps, so the hint cell and its two
// neighbours are tried before a binary search. The result does not depend
// on the hint: index is always the largest i <= size - 2 with
// breakpoints[i] <= value.
AxisPosition locate(const TableAxis& axis, double value, std::uint32_t hint = 0);

// The same without a hint: binary search straight away.
AxisPosition locate_unhinted(const TableAxis& axis, double value);

// "multi-index [0, 2, 1] (sweep_deg[0] = 16, mach[2] = 0.9, ...)" for a
// flat index into data laid out over these (valid) axes; for error messages.
std::string describe_data_index(const std::vector<TableAxis>& axes, std::size_t flat_index);

class LookupStats;

// Positions indexed by axis kind: for a caller that locates each variable
// once per evaluation and interpolates many tables from them.
using PositionsByKind = std::array<AxisPosition, kAxisKindCount>;
constexpr std::size_t kind_slot(AxisKind kind) { return static_cast<std::size_t>(kind); }

class Table {
 public:
  // Validates (dimension count, axes, data count, finiteness) and throws
  // InputError naming the table, the axis or data index and the problem.
  // data is row-major with the last axis varying fastest.
  Table(std::string name, std::string units, std::vector<TableAxis> axes, std::vector<double> data,
        std::string description = {});

  const std::string& name() const { return name_; }
  const std::string& units() const { return units_; }
  const std::string& description() const { return description_; }
  std::size_t dimensions() const { return axes_.size(); }
  const std::vector<TableAxis>& axes() const { return axes_; }
  std::span<const double> data() const { return data_; }
  // Distance in data() between neighbouring breakpoints of axis i.
  std::size_t stride(std::size_t axis) const { return strides_[axis]; }
  // A fingerprint of name, units, axes and data: equal tables have equal
  // ids (no process-wide counter).
  // LookupStats keys its counters on it.
  std::uint64_t id() const { return id_; }

  // Multilinear interpolation with every axis already located, positions in
  // the table's axis order. Lets a caller locate shared axes once for many
  // tables. No heap allocation. Throws std::invalid_argument if the count is
  // not dimensions().
  double interpolate(std::span<const AxisPosition> positions) const;

  // The same with each axis's position taken from by_kind[kind_slot(kind)],
  // so that the caller gathers nothing per table. Valid only if every axis
  // of this table has the breakpoints its position was located on: check
  // once, when preparing, with has_axis(). No heap allocation.
  double interpolate_by_kind(const PositionsByKind& by_kind) const;

  // The same with axis d's position taken from pool[slots[d]]: for callers
  // that locate each distinct axis once per evaluation into a pool and keep
  // each table's slots (unused entries of slots are ignored). Valid only if
  // pool[slots[d]] was located on this table's axis d. Throws
  // std::out_of_range if a slot is outside the pool. No heap allocation.
  double interpolate_from(std::span<const AxisPosition> pool,
                          const std::array<std::uint8_t, kMaxTableDimensions>& slots) const;

  // Whether the table has an axis of this kind with these breakpoints.
  bool has_axis(const TableAxis& axis) const;

  // locate + interpolate, values in the table's axis order; clamped
  // look-ups are recorded in stats if given. No heap allocation (stats
  // allocates only on the first record for a table).
  double lookup(std::span<const double> values, LookupStats* stats = nullptr) const;

  // The same with caller-owned hints (one per axis, updated in place), for
  // callers that look up the same table every time step.
  double lookup(std::span<const double> values, std::span<std::uint32_t> hints,
                LookupStats* stats = nullptr) const;

  // Fixes one axis at a value by linear interpolation along it and returns
  // the (N-1)-D table with the same name, units and description; a 1-D
  // table gives a 0-D constant. Used to fix the wing sweep for a run
  // (report §2.2). Throws InputError if the table has no such axis or the
  // value is outside the axis (fixing a run-wide value by clamping would
  // hide a configuration error for the whole run).
  Table slice(AxisKind axis, double value) const;

  std::optional<std::size_t> axis_index(AxisKind kind) const;

  friend bool operator==(const Table& a, const Table& b);

 private:
  double interpolate_unchecked(const AxisPosition* positions) const;

  std::string name_;
  std::string units_;
  std::string description_;
  std::vector<TableAxis> axes_;
  std::vector<double> data_;
  std::array<std::size_t, kMaxTableDimensions> strides_{};
  std::array<std::uint8_t, kMaxTableDimensions> kind_slots_{};  // kind_slot of each axis
  std::uint64_t id_ = 0;
};

bool operator==(const TableAxis& a, const TableAxis& b);

// Out-of-range look-ups of one axis of one table.
struct OutOfRangeCount {
  std::string table;
  AxisKind axis = AxisKind::kSweepDeg;
  std::uint64_t below = 0;  // look-ups clamped to the first breakpoint
  std::uint64_t above = 0;  // look-ups clamped to the last breakpoint
  double min_value = 0.0;   // extremes of the out-of-range values seen
  double max_value = 0.0;
  double lower_limit = 0.0;  // the axis range
  double upper_limit = 0.0;
};

// Caller-owned scratch counting clamped look-ups, per table and per axis.
// Recording allocates only the first time a table is recorded.
class LookupStats {
 public:
  // Records one look-up whose positions (table axis order) were clamped on
  // at least one axis; values are the requested values. Callers using
  // locate + interpolate call it themselves.
  void record(const Table& table, std::span<const AxisPosition> positions,
              std::span<const double> values);
  // For interpolate_by_kind callers: records the look-up if any of the
  // table's axes is clamped in by_kind; values_by_kind[kind_slot(kind)] are
  // the requested values. No allocation after a table's first record.
  void record_by_kind(const Table& table, const PositionsByKind& by_kind,
                      std::span<const double, kAxisKindCount> values_by_kind);
  void merge(const LookupStats& other);
  void reset();

  bool empty() const { return tables_.empty(); }
  // Look-ups clamped on at least one axis, over all tables.
  std::uint64_t clamped_lookups() const;
  // Look-ups of the named table clamped on at least one axis.
  std::uint64_t clamped_lookups(std::string_view table) const;
  // One entry per table and axis that was clamped, sorted by table name and
  // then axis order.
  std::vector<OutOfRangeCount> entries() const;
  // One line per entry, for a run log.
  std::string report() const;

 private:
  struct AxisCounter {
    std::uint64_t below = 0;
    std::uint64_t above = 0;
    double min_value = 0.0;
    double max_value = 0.0;
  };
  struct TableCounter {
    std::uint64_t table_id = 0;
    std::string name;
    std::uint64_t clamped = 0;
    std::size_t dimensions = 0;
    std::array<AxisKind, kMaxTableDimensions> kinds{};
    std::array<double, kMaxTableDimensions> lower_limits{};
    std::array<double, kMaxTableDimensions> upper_limits{};
    std::array<AxisCounter, kMaxTableDimensions> axes{};
  };
  TableCounter& counter_for(const Table& table);
  TableCounter& counter_for(const TableCounter& like);

  std::vector<TableCounter> tables_;
  std::size_t last_hit_ = 0;
};

// The tables of one database file (report §6.3: longitudinal, lateral and
// engine databases), by name, with the file's metadata. load_table_set and
// save_table_set (table_io.h) read and write it.
class TableSet {
 public:
  TableSet() = default;
  // source names the file in error messages.
  explicit TableSet(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  const std::string& variant() const { return variant_; }
  const std::string& description() const { return description_; }
  const std::string& provenance() const { return provenance_; }
  // The file's free-form "metadata" object as compact JSON text, keys
  // sorted ("{}" if none). Text keeps this header free of any JSON library;
  // io/table_json.h gives it as a JSON value.
  const std::string& metadata_json() const { return metadata_json_; }

  void set_variant(std::string variant) { variant_ = std::move(variant); }
  void set_description(std::string description) { description_ = std::move(description); }
  void set_provenance(std::string provenance) { provenance_ = std::move(provenance); }
  // Throws InputError unless the text is one JSON object; stores it in the
  // compact form above, so equal objects compare equal.
  void set_metadata_json(std::string_view metadata_json);

  // Throws InputError if a table of that name is already there.
  void add(Table table);
  // Throws InputError naming the file and the table if there is none.
  const Table& at(std::string_view name) const;
  bool contains(std::string_view name) const;
  // Sorted.
  std::vector<std::string> names() const;
  std::size_t size() const { return tables_.size(); }
  const std::map<std::string, Table, std::less<>>& tables() const { return tables_; }

  // Equal content; the source is not compared.
  friend bool operator==(const TableSet& a, const TableSet& b);

 private:
  std::string source_;
  std::string variant_;
  std::string description_;
  std::string provenance_;
  std::string metadata_json_ = "{}";
  std::map<std::string, Table, std::less<>> tables_;
};

}  // namespace f111
