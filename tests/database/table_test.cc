#include "f111/database/table.h"

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/io/table_json.h"

// Counts heap allocations so that the "no allocation per look-up" promise
// is checked, not assumed. Forwarding to malloc keeps behaviour unchanged
// for every other test in the executable.
namespace {
std::atomic<std::size_t> allocation_count{0};
}  // namespace

// GCC cannot see that these replacements pair malloc with free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return ::operator new(size, tag);
}
// Every matching delete: a sanitizer's allocator would otherwise pair its
// own operator new[] with this free (ASan: alloc-dealloc-mismatch).
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace f111 {
namespace {

using Catch::Matchers::Contains;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::size_t product_of_sizes(const std::vector<TableAxis>& axes) {
  std::size_t count = 1;
  for (const TableAxis& axis : axes) {
    count *= axis.breakpoints.size();
  }
  return count;
}

// Multi-index of a flat row-major index, last axis fastest.
std::vector<std::size_t> unflatten(const std::vector<TableAxis>& axes, std::size_t flat) {
  std::vector<std::size_t> index(axes.size());
  for (std::size_t d = axes.size(); d-- > 0;) {
    index[d] = flat % axes[d].breakpoints.size();
    flat /= axes[d].breakpoints.size();
  }
  return index;
}

std::vector<double> grid_point(const std::vector<TableAxis>& axes, std::size_t flat) {
  const std::vector<std::size_t> index = unflatten(axes, flat);
  std::vector<double> point(axes.size());
  for (std::size_t d = 0; d < axes.size(); ++d) {
    point[d] = axes[d].breakpoints[index[d]];
  }
  return point;
}

// Sorted, distinct, unevenly spaced breakpoints in [low, high].
std::vector<double> random_breakpoints(std::mt19937_64& rng, std::size_t count, double low,
                                       double high) {
  std::uniform_real_distribution<double> gap(0.2, 1.8);
  std::vector<double> points{low};
  for (std::size_t i = 1; i < count; ++i) {
    points.push_back(points.back() + gap(rng));
  }
  const double scale = (high - low) / (points.back() - low);
  for (double& p : points) {
    p = low + (p - low) * scale;
  }
  points.back() = high;
  return points;
}

std::vector<TableAxis> random_axes(std::mt19937_64& rng, std::size_t dimensions) {
  std::uniform_int_distribution<std::size_t> size(2, 7);
  std::vector<TableAxis> axes;
  for (std::size_t d = 0; d < dimensions; ++d) {
    axes.push_back(TableAxis{kAllAxisKinds[d], random_breakpoints(rng, size(rng), -3.0, 5.0)});
  }
  return axes;
}

// f(x) = sum over subsets S of the axes of a_S * prod_{d in S} x_d: the
// general multilinear function, which multilinear interpolation reproduces
// exactly (up to rounding) anywhere inside the grid.
struct Multilinear {
  std::vector<double> coefficients;  // indexed by the subset bit mask

  double operator()(const std::vector<double>& x) const {
    double sum = 0.0;
    for (std::size_t subset = 0; subset < coefficients.size(); ++subset) {
      double term = coefficients[subset];
      for (std::size_t d = 0; d < x.size(); ++d) {
        term *= ((subset >> d) & 1U) ? x[d] : 1.0;
      }
      sum += term;
    }
    return sum;
  }
};

Table tabulate(const std::string& name, const std::vector<TableAxis>& axes, const Multilinear& f) {
  std::vector<double> data(product_of_sizes(axes));
  for (std::size_t i = 0; i < data.size(); ++i) {
    data[i] = f(grid_point(axes, i));
  }
  return Table(name, "1", axes, data);
}

Table random_table(std::mt19937_64& rng, std::size_t dimensions) {
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  const std::vector<TableAxis> axes = random_axes(rng, dimensions);
  std::vector<double> data(product_of_sizes(axes));
  for (double& v : data) {
    v = value(rng);
  }
  return Table("random" + std::to_string(dimensions), "1", axes, data);
}

std::vector<double> random_inside(std::mt19937_64& rng, const std::vector<TableAxis>& axes) {
  std::vector<double> point;
  for (const TableAxis& axis : axes) {
    std::uniform_real_distribution<double> value(axis.breakpoints.front(), axis.breakpoints.back());
    point.push_back(value(rng));
  }
  return point;
}

double max_abs(std::span<const double> values) {
  double m = 0.0;
  for (const double v : values) {
    m = std::max(m, std::abs(v));
  }
  return m;
}

std::string error_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  FAIL("expected an InputError");
  return {};
}

TEST_CASE("axis names and units are the closed set of the file format", "[table]") {
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"sweep_deg", "deg"},  {"altitude_ft", "ft"},   {"mach", "1"},
      {"alpha_deg", "deg"},  {"elevator_deg", "deg"}, {"aileron_deg", "deg"},
      {"rudder_deg", "deg"}, {"spoiler_deg", "deg"},  {"throttle", "throttle"},
      {"mass_kg", "kg"}};
  REQUIRE(expected.size() == kAllAxisKinds.size());
  for (std::size_t i = 0; i < kAllAxisKinds.size(); ++i) {
    const AxisKind kind = kAllAxisKinds[i];
    CHECK(static_cast<std::size_t>(kind) == i);
    CHECK(axis_name(kind) == expected[i].first);
    CHECK(axis_units(kind) == expected[i].second);
    CHECK(axis_from_name(expected[i].first) == kind);
  }
  CHECK_FALSE(axis_from_name("Mach").has_value());
  CHECK_FALSE(axis_from_name("beta_deg").has_value());
  CHECK_FALSE(axis_from_name("").has_value());
}

