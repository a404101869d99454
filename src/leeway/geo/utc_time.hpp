#pragma once
// UTC instants as a scenario gives them ("2026-06-21T10:00:00Z") and as NMEA 0183 writes them
// (hhmmss.ss, ddmmyy): seconds since 1970-01-01T00:00:00Z, without leap seconds (as POSIX time).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace leeway::geo {

// "YYYY-MM-DDTHH:MM:SS[.fff]Z" (a space may replace the T) for the years 1970 to 2099, or nothing
// when the text is not that.
std::optional<double> parse_utc(std::string_view text);

// A civil UTC time, split from seconds since the epoch.
struct CivilTime {
  int year = 1970, month = 1, day = 1;
  int hour = 0, minute = 0;
  int second = 0;
  int centisecond = 0;  // hundredths of a second
};

// `epoch_s` rounded to the nearest hundredth of a second, then split (so 23:59:59.996 becomes the
// next day's 00:00:00.00, date included).
CivilTime civil_from_epoch(double epoch_s);

// "YYYY-MM-DDTHH:MM:SS.ssZ" for logs and summaries.
std::string iso_utc(double epoch_s);

}  // namespace leeway::geo
