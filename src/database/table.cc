#include "f111/database/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "axis_search.h"
#include "f111/common/error.h"

namespace f111 {
namespace {

struct AxisKindInfo {
  std::string_view name;
  std::string_view units;
};

// Indexed by AxisKind.
constexpr std::array<AxisKindInfo, kAxisKindCount> kAxisKindInfo = {{
    {"sweep_deg", "deg"},
    {"altitude_ft", "ft"},
    {"mach", "1"},
    {"alpha_deg", "deg"},
    {"elevator_deg", "deg"},
    {"aileron_deg", "deg"},
    {"rudder_deg", "deg"},
    {"spoiler_deg", "deg"},
    {"throttle", "throttle"},
    {"mass_kg", "kg"},
}};

bool valid_kind(AxisKind kind) { return static_cast<std::size_t>(kind) < kAxisKindCount; }

constexpr std::string_view kConstructorSource = "table constructor";

InputError table_error(const std::string& field, std::string value, std::string allowed,
                       std::string problem) {
  return InputError(InputErrorDetail{std::string(kConstructorSource), field, std::move(value),
                                     std::move(allowed), std::move(problem)});
}

std::string axis_field(const std::string& table, std::size_t axis) {
  return fmt::format("{}.axes[{}]", table, axis);
}

void validate_axis(const std::string& table, std::size_t axis_number, const TableAxis& axis) {
  if (!valid_kind(axis.kind)) {
    throw table_error(axis_field(table, axis_number),
                      std::to_string(static_cast<unsigned>(axis.kind)), "an AxisKind",
                      "unknown axis kind");
  }
  const std::string_view name = axis_name(axis.kind);
  const std::vector<double>& points = axis.breakpoints;
  const std::string field = axis_field(table, axis_number) + ".breakpoints";
  if (points.size() < 2) {
    throw table_error(field, fmt::format("{} breakpoints", points.size()),
                      "at least 2 strictly increasing finite breakpoints",
                      fmt::format("axis {} has too few breakpoints (a variable the parameter does "
                                  "not depend on has no axis)",
                                  name));
  }
  if (points.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw table_error(field, fmt::format("{} breakpoints", points.size()), "fewer than 2^32",
                      fmt::format("axis {} is too long", name));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i])) {
      throw table_error(fmt::format("{}[{}]", field, i), fmt::format("{}", points[i]),
                        "finite numbers",
                        fmt::format("axis {} breakpoint {} is not finite", name, i));
    }
    if (i > 0 && !(points[i] > points[i - 1])) {
      throw table_error(
          fmt::format("{}[{}]", field, i), fmt::format("{}", points[i]),
          fmt::format("values greater than breakpoints[{}] = {}", i - 1, points[i - 1]),
          fmt::format("axis {} breakpoints must be strictly increasing, but "
                      "breakpoints[{}] = {} does not exceed breakpoints[{}] = {}",
                      name, i, points[i], i - 1, points[i - 1]));
    }
  }
}

void validate_axes(const std::string& table, const std::vector<TableAxis>& axes) {
  if (axes.size() > kMaxTableDimensions) {
    throw table_error(table + ".axes", fmt::format("{} axes", axes.size()),
                      fmt::format("at most {} axes", kMaxTableDimensions),
                      "too many independent variables (report Table D1 has at most six)");
  }
  for (std::size_t i = 0; i < axes.size(); ++i) {
    validate_axis(table, i, axes[i]);
    for (std::size_t j = 0; j < i; ++j) {
      if (axes[j].kind == axes[i].kind) {
        throw table_error(axis_field(table, i), std::string(axis_name(axes[i].kind)),
                          "each axis at most once per table",
                          fmt::format("axis {} appears twice (axes[{}] and axes[{}])",
                                      axis_name(axes[i].kind), j, i));
      }
    }
  }
}

// Product of the axis sizes, saturating so that an absurd product still
// reports as "more than there is".
std::size_t expected_data_count(const std::vector<TableAxis>& axes) {
  std::size_t count = 1;
  for (const TableAxis& axis : axes) {
    const std::size_t size = axis.breakpoints.size();
    if (count > std::numeric_limits<std::size_t>::max() / size) {
      return std::numeric_limits<std::size_t>::max();
    }
    count *= size;
  }
  return count;
}