TEST_CASE("locate finds the cell and fraction and clamps at both edges", "[table]") {
  const TableAxis axis{AxisKind::kMach, {0.0, 1.0, 3.0, 6.0}};
  const auto check = [&](double value, std::uint32_t index, double fraction, bool below,
                         bool above) {
    INFO("value " << value);
    for (std::uint32_t hint = 0; hint < 6; ++hint) {
      const AxisPosition p = locate(axis, value, hint);
      CHECK(p.index == index);
      CHECK(p.fraction == fraction);
      CHECK(p.below == below);
      CHECK(p.above == above);
    }
    const AxisPosition q = locate_unhinted(axis, value);
    CHECK(q.index == index);
    CHECK(q.fraction == fraction);
  };
  check(2.0, 1, 0.5, false, false);
  check(4.5, 2, 0.5, false, false);
  check(0.25, 0, 0.25, false, false);
  check(0.0, 0, 0.0, false, false);  // first breakpoint: inside
  check(1.0, 1, 0.0, false, false);  // interior breakpoint: start of the upper cell
  // The same two cells above a hint of 0: the hinted search's second try
  // must not take the breakpoint as the end of the cell below.
  check(3.0, 2, 0.0, false, false);
  check(6.0, 2, 1.0, false, false);  // last breakpoint: inside, end of the last cell
  check(-0.5, 0, 0.0, true, false);
  check(-kInf, 0, 0.0, true, false);
  check(6.5, 2, 1.0, false, true);
  check(kInf, 2, 1.0, false, true);

  const AxisPosition nan = locate(axis, kNaN, 1);
  CHECK(std::isnan(nan.fraction));
  CHECK_FALSE(nan.clamped());
}

TEST_CASE("hinted and unhinted locate agree exactly on random queries", "[table]") {
  std::mt19937_64 rng(20240601);
  std::uniform_int_distribution<std::size_t> size(2, 25);
  for (int trial = 0; trial < 200; ++trial) {
    const TableAxis axis{AxisKind::kAlphaDeg, random_breakpoints(rng, size(rng), -10.0, 30.0)};
    std::uniform_real_distribution<double> value(-15.0, 35.0);
    std::uniform_int_distribution<std::uint32_t> hint(0, 30);
    std::uint32_t previous = 0;
    double slow = value(rng);
    std::normal_distribution<double> step(0.0, 0.5);
    for (int q = 0; q < 200; ++q) {
      // Random jumps with random hints, and a slow random walk with the
      // previous index as hint (the simulation's case).
      const double v = value(rng);
      const AxisPosition expected = locate_unhinted(axis, v);
      const AxisPosition hinted = locate(axis, v, hint(rng));
      REQUIRE(hinted.index == expected.index);
      REQUIRE(hinted.fraction == expected.fraction);
      REQUIRE(hinted.below == expected.below);
      REQUIRE(hinted.above == expected.above);

      slow += step(rng);
      const AxisPosition walked = locate(axis, slow, previous);
      const AxisPosition reference = locate_unhinted(axis, slow);
      REQUIRE(walked.index == reference.index);
      REQUIRE(walked.fraction == reference.fraction);
      previous = walked.index;
    }
  }
}

