#pragma once
// `leeway live` without the command line: a stepping simulator paced against the wall clock,
// its instruments served as NMEA 0183 over TCP and UDP, the helm taken from command lines, all
// from one poll() loop. The endpoints open when the session is made (so their ports can be
// told before it runs); run() goes until the simulator finishes or fails, or the stop flag is set.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "leeway/geo/geo_settings.hpp"
#include "leeway/live/helm.hpp"
#include "leeway/live/instruments.hpp"
#include "leeway/live/live_settings.hpp"
#include "leeway/live/pacer.hpp"
#include "leeway/live/sitl_json.hpp"
#include "leeway/live/sockets.hpp"
#include "leeway/sim/simulator.hpp"

namespace leeway::live {

struct LiveReport {
  bool interrupted = false;                  // stopped by the flag
  double wall_s = 0.0;                       // real time the run took (s)
  double simulated_s = 0.0;                  // simulated time covered (s)
  std::vector<LagMinute> lag_minutes;        // paced runs only
  double mean_lag_s = 0.0, worst_lag_s = 0.0, slipped_s = 0.0;
  std::array<long, kSentenceCount> sent{};   // sentences of each kind sent
  std::size_t tcp_bytes = 0;
  std::size_t max_clients = 0;
  long commands_accepted = 0, commands_refused = 0, watchdog_trips = 0;
  std::size_t udp_failures = 0;
  long sitl_frames = 0;                      // SITL servo frames stepped (lockstep mode)
};

class LiveSession {
 public:
  // Throws std::runtime_error when a socket cannot be opened (a port in use).
  LiveSession(sim::Simulator& sim, const LiveSettings& s, const geo::GeoSettings& g, std::uint64_t seed);
  ~LiveSession();

  int tcp_port() const { return tcp_.port(); }
  std::optional<int> command_udp_port() const;
  std::string udp_destination() const;  // "" without UDP output
  std::optional<int> sitl_port() const;    // ArduPilot SITL's JSON physics port, when on

  // Every log line goes to `log` (prefixed with the simulated time by the session).
  LiveReport run(const std::atomic<bool>* stop, const std::function<void(const std::string&)>& log);

 private:
  void wait_and_service(Pacer::Clock::time_point until, const std::atomic<bool>* stop,
                        std::vector<IncomingLine>& in, LogLines& log);
  // SITL lockstep: serves the sockets until a servo frame arrives (true) or the stop flag is set.
  bool wait_for_servo_frame(const std::atomic<bool>* stop, std::vector<IncomingLine>& in, LogLines& log,
                            ServoFrame& frame);

  sim::Simulator& sim_;
  LiveSettings s_;
  geo::GeoSettings g_;
  TcpServer tcp_;
  std::unique_ptr<UdpReceiver> commands_;
  std::unique_ptr<UdpSender> udp_out_;
  std::unique_ptr<UdpResponder> sitl_;
  Instruments instruments_;
  Helm helm_;
  std::vector<pollfd> fds_;
};

}  // namespace leeway::live
