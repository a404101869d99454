#pragma once
// The boat's instruments as `leeway live` reports them: the simulation's observation, each
// instrument delayed and noised as [live.instruments] asks, turned into NMEA readings on the
// Earth (geo::LocalFrame) and in UTC. Noise is white Gaussian, drawn at every control step from
// one random stream per instrument seeded by the run's seed: the same seed, the same readings.

#include <cstdint>
#include <deque>

#include "leeway/boat/observation.hpp"
#include "leeway/core/rng.hpp"
#include "leeway/geo/geo_settings.hpp"
#include "leeway/geo/local_frame.hpp"
#include "leeway/live/live_settings.hpp"
#include "leeway/live/nmea.hpp"

namespace leeway::live {

class Instruments {
 public:
  Instruments(const LiveSettings& s, const geo::GeoSettings& g, std::uint64_t seed, double control_dt_s);
  // The observation of this control step (call once per step, in time order), and the readings
  // the instruments give now.
  const Readings& update(const boat::Observation& now);
  const geo::LocalFrame& frame() const { return frame_; }

 private:
  struct Channel {
    InstrumentError error;
    std::size_t delay_steps;
    core::Rng rng;
  };
  const boat::Observation& delayed(const Channel& c) const;
  double noise(Channel& c);

  LiveSettings s_;
  geo::GeoSettings g_;
  geo::LocalFrame frame_;
  std::deque<boat::Observation> history_;  // the newest at the back, as long as the longest delay
  std::size_t max_delay_steps_ = 0;
  Channel gps_, compass_, wind_, wind_speed_, log_, attitude_, rudder_;
  Readings readings_;
};

}  // namespace leeway::live