TEST_CASE("a hand-worked bilinear look-up uses row-major data, last axis fastest", "[table]") {
  // f(x=0,y=0)=1, f(0,4)=2, f(2,0)=3, f(2,4)=5. At (1, 1): fx = 0.5,
  // fy = 0.25, so f = 0.375*1 + 0.125*2 + 0.375*3 + 0.125*5 = 2.375.
  const Table table(
      "hand", "1",
      {TableAxis{AxisKind::kMach, {0.0, 2.0}}, TableAxis{AxisKind::kAlphaDeg, {0.0, 4.0}}},
      {1.0, 2.0, 3.0, 5.0});
  const std::vector<double> at{1.0, 1.0};
  CHECK(table.lookup(at) == Approx(2.375).epsilon(1e-15));
  CHECK(table.stride(0) == 2);
  CHECK(table.stride(1) == 1);
}

TEST_CASE("linear interpolation of a non-linear function gives the chord", "[table]") {
  // x^2 tabulated at 0, 1, 2: at 0.5 the chord gives 0.5, at 1.5 it gives 2.5.
  const Table table("square", "1", {TableAxis{AxisKind::kThrottle, {0.0, 1.0, 2.0}}},
                    {0.0, 1.0, 4.0});
  CHECK(table.lookup(std::vector<double>{0.5}) == 0.5);
  CHECK(table.lookup(std::vector<double>{1.5}) == 2.5);
}

TEST_CASE("multilinear functions are reproduced inside cells in 1 to 6 dimensions", "[table]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  for (std::size_t n = 1; n <= kMaxTableDimensions; ++n) {
    INFO(n << "-D");
    Multilinear f;
    for (std::size_t s = 0; s < (std::size_t{1} << n); ++s) {
      f.coefficients.push_back(coefficient(rng));
    }
    const std::vector<TableAxis> axes = random_axes(rng, n);
    const Table table = tabulate("multilinear", axes, f);
    // Exact in real arithmetic; rounding is a few ulp of the largest corner.
    const double tolerance = 1e-13 * max_abs(table.data());
    for (int q = 0; q < 500; ++q) {
      const std::vector<double> x = random_inside(rng, axes);
      REQUIRE(std::abs(table.lookup(x) - f(x)) <= tolerance);
    }
  }
}

TEST_CASE("look-ups at breakpoints return the stored values exactly", "[table]") {
  std::mt19937_64 rng(11);
  for (std::size_t n = 1; n <= kMaxTableDimensions; ++n) {
    const Table table = random_table(rng, n);
    const std::vector<double> values(table.data().begin(), table.data().end());
    for (std::size_t i = 0; i < values.size(); ++i) {
      REQUIRE(table.lookup(grid_point(table.axes(), i)) == values[i]);
    }
  }
}

TEST_CASE("locate once + interpolate equals lookup", "[table]") {
  std::mt19937_64 rng(13);
  const Table table = random_table(rng, 4);
  std::vector<std::uint32_t> hints(4, 0);
  for (int q = 0; q < 300; ++q) {
    const std::vector<double> x = random_inside(rng, table.axes());
    std::vector<AxisPosition> positions;
    for (std::size_t d = 0; d < 4; ++d) {
      positions.push_back(locate(table.axes()[d], x[d], hints[d]));
    }
    const double direct = table.lookup(x);
    REQUIRE(table.interpolate(positions) == direct);
    REQUIRE(table.lookup(x, hints) == direct);
  }
}