std::string shape_text(const std::vector<TableAxis>& axes) {
  if (axes.empty()) {
    return "1 value (0-D table)";
  }
  std::string text;
  for (const TableAxis& axis : axes) {
    text += text.empty() ? "" : " x ";
    text += fmt::format("{} ({})", axis.breakpoints.size(), axis_name(axis.kind));
  }
  return text;
}

void validate_data(const std::string& table, const std::vector<TableAxis>& axes,
                   const std::vector<double>& data) {
  const std::size_t expected = expected_data_count(axes);
  if (data.size() != expected) {
    throw table_error(
        table + ".data", fmt::format("{} values", data.size()),
        fmt::format("{} values = {}, row-major, last axis fastest", expected, shape_text(axes)),
        fmt::format("data count {} does not match the axes, which need {}", data.size(), expected));
  }
  if (data.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw table_error(table + ".data", fmt::format("{} values", data.size()), "fewer than 2^32",
                      "table too large");
  }
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (!std::isfinite(data[i])) {
      throw table_error(
          fmt::format("{}.data[{}]", table, i), fmt::format("{}", data[i]), "finite numbers",
          fmt::format("non-finite value at flat index {} = {}", i, describe_data_index(axes, i)));
    }
  }
}

// FNV-1a style over the values, a 64-bit word per step (a byte per step
// cost milliseconds per database load), so that equal tables get equal ids
// without any process-wide counter.
class Fingerprint {
 public:
  void add_word(std::uint64_t word) { hash_ = std::rotl((hash_ ^ word) * kPrime, 27); }
  void add(double value) {
    // +0 and -0 compare equal, so they must hash equal.
    const double canonical = value == 0.0 ? 0.0 : value;
    add_word(std::bit_cast<std::uint64_t>(canonical));
  }
  void add(std::string_view text) {
    add_word(text.size());
    for (const char c : text) {
      add_word(static_cast<unsigned char>(c));
    }
  }
  std::uint64_t value() const { return hash_ ^ (hash_ >> 31); }

 private:
  static constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t hash_ = 14695981039346656037ULL;
};

std::uint64_t table_fingerprint(const std::string& name, const std::string& units,
                                const std::vector<TableAxis>& axes,
                                const std::vector<double>& data) {
  Fingerprint fingerprint;
  fingerprint.add(name);
  fingerprint.add(units);
  for (const TableAxis& axis : axes) {
    fingerprint.add(axis_name(axis.kind));
    for (const double point : axis.breakpoints) {
      fingerprint.add(point);
    }
  }
  for (const double value : data) {
    fingerprint.add(value);
  }
  return fingerprint.value();
}

// The two values of a cell along the last axis, which are adjacent in
// memory. With GCC/Clang vector extensions both are blended in one SIMD
// operation (SSE2 on x86-64, NEON on AArch64: no special compiler flags).
#if defined(__GNUC__)
using CellPair = double __attribute__((vector_size(2 * sizeof(double))));

[[gnu::always_inline]] inline CellPair load_pair(const double* p) {
  CellPair pair;
  std::memcpy(&pair, p, sizeof pair);
  return pair;
}
#else
struct CellPair {
  double low;
  double high;
  CellPair operator+(const CellPair& b) const { return {low + b.low, high + b.high}; }
  double operator[](int i) const { return i == 0 ? low : high; }
};
inline CellPair operator*(double w, const CellPair& p) { return {w * p.low, w * p.high}; }
inline CellPair load_pair(const double* p) { return {p[0], p[1]}; }
#endif

// Blends the two halves of the cell along axis D, each half blended along
// the axes after D, down to pairs along the last axis: 2^(N-1) pair loads
// and 2^(N-1) - 1 pair blends, fully unrolled for each N. The weights
// (1 - f) and f make a corner value exact when f is 0 or 1 (a look-up at a
// breakpoint returns the stored value).
template <std::size_t D, std::size_t N>
[[gnu::always_inline]] inline CellPair blend_pairs(const double* cell, const std::size_t* strides,
                                                   const double* fractions) {
  if constexpr (D + 1 == N) {
    return load_pair(cell);
  } else {
    const double upper = fractions[D];
    const double lower = 1.0 - upper;
    return lower * blend_pairs<D + 1, N>(cell, strides, fractions) +
           upper * blend_pairs<D + 1, N>(cell + strides[D], strides, fractions);
  }
}

