#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "f111/database/table.h"

// Look-up speed of the database tables. The budget (docs/tables.md): one
// RK4 step is 4 derivative evaluations of ~35 look-ups of 3-5-D tables and
// must take at most 3 us, so a derivative evaluation's look-ups get well
// under 750 ns.

namespace {

using f111::AxisKind;
using f111::AxisPosition;
using f111::Table;
using f111::TableAxis;

constexpr std::size_t kQueryCount = 4096;

std::vector<double> evenly_spaced(double low, double high, std::size_t count) {
  std::vector<double> points(count);
  for (std::size_t i = 0; i < count; ++i) {
    points[i] = low + (high - low) * static_cast<double>(i) / static_cast<double>(count - 1);
  }
  return points;
}

// Realistic axes of the report's database (Table D1 variables).
TableAxis sweep() { return {AxisKind::kSweepDeg, {16.0, 26.0, 35.0, 45.0, 54.0, 72.5}}; }
TableAxis altitude() { return {AxisKind::kAltitudeFt, evenly_spaced(0.0, 60000.0, 10)}; }
TableAxis mach() {
  return {AxisKind::kMach, {0.2, 0.4, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1.05, 1.2, 1.6, 2.2}};
}
TableAxis alpha() { return {AxisKind::kAlphaDeg, evenly_spaced(-8.0, 28.0, 13)}; }
TableAxis elevator() { return {AxisKind::kElevatorDeg, evenly_spaced(-25.0, 10.0, 8)}; }
TableAxis aileron() { return {AxisKind::kAileronDeg, evenly_spaced(-20.0, 20.0, 5)}; }

Table make_table(std::vector<TableAxis> axes, std::uint64_t seed) {
  std::size_t count = 1;
  for (const TableAxis& axis : axes) {
    count *= axis.breakpoints.size();
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> data(count);
  for (double& v : data) {
    v = value(rng);
  }
  return Table("bench", "1", std::move(axes), std::move(data));
}

// Random-walk step as a fraction of each axis range. kFastStep moves to a
// new cell every few queries (a stress case for the caches and the hint);
// kFlightStep is a brisk manoeuvre sampled at the RK4 stages of a 60 Hz run
// (alpha moving ~20 deg/s over a 36 deg axis is ~0.002 of the range per
// stage).
constexpr double kFastStep = 0.02;
constexpr double kFlightStep = 0.002;

// A random walk over each axis, occasionally leaving the axis range.
std::vector<std::vector<double>> trajectory(const std::vector<TableAxis>& axes,
                                            double step_fraction) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> step(0.0, step_fraction);
  std::vector<double> position(axes.size(), 0.5);
  std::vector<std::vector<double>> points;
  for (std::size_t q = 0; q < kQueryCount; ++q) {
    std::vector<double> point;
    for (std::size_t d = 0; d < axes.size(); ++d) {
      position[d] = std::clamp(position[d] + step(rng), -0.05, 1.05);
      const std::vector<double>& b = axes[d].breakpoints;
      point.push_back(b.front() + position[d] * (b.back() - b.front()));
    }
    points.push_back(point);
  }
  return points;
}

Table table_of_dimension(std::size_t n) {
  switch (n) {
    case 2:
      return make_table({sweep(), mach()}, 2);
    case 4:
      return make_table({sweep(), altitude(), mach(), alpha()}, 4);
    default:
      return make_table({sweep(), altitude(), mach(), alpha(), elevator(), aileron()}, 6);
  }
}

void BM_Lookup(benchmark::State& state) {
  const Table table = table_of_dimension(static_cast<std::size_t>(state.range(0)));
  const auto points = trajectory(table.axes(), kFastStep);
  f111::LookupStats stats;
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.lookup(points[q], &stats));
    q = (q + 1) % kQueryCount;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["values"] = static_cast<double>(table.data().size());
}
BENCHMARK(BM_Lookup)->Arg(2)->Arg(4)->Arg(6);

