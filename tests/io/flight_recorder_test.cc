#include "f111/io/flight_recorder.h"

#include <fmt/format.h>

#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "f111/common/error.h"

namespace f111 {
namespace {

using Catch::Matchers::Contains;

std::filesystem::path scratch_dir(const std::string& name) {
  std::filesystem::path dir =
      std::filesystem::path(F111_TEST_BINARY_DIR) / "tests" / "io_recorder" / name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A sample whose fields exercise the formatting: NaN references, negative
// zero, tiny and huge magnitudes, integers.
Sample awkward_sample(int k) {
  Sample s;
  s.time_s = k / 60.0;
  s.manoeuvre = k;
  s.state.airframe.tas_mps = 237.123456789012345 + k;
  s.state.airframe.alpha_rad = -0.0;
  s.state.airframe.beta_rad = 1e-300;
  s.state.airframe.xe_m = 1.23456789e12;
  s.state.airframe.psiw_rad = -3.0;
  s.state.airframe.mass_kg = 30000.0;
  s.inputs.throttle_lever = std::numeric_limits<double>::infinity();
  s.references.tas_mps = std::nan("");
  return s;
}

// The row as the recorder wrote it before it buffered: format_value of
// each column, joined by commas.
std::string expected_row(const Sample& s, std::span<const std::string_view> names) {
  std::string row;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) {
      row += ',';
    }
    row += format_value(column_value(s, names[i]));
  }
  return row + '\n';
}

std::vector<std::string_view> all_names() {
  std::vector<std::string_view> names;
  for (const Column& column : all_columns()) {
    names.push_back(column.name);
  }
  return names;
}

TEST_CASE("every file's rows are format_value of their columns, each field formatted once") {
  const std::filesystem::path dir = scratch_dir("rows");
  std::string all;
  std::vector<std::string> subsets(subset_files().size());
  {
    FlightRecorder recorder(dir);
    for (int k = 0; k < 5; ++k) {
      const Sample s = awkward_sample(k);
      recorder.write(s);
      all += expected_row(s, all_names());
      for (std::size_t f = 0; f < subsets.size(); ++f) {
        subsets[f] += expected_row(s, subset_files()[f].columns);
      }
    }
  }
  const std::string written = read_file(dir / "all.csv");
  CHECK(written.substr(written.find('\n') + 1) == all);
  CHECK_THAT(written, Contains(",nan,"));
  for (std::size_t f = 0; f < subsets.size(); ++f) {
    const std::string text = read_file(dir / std::string(subset_files()[f].file_name));
    CHECK(text.substr(text.find('\n') + 1) == subsets[f]);
  }
}

TEST_CASE("format_value keeps its semantics") {
  CHECK(format_value(std::nan("")) == "nan");
  CHECK(format_value(-0.0) == "-0");
  CHECK(format_value(0.1) == "0.1");
  CHECK(format_value(1.0 / 3.0) == "0.3333333333");
  CHECK(format_value(1.23456789e12) == "1.23456789e+12");
  CHECK(format_value(std::numeric_limits<double>::infinity()) == "inf");
}

TEST_CASE("format_value is fmt's {:.10g} for every kind of double") {
  std::mt19937_64 random(16);
  std::uniform_real_distribution<double> wide(-1e6, 1e6);
  int differing = 0;
  const auto check = [&differing](double value) {
    if (!std::isnan(value) && format_value(value) != fmt::format("{:.10g}", value)) {
      ++differing;
    }
  };
  for (int i = 0; i < 200000; ++i) {
    check(std::bit_cast<double>(random()));  // any bit pattern: all exponents
    check(wide(random));
    check(std::round(wide(random) * 1000.0) / 1000.0);  // few digits
    check(wide(random) * 1e-7);
  }
  for (const double value : {0.0, -0.0, 1e10, 1e-5, 1e-4, 9999999999.5, 1e21, 5e-324,
                             1.7976931348623157e308, -std::numeric_limits<double>::infinity()}) {
    check(value);
  }
  CHECK(differing == 0);
}

TEST_CASE("format_value's exact integer path is fmt's {:.10g} where it applies") {
  // The path covers 1e-5 <= |x| < 1e15 (src/io/general_format.cc): its
  // edges, the powers of ten a step either side, exact ties at the tenth
  // digit (round half to even) and a log-uniform sweep of the range.
  int differing = 0;
  int checked = 0;
  const auto check = [&](double value) {
    ++checked;
    const std::string ours = format_value(value);
    const std::string reference = fmt::format("{:.10g}", value);
    if (ours != reference && ++differing <= 10) {
      UNSCOPED_INFO(fmt::format("{:.17g}: {} vs {}", value, ours, reference));
    }
  };
  for (int e = -6; e <= 16; ++e) {
    const double power = std::pow(10.0, e);
    double below = power;
    double above = power;
    for (int k = 0; k < 40; ++k) {
      check(below);
      check(above);
      check(-below);
      below = std::nextafter(below, 0.0);
      above = std::nextafter(above, 1e300);
    }
    // 9.9999999995 · 10^e and its neighbours: the round-up to the next power.
    const double nines = 9.9999999995 * power;
    check(nines);
    check(std::nextafter(nines, 0.0));
    check(std::nextafter(nines, 1e300));
  }
  // Exact ties: ten significant digits and a trailing 5 that is exact in
  // binary (the fraction .5, .25, .125 of a whole number).
  std::mt19937_64 random(19);
  for (int i = 0; i < 20000; ++i) {
    const double whole = static_cast<double>(1'000'000'000 + random() % 9'000'000'000ULL);
    check(whole + 0.5);
    check((whole + 0.5) / 8.0);
    check((whole * 10.0 + 5.0) / 1024.0);
  }
  std::uniform_real_distribution<double> log_magnitude(-5.0, 15.0);
  for (int i = 0; i < 400000; ++i) {
    const double value = std::pow(10.0, log_magnitude(random));
    check(value);
    check(-value);
    check(std::round(value * 1e3) / 1e3);
  }
  INFO(checked << " values");
  CHECK(differing == 0);
}

TEST_CASE("format_value's layout, exponent and zero cases are fmt's {:.10g}") {
  // Every binary exponent of the exact path's range and either side, with
  // random mantissas; whole numbers and short binary fractions (trailing
  // zeros to drop, integer parts padded with zeros); the doubles nearest
  // each power of ten and their neighbours; the zeros' fast path.
  int differing = 0;
  const auto check = [&](double value) {
    const std::string ours = format_value(value);
    const std::string reference = fmt::format("{:.10g}", value);
    if (ours != reference && ++differing <= 10) {
      UNSCOPED_INFO(fmt::format("{:.17g}: {} vs {}", value, ours, reference));
    }
  };
  std::mt19937_64 random(20);
  for (int exponent = -20; exponent <= 52; ++exponent) {
    for (int i = 0; i < 2000; ++i) {
      const double mantissa = 1.0 + static_cast<double>(random() >> 12) * 0x1p-52;
      check(std::ldexp(mantissa, exponent));
      check(-std::ldexp(mantissa, exponent));
    }
  }
  for (int whole = 1; whole <= 100000; ++whole) {
    check(whole);
    check(whole * 1e5);
    check(whole / 64.0);
    check(-whole / 1e5);
  }
  for (const char* power : {"1e-6", "1e-5", "1e-4", "1e-3", "1e-2", "1e-1", "1e0", "1e1", "1e9",
                            "1e10", "1e14", "1e15", "1e16"}) {
    const double nearest = std::strtod(power, nullptr);
    check(nearest);
    check(std::nextafter(nearest, 0.0));
    check(std::nextafter(nearest, 1e300));
    check(-nearest);
  }
  for (const double zero : {0.0, -0.0}) {
    check(zero);
  }
  CHECK(format_value(0.0) == "0");
  CHECK(format_value(-0.0) == "-0");
  CHECK(format_value(-std::nan("")) == "nan");
  CHECK(differing == 0);
}

TEST_CASE("column_values are each column's value(), in order") {
  Sample s = awkward_sample(3);
  s.state.airframe.psi_rad = -2.5;
  s.state.fcs.x51 = 4.25;
  s.outputs.airframe.rates.xew_m = -3.0;
  s.outputs.airframe.rates.yew_m = 1.0;
  s.outputs.airframe.air_mass_velocity_ned_mps = {1.5, -2.5, 0.25};
  s.turbulence_mps = {0.1, 0.2, 0.3};
  s.turbulence_rates_radps = {0.01, 0.02, 0.03};
  s.references.heading_rad = -1.0;
  std::vector<double> values(all_columns().size());
  column_values(s, values);
  for (std::size_t i = 0; i < values.size(); ++i) {
    INFO(all_columns()[i].name);
    const double expected = all_columns()[i].value(s);
    CHECK(std::bit_cast<std::uint64_t>(values[i]) == std::bit_cast<std::uint64_t>(expected));
  }
  std::vector<double> too_few(values.size() - 1);
  CHECK_THROWS_AS(column_values(s, too_few), std::invalid_argument);
}

TEST_CASE("rows stay whole and in order while the buffers grow") {
  const std::filesystem::path dir = scratch_dir("growth");
  std::string all;
  std::string drag;
  {
    FlightRecorder recorder(dir, RecorderOptions{100000, std::chrono::hours(1)});
    for (int k = 0; k < 3000; ++k) {
      Sample s = awkward_sample(k);
      s.outputs.propulsion.thrust_N = -1.0 / (k + 1);
      s.outputs.airframe.aero_forces.drag_N = k % 7 == 0 ? 0.0 : 1e20 / (k + 1);
      recorder.write(s);
      all += expected_row(s, all_names());
      drag += expected_row(s, subset_files()[4].columns);
    }
  }
  const std::string written = read_file(dir / "all.csv");
  CHECK(written.substr(written.find('\n') + 1) == all);
  const std::string written_drag = read_file(dir / std::string(subset_files()[4].file_name));
  CHECK(written_drag.substr(written_drag.find('\n') + 1) == drag);
}

TEST_CASE("rows are written every flush_every_rows rows, on flush() and on destruction") {
  const std::filesystem::path dir = scratch_dir("flush");
  {
    FlightRecorder recorder(dir, RecorderOptions{3, std::chrono::hours(1)});
    CHECK(lines(read_file(dir / "all.csv")) == 1);  // the header at once
    recorder.write(awkward_sample(0));
    recorder.write(awkward_sample(1));
    CHECK(lines(read_file(dir / "all.csv")) == 1);
    recorder.write(awkward_sample(2));
    CHECK(lines(read_file(dir / "all.csv")) == 4);
    recorder.write(awkward_sample(3));
    recorder.flush();
    CHECK(lines(read_file(dir / "long.csv")) == 5);
    recorder.write(awkward_sample(4));
  }
  for (const char* file : {"all.csv", "long.csv", "lat.csv", "xyz.csv", "mass.csv", "drag.csv"}) {
    INFO(file);
    CHECK(lines(read_file(dir / file)) == 6);
  }
}

TEST_CASE("with a zero flush interval every row is written at once") {
  // The timer half of the flushing rule (flush_interval, 0.5 s by default),
  // without a wait: an interval of zero is always due.
  const std::filesystem::path dir = scratch_dir("interval");
  FlightRecorder recorder(dir, RecorderOptions{1000, std::chrono::milliseconds(0)});
  for (int k = 0; k < 3; ++k) {
    recorder.write(awkward_sample(k));
    for (const SubsetFile& subset : subset_files()) {
      CHECK(lines(read_file(dir / std::string(subset.file_name))) == k + 2);
    }
    CHECK(lines(read_file(dir / "all.csv")) == k + 2);
  }
}

TEST_CASE("a failure unwinding past the recorder leaves every row up to it") {
  const std::filesystem::path dir = scratch_dir("unwind");
  try {
    FlightRecorder recorder(dir);
    for (int k = 0; k < 7; ++k) {
      recorder.write(awkward_sample(k));
    }
    throw ComputationError("diverged");
  } catch (const ComputationError&) {
  }
  CHECK(lines(read_file(dir / "all.csv")) == 8);
  CHECK(lines(read_file(dir / "drag.csv")) == 8);
}

TEST_CASE("a write error is reported naming the file") {
  if (!std::filesystem::exists("/dev/full")) {
    WARN("no /dev/full on this system: the write-error check is not run");
    return;
  }
  const std::filesystem::path dir = scratch_dir("full");
  std::filesystem::create_directories(dir);
  std::filesystem::create_symlink("/dev/full", dir / "lat.csv");
  // The header is written at once, so the full disk shows in the constructor.
  CHECK_THROWS_MATCHES(FlightRecorder(dir), OutputError,
                       Catch::Matchers::Message("cannot write " + (dir / "lat.csv").string() +
                                                ": No space left on device"));
}

TEST_CASE("a recorder can be moved and the moved-to one keeps writing") {
  const std::filesystem::path dir = scratch_dir("move");
  {
    FlightRecorder first(dir);
    first.write(awkward_sample(0));
    FlightRecorder second(std::move(first));
    second.write(awkward_sample(1));
    CHECK(second.rows_written() == 2);
  }
  CHECK(lines(read_file(dir / "all.csv")) == 3);
}

}  // namespace
}  // namespace f111