// position_of(d) gives the position on axis d, from wherever the caller
// keeps it (an array in axis order, or one indexed by axis kind).
template <std::size_t N, typename PositionOf>
[[gnu::always_inline]] inline double interpolate_fixed(const double* data,
                                                       const std::size_t* strides,
                                                       PositionOf position_of) {
  std::array<double, N> fractions;
  std::size_t base = 0;
  for (std::size_t d = 0; d < N; ++d) {
    const AxisPosition& position = position_of(d);
    base += position.index * strides[d];
    fractions[d] = position.fraction;
  }
  const CellPair pair = blend_pairs<0, N>(data + base, strides, fractions.data());
  const double upper = fractions[N - 1];
  return (1.0 - upper) * pair[0] + upper * pair[1];
}

template <typename PositionOf>
[[gnu::always_inline]] inline double interpolate_any(std::size_t dimensions, const double* data,
                                                     const std::size_t* strides,
                                                     PositionOf position_of) {
  switch (dimensions) {
    case 0:
      return data[0];
    case 1:
      return interpolate_fixed<1>(data, strides, position_of);
    case 2:
      return interpolate_fixed<2>(data, strides, position_of);
    case 3:
      return interpolate_fixed<3>(data, strides, position_of);
    case 4:
      return interpolate_fixed<4>(data, strides, position_of);
    case 5:
      return interpolate_fixed<5>(data, strides, position_of);
    default:
      return interpolate_fixed<6>(data, strides, position_of);
  }
}

[[noreturn]] void throw_count_mismatch(const std::string& table, const char* what,
                                       std::size_t given, std::size_t expected) {
  throw std::invalid_argument(
      fmt::format("table {}: {} {} given for a {}-D table", table, given, what, expected));
}

}  // namespace

std::string describe_data_index(const std::vector<TableAxis>& axes, std::size_t flat_index) {
  std::vector<std::size_t> index(axes.size());
  std::size_t rest = flat_index;
  for (std::size_t d = axes.size(); d-- > 0;) {
    const std::size_t size = axes[d].breakpoints.size();
    index[d] = rest % size;
    rest /= size;
  }
  std::string numbers;
  std::string meaning;
  for (std::size_t d = 0; d < axes.size(); ++d) {
    numbers += fmt::format("{}{}", d == 0 ? "" : ", ", index[d]);
    meaning += fmt::format("{}{}[{}] = {}", d == 0 ? "" : ", ", axis_name(axes[d].kind), index[d],
                           axes[d].breakpoints[index[d]]);
  }
  return fmt::format("multi-index [{}] ({})", numbers, meaning);
}

std::string_view axis_name(AxisKind kind) {
  return valid_kind(kind) ? kAxisKindInfo[static_cast<std::size_t>(kind)].name : "unknown_axis";
}

std::string_view axis_units(AxisKind kind) {
  return valid_kind(kind) ? kAxisKindInfo[static_cast<std::size_t>(kind)].units : "";
}

std::optional<AxisKind> axis_from_name(std::string_view name) {
  for (const AxisKind kind : kAllAxisKinds) {
    if (axis_name(kind) == name) {
      return kind;
    }
  }
  return std::nullopt;
}

AxisPosition locate(const TableAxis& axis, double value, std::uint32_t hint) {
  const std::vector<double>& points = axis.breakpoints;
  return axis_search::locate(points.data(), static_cast<std::uint32_t>(points.size()), value, hint);
}

AxisPosition locate_unhinted(const TableAxis& axis, double value) {
  const std::vector<double>& points = axis.breakpoints;
  return axis_search::locate_unhinted(points.data(), static_cast<std::uint32_t>(points.size()),
                                      value);
}

bool operator==(const TableAxis& a, const TableAxis& b) {
  return a.kind == b.kind && a.breakpoints == b.breakpoints;
}

Table::Table(std::string name, std::string units, std::vector<TableAxis> axes,
             std::vector<double> data, std::string description)
    : name_(std::move(name)),
      units_(std::move(units)),
      description_(std::move(description)),
      axes_(std::move(axes)),
      data_(std::move(data)) {
  validate_axes(name_, axes_);
  validate_data(name_, axes_, data_);
  const std::size_t n = axes_.size();
  std::size_t stride = 1;
  for (std::size_t d = n; d-- > 0;) {
    strides_[d] = stride;
    stride *= axes_[d].breakpoints.size();
  }
  for (std::size_t d = 0; d < n; ++d) {
    kind_slots_[d] = static_cast<std::uint8_t>(axes_[d].kind);
  }
  id_ = table_fingerprint(name_, units_, axes_, data_);
}