void BM_LookupWithHints(benchmark::State& state) {
  const Table table = table_of_dimension(static_cast<std::size_t>(state.range(0)));
  const auto points = trajectory(table.axes(), kFastStep);
  std::vector<std::uint32_t> hints(table.dimensions(), 0);
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.lookup(points[q], hints));
    q = (q + 1) % kQueryCount;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LookupWithHints)->Arg(2)->Arg(4)->Arg(6);

void BM_LocateThenInterpolate(benchmark::State& state) {
  const Table table = table_of_dimension(static_cast<std::size_t>(state.range(0)));
  const auto points = trajectory(table.axes(), kFastStep);
  std::vector<AxisPosition> positions(table.dimensions());
  std::size_t q = 0;
  for (auto _ : state) {
    for (std::size_t d = 0; d < table.dimensions(); ++d) {
      positions[d] = f111::locate(table.axes()[d], points[q][d], positions[d].index);
    }
    benchmark::DoNotOptimize(table.interpolate(positions));
    q = (q + 1) % kQueryCount;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LocateThenInterpolate)->Arg(2)->Arg(4)->Arg(6);

// The corner loop alone: every axis already located (the shared-axes case).
void BM_InterpolateOnly(benchmark::State& state) {
  const Table table = table_of_dimension(static_cast<std::size_t>(state.range(0)));
  const auto points = trajectory(table.axes(), kFastStep);
  std::vector<std::vector<AxisPosition>> located;
  for (const auto& point : points) {
    std::vector<AxisPosition> positions;
    for (std::size_t d = 0; d < table.dimensions(); ++d) {
      positions.push_back(f111::locate_unhinted(table.axes()[d], point[d]));
    }
    located.push_back(positions);
  }
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.interpolate(located[q]));
    q = (q + 1) % kQueryCount;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InterpolateOnly)->Arg(2)->Arg(4)->Arg(6);

