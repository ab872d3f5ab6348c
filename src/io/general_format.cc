#include "general_format.h"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace f111::io_detail {
namespace {

// GCC and Clang extension; __extension__ keeps -Wpedantic quiet.
__extension__ using u128 = unsigned __int128;

constexpr int kSignificantDigits = 10;  // the P of %.10g
constexpr std::uint64_t kTenToThe9 = 1'000'000'000ULL;
constexpr std::uint64_t kTenToThe10 = 10'000'000'000ULL;
// Fast-path range: X = floor(log10 |x|) from −5 to 14, so that the scale
// 10^(9 − X) runs from 10^14 down to 10^−5 and every product below fits in
// 128 bits (m < 2^53, 10^14 < 2^47, |x| < 2^50 so the binary exponent is
// negative and the shifts are under 2^70).
constexpr double kFastMin = 1e-5;
constexpr double kFastMax = 1e15;
constexpr int kLowestPower = -5;

constexpr std::array<std::uint64_t, 20> kPowersOfTen = [] {
  std::array<std::uint64_t, 20> p{};
  std::uint64_t v = 1;
  for (auto& x : p) {
    x = v;
    v *= 10;
  }
  return p;
}();

// The doubles nearest 10^k, k = −5 … 15 (exact from 10^0 up).
constexpr double kPowerOfTenDoubles[] = {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0,  1e1,
                                         1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,
                                         1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

// "00" … "99": two digits per table look-up.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> pairs{};
  for (std::size_t i = 0; i < 100; ++i) {
    pairs[2 * i] = static_cast<char>('0' + i / 10);
    pairs[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return pairs;
}();

void put_pair(char* out, std::uint32_t value) {
  std::memcpy(out, kDigitPairs.data() + std::size_t{2} * value, 2);
}

// |x| = mantissa · 2^exponent exactly (a normal double: 2^52 <= m < 2^53).
struct BinaryValue {
  std::uint64_t mantissa;
  int exponent;
};

BinaryValue decompose(double magnitude) {
  const auto bits = std::bit_cast<std::uint64_t>(magnitude);
  const int biased = static_cast<int>(bits >> 52);
  return {(bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52), biased - 1075};
}

// round-half-even(N / D) for whole N < 2^53, D < 2^37.
std::uint64_t rounded_quotient(std::uint64_t numerator, std::uint64_t denominator) {
  const std::uint64_t quotient = numerator / denominator;
  const std::uint64_t twice_remainder = 2 * (numerator - quotient * denominator);
  const bool round_up =
      twice_remainder > denominator || (twice_remainder == denominator && (quotient & 1) != 0);
  return quotient + (round_up ? 1 : 0);
}

// round-half-even(|x| · 10^scale), exactly; the binary exponent is negative
// over the fast range.
[[gnu::always_inline]] inline std::uint64_t scaled_rounded(const BinaryValue& x, int scale) {
  const int shift = -x.exponent;  // 19 … 69
  if (scale < 0) {                // |x| >= 1e10: rare; 10^5 · 2^19 < 2^37
    return rounded_quotient(x.mantissa, kPowersOfTen[static_cast<std::size_t>(-scale)] << shift);
  }
  // 10^scale whole: |x| · 10^scale = m · 10^scale / 2^shift, a shift. Its
  // top bits are the quotient and the half bit; a tie has no bit below.
  const u128 numerator = u128{x.mantissa} * kPowersOfTen[static_cast<std::size_t>(scale)];
  const auto twice = static_cast<std::uint64_t>(numerator >> (shift - 1));  // < 2^35
  const std::uint64_t quotient = twice >> 1;
  const bool below_half = (numerator << (129 - shift)) != 0;
  const bool round_up = (twice & 1) != 0 && (below_half || (quotient & 1) != 0);
  return quotient + (round_up ? 1 : 0);
}

// The ten digits of 10^9 <= d < 10^10 at out; returns how many are left
// without the trailing zeros. The first two come from the table, the other
// eight at once, as four-, two- and one-digit lanes of a 64-bit word
// (x / 100 = x · 10486 >> 20 for x < 10^4, x / 10 = x · 103 >> 10 for
// x < 100; no lane overflows into the next), the last digit in the top byte.
[[gnu::always_inline]] inline int put_ten_digits(char* out, std::uint64_t d) {
  const auto high = static_cast<std::uint32_t>(d / 100'000'000);  // 10 … 99
  put_pair(out, high);
  const std::uint64_t low = d % 100'000'000;
  std::uint64_t lanes = (low / 10'000) | ((low % 10'000) << 32);
  const std::uint64_t hundreds = ((lanes * 10486) >> 20) & 0x0000'007F'0000'007FULL;
  lanes = ((lanes - hundreds * 100) << 16) | hundreds;
  const std::uint64_t tens = ((lanes * 103) >> 10) & 0x000F'000F'000F'000FULL;
  const std::uint64_t digits = ((lanes - tens * 10) << 8) | tens;  // 0 … 9 a byte
  std::uint64_t text = digits | 0x3030'3030'3030'3030ULL;
  if constexpr (std::endian::native == std::endian::big) {
    text = __builtin_bswap64(text);
  }
  std::memcpy(out + 2, &text, 8);
  if (digits != 0) {  // each zero byte at the top is a trailing zero
    return kSignificantDigits - std::countl_zero(digits) / 8;
  }
  return high % 10 != 0 ? 2 : 1;
}

char* put_exponent(char* out, int exponent) {
  out[0] = 'e';
  out[1] = exponent < 0 ? '-' : '+';
  // At least two digits, as printf; |X| <= 15 here.
  put_pair(out + 2, static_cast<std::uint32_t>(exponent < 0 ? -exponent : exponent));
  return out + 4;
}

// %g's layout of the ten digits (count of them significant, the rest
// trailing zeros) times 10^(X − 9): fixed for −4 <= X < P, scientific
// otherwise. digits holds 32 bytes; the copies are whole 16-byte blocks.
[[gnu::always_inline]] inline char* put_layout(char* out, const char* digits, int count,
                                               int exponent) {
  if (exponent < -4 || exponent >= kSignificantDigits) {
    out[0] = digits[0];
    if (count == 1) {
      return put_exponent(out + 1, exponent);
    }
    out[1] = '.';
    std::memcpy(out + 2, digits + 1, 16);
    return put_exponent(out + count + 1, exponent);
  }
  if (exponent < 0) {                 // "0." and −X − 1 zeros before the digits
    std::memcpy(out, "0.000000", 8);  // NOLINT(bugprone-not-null-terminated-result): no null wanted
    char* const first = out + 1 - exponent;
    std::memcpy(first, digits, 16);
    return first + count;
  }
  const int integer_digits = exponent + 1;
  std::memcpy(out, digits, 16);  // the integer part, its trailing zeros included
  if (count <= integer_digits) {
    return out + integer_digits;
  }
  out[integer_digits] = '.';
  std::memcpy(out + integer_digits + 1, digits + integer_digits, 16);
  return out + count + 1;
}

// The exact integer path: the end of the text, or nullptr (nothing written)
// when |value| is outside 1e-5 <= |value| < 1e15.
[[gnu::always_inline]] inline char* write_exact(char* out, double value) {
  const double magnitude = std::fabs(value);
  if (!(magnitude >= kFastMin && magnitude < kFastMax)) {
    return nullptr;
  }
  const BinaryValue x = decompose(magnitude);
  // floor(log10 |x|) is X0 or X0 + 1 with X0 = floor((e + 52) log10 2)
  // (78913 / 2^18 is log10 2 to 6e-7, exact over this range): it is X0 + 1
  // when |x| reaches the double nearest 10^(X0 + 1). Only when that double
  // is itself below the power is the comparison one too high, and then the
  // digits round to 10^9 with either exponent: the same text.
  int exponent = ((x.exponent + 52) * 78913) >> 18;
  exponent += magnitude >= kPowerOfTenDoubles[static_cast<std::size_t>(exponent + 1 - kLowestPower)]
                  ? 1
                  : 0;
  std::uint64_t digits = scaled_rounded(x, kSignificantDigits - 1 - exponent);
  if (digits == kTenToThe10) {  // rounded up to the next power of ten
    digits = kTenToThe9;
    ++exponent;
  }
  std::array<char, 32> text{};
  const int count = put_ten_digits(text.data(), digits);
  if (value < 0.0) {
    *out++ = '-';
  }
  return put_layout(out, text.data(), count, exponent);
}

[[gnu::always_inline]] inline char* write_value(char* out, double value) {
  if (std::isnan(value)) {
    std::memcpy(out, "nan", 3);  // NOLINT(bugprone-not-null-terminated-result): no null wanted
    return out + 3;
  }
  if (value == 0.0) {  // 10 of all.csv's 51 columns in still air
    if (std::signbit(value)) {
      *out++ = '-';
    }
    *out = '0';
    return out + 1;
  }
  if (char* const end = write_exact(out, value)) {
    return end;
  }
  return std::to_chars(out, out + kGeneral10Room, value, std::chars_format::general, 10).ptr;
}

}  // namespace

char* write_general10(char* out, double value) { return write_value(out, value); }

char* write_csv_row(char* out, std::span<const double> values,
                    std::span<std::uint32_t> field_ends) {
  char* end = out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    end = write_value(end, values[i]);
    field_ends[i] = static_cast<std::uint32_t>(end - out);
    *end++ = ',';
  }
  if (end != out) {
    end[-1] = '\n';
  }
  return end;
}

}  // namespace f111::io_detail