double Table::interpolate_unchecked(const AxisPosition* positions) const {
  return interpolate_any(
      axes_.size(), data_.data(), strides_.data(),
      [positions](std::size_t d) -> const AxisPosition& { return positions[d]; });
}

double Table::interpolate_by_kind(const PositionsByKind& by_kind) const {
  return interpolate_any(
      axes_.size(), data_.data(), strides_.data(),
      [&](std::size_t d) -> const AxisPosition& { return by_kind[kind_slots_[d]]; });
}

double Table::interpolate_from(std::span<const AxisPosition> pool,
                               const std::array<std::uint8_t, kMaxTableDimensions>& slots) const {
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    if (slots[d] >= pool.size()) {
      throw std::out_of_range(fmt::format("table {}: axis {} slot {} outside a pool of {}", name_,
                                          d, slots[d], pool.size()));
    }
  }
  const AxisPosition* positions = pool.data();
  return interpolate_any(axes_.size(), data_.data(), strides_.data(),
                         [&](std::size_t d) -> const AxisPosition& { return positions[slots[d]]; });
}

bool Table::has_axis(const TableAxis& axis) const {
  const std::optional<std::size_t> d = axis_index(axis.kind);
  return d && axes_[*d].breakpoints == axis.breakpoints;
}

double Table::interpolate(std::span<const AxisPosition> positions) const {
  if (positions.size() != axes_.size()) {
    throw_count_mismatch(name_, "positions", positions.size(), axes_.size());
  }
  return interpolate_unchecked(positions.data());
}

double Table::lookup(std::span<const double> values, LookupStats* stats) const {
  if (values.size() != axes_.size()) {
    throw_count_mismatch(name_, "values", values.size(), axes_.size());
  }
  std::array<AxisPosition, kMaxTableDimensions> positions;
  bool clamped = false;
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    const std::vector<double>& points = axes_[d].breakpoints;
    positions[d] = axis_search::locate_unhinted(
        points.data(), static_cast<std::uint32_t>(points.size()), values[d]);
    clamped = clamped || positions[d].clamped();
  }
  if (clamped && stats != nullptr) {
    stats->record(*this, std::span<const AxisPosition>(positions.data(), axes_.size()), values);
  }
  return interpolate_unchecked(positions.data());
}

double Table::lookup(std::span<const double> values, std::span<std::uint32_t> hints,
                     LookupStats* stats) const {
  if (values.size() != axes_.size()) {
    throw_count_mismatch(name_, "values", values.size(), axes_.size());
  }
  if (hints.size() != axes_.size()) {
    throw_count_mismatch(name_, "hints", hints.size(), axes_.size());
  }
  std::array<AxisPosition, kMaxTableDimensions> positions;
  bool clamped = false;
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    const std::vector<double>& points = axes_[d].breakpoints;
    positions[d] = axis_search::locate(points.data(), static_cast<std::uint32_t>(points.size()),
                                       values[d], hints[d]);
    hints[d] = positions[d].index;
    clamped = clamped || positions[d].clamped();
  }
  if (clamped && stats != nullptr) {
    stats->record(*this, std::span<const AxisPosition>(positions.data(), axes_.size()), values);
  }
  return interpolate_unchecked(positions.data());
}

std::optional<std::size_t> Table::axis_index(AxisKind kind) const {
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    if (axes_[d].kind == kind) {
      return d;
    }
  }
  return std::nullopt;
}