TEST_CASE("interpolate_by_kind and interpolate_from equal lookup on shared axes", "[table]") {
  std::mt19937_64 rng(23);
  // Two tables over the same altitude, mach and alpha axes, in different
  // orders and subsets, as the database shares variables between tables.
  const std::vector<TableAxis> axes = random_axes(rng, 4);  // sweep, altitude, mach, alpha
  const TableAxis& altitude = axes[1];
  const TableAxis& mach = axes[2];
  const TableAxis& alpha = axes[3];
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  const auto filled = [&](const std::string& name, std::vector<TableAxis> table_axes) {
    std::vector<double> data(product_of_sizes(table_axes));
    for (double& v : data) {
      v = value(rng);
    }
    return Table(name, "1", std::move(table_axes), std::move(data));
  };
  const Table a = filled("a", {mach, alpha, altitude});
  const Table b = filled("b", {altitude, mach});
  CHECK(a.has_axis(mach));
  CHECK_FALSE(b.has_axis(alpha));
  CHECK_FALSE(a.has_axis(TableAxis{AxisKind::kMach, {0.0, 1.0}}));

  PositionsByKind by_kind{};
  std::array<double, kAxisKindCount> values_by_kind{};
  LookupStats by_kind_stats;
  LookupStats lookup_stats;
  std::uniform_real_distribution<double> wide(-4.0, 6.0);  // partly outside [-3, 5]
  for (int q = 0; q < 300; ++q) {
    for (const TableAxis* axis : {&altitude, &mach, &alpha}) {
      const std::size_t slot = kind_slot(axis->kind);
      values_by_kind[slot] = wide(rng);
      by_kind[slot] = locate(*axis, values_by_kind[slot], by_kind[slot].index);
    }
    const auto value_of = [&](AxisKind kind) { return values_by_kind[kind_slot(kind)]; };
    const std::vector<double> xa{value_of(AxisKind::kMach), value_of(AxisKind::kAlphaDeg),
                                 value_of(AxisKind::kAltitudeFt)};
    const std::vector<double> xb{value_of(AxisKind::kAltitudeFt), value_of(AxisKind::kMach)};
    REQUIRE(a.interpolate_by_kind(by_kind) == a.lookup(xa, &lookup_stats));
    REQUIRE(b.interpolate_by_kind(by_kind) == b.lookup(xb, &lookup_stats));
    // A pool of the three located axes, with each table's slots into it.
    const std::array<AxisPosition, 3> pool = {by_kind[kind_slot(AxisKind::kAltitudeFt)],
                                              by_kind[kind_slot(AxisKind::kMach)],
                                              by_kind[kind_slot(AxisKind::kAlphaDeg)]};
    REQUIRE(a.interpolate_from(pool, {1, 2, 0}) == a.lookup(xa));
    REQUIRE(b.interpolate_from(pool, {0, 1}) == b.lookup(xb));
    by_kind_stats.record_by_kind(a, by_kind, values_by_kind);
    by_kind_stats.record_by_kind(b, by_kind, values_by_kind);
  }
  CHECK(lookup_stats.clamped_lookups() > 0);
  CHECK(by_kind_stats.clamped_lookups() == lookup_stats.clamped_lookups());
  const std::array<AxisPosition, 2> short_pool{};
  CHECK_THROWS_AS(a.interpolate_from(short_pool, {0, 1, 2}), std::out_of_range);
  const auto expected = lookup_stats.entries();
  const auto actual = by_kind_stats.entries();
  REQUIRE(actual.size() == expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    CHECK(actual[i].table == expected[i].table);
    CHECK(actual[i].axis == expected[i].axis);
    CHECK(actual[i].below == expected[i].below);
    CHECK(actual[i].above == expected[i].above);
    CHECK(actual[i].min_value == expected[i].min_value);
    CHECK(actual[i].max_value == expected[i].max_value);
  }
}

