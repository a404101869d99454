#pragma once
// Fixed-point decimal text of a double, the bytes of fmt's "{:.Nf}" at a fraction of its cost:
// trajectory.csv writes ~25 numbers a row, and fmt's exact fixed formatting costs ~1000
// instructions a number.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace leeway::io {

// fmt::format("{:.Nf}", x) appended: the general case.
void append_fixed_fmt(std::string& out, double x, int decimals);

// Most bytes write_fixed writes: a sign, ten integer digits, the point and six decimals.
inline constexpr int kMaxFastFixedChars = 18;

// "00" to "99": two digits a division, half the divisions of one digit at a time.
inline constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Writes x with `Decimals` decimals (0 < Decimals <= 6) at p, which has room for
// kMaxFastFixedChars bytes, exactly as fmt::format("{:.Nf}", x), and returns the end: the exact
// binary value rounded to nearest, ties to even, '-' whenever the sign bit is set (-0.0 and small
// negatives print "-0.000"). Only |x| 10^N below 2^31, scaled in double (error under 1e-6 of a
// unit in the last place printed), so the rounding is unambiguous unless the scaled value lies
// within 1e-6 of a half; for those, NaN, infinities and large values it writes nothing and
// returns nullptr: the caller hands them to append_fixed_fmt.
template <int Decimals>
char* write_fixed(char* p, double x) {
  static_assert(Decimals > 0 && Decimals <= 6);
  constexpr std::int64_t kScale = [] {
    std::int64_t s = 1;
    for (int i = 0; i < Decimals; ++i) s *= 10;
    return s;
  }();
  const double ax = std::abs(x);
  const double y = ax * static_cast<double>(kScale);
  if (!(y < 2147483648.0)) return nullptr;  // NaN, infinities and large values
  // y >= 0: truncation is floor, without the libm call baseline x86-64 makes of std::floor.
  const auto whole = static_cast<std::uint64_t>(y);
  const double frac = y - static_cast<double>(whole);  // exact
  if (std::abs(frac - 0.5) < 1e-6) return nullptr;
  const std::uint64_t n = whole + (frac > 0.5 ? 1 : 0);
  std::uint64_t int_part = n / kScale, dec_part = n % kScale;
  int int_digits = 1;
  for (std::uint64_t bound = 10; int_digits < 10 && int_part >= bound; bound *= 10) ++int_digits;
  if (std::signbit(x)) *p++ = '-';
  char* const end = p + int_digits + 1 + Decimals;
  char* q = end;  // digits right to left, two a division where there are two
  int decimals = Decimals;
  for (; decimals >= 2; decimals -= 2, dec_part /= 100) {
    q -= 2;
    std::memcpy(q, kDigitPairs + 2 * (dec_part % 100), 2);
  }
  if (decimals == 1) *--q = static_cast<char>('0' + dec_part);
  *--q = '.';
  for (; int_part >= 100; int_part /= 100) {
    q -= 2;
    std::memcpy(q, kDigitPairs + 2 * (int_part % 100), 2);
  }
  if (int_part >= 10) {
    q -= 2;
    std::memcpy(q, kDigitPairs + 2 * int_part, 2);
  } else {
    *--q = static_cast<char>('0' + int_part);
  }
  return end;
}

}  // namespace leeway::io
