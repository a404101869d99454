#include "leeway/geo/utc_time.hpp"

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace leeway::geo {

namespace {

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<long long>(era) * 146097 + doe - 719468;
}

void civil_from_days(long long z, int& y, int& m, int& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const long long doe = z - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2));
}

bool digits(std::string_view s, std::size_t pos, std::size_t n, int& out) {
  if (pos + n > s.size()) return false;
  out = 0;
  for (std::size_t i = pos; i < pos + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    out = out * 10 + (s[i] - '0');
  }
  return true;
}

}  // namespace

std::optional<double> parse_utc(std::string_view s) {
  int y, mo, d, h, mi, se;
  if (s.size() < 20 || !digits(s, 0, 4, y) || s[4] != '-' || !digits(s, 5, 2, mo) || s[7] != '-' ||
      !digits(s, 8, 2, d) || (s[10] != 'T' && s[10] != ' ') || !digits(s, 11, 2, h) || s[13] != ':' ||
      !digits(s, 14, 2, mi) || s[16] != ':' || !digits(s, 17, 2, se) || s.back() != 'Z')
    return std::nullopt;
  double frac = 0.0;
  std::size_t i = 19;
  if (s[i] == '.') {
    double scale = 0.1;
    if (i + 1 >= s.size() - 1) return std::nullopt;  // "." with no digit
    for (++i; i < s.size() - 1; ++i, scale *= 0.1) {
      if (s[i] < '0' || s[i] > '9' || scale < 1e-9) return std::nullopt;
      frac += (s[i] - '0') * scale;
    }
  }
  if (i != s.size() - 1) return std::nullopt;
  static constexpr int kDays[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  if (y < 1970 || y > 2099 || mo < 1 || mo > 12 || d < 1 || d > kDays[mo - 1] || (mo == 2 && d == 29 && !leap) ||
      h > 23 || mi > 59 || se > 59)
    return std::nullopt;
  return static_cast<double>(days_from_civil(y, mo, d)) * 86400.0 + h * 3600.0 + mi * 60.0 + se + frac;
}

CivilTime civil_from_epoch(double epoch_s) {
  const long long cs = std::llround(epoch_s * 100.0);
  long long days = cs / 8640000;
  long long rest = cs % 8640000;
  if (rest < 0) {
    rest += 8640000;
    --days;
  }
  CivilTime t;
  civil_from_days(days, t.year, t.month, t.day);
  t.hour = static_cast<int>(rest / 360000);
  t.minute = static_cast<int>(rest / 6000 % 60);
  t.second = static_cast<int>(rest / 100 % 60);
  t.centisecond = static_cast<int>(rest % 100);
  return t;
}

std::string iso_utc(double epoch_s) {
  const CivilTime t = civil_from_epoch(epoch_s);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:02}Z", t.year, t.month, t.day, t.hour, t.minute,
                     t.second, t.centisecond);
}

}  // namespace leeway::geo
