#pragma once

// printf's "%.10g" (and fmt's "{:.10g}"), the text of every value in the
// output CSVs, computed exactly with integer arithmetic for the magnitudes
// a flight writes (docs/performance.md). Internal to src/io.

#include <cstddef>

namespace f111::io_detail {

// The room write_general10 needs at out: the longest text is 17 characters
// ("-1.234567891e-300"), and the exact path stores whole 16-byte blocks of
// digits, some of them past the end it returns (overwritten by what follows).
inline constexpr std::size_t kGeneral10Room = 48;

// Writes "%.10g" of value at out (kGeneral10Room bytes there) and returns
// the end of the text: "nan" for every NaN, "0" and "-0" for the zeros, the
// exact integer path for 1e-5 <= |value| < 1e15, std::to_chars otherwise.
char* write_general10(char* out, double value);

// The exact integer path alone: the end of the text, or nullptr (nothing
// meaningful written) when |value| is outside 1e-5 <= |value| < 1e15.
char* write_general10_exact(char* out, double value);

}  // namespace f111::io_detail
