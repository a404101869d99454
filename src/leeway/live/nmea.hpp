#pragma once
// NMEA 0183 sentences: built from what Leeway's instruments read, and parsed from what a chart
// plotter's autopilot output sends. Every sentence goes out as "$BODY*HH\r\n", HH the XOR of the
// bytes of BODY in upper-case hex. Units at this edge are the NMEA ones (knots, degrees,
// nautical miles); inside, SI and radians as everywhere.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace leeway::live {

// The sentences Leeway sends. kMwvRelative and kMwvTrue are both MWV (field 2 R or T).
enum class Sentence { kGga, kRmc, kVtg, kGll, kHdt, kHdg, kMwvRelative, kMwvTrue, kMwd, kVhw, kXdr, kRsa, kDpt };
inline constexpr std::size_t kSentenceCount = 13;
inline constexpr std::array<Sentence, kSentenceCount> kAllSentences = {
    Sentence::kGga, Sentence::kRmc, Sentence::kVtg, Sentence::kGll, Sentence::kHdt,
    Sentence::kHdg, Sentence::kMwvRelative, Sentence::kMwvTrue, Sentence::kMwd, Sentence::kVhw,
    Sentence::kXdr, Sentence::kRsa, Sentence::kDpt};
// "gga", "rmc", ..., "mwv_relative", "mwv_true", ...: the names of the [live.rates] keys.
const char* sentence_key(Sentence s);

// What the instruments read at one instant, as the sentences need it.
struct Readings {
  double utc_epoch_s = 0.0;          // seconds since 1970-01-01T00:00:00Z
  double lat_deg = 0.0, lon_deg = 0.0;
  double sog_mps = 0.0;              // speed over ground
  double cog_rad = 0.0;              // course over ground, true, clockwise from north
  double heading_rad = 0.0;          // true heading
  double variation_rad = 0.0;        // magnetic variation, + east (magnetic = true - variation)
  double apparent_wind_angle_rad = 0.0;  // where it comes from, off the bow, + starboard
  double apparent_wind_speed_mps = 0.0;
  double true_wind_from_rad = 0.0;   // where it comes from, true, clockwise from north
  double true_wind_speed_mps = 0.0;
  double stw_mps = 0.0;              // speed through water, forward
  double heel_rad = 0.0;             // + to starboard
  double pitch_rad = 0.0;            // + bow up
  double rudder_rad = 0.0;           // Leeway's convention: + turns the boat to port
  std::optional<double> depth_m;     // below the transducer
};

// The two hex digits of the checksum of `body` (the bytes between '$' and '*').
std::string checksum(std::string_view body);
// "$" body "*HH\r\n".
std::string frame(std::string_view body);
// One sentence, framed. DPT without a depth returns "".
std::string build(Sentence s, const Readings& r);

// Field formats, exposed for the tests. Latitude "ddmm.mmmmm,N" and longitude "dddmm.mmmmm,E":
// the minutes rounded to 1e-5 (1.9 cm of latitude) before they are split, so 59.999996' carries
// into the degrees instead of printing 60.00000.
std::string nmea_latitude(double lat_deg);
std::string nmea_longitude(double lon_deg);
// "hhmmss.ss" and "ddmmyy" of the same instant rounded to 0.01 s.
std::string nmea_time(double utc_epoch_s);
std::string nmea_date(double utc_epoch_s);
inline constexpr double kKnotsPerMps = 3600.0 / 1852.0;

// A received sentence, checked: its fields after the address ("GPAPB" -> talker "GP", type "APB").
struct ParsedSentence {
  std::string talker;
  std::string type;
  std::vector<std::string> fields;  // fields[0] is the first after the address
};
// Parses "$...*HH" (with or without "\r\n"). The checksum is required and must match; on
// failure returns nothing and says why in `why`.
std::optional<ParsedSentence> parse_sentence(std::string_view line, std::string& why);

// What a chart plotter's autopilot output asks for.
struct SteerRequest {
  enum class Kind { kHeading, kBearing, kCrossTrack } kind = Kind::kHeading;
  double heading_rad = 0.0;      // kHeading: heading to steer (true); kBearing: bearing to the
                                 // destination (true)
  double cross_track_m = 0.0;    // kBearing and kCrossTrack: the cross-track error, >= 0
  double steer_sign = 0.0;       // +1 steer right (to starboard), -1 left, 0 unknown
};
// APB (heading to steer, fields 13-14), RMB (bearing to destination, field 11, and cross-track
// error, fields 2-3) and XTE (fields 3-4). A magnetic heading is made true with `variation_rad`.
// Returns nothing with the reason in `why` for another type, data flagged invalid (status V),
// or a missing or out-of-range field.
std::optional<SteerRequest> steer_request(const ParsedSentence& s, double variation_rad, std::string& why);

}  // namespace leeway::live
