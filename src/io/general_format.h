#pragma once

// printf's "%.10g" (and fmt's "{:.10g}"), the text of every value in the
// output CSVs, computed exactly with integer arithmetic for the magnitudes
// a flight writes (docs/performance.md). Internal to src/io.

#include <cstddef>
#include <cstdint>
#include <span>

namespace f111::io_detail {

// The room write_general10 needs at out: the longest text is 17 characters
// ("-1.234567891e-300"), and the exact path stores whole 16-byte blocks of
// digits, some of them past the end it returns (overwritten by what follows).
inline constexpr std::size_t kGeneral10Room = 48;

// Writes "%.10g" of value at out (kGeneral10Room bytes there) and returns
// the end of the text: "nan" for every NaN, "0" and "-0" for the zeros, the
// exact integer path for 1e-5 <= |value| < 1e15, std::to_chars otherwise.
char* write_general10(char* out, double value);

// Writes values as one CSV row at out, which has (values.size() + 1) *
// kGeneral10Room bytes: each as write_general10, commas between, '\n' at
// the end. field_ends[i] receives the offset from out of field i's end (the
// comma or newline after it). Returns the end of the row.
char* write_csv_row(char* out, std::span<const double> values, std::span<std::uint32_t> field_ends);

}  // namespace f111::io_detail
