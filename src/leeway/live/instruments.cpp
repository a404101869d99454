#include "leeway/live/instruments.hpp"

#include <algorithm>
#include <cmath>

namespace leeway::live {

namespace {

// Random streams of the instruments, apart from the environment's (env/wind.cpp uses 1 and 2).
constexpr std::uint64_t kStreamBase = 1400;

}  // namespace

Instruments::Instruments(const LiveSettings& s, const geo::GeoSettings& g, std::uint64_t seed, double control_dt_s)
    : s_(s), g_(g), frame_(g.origin_lat_deg, g.origin_lon_deg) {
  std::uint64_t stream = kStreamBase;
  const auto channel = [&](const InstrumentError& e) {
    const auto steps = static_cast<std::size_t>(std::llround(e.delay_s / control_dt_s));
    max_delay_steps_ = std::max(max_delay_steps_, steps);
    return Channel{e, steps, core::make_rng(seed, stream++)};
  };
  gps_ = channel(s.gps);
  compass_ = channel(s.compass);
  wind_ = channel(s.wind);
  wind_speed_ = channel(s.wind_speed);
  log_ = channel(s.log);
  attitude_ = channel(s.attitude);
  rudder_ = channel(s.rudder);
  readings_.variation_rad = s.variation_rad;
  readings_.depth_m = s.depth_m;
}

const boat::Observation& Instruments::delayed(const Channel& c) const {
  // Before the run has been going for the delay, the oldest state stands in.
  const std::size_t back = std::min(c.delay_steps, history_.size() - 1);
  return history_[history_.size() - 1 - back];
}

double Instruments::noise(Channel& c) {
  // Drawn every step whether or not the instrument is noisy, so that streams stay aligned.
  const double z = core::standard_normal(c.rng);
  return c.error.noise * z;
}

const Readings& Instruments::update(const boat::Observation& now) {
  history_.push_back(now);
  while (history_.size() > max_delay_steps_ + 1) history_.pop_front();
  Readings& r = readings_;
  {
    const boat::Observation& o = delayed(gps_);
    const double dn = noise(gps_), de = noise(gps_);
    const geo::LatLon p = frame_.to_geodetic(o.north_m + dn, o.east_m + de);
    // A receiver stamps a fix with the time it was taken: a delayed fix carries its own time.
    r.utc_epoch_s = g_.start_epoch_s + o.t_s;
    r.lat_deg = p.lat_deg;
    r.lon_deg = p.lon_deg;
    r.sog_mps = o.speed_over_ground_mps;
    r.cog_rad = o.course_rad;
  }
  r.heading_rad = delayed(compass_).heading_rad + noise(compass_);
  {
    const boat::Observation& o = delayed(wind_);
    r.apparent_wind_angle_rad = o.apparent_wind_angle_rad + noise(wind_);
    r.true_wind_from_rad = o.true_wind_from_rad + noise(wind_);
    const boat::Observation& os = delayed(wind_speed_);
    r.apparent_wind_speed_mps = std::max(0.0, os.apparent_wind_speed_mps + noise(wind_speed_));
    r.true_wind_speed_mps = std::max(0.0, os.true_wind_speed_mps + noise(wind_speed_));
    // MWV true is off the bow: the compass's heading, as an instrument system computes it.
  }
  r.stw_mps = delayed(log_).surge_water_mps + noise(log_);
  r.heel_rad = delayed(attitude_).roll_rad + noise(attitude_);
  r.pitch_rad = 0.0;  // neither model has pitch
  r.rudder_rad = delayed(rudder_).rudder_rad + noise(rudder_);
  return r;
}

}  // namespace leeway::live