TEST_CASE("look-ups clamp at both edges and never extrapolate", "[table]") {
  // f = 1 + 2 m + 3 a, linear, so the clamped values are known exactly.
  const Table table("CL", "1",
                    {TableAxis{AxisKind::kMach, {0.2, 0.6, 1.2}},
                     TableAxis{AxisKind::kAlphaDeg, {-4.0, 0.0, 10.0, 20.0}}},
                    {1.0 + 0.4 - 12.0, 1.0 + 0.4, 1.0 + 0.4 + 30.0, 1.0 + 0.4 + 60.0,
                     1.0 + 1.2 - 12.0, 1.0 + 1.2, 1.0 + 1.2 + 30.0, 1.0 + 1.2 + 60.0,
                     1.0 + 2.4 - 12.0, 1.0 + 2.4, 1.0 + 2.4 + 30.0, 1.0 + 2.4 + 60.0});
  const auto f = [](double m, double a) { return 1.0 + 2.0 * m + 3.0 * a; };
  LookupStats stats;
  const auto at = [&](double m, double a) {
    return table.lookup(std::vector<double>{m, a}, &stats);
  };

  CHECK(at(0.1, 5.0) == Approx(f(0.2, 5.0)));    // mach below
  CHECK(at(0.0, 5.0) == Approx(f(0.2, 5.0)));    // mach below
  CHECK(at(-1.0, 5.0) == Approx(f(0.2, 5.0)));   // mach below, lowest value
  CHECK(at(0.4, 25.0) == Approx(f(0.4, 20.0)));  // alpha above
  CHECK(at(0.4, 40.0) == Approx(f(0.4, 20.0)));  // alpha above, highest value
  CHECK(at(2.0, -9.0) == Approx(f(1.2, -4.0)));  // mach above and alpha below
  CHECK(at(0.9, 2.0) == Approx(f(0.9, 2.0)));    // inside
  CHECK(at(1.2, 20.0) == Approx(f(1.2, 20.0)));  // both at the last breakpoint: inside

  CHECK(stats.clamped_lookups() == 6);
  CHECK(stats.clamped_lookups("CL") == 6);
  CHECK(stats.clamped_lookups("CD") == 0);
  const std::vector<OutOfRangeCount> entries = stats.entries();
  REQUIRE(entries.size() == 2);
  CHECK(entries[0].table == "CL");
  CHECK(entries[0].axis == AxisKind::kMach);
  CHECK(entries[0].below == 3);
  CHECK(entries[0].above == 1);
  CHECK(entries[0].min_value == -1.0);
  CHECK(entries[0].max_value == 2.0);
  CHECK(entries[0].lower_limit == 0.2);
  CHECK(entries[0].upper_limit == 1.2);
  CHECK(entries[1].axis == AxisKind::kAlphaDeg);
  CHECK(entries[1].below == 1);
  CHECK(entries[1].above == 2);
  CHECK(entries[1].min_value == -9.0);
  CHECK(entries[1].max_value == 40.0);
  CHECK_THAT(stats.report(), Contains("CL: mach") && Contains("alpha_deg"));

  SECTION("merge adds counts and widens the extremes") {
    LookupStats other;
    table.lookup(std::vector<double>{3.0, 0.0}, &other);    // mach above, new maximum
    table.lookup(std::vector<double>{0.5, -20.0}, &other);  // alpha below, new minimum
    const Table cd("CD", "1", {TableAxis{AxisKind::kMach, {0.2, 1.2}}}, {0.02, 0.05});
    cd.lookup(std::vector<double>{0.1}, &other);
    stats.merge(other);
    CHECK(stats.clamped_lookups() == 9);
    const std::vector<OutOfRangeCount> merged = stats.entries();
    REQUIRE(merged.size() == 3);
    CHECK(merged[0].table == "CD");  // sorted by table name
    CHECK(merged[0].below == 1);
    CHECK(merged[1].axis == AxisKind::kMach);
    CHECK(merged[1].above == 2);
    CHECK(merged[1].max_value == 3.0);
    CHECK(merged[1].min_value == -1.0);
    CHECK(merged[2].below == 2);
    CHECK(merged[2].min_value == -20.0);
    CHECK(merged[2].max_value == 40.0);
  }
  SECTION("reset empties it") {
    stats.reset();
    CHECK(stats.empty());
    CHECK(stats.clamped_lookups() == 0);
    CHECK(stats.entries().empty());
  }
  SECTION("look-ups without stats clamp the same") {
    CHECK(table.lookup(std::vector<double>{-1.0, 5.0}) == at(-1.0, 5.0));
  }
}