void BM_Locate(benchmark::State& state) {
  const bool hinted = state.range(0) != 0;
  const TableAxis axis = mach();
  const Table table = make_table({axis}, 1);
  const auto points = trajectory(table.axes(), kFastStep);
  std::uint32_t hint = 0;
  std::size_t q = 0;
  for (auto _ : state) {
    const AxisPosition p =
        hinted ? f111::locate(axis, points[q][0], hint) : f111::locate_unhinted(axis, points[q][0]);
    hint = p.index;
    benchmark::DoNotOptimize(p);
    q = (q + 1) % kQueryCount;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Locate)->ArgName("hinted")->Arg(0)->Arg(1);

// One derivative evaluation's database work after the sweep is sliced out:
// the 34 look-ups of Table D1 (aero_data.h), with CL looked up twice (at
// delta_e and at 0). Four ways of doing it: independent lookup() calls;
// the same with per-table hints; every variable located once and the
// positions gathered per table for interpolate(); and located once into a
// PositionsByKind for interpolate_by_kind().
TableAxis rudder() { return {AxisKind::kRudderDeg, evenly_spaced(-30.0, 30.0, 5)}; }
TableAxis spoiler() { return {AxisKind::kSpoilerDeg, evenly_spaced(0.0, 45.0, 5)}; }
TableAxis throttle() { return {AxisKind::kThrottle, evenly_spaced(1.0, 15.0, 15)}; }

TableAxis shared_axis(AxisKind kind) {
  switch (kind) {
    case AxisKind::kAltitudeFt:
      return altitude();
    case AxisKind::kMach:
      return mach();
    case AxisKind::kAlphaDeg:
      return alpha();
    case AxisKind::kElevatorDeg:
      return elevator();
    case AxisKind::kAileronDeg:
      return aileron();
    case AxisKind::kRudderDeg:
      return rudder();
    case AxisKind::kSpoilerDeg:
      return spoiler();
    default:
      return throttle();
  }
}

constexpr std::array<AxisKind, 8> kFlightKinds = {
    AxisKind::kAltitudeFt, AxisKind::kMach,      AxisKind::kAlphaDeg,   AxisKind::kElevatorDeg,
    AxisKind::kAileronDeg, AxisKind::kRudderDeg, AxisKind::kSpoilerDeg, AxisKind::kThrottle};

std::vector<Table> table_d1() {
  using K = AxisKind;
  const std::vector<K> h_m{K::kAltitudeFt, K::kMach};
  const std::vector<K> m{K::kMach};
  const std::vector<K> h_m_a{K::kAltitudeFt, K::kMach, K::kAlphaDeg};
  const std::vector<K> h_m_de_a{K::kAltitudeFt, K::kMach, K::kElevatorDeg, K::kAlphaDeg};
  const std::vector<K> h_m_a_de{K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg};
  const std::vector<K> h_m_a_ds{K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kSpoilerDeg};
  const std::vector<K> h_m_a_dr{K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kRudderDeg};
  const std::vector<K> h_m_a_de_da{K::kAltitudeFt, K::kMach, K::kAlphaDeg, K::kElevatorDeg,
                                   K::kAileronDeg};
  const std::vector<K> h_m_t{K::kAltitudeFt, K::kMach, K::kThrottle};
  const std::vector<std::vector<K>> layouts = {
      h_m_de_a, h_m_de_a, m,           h_m_a,    h_m_de_a, h_m_a,       h_m_a, m,        m,
      m,        m,        m,           h_m_a_de, h_m_a_de, h_m,         h_m_a, h_m_a,    h_m_a,
      h_m_a,    h_m_a_ds, h_m_a_de,    h_m_a_de, h_m_a_de, h_m_a_de_da, h_m_a, h_m_a_ds, h_m_a_de,
      h_m_a,    h_m_a,    h_m_a_de_da, h_m_a_dr, h_m_a_ds, h_m_t,       h_m_t};
  std::vector<Table> tables;
  std::uint64_t seed = 1;
  for (const std::vector<K>& layout : layouts) {
    std::vector<TableAxis> axes;
    axes.reserve(layout.size());
    for (const K kind : layout) {
      axes.push_back(shared_axis(kind));
    }
    tables.push_back(make_table(axes, seed++));
  }
  return tables;
}

std::vector<TableAxis> flight_axes() {
  std::vector<TableAxis> axes;
  axes.reserve(kFlightKinds.size());
  for (const AxisKind kind : kFlightKinds) {
    axes.push_back(shared_axis(kind));
  }
  return axes;
}

// Flight variables by kind slot, one set per evaluation.
std::vector<std::array<double, f111::kAxisKindCount>> flight_trajectory(double step_fraction) {
  const auto points = trajectory(flight_axes(), step_fraction);
  std::vector<std::array<double, f111::kAxisKindCount>> by_kind(points.size());
  for (std::size_t q = 0; q < points.size(); ++q) {
    for (std::size_t k = 0; k < kFlightKinds.size(); ++k) {
      by_kind[q][f111::kind_slot(kFlightKinds[k])] = points[q][k];
    }
  }
  return by_kind;
}

double step_of(const benchmark::State& state) {
  return state.range(0) == 0 ? kFastStep : kFlightStep;
}

template <typename Evaluate>
void run_derivative_evaluations(benchmark::State& state, Evaluate evaluate) {
  const std::vector<Table> tables = table_d1();
  const auto points = flight_trajectory(step_of(state));
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluate(tables, points[q]));
    q = (q + 1) % kQueryCount;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(tables.size()));
}

using FlightPoint = std::array<double, f111::kAxisKindCount>;

void BM_TableD1Lookups(benchmark::State& state) {
  f111::LookupStats stats;
  run_derivative_evaluations(state, [&](const std::vector<Table>& tables, const FlightPoint& x) {
    double sum = 0.0;
    for (const Table& table : tables) {
      std::array<double, f111::kMaxTableDimensions> values{};
      for (std::size_t d = 0; d < table.dimensions(); ++d) {
        values[d] = x[f111::kind_slot(table.axes()[d].kind)];
      }
      sum += table.lookup(std::span<const double>(values.data(), table.dimensions()), &stats);
    }
    return sum;
  });
}
BENCHMARK(BM_TableD1Lookups)->ArgName("flight")->Arg(0)->Arg(1);

