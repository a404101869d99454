#pragma once
// Fixed-point decimal text of a double, the bytes of fmt's "{:.Nf}" at a fraction of its cost:
// trajectory.csv writes ~25 numbers a row, and fmt's exact fixed formatting costs ~1000
// instructions a number.

#include <cmath>
#include <cstdint>
#include <string>

namespace leeway::io {

// Appends x with `Decimals` decimals (0 < Decimals <= 6), exactly as fmt::format("{:.Nf}", x):
// the exact binary value rounded to nearest, ties to even, '-' whenever the sign bit is set
// (-0.0 and small negatives print "-0.000"). Fast path: |x| 10^N below 2^31, scaled in double
// (error under 1e-6 of a unit in the last place printed), so the rounding is unambiguous unless
// the scaled value lies within 1e-6 of a half; those, NaN, infinities and large values go to fmt.
// fmt::format("{:.Nf}", x) appended: the general case.
void append_fixed_fmt(std::string& out, double x, int decimals);

template <int Decimals>
void append_fixed(std::string& out, double x) {
  static_assert(Decimals > 0 && Decimals <= 6);
  constexpr std::int64_t kScale = [] {
    std::int64_t s = 1;
    for (int i = 0; i < Decimals; ++i) s *= 10;
    return s;
  }();
  const double ax = std::abs(x);
  const double y = ax * static_cast<double>(kScale);
  if (!(y < 2147483648.0)) {  // NaN, infinities and large values
    append_fixed_fmt(out, x, Decimals);
    return;
  }
  const double whole = std::floor(y), frac = y - whole;  // both exact
  if (std::abs(frac - 0.5) < 1e-6) {
    append_fixed_fmt(out, x, Decimals);
    return;
  }
  const auto n = static_cast<std::int64_t>(whole) + (frac > 0.5 ? 1 : 0);
  char buf[24];
  char* end = buf + sizeof buf;
  char* p = end;
  std::int64_t int_part = n / kScale, dec_part = n % kScale;
  for (int i = 0; i < Decimals; ++i) {
    *--p = static_cast<char>('0' + dec_part % 10);
    dec_part /= 10;
  }
  *--p = '.';
  do {
    *--p = static_cast<char>('0' + int_part % 10);
    int_part /= 10;
  } while (int_part != 0);
  if (std::signbit(x)) *--p = '-';
  out.append(p, end);
}

}  // namespace leeway::io