TEST_CASE("look-ups and stats recording do not allocate after the first record", "[table]") {
  std::mt19937_64 rng(17);
  const Table table = random_table(rng, 5);
  const std::vector<double> inside = random_inside(rng, table.axes());
  std::vector<double> outside = inside;
  outside[2] = table.axes()[2].breakpoints.back() + 1.0;
  std::vector<AxisPosition> positions;
  for (std::size_t d = 0; d < 5; ++d) {
    positions.push_back(locate(table.axes()[d], inside[d]));
  }
  std::vector<std::uint32_t> hints(5, 0);
  PositionsByKind by_kind{};
  std::array<double, kAxisKindCount> values_by_kind{};
  for (std::size_t d = 0; d < 5; ++d) {
    const std::size_t slot = kind_slot(table.axes()[d].kind);
    values_by_kind[slot] = outside[d];
    by_kind[slot] = locate(table.axes()[d], outside[d]);
  }
  LookupStats stats;
  table.lookup(outside, &stats);  // the first record may allocate

  const std::size_t before = allocation_count.load();
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    sum += table.lookup(inside, &stats);
    sum += table.lookup(outside, &stats);
    sum += table.lookup(outside, hints, &stats);
    sum += table.interpolate(positions);
    sum += table.interpolate_by_kind(by_kind);
    sum += table.interpolate_from(positions, {0, 1, 2, 3, 4});
    stats.record_by_kind(table, by_kind, values_by_kind);
  }
  CHECK(allocation_count.load() == before);
  CHECK(std::isfinite(sum));
  CHECK(stats.clamped_lookups() == 301);
}

TEST_CASE("slicing then looking up equals looking up with the fixed value", "[table]") {
  std::mt19937_64 rng(19);
  const Table table = random_table(rng, 4);
  const double tolerance = 1e-13 * max_abs(table.data());
  for (std::size_t k = 0; k < 4; ++k) {
    const TableAxis& axis = table.axes()[k];
    std::uniform_real_distribution<double> fixed(axis.breakpoints.front(), axis.breakpoints.back());
    for (int s = 0; s < 10; ++s) {
      const double value = fixed(rng);
      const Table sliced = table.slice(axis.kind, value);
      REQUIRE(sliced.dimensions() == 3);
      CHECK_FALSE(sliced.axis_index(axis.kind).has_value());
      CHECK(sliced.name() == table.name());
      for (int q = 0; q < 50; ++q) {
        std::vector<double> x = random_inside(rng, table.axes());
        x[k] = value;
        std::vector<double> rest = x;
        rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k));
        REQUIRE(std::abs(sliced.lookup(rest) - table.lookup(x)) <= tolerance);
      }
    }
  }
}

