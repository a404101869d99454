#include "leeway/live/nmea.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/geo/utc_time.hpp"

namespace leeway::live {

namespace {

using core::rad2deg;

// A compass angle with one decimal in [0, 360): 359.96 prints as 0.0, never 360.0.
std::string compass1(double rad) { return fmt::format("{:.1f}", core::compass_deg(rad, 1)); }

// A signed value with `decimals` decimals and no "-0.0".
std::string fixed(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(v * scale) / scale;
  return fmt::format("{:.{}f}", r == 0.0 ? 0.0 : r, decimals);
}

// An angle off the bow, + starboard, as MWV gives it: 0 to 359.9 clockwise from the bow.
std::string off_bow1(double rad) { return compass1(rad); }

std::string lat_lon(double deg, int deg_digits, char pos, char neg) {
  const char hemi = deg < 0.0 ? neg : pos;
  // Whole units of 1e-5 minute, then split: no 60.00000 minutes.
  const long long units = std::llround(std::abs(deg) * 60.0 * 1e5);
  const long long whole_deg = units / (60LL * 100000LL);
  const long long minute_units = units % (60LL * 100000LL);
  return fmt::format("{:0{}}{:02}.{:05},{}", whole_deg, deg_digits, minute_units / 100000, minute_units % 100000,
                     hemi);
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// A number field; nothing when empty or not a number. NMEA 0183 writes numbers as decimal
// digits with an optional sign and point: strtod alone would also take "0x10" (16), "1e3",
// " 5" or "infinity", which no instrument sends.
std::optional<double> number(const std::string& f) {
  if (f.empty()) return std::nullopt;
  std::size_t i = f[0] == '+' || f[0] == '-' ? 1 : 0, digits = 0, points = 0;
  for (; i < f.size(); ++i) {
    if (f[i] >= '0' && f[i] <= '9') ++digits;
    else if (f[i] == '.' && ++points == 1) continue;
    else return std::nullopt;
  }
  if (digits == 0) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  if (end != f.c_str() + f.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

const char* sentence_key(Sentence s) {
  switch (s) {
    case Sentence::kGga: return "gga";
    case Sentence::kRmc: return "rmc";
    case Sentence::kVtg: return "vtg";
    case Sentence::kGll: return "gll";
    case Sentence::kHdt: return "hdt";
    case Sentence::kHdg: return "hdg";
    case Sentence::kMwvRelative: return "mwv_relative";
    case Sentence::kMwvTrue: return "mwv_true";
    case Sentence::kMwd: return "mwd";
    case Sentence::kVhw: return "vhw";
    case Sentence::kXdr: return "xdr";
    case Sentence::kRsa: return "rsa";
    case Sentence::kDpt: return "dpt";
  }
  return "?";
}

std::string checksum(std::string_view body) {
  unsigned char x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  return fmt::format("{:02X}", x);
}

std::string frame(std::string_view body) { return fmt::format("${}*{}\r\n", body, checksum(body)); }

std::string nmea_latitude(double lat_deg) { return lat_lon(lat_deg, 2, 'N', 'S'); }
std::string nmea_longitude(double lon_deg) { return lat_lon(lon_deg, 3, 'E', 'W'); }

std::string nmea_time(double utc_epoch_s) {
  const geo::CivilTime t = geo::civil_from_epoch(utc_epoch_s);
  return fmt::format("{:02}{:02}{:02}.{:02}", t.hour, t.minute, t.second, t.centisecond);
}

std::string nmea_date(double utc_epoch_s) {
  const geo::CivilTime t = geo::civil_from_epoch(utc_epoch_s);
  return fmt::format("{:02}{:02}{:02}", t.day, t.month, t.year % 100);
}

std::string build(Sentence s, const Readings& r) {
  const double sog_kn = r.sog_mps * kKnotsPerMps;
  const double var_deg = rad2deg(r.variation_rad);
  const std::string var = fmt::format("{:.1f},{}", std::abs(std::round(var_deg * 10.0) / 10.0), var_deg < 0.0 ? 'W' : 'E');
  const double mag = r.heading_rad - r.variation_rad;
  switch (s) {
    case Sentence::kGga:
      // Fix quality 1 (GPS), 8 satellites, HDOP 1.0, antenna at sea level on the ellipsoid.
      return frame(fmt::format("GPGGA,{},{},{},1,08,1.0,0.0,M,0.0,M,,", nmea_time(r.utc_epoch_s),
                               nmea_latitude(r.lat_deg), nmea_longitude(r.lon_deg)));
    case Sentence::kRmc:
      return frame(fmt::format("GPRMC,{},A,{},{},{},{},{},{},A", nmea_time(r.utc_epoch_s), nmea_latitude(r.lat_deg),
                               nmea_longitude(r.lon_deg), fixed(sog_kn, 2), compass1(r.cog_rad),
                               nmea_date(r.utc_epoch_s), var));
    case Sentence::kVtg:
      return frame(fmt::format("GPVTG,{},T,{},M,{},N,{},K,A", compass1(r.cog_rad), compass1(r.cog_rad - r.variation_rad),
                               fixed(sog_kn, 2), fixed(r.sog_mps * 3.6, 2)));
    case Sentence::kGll:
      return frame(fmt::format("GPGLL,{},{},{},A,A", nmea_latitude(r.lat_deg), nmea_longitude(r.lon_deg),
                               nmea_time(r.utc_epoch_s)));
    case Sentence::kHdt: return frame(fmt::format("IIHDT,{},T", compass1(r.heading_rad)));
    case Sentence::kHdg:
      // A magnetic compass without deviation: its reading is the magnetic heading.
      return frame(fmt::format("HCHDG,{},0.0,E,{}", compass1(mag), var));
    case Sentence::kMwvRelative:
      return frame(fmt::format("WIMWV,{},R,{},N,A", off_bow1(r.apparent_wind_angle_rad),
                               fixed(r.apparent_wind_speed_mps * kKnotsPerMps, 1)));
    case Sentence::kMwvTrue:
      return frame(fmt::format("WIMWV,{},T,{},N,A", off_bow1(r.true_wind_from_rad - r.heading_rad),
                               fixed(r.true_wind_speed_mps * kKnotsPerMps, 1)));
    case Sentence::kMwd:
      return frame(fmt::format("WIMWD,{},T,{},M,{},N,{},M", compass1(r.true_wind_from_rad),
                               compass1(r.true_wind_from_rad - r.variation_rad),
                               fixed(r.true_wind_speed_mps * kKnotsPerMps, 1), fixed(r.true_wind_speed_mps, 1)));
    case Sentence::kVhw:
      return frame(fmt::format("IIVHW,{},T,{},M,{},N,{},K", compass1(r.heading_rad), compass1(mag),
                               fixed(r.stw_mps * kKnotsPerMps, 2), fixed(r.stw_mps * 3.6, 2)));
    case Sentence::kXdr:
      return frame(fmt::format("IIXDR,A,{},D,ROLL,A,{},D,PITCH", fixed(rad2deg(r.heel_rad), 1),
                               fixed(rad2deg(r.pitch_rad), 1)));
    case Sentence::kRsa:
      // RSA's sign is the turn: "-" to port. Leeway's rudder angle is + to port.
      return frame(fmt::format("IIRSA,{},A,,V", fixed(-rad2deg(r.rudder_rad), 1)));
    case Sentence::kDpt:
      if (!r.depth_m) return {};
      return frame(fmt::format("SDDPT,{},0.0", fixed(*r.depth_m, 1)));
  }
  return {};
}

std::optional<ParsedSentence> parse_sentence(std::string_view line, std::string& why) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
  if (line.size() < 9 || (line[0] != '$' && line[0] != '!')) {
    why = "not an NMEA 0183 sentence (it starts with '$' and ends with *HH)";
    return std::nullopt;
  }
  if (line.size() > 82) {
    why = "longer than the 82 characters NMEA 0183 allows";
    return std::nullopt;
  }
  const auto star = line.rfind('*');
  if (star == std::string_view::npos || star + 3 != line.size()) {
    why = "no checksum (*HH at the end)";
    return std::nullopt;
  }
  const int hi = hex_value(line[star + 1]), lo = hex_value(line[star + 2]);
  const std::string_view body = line.substr(1, star - 1);
  if (hi < 0 || lo < 0) {
    why = "the checksum is not two hex digits";
    return std::nullopt;
  }
  const std::string expected = checksum(body);
  if (hi * 16 + lo != std::stoi(expected, nullptr, 16)) {
    why = fmt::format("checksum {} does not match the sentence (expected {})", line.substr(star + 1), expected);
    return std::nullopt;
  }
  ParsedSentence p;
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto comma = body.find(',', start);
    parts.emplace_back(body.substr(start, comma == std::string_view::npos ? body.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (parts[0].size() != 5) {
    why = "the address is not a 2-letter talker and a 3-letter type";
    return std::nullopt;
  }
  p.talker = parts[0].substr(0, 2);
  p.type = parts[0].substr(2);
  p.fields.assign(parts.begin() + 1, parts.end());
  return p;
}

std::optional<SteerRequest> steer_request(const ParsedSentence& s, double variation_rad, std::string& why) {
  const auto field = [&](std::size_t i) -> const std::string& {
    static const std::string kEmpty;
    return i < s.fields.size() ? s.fields[i] : kEmpty;
  };
  const auto steer = [&](std::size_t i) {
    return field(i) == "R" ? 1.0 : field(i) == "L" ? -1.0 : 0.0;
  };
  constexpr double kMetresPerNm = 1852.0;
  SteerRequest q;
  if (s.type == "APB") {
    // 1-2 status, 3-5 XTE, 6-7 arrival, 8-9 bearing origin->dest, 10 dest id, 11-12 bearing
    // present->dest, 13-14 heading to steer (fields numbered from 1).
    if (field(0) == "V" || field(1) == "V") {
      why = "APB flags its data invalid (status V)";
      return std::nullopt;
    }
    const auto h = number(field(12));
    if (!h || *h < 0.0 || *h > 360.0 || (field(13) != "T" && field(13) != "M")) {
      why = "APB has no heading to steer (fields 13-14: degrees in [0, 360], T or M)";
      return std::nullopt;
    }
    q.kind = SteerRequest::Kind::kHeading;
    q.heading_rad = core::wrap_2pi(core::deg2rad(*h) + (field(13) == "M" ? variation_rad : 0.0));
    return q;
  }
  if (s.type == "RMB") {
    if (field(0) == "V") {
      why = "RMB flags its data invalid (status V)";
      return std::nullopt;
    }
    const auto b = number(field(10));
    if (!b || *b < 0.0 || *b > 360.0) {
      why = "RMB has no bearing to the destination (field 11: degrees true in [0, 360])";
      return std::nullopt;
    }
    const auto x = number(field(1));
    q.kind = SteerRequest::Kind::kBearing;
    q.heading_rad = core::wrap_2pi(core::deg2rad(*b));
    q.cross_track_m = x && *x >= 0.0 ? *x * kMetresPerNm : 0.0;
    q.steer_sign = steer(2);
    return q;
  }
  if (s.type == "XTE") {
    if (field(0) == "V" || field(1) == "V") {
      why = "XTE flags its data invalid (status V)";
      return std::nullopt;
    }
    const auto x = number(field(2));
    if (!x || *x < 0.0 || *x > 100.0 || steer(3) == 0.0 || (field(4) != "N" && field(4) != "K")) {
      why = "XTE has no cross-track error (fields 3-5: a distance in [0, 100], L or R, N or K)";
      return std::nullopt;
    }
    q.kind = SteerRequest::Kind::kCrossTrack;
    q.cross_track_m = *x * (field(4) == "K" ? 1000.0 : kMetresPerNm);
    q.steer_sign = steer(3);
    return q;
  }
  why = fmt::format("{} is not a sentence Leeway steers by (APB, RMB, XTE)", s.type);
  return std::nullopt;
}

}  // namespace leeway::live
