// NMEA 0183 sentences: checksums, field formats and rounding, and the autopilot sentences read
// back (APB, RMB, XTE).

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/live/nmea.hpp"

namespace {

using namespace leeway::live;
using leeway::core::deg2rad;

constexpr double kStart = 1782036000.0;  // 2026-06-21T10:00:00Z

Readings sample() {
  Readings r;
  r.utc_epoch_s = kStart + 0.004;  // rounds to 10:00:00.00
  r.lat_deg = 54.38;
  r.lon_deg = 10.19;
  r.sog_mps = 2.0;
  r.cog_rad = deg2rad(359.97);
  r.heading_rad = deg2rad(45.0);
  r.variation_rad = deg2rad(3.5);
  r.apparent_wind_angle_rad = deg2rad(-30.0);
  r.apparent_wind_speed_mps = 5.0;
  r.true_wind_from_rad = deg2rad(310.0);
  r.true_wind_speed_mps = 4.0;
  r.stw_mps = 1.9;
  r.heel_rad = deg2rad(-2.96);
  r.rudder_rad = deg2rad(5.0);
  return r;
}

// The body of a framed sentence, checked: "$" BODY "*HH\r\n" with HH its checksum.
std::string body_of(const std::string& s) {
  EXPECT_EQ(s.front(), '$');
  EXPECT_TRUE(s.ends_with("\r\n")) << s;
  const auto star = s.rfind('*');
  EXPECT_NE(star, std::string::npos) << s;
  const std::string body = s.substr(1, star - 1);
  EXPECT_EQ(s.substr(star + 1, 2), checksum(body)) << s;
  EXPECT_LE(s.size(), 82u) << s;  // NMEA 0183's longest sentence, CR LF included
  return body;
}

TEST(Nmea, ChecksumOfTheTextbookSentences) {
  // The GGA and RMB examples of the NMEA 0183 references, with their published checksums.
  EXPECT_EQ(checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "47");
  EXPECT_EQ(checksum("GPRMB,A,0.66,L,003,004,4917.24,N,12309.57,W,001.3,052.5,000.5,V"), "20");
  EXPECT_EQ(frame("GPXTE,A,A,0.67,L,N"), "$GPXTE,A,A,0.67,L,N*6F\r\n");
}

TEST(Nmea, LatitudeAndLongitudeFields) {
  EXPECT_EQ(nmea_latitude(54.38), "5422.80000,N");
  EXPECT_EQ(nmea_longitude(10.19), "01011.40000,E");
  EXPECT_EQ(nmea_latitude(-33.5), "3330.00000,S");
  EXPECT_EQ(nmea_longitude(-0.5), "00030.00000,W");
  EXPECT_EQ(nmea_longitude(-179.25), "17915.00000,W");
  // Rounded to 1e-5 minute, the half up.
  EXPECT_EQ(nmea_latitude(54.0 + 12.3456751 / 60.0), "5412.34568,N");
  EXPECT_EQ(nmea_latitude(54.0 + 12.3456749 / 60.0), "5412.34567,N");
  // 59.999999994' carries into the degrees: never 60.00000 minutes.
  EXPECT_EQ(nmea_latitude(10.9999999999), "1100.00000,N");
  EXPECT_EQ(nmea_longitude(9.99999999999), "01000.00000,E");
}

TEST(Nmea, TimeAndDateFields) {
  EXPECT_EQ(nmea_time(kStart + 3723.456), "110203.46");
  EXPECT_EQ(nmea_date(kStart), "210626");
  // 23:59:59.996 is the next day's midnight, date and all.
  const double midnight = kStart + 14.0 * 3600.0;
  EXPECT_EQ(nmea_time(midnight - 0.004), "000000.00");
  EXPECT_EQ(nmea_date(midnight - 0.004), "220626");
  EXPECT_EQ(nmea_time(midnight - 0.006), "235959.99");
}

TEST(Nmea, PositionAndMotionSentences) {
  const Readings r = sample();
  EXPECT_EQ(body_of(build(Sentence::kGga, r)), "GPGGA,100000.00,5422.80000,N,01011.40000,E,1,08,1.0,0.0,M,0.0,M,,");
  // 2 m/s = 3.8877 kn; 359.97 deg prints as 0.0, never 360.0.
  EXPECT_EQ(body_of(build(Sentence::kRmc, r)), "GPRMC,100000.00,A,5422.80000,N,01011.40000,E,3.89,0.0,210626,3.5,E,A");
  EXPECT_EQ(body_of(build(Sentence::kVtg, r)), "GPVTG,0.0,T,356.5,M,3.89,N,7.20,K,A");
  EXPECT_EQ(body_of(build(Sentence::kGll, r)), "GPGLL,5422.80000,N,01011.40000,E,100000.00,A,A");
  Readings west = r;
  west.variation_rad = deg2rad(-2.04);
  EXPECT_EQ(body_of(build(Sentence::kRmc, west)), "GPRMC,100000.00,A,5422.80000,N,01011.40000,E,3.89,0.0,210626,2.0,W,A");
}

TEST(Nmea, HeadingWindSpeedHeelRudderSentences) {
  const Readings r = sample();
  EXPECT_EQ(body_of(build(Sentence::kHdt, r)), "IIHDT,45.0,T");
  EXPECT_EQ(body_of(build(Sentence::kHdg, r)), "HCHDG,41.5,0.0,E,3.5,E");  // magnetic = true - east variation
  // Apparent wind 30 deg off the port bow: 330 clockwise from the bow; 5 m/s = 9.72 kn.
  EXPECT_EQ(body_of(build(Sentence::kMwvRelative, r)), "WIMWV,330.0,R,9.7,N,A");
  // True wind from 310 with the bow on 045: 265 off the bow.
  EXPECT_EQ(body_of(build(Sentence::kMwvTrue, r)), "WIMWV,265.0,T,7.8,N,A");
  EXPECT_EQ(body_of(build(Sentence::kMwd, r)), "WIMWD,310.0,T,306.5,M,7.8,N,4.0,M");
  EXPECT_EQ(body_of(build(Sentence::kVhw, r)), "IIVHW,45.0,T,41.5,M,3.69,N,6.84,K");
  EXPECT_EQ(body_of(build(Sentence::kXdr, r)), "IIXDR,A,-3.0,D,ROLL,A,0.0,D,PITCH");
  // Leeway's rudder +5 deg turns to port: RSA says -5.0.
  EXPECT_EQ(body_of(build(Sentence::kRsa, r)), "IIRSA,-5.0,A,,V");
  Readings tiny = r;
  tiny.rudder_rad = deg2rad(0.04);
  tiny.heel_rad = deg2rad(-0.04);
  EXPECT_EQ(body_of(build(Sentence::kRsa, tiny)), "IIRSA,0.0,A,,V");  // no -0.0
  EXPECT_EQ(body_of(build(Sentence::kXdr, tiny)), "IIXDR,A,0.0,D,ROLL,A,0.0,D,PITCH");
}

TEST(Nmea, DepthOnlyWhenGiven) {
  Readings r = sample();
  EXPECT_EQ(build(Sentence::kDpt, r), "");
  r.depth_m = 12.04;
  EXPECT_EQ(body_of(build(Sentence::kDpt, r)), "SDDPT,12.0,0.0");
}

TEST(Nmea, EverySentenceParsesBack) {
  Readings r = sample();
  r.depth_m = 3.0;
  for (Sentence k : kAllSentences) {
    const std::string s = build(k, r);
    std::string why;
    const auto p = parse_sentence(s, why);
    ASSERT_TRUE(p) << s << ": " << why;
    EXPECT_EQ(p->talker.size(), 2u);
    EXPECT_EQ(std::string(sentence_key(k)).substr(0, 3), [&] {
      std::string t = p->type;
      for (char& c : t) c = static_cast<char>(std::tolower(c));
      return t;
    }());
  }
}

TEST(Nmea, ParseRefusesBadSentences) {
  std::string why;
  EXPECT_FALSE(parse_sentence("$GPXTE,A,A,0.67,L,N*6E", why));
  EXPECT_NE(why.find("checksum"), std::string::npos) << why;
  EXPECT_FALSE(parse_sentence("$GPXTE,A,A,0.67,L,N", why));
  EXPECT_NE(why.find("no checksum"), std::string::npos) << why;
  EXPECT_FALSE(parse_sentence("GPXTE,A,A,0.67,L,N*6F", why));
  EXPECT_FALSE(parse_sentence("$GPXTE,A,A,0.67,L,N*G1", why));
  EXPECT_FALSE(parse_sentence("$" + std::string(90, 'A') + "*00", why));
  EXPECT_TRUE(parse_sentence("$GPXTE,A,A,0.67,L,N*6f\r\n", why)) << why;  // lower-case hex is fine
}

std::optional<SteerRequest> steer(const std::string& body, double variation_deg, std::string& why) {
  const auto p = parse_sentence(frame(body), why);
  if (!p) return std::nullopt;
  return steer_request(*p, deg2rad(variation_deg), why);
}

TEST(Nmea, ApbGivesTheHeadingToSteer) {
  std::string why;
  const auto q = steer("GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,011,M", 3.5, why);
  ASSERT_TRUE(q) << why;
  EXPECT_EQ(q->kind, SteerRequest::Kind::kHeading);
  EXPECT_NEAR(leeway::core::rad2deg(q->heading_rad), 14.5, 1e-9);  // 011 magnetic + 3.5 E
  const auto t = steer("GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,358.5,T", 3.5, why);
  ASSERT_TRUE(t) << why;
  EXPECT_NEAR(leeway::core::rad2deg(t->heading_rad), 358.5, 1e-9);
  EXPECT_FALSE(steer("GPAPB,V,A,0.10,R,N,V,V,011,M,DEST,011,M,011,M", 0, why));
  EXPECT_NE(why.find("invalid"), std::string::npos);
  EXPECT_FALSE(steer("GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,,M", 0, why));
  EXPECT_FALSE(steer("GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,400,T", 0, why));
  // NMEA numbers are decimal: a heading of "0x10" is not 16 deg, nor "1e1" 10 deg
  for (const char* bad : {"0x10", "1e1", " 16", "16 ", "+", ".", "1.2.3", "inf"})
    EXPECT_FALSE(steer(std::string("GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,") + bad + ",T", 0, why)) << bad;
  for (const char* good : {"16", "16.", ".5", "+16.0", "016.25"})
    EXPECT_TRUE(steer(std::string("GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,") + good + ",T", 0, why)) << good << why;
}

TEST(Nmea, RmbGivesBearingAndCrossTrack) {
  std::string why;
  const auto q = steer("GPRMB,A,0.66,L,003,004,4917.24,N,12309.57,W,001.3,052.5,000.5,V", 0, why);
  ASSERT_TRUE(q) << why;
  EXPECT_EQ(q->kind, SteerRequest::Kind::kBearing);
  EXPECT_NEAR(leeway::core::rad2deg(q->heading_rad), 52.5, 1e-9);
  EXPECT_NEAR(q->cross_track_m, 0.66 * 1852.0, 1e-9);
  EXPECT_EQ(q->steer_sign, -1.0);
  EXPECT_FALSE(steer("GPRMB,A,0.66,L,003,004,4917.24,N,12309.57,W,001.3,,000.5,V", 0, why));
}

TEST(Nmea, XteGivesCrossTrackAndWhichWay) {
  std::string why;
  const auto q = steer("GPXTE,A,A,0.67,R,N", 0, why);
  ASSERT_TRUE(q) << why;
  EXPECT_EQ(q->kind, SteerRequest::Kind::kCrossTrack);
  EXPECT_NEAR(q->cross_track_m, 0.67 * 1852.0, 1e-9);
  EXPECT_EQ(q->steer_sign, 1.0);
  EXPECT_FALSE(steer("GPXTE,A,A,0.67,X,N", 0, why));
  EXPECT_FALSE(steer("GPXTE,A,A,nan,R,N", 0, why));
  EXPECT_FALSE(steer("GPGGA,1,2", 0, why));
  EXPECT_NE(why.find("not a sentence Leeway steers by"), std::string::npos) << why;
}

}  // namespace