TEST_CASE("slicing at a breakpoint picks the stored hyperplane exactly", "[table]") {
  // 2 x 3 table over (sweep, mach); fixing sweep = 26 gives the second row.
  const Table table(
      "CLa", "per_deg",
      {TableAxis{AxisKind::kSweepDeg, {16.0, 26.0}}, TableAxis{AxisKind::kMach, {0.2, 0.8, 1.2}}},
      {0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  const Table row = table.slice(AxisKind::kSweepDeg, 26.0);
  REQUIRE(row.dimensions() == 1);
  CHECK(row.axes()[0].kind == AxisKind::kMach);
  CHECK(std::vector<double>(row.data().begin(), row.data().end()) ==
        std::vector<double>{0.4, 0.5, 0.6});
  const Table column = table.slice(AxisKind::kMach, 0.8);
  CHECK(std::vector<double>(column.data().begin(), column.data().end()) ==
        std::vector<double>{0.2, 0.5});
  // Half-way along sweep: the mean of the rows.
  const Table middle = table.slice(AxisKind::kSweepDeg, 21.0);
  CHECK(middle.data()[1] == Approx(0.35).epsilon(1e-15));
}

TEST_CASE("0-D tables are constants, and slicing a 1-D table gives one", "[table]") {
  const Table constant("K", "1", {}, {4.5});
  CHECK(constant.dimensions() == 0);
  CHECK(constant.interpolate({}) == 4.5);
  CHECK(constant.lookup({}) == 4.5);
  CHECK_THROWS_AS(constant.lookup(std::vector<double>{1.0}), std::invalid_argument);

  const Table line("T", "lbf", {TableAxis{AxisKind::kThrottle, {1.0, 3.0, 15.0}}},
                   {0.0, 2000.0, 8000.0});
  const Table point = line.slice(AxisKind::kThrottle, 9.0);  // half-way 3..15: 5000
  CHECK(point.dimensions() == 0);
  CHECK(point.data().size() == 1);
  CHECK(point.lookup({}) == Approx(5000.0).epsilon(1e-15));
  CHECK(point.units() == "lbf");
}

TEST_CASE("slice rejects a missing axis and values outside the axis", "[table]") {
  const Table table(
      "Cmq", "per_rad",
      {TableAxis{AxisKind::kSweepDeg, {16.0, 72.5}}, TableAxis{AxisKind::kMach, {0.2, 1.2}}},
      {1.0, 2.0, 3.0, 4.0});
  CHECK_THAT(error_message([&] { (void)table.slice(AxisKind::kAlphaDeg, 1.0); }),
             Contains("Cmq") && Contains("alpha_deg"));
  CHECK_THAT(error_message([&] { (void)table.slice(AxisKind::kSweepDeg, 80.0); }),
             Contains("Cmq") && Contains("sweep_deg") && Contains("80") && Contains("16 to 72.5"));
  CHECK_THROWS_AS(table.slice(AxisKind::kSweepDeg, 10.0), InputError);
  CHECK_THROWS_AS(table.slice(AxisKind::kSweepDeg, kNaN), InputError);
}

TEST_CASE("look-ups with the wrong number of values are rejected", "[table]") {
  const Table table("CD", "1", {TableAxis{AxisKind::kMach, {0.2, 1.2}}}, {0.02, 0.05});
  CHECK_THROWS_AS(table.lookup(std::vector<double>{0.5, 1.0}), std::invalid_argument);
  CHECK_THROWS_AS(table.interpolate({}), std::invalid_argument);
  std::vector<std::uint32_t> no_hints;
  CHECK_THROWS_AS(table.lookup(std::vector<double>{0.5}, no_hints), std::invalid_argument);
}

TEST_CASE("NaN inputs give NaN results", "[table]") {
  const Table table("CD", "1", {TableAxis{AxisKind::kMach, {0.2, 1.2}}}, {0.02, 0.05});
  LookupStats stats;
  CHECK(std::isnan(table.lookup(std::vector<double>{kNaN}, &stats)));
  CHECK(stats.empty());
}

TEST_CASE("the constructor rejects each kind of invalid table, naming it", "[table]") {
  const auto make = [](std::vector<TableAxis> axes, std::vector<double> data) {
    return [axes = std::move(axes), data = std::move(data)] {
      (void)Table("Cnb", "per_deg", axes, data);
    };
  };
  const TableAxis mach{AxisKind::kMach, {0.2, 0.6, 0.9}};

  SECTION("too few breakpoints") {
    CHECK_THAT(
        error_message(make({mach, {AxisKind::kAlphaDeg, {5.0}}}, {1, 2, 3})),
        Contains("Cnb.axes[1].breakpoints") && Contains("alpha_deg") && Contains("1 breakpoints"));
    CHECK_THAT(error_message(make({{AxisKind::kAlphaDeg, {}}, mach}, {})),
               Contains("Cnb.axes[0].breakpoints") && Contains("0 breakpoints"));
  }
  SECTION("breakpoints not strictly increasing") {
    CHECK_THAT(error_message(make({{AxisKind::kMach, {0.2, 0.6, 0.6}}}, {1, 2, 3})),
               Contains("Cnb.axes[0].breakpoints[2]") && Contains("mach") &&
                   Contains("strictly increasing"));
    CHECK_THAT(error_message(make({mach, {AxisKind::kAlphaDeg, {0, 10, 5, 20}}},
                                  std::vector<double>(12, 1.0))),
               Contains("Cnb.axes[1].breakpoints[2]") && Contains("alpha_deg"));
  }
  SECTION("non-finite breakpoints") {
    CHECK_THAT(error_message(make({{AxisKind::kMach, {0.2, kNaN, 0.9}}}, {1, 2, 3})),
               Contains("Cnb.axes[0].breakpoints[1]") && Contains("not finite"));
    CHECK_THAT(error_message(make({{AxisKind::kMach, {0.2, 0.6, kInf}}}, {1, 2, 3})),
               Contains("Cnb.axes[0].breakpoints[2]"));
  }
  SECTION("non-finite data names the flat index and the multi-index") {
    std::vector<double> data(6, 1.0);
    data[4] = kNaN;  // row-major over mach (3) x elevator (2): [2, 0]
    CHECK_THAT(error_message(make({mach, {AxisKind::kElevatorDeg, {-10.0, 10.0}}}, data)),
               Contains("Cnb.data[4]") && Contains("flat index 4") &&
                   Contains("multi-index [2, 0]") && Contains("mach[2] = 0.9") &&
                   Contains("elevator_deg[0] = -10"));
  }
  SECTION("data count mismatch gives the expected product and the actual count") {
    CHECK_THAT(error_message(make({mach, {AxisKind::kElevatorDeg, {-10.0, 10.0}}},
                                  std::vector<double>(5, 1.0))),
               Contains("Cnb.data") && Contains("5 values") && Contains("need 6") &&
                   Contains("3 (mach) x 2 (elevator_deg)"));
    CHECK_THAT(error_message(make({}, {1.0, 2.0})), Contains("need 1"));
  }
  SECTION("duplicate axis") {
    CHECK_THAT(error_message(
                   make({mach, {AxisKind::kAlphaDeg, {0, 1}}, mach}, std::vector<double>(18, 1.0))),
               Contains("Cnb.axes[2]") && Contains("mach appears twice") &&
                   Contains("axes[0] and axes[2]"));
  }
  SECTION("more than six axes") {
    std::vector<TableAxis> axes;
    for (std::size_t d = 0; d < 7; ++d) {
      axes.push_back({kAllAxisKinds[d], {0.0, 1.0}});
    }
    CHECK_THAT(error_message(make(axes, std::vector<double>(128, 1.0))),
               Contains("Cnb.axes") && Contains("7 axes") && Contains("at most 6"));
  }
  SECTION("an out-of-range axis kind") {
    CHECK_THAT(error_message(make({{static_cast<AxisKind>(42), {0.0, 1.0}}}, {1.0, 2.0})),
               Contains("Cnb.axes[0]") && Contains("unknown axis kind"));
  }
}

TEST_CASE("equal tables have equal ids, different ones differ", "[table]") {
  const TableAxis mach{AxisKind::kMach, {0.2, 1.2}};
  const Table a("CD", "1", {mach}, {0.02, 0.05});
  const Table b("CD", "1", {mach}, {0.02, 0.05});
  const Table c("CD", "1", {mach}, {0.02, 0.06});
  const Table d("CY", "1", {mach}, {0.02, 0.05});
  CHECK(a == b);
  CHECK(a.id() == b.id());
  CHECK_FALSE(a == c);
  CHECK(a.id() != c.id());
  CHECK(a.id() != d.id());
}

TEST_CASE("TableSet finds tables by name and names the file when one is missing", "[table]") {
  TableSet set("data/longitudinal.json");
  set.add(Table("CL", "1", {TableAxis{AxisKind::kMach, {0.2, 1.2}}}, {0.1, 0.2}));
  set.add(Table("CD", "1", {}, {0.02}));
  CHECK(set.contains("CL"));
  CHECK_FALSE(set.contains("Cm"));
  CHECK(set.names() == std::vector<std::string>{"CD", "CL"});
  CHECK(set.at("CD").lookup({}) == 0.02);
  CHECK_THAT(error_message([&] { (void)set.at("Cmq"); }),
             Contains("data/longitudinal.json") && Contains("tables.Cmq") &&
                 Contains("no table named Cmq") && Contains("CD, CL"));
  CHECK_THAT(error_message([&] { set.add(Table("CD", "1", {}, {0.03})); }),
             Contains("data/longitudinal.json") && Contains("duplicate table name"));
  CHECK_THROWS_AS(set_table_metadata(set, nlohmann::json::array()), InputError);
}

}  // namespace
}  // namespace f111