void BM_TableD1LookupsWithHints(benchmark::State& state) {
  std::vector<std::array<std::uint32_t, f111::kMaxTableDimensions>> hints(64);
  run_derivative_evaluations(state, [&](const std::vector<Table>& tables, const FlightPoint& x) {
    double sum = 0.0;
    for (std::size_t t = 0; t < tables.size(); ++t) {
      const Table& table = tables[t];
      std::array<double, f111::kMaxTableDimensions> values{};
      for (std::size_t d = 0; d < table.dimensions(); ++d) {
        values[d] = x[f111::kind_slot(table.axes()[d].kind)];
      }
      sum += table.lookup(std::span<const double>(values.data(), table.dimensions()),
                          std::span<std::uint32_t>(hints[t].data(), table.dimensions()));
    }
    return sum;
  });
}
BENCHMARK(BM_TableD1LookupsWithHints)->ArgName("flight")->Arg(0)->Arg(1);

f111::PositionsByKind locate_flight_point(const std::vector<TableAxis>& axes, const FlightPoint& x,
                                          f111::PositionsByKind& previous) {
  for (const TableAxis& axis : axes) {
    const std::size_t slot = f111::kind_slot(axis.kind);
    previous[slot] = f111::locate(axis, x[slot], previous[slot].index);
  }
  return previous;
}

void BM_TableD1SharedAxesGathered(benchmark::State& state) {
  const std::vector<TableAxis> axes = flight_axes();
  f111::PositionsByKind located{};
  run_derivative_evaluations(state, [&](const std::vector<Table>& tables, const FlightPoint& x) {
    const f111::PositionsByKind by_kind = locate_flight_point(axes, x, located);
    double sum = 0.0;
    for (const Table& table : tables) {
      std::array<AxisPosition, f111::kMaxTableDimensions> positions;
      for (std::size_t d = 0; d < table.dimensions(); ++d) {
        positions[d] = by_kind[f111::kind_slot(table.axes()[d].kind)];
      }
      sum += table.interpolate(std::span<const AxisPosition>(positions.data(), table.dimensions()));
    }
    return sum;
  });
}
BENCHMARK(BM_TableD1SharedAxesGathered)->ArgName("flight")->Arg(0)->Arg(1);

void BM_TableD1SharedAxesByKind(benchmark::State& state) {
  const std::vector<TableAxis> axes = flight_axes();
  f111::PositionsByKind located{};
  run_derivative_evaluations(state, [&](const std::vector<Table>& tables, const FlightPoint& x) {
    const f111::PositionsByKind by_kind = locate_flight_point(axes, x, located);
    double sum = 0.0;
    for (const Table& table : tables) {
      sum += table.interpolate_by_kind(by_kind);
    }
    return sum;
  });
}
BENCHMARK(BM_TableD1SharedAxesByKind)->ArgName("flight")->Arg(0)->Arg(1);

// As the aircraft database does it: a pool of located axes and per-table
// slots into it.
void BM_TableD1SharedAxesPool(benchmark::State& state) {
  const std::vector<TableAxis> axes = flight_axes();
  const std::vector<Table> tables = table_d1();
  std::vector<std::array<std::uint8_t, f111::kMaxTableDimensions>> slots(tables.size());
  for (std::size_t t = 0; t < tables.size(); ++t) {
    for (std::size_t d = 0; d < tables[t].dimensions(); ++d) {
      const auto found =
          std::find(kFlightKinds.begin(), kFlightKinds.end(), tables[t].axes()[d].kind);
      slots[t][d] = static_cast<std::uint8_t>(found - kFlightKinds.begin());
    }
  }
  std::array<AxisPosition, kFlightKinds.size()> pool{};
  run_derivative_evaluations(state, [&](const std::vector<Table>& d1, const FlightPoint& x) {
    for (std::size_t k = 0; k < axes.size(); ++k) {
      pool[k] = f111::locate(axes[k], x[f111::kind_slot(axes[k].kind)], pool[k].index);
    }
    double sum = 0.0;
    for (std::size_t t = 0; t < d1.size(); ++t) {
      sum += d1[t].interpolate_from(pool, slots[t]);
    }
    return sum;
  });
}
BENCHMARK(BM_TableD1SharedAxesPool)->ArgName("flight")->Arg(0)->Arg(1);

}  // namespace