Table Table::slice(AxisKind axis, double value) const {
  const std::optional<std::size_t> k = axis_index(axis);
  if (!k) {
    throw InputError(InputErrorDetail{fmt::format("table {}", name_), std::string(axis_name(axis)),
                                      fmt::format("{}", value), shape_text(axes_),
                                      "cannot fix an axis the table does not have"});
  }
  const std::vector<double>& points = axes_[*k].breakpoints;
  const AxisPosition position = locate_unhinted(axes_[*k], value);
  if (position.clamped() || std::isnan(value)) {
    throw InputError(InputErrorDetail{
        fmt::format("table {}", name_), fmt::format("{}.axes[{}] ({})", name_, *k, axis_name(axis)),
        fmt::format("{}", value), fmt::format("{} to {}", points.front(), points.back()),
        "fixed value outside the axis (slices never extrapolate)"});
  }
  const std::size_t inner = strides_[*k];
  const std::size_t size = points.size();
  const std::size_t outer = data_.size() / (inner * size);
  const double upper = position.fraction;
  const double lower = 1.0 - upper;
  std::vector<double> sliced(outer * inner);
  for (std::size_t o = 0; o < outer; ++o) {
    const double* low = data_.data() + (o * size + position.index) * inner;
    const double* high = low + inner;
    for (std::size_t i = 0; i < inner; ++i) {
      sliced[o * inner + i] = lower * low[i] + upper * high[i];
    }
  }
  std::vector<TableAxis> remaining = axes_;
  remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(*k));
  return Table(name_, units_, std::move(remaining), std::move(sliced), description_);
}

bool operator==(const Table& a, const Table& b) {
  return a.name_ == b.name_ && a.units_ == b.units_ && a.description_ == b.description_ &&
         a.axes_ == b.axes_ && a.data_ == b.data_;
}

LookupStats::TableCounter& LookupStats::counter_for(const Table& table) {
  if (last_hit_ < tables_.size() && tables_[last_hit_].table_id == table.id()) {
    return tables_[last_hit_];
  }
  for (std::size_t i = 0; i < tables_.size(); ++i) {
    if (tables_[i].table_id == table.id()) {
      last_hit_ = i;
      return tables_[i];
    }
  }
  TableCounter counter;
  counter.table_id = table.id();
  counter.name = table.name();
  counter.dimensions = table.dimensions();
  for (std::size_t d = 0; d < table.dimensions(); ++d) {
    const TableAxis& axis = table.axes()[d];
    counter.kinds[d] = axis.kind;
    counter.lower_limits[d] = axis.breakpoints.front();
    counter.upper_limits[d] = axis.breakpoints.back();
  }
  tables_.push_back(std::move(counter));
  last_hit_ = tables_.size() - 1;
  return tables_.back();
}

LookupStats::TableCounter& LookupStats::counter_for(const TableCounter& like) {
  for (TableCounter& counter : tables_) {
    if (counter.table_id == like.table_id) {
      return counter;
    }
  }
  TableCounter counter = like;
  counter.clamped = 0;
  counter.axes = {};
  tables_.push_back(std::move(counter));
  return tables_.back();
}

namespace {

void note_extreme(std::uint64_t previous_count, double value, double& min_value,
                  double& max_value) {
  if (previous_count == 0) {
    min_value = value;
    max_value = value;
  } else {
    min_value = std::min(min_value, value);
    max_value = std::max(max_value, value);
  }
}

}  // namespace

void LookupStats::record(const Table& table, std::span<const AxisPosition> positions,
                         std::span<const double> values) {
  TableCounter& counter = counter_for(table);
  ++counter.clamped;
  const std::size_t n = std::min({positions.size(), values.size(), counter.dimensions});
  for (std::size_t d = 0; d < n; ++d) {
    if (!positions[d].clamped()) {
      continue;
    }
    AxisCounter& axis = counter.axes[d];
    note_extreme(axis.below + axis.above, values[d], axis.min_value, axis.max_value);
    axis.below += positions[d].below ? 1 : 0;
    axis.above += positions[d].above ? 1 : 0;
  }
}

void LookupStats::record_by_kind(const Table& table, const PositionsByKind& by_kind,
                                 std::span<const double, kAxisKindCount> values_by_kind) {
  std::array<AxisPosition, kMaxTableDimensions> positions;
  std::array<double, kMaxTableDimensions> values{};
  bool clamped = false;
  for (std::size_t d = 0; d < table.dimensions(); ++d) {
    const std::size_t slot = kind_slot(table.axes()[d].kind);
    positions[d] = by_kind[slot];
    values[d] = values_by_kind[slot];
    clamped = clamped || positions[d].clamped();
  }
  if (clamped) {
    record(table, std::span<const AxisPosition>(positions.data(), table.dimensions()),
           std::span<const double>(values.data(), table.dimensions()));
  }
}

void LookupStats::merge(const LookupStats& other) {
  for (const TableCounter& theirs : other.tables_) {
    TableCounter& ours = counter_for(theirs);
    ours.clamped += theirs.clamped;
    for (std::size_t d = 0; d < ours.dimensions; ++d) {
      const AxisCounter& from = theirs.axes[d];
      AxisCounter& to = ours.axes[d];
      if (from.below + from.above == 0) {
        continue;
      }
      note_extreme(to.below + to.above, from.min_value, to.min_value, to.max_value);
      note_extreme(1, from.max_value, to.min_value, to.max_value);
      to.below += from.below;
      to.above += from.above;
    }
  }
}

void LookupStats::reset() {
  tables_.clear();
  last_hit_ = 0;
}

std::uint64_t LookupStats::clamped_lookups() const {
  std::uint64_t total = 0;
  for (const TableCounter& counter : tables_) {
    total += counter.clamped;
  }
  return total;
}

std::uint64_t LookupStats::clamped_lookups(std::string_view table) const {
  std::uint64_t total = 0;
  for (const TableCounter& counter : tables_) {
    total += counter.name == table ? counter.clamped : 0;
  }
  return total;
}

std::vector<OutOfRangeCount> LookupStats::entries() const {
  std::vector<OutOfRangeCount> result;
  for (const TableCounter& counter : tables_) {
    for (std::size_t d = 0; d < counter.dimensions; ++d) {
      const AxisCounter& axis = counter.axes[d];
      if (axis.below + axis.above == 0) {
        continue;
      }
      result.push_back(OutOfRangeCount{counter.name, counter.kinds[d], axis.below, axis.above,
                                       axis.min_value, axis.max_value, counter.lower_limits[d],
                                       counter.upper_limits[d]});
    }
  }
  // Stable, so that one table's axes stay in axis order.
  std::stable_sort(
      result.begin(), result.end(),
      [](const OutOfRangeCount& a, const OutOfRangeCount& b) { return a.table < b.table; });
  return result;
}

std::string LookupStats::report() const {
  std::string text;
  for (const OutOfRangeCount& entry : entries()) {
    text += fmt::format(
        "{}: {} clamped {} times below {} and {} times above {} (values seen {} to {})\n",
        entry.table, axis_name(entry.axis), entry.below, entry.lower_limit, entry.above,
        entry.upper_limit, entry.min_value, entry.max_value);
  }
  return text;
}

void TableSet::set_metadata_json(std::string_view metadata_json) {
  const nlohmann::json metadata = nlohmann::json::parse(metadata_json, nullptr, false);
  if (!metadata.is_object()) {
    throw InputError(InputErrorDetail{source_, "metadata", std::string(metadata_json),
                                      "a JSON object", "metadata must be an object"});
  }
  metadata_json_ = metadata.dump();
}

void TableSet::add(Table table) {
  if (contains(table.name())) {
    throw InputError(InputErrorDetail{source_, "tables." + table.name(), table.name(),
                                      "one table per name", "duplicate table name"});
  }
  std::string name = table.name();
  tables_.emplace(std::move(name), std::move(table));
}

const Table& TableSet::at(std::string_view name) const {
  const auto found = tables_.find(name);
  if (found == tables_.end()) {
    std::string known;
    for (const auto& [table_name, table] : tables_) {
      known += known.empty() ? table_name : ", " + table_name;
    }
    throw InputError(InputErrorDetail{source_.empty() ? std::string("table set") : source_,
                                      fmt::format("tables.{}", name), std::string(name),
                                      known.empty() ? std::string("(no tables)") : known,
                                      fmt::format("no table named {}", name)});
  }
  return found->second;
}

bool TableSet::contains(std::string_view name) const { return tables_.find(name) != tables_.end(); }

std::vector<std::string> TableSet::names() const {
  std::vector<std::string> result;
  result.reserve(tables_.size());
  for (const auto& [name, table] : tables_) {
    result.push_back(name);
  }
  return result;
}

bool operator==(const TableSet& a, const TableSet& b) {
  return a.variant_ == b.variant_ && a.description_ == b.description_ &&
         a.provenance_ == b.provenance_ && a.metadata_json_ == b.metadata_json_ &&
         a.tables_ == b.tables_;
}

}  // namespace f111
