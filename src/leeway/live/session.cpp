#include "leeway/live/session.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <thread>

#include <fmt/format.h>

namespace leeway::live {

LiveSession::LiveSession(sim::Simulator& sim, const LiveSettings& s, const geo::GeoSettings& g, std::uint64_t seed)
    : sim_(sim), s_(s), g_(g), tcp_(s.bind, s.tcp_port),
      instruments_(s, g, seed, sim.settings().control_dt_s), helm_(s) {
  if (s.command_udp_port >= 0) commands_ = std::make_unique<UdpReceiver>(s.bind, s.command_udp_port);
  if (!s.udp_host.empty()) udp_out_ = std::make_unique<UdpSender>(s.udp_host, s.udp_port);
  if (s.sitl_port >= 0) sitl_ = std::make_unique<UdpResponder>(s.bind, s.sitl_port);
}

std::optional<int> LiveSession::sitl_port() const {
  if (!sitl_) return std::nullopt;
  return sitl_->port();
}

bool LiveSession::wait_for_servo_frame(const std::atomic<bool>* stop, std::vector<IncomingLine>& in, LogLines& log,
                                       ServoFrame& frame) {
  std::vector<unsigned char> data;
  std::string from, why;
  // Until ArduPilot sends (it paces the lockstep), waking every 100 ms for the stop flag.
  while (!(stop && stop->load(std::memory_order_relaxed))) {
    fds_.clear();
    tcp_.collect(fds_);
    if (commands_) commands_->collect(fds_);
    sitl_->collect(fds_);
    if (::poll(fds_.data(), fds_.size(), 100) <= 0) continue;
    tcp_.service(fds_, in, log);
    if (commands_) commands_->service(fds_, in, log);
    for (int round = 0; round < 64 && sitl_->receive(data, from); ++round) {
      if (const auto f = parse_servo_frame(data.data(), data.size(), why)) {
        frame = *f;
        return true;
      }
      log.push_back(fmt::format("{}: packet refused: {}", from, why));
    }
    if (!in.empty()) return false;  // command lines to log (refused in lockstep) before waiting on
  }
  return false;
}

LiveSession::~LiveSession() = default;

std::optional<int> LiveSession::command_udp_port() const {
  if (!commands_) return std::nullopt;
  return commands_->port();
}

std::string LiveSession::udp_destination() const { return udp_out_ ? udp_out_->destination() : std::string(); }

void LiveSession::wait_and_service(Pacer::Clock::time_point until, const std::atomic<bool>* stop,
                                   std::vector<IncomingLine>& in, LogLines& log) {
  // At least one look at the sockets per step; then sleep in poll() until the step is due, waking
  // for traffic and at least every 100 ms to see the stop flag.
  for (int round = 0;; ++round) {
    const auto now = Pacer::Clock::now();
    long long wait_ms = 0;
    if (until > now)
      wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count();
    if (round > 0 && until <= now) return;
    fds_.clear();
    tcp_.collect(fds_);
    if (commands_) commands_->collect(fds_);
    // Sub-millisecond remainders are slept after poll, so that steps are not a millisecond late.
    const int ms = static_cast<int>(std::min<long long>(wait_ms, 100));
    const int ready = ::poll(fds_.data(), fds_.size(), ms);
    if (ready > 0) {
      tcp_.service(fds_, in, log);
      if (commands_) commands_->service(fds_, in, log);
    }
    if (stop && stop->load(std::memory_order_relaxed)) return;
    if (ms == wait_ms && ready <= 0) {
      if (until > Pacer::Clock::now()) std::this_thread::sleep_until(until);
      return;
    }
    if (round > 100000) return;  // bounded whatever the clock does
  }
}

LiveReport LiveSession::run(const std::atomic<bool>* stop, const std::function<void(const std::string&)>& log) {
  LiveReport rep;
  const double dt = sim_.settings().control_dt_s;
  const double t0 = sim_.time();
  Pacer pacer(s_.speed, t0, s_.max_lag_s);
  std::array<long, kSentenceCount> emitted{};  // n: kind k is next due at t0 + n / rate
  std::vector<IncomingLine> in;
  LogLines net_log;
  std::string batch, line;
  constexpr long kLoggedRefusals = 10;
  std::map<std::string, long> refusals_by_source;
  bool have_frame = false;
  std::uint32_t last_frame = 0;
  SitlMapping sitl_map;
  sitl_map.rudder_channel = s_.sitl_rudder_channel;
  sitl_map.sail_channel = s_.sitl_sail_channel;
  sitl_map.max_rudder_rad = s_.max_rudder_rad;
  sitl_map.max_sail_rad = s_.max_sail_rad;
  const auto say = [&](const std::string& text) { log(fmt::format("[t = {:.1f} s] {}", sim_.time(), text)); };

  while (!sim_.done()) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      rep.interrupted = true;
      break;
    }
    const double t = sim_.time();
    in.clear();
    net_log.clear();
    std::optional<boat::Command> sitl_command;
    if (sitl_) {
      // Lockstep with ArduPilot: one control step per servo frame, the state as the reply.
      ServoFrame f;
      const bool got = wait_for_servo_frame(stop, in, net_log, f);
      for (const auto& l : net_log) say(l);
      for (const auto& l : in) say(fmt::format("{}: ignored: the helm is ArduPilot's (live.sitl_port)", l.from));
      if (!got) continue;
      if (have_frame && f.frame_count == last_frame) {  // a resend: the same state again, no step
        sitl_->reply(sitl_state_json(sim_.observation()));
        continue;
      }
      if (!have_frame && f.frame_rate_hz > 0 && std::abs(1.0 / f.frame_rate_hz - dt) > 1e-9)
        say(fmt::format("SITL runs at {} Hz; Leeway steps run.control_dt_s = {:g} s per frame (set SIM_RATE_HZ = "
                        "{:g} for ArduPilot's clock to match)", f.frame_rate_hz, dt, 1.0 / dt));
      if (!have_frame) say(fmt::format("SITL connected: lockstep, {} servo channels", f.pwm_us.size()));
      if (have_frame && f.frame_count < last_frame)
        say(fmt::format("SITL restarted (frame {} after {}); the run goes on", f.frame_count, last_frame));
      have_frame = true;
      last_frame = f.frame_count;
      std::string why;
      sitl_command = command_from_servos(f, sitl_map, sim_.observation(), why);
      if (!sitl_command) {
        say("servo frame refused: " + why + "; the command in force holds");
        sitl_command = sim_.command();
      }
      in.clear();
    } else {
      wait_and_service(pacer.due(t), stop, in, net_log);
      if (const std::string m = pacer.arrived(t, Pacer::Clock::now()); !m.empty()) {
        std::size_t from = 0;
        for (std::size_t nl; (nl = m.find('\n', from)) != std::string::npos; from = nl + 1) say(m.substr(from, nl - from));
        say(m.substr(from));
      }
      for (const auto& l : net_log) say(l);
    }
    rep.max_clients = std::max(rep.max_clients, tcp_.clients());
    for (const auto& l : in) {
      const long refused_before = helm_.refused();
      const std::string result = helm_.take(l.from, l.text, t, sim_.command());
      if (helm_.refused() == refused_before) {
        say(result);
        continue;
      }
      // Refusals are logged, but a chatty source (gpsd probes a new device with proprietary
      // sentences and binary) only up to kLoggedRefusals times; the rest are counted.
      const long n = ++refusals_by_source[l.from];
      if (n <= kLoggedRefusals) say(result);
      if (n == kLoggedRefusals)
        say(fmt::format("{}: {} lines refused; further refusals from it are counted, not logged", l.from, n));
    }

    // The instruments at t, the sentences due at t.
    const Readings& r = instruments_.update(sim_.observation());
    batch.clear();
    for (Sentence k : kAllSentences) {
      const auto i = static_cast<std::size_t>(k);
      const double rate = s_.rate_hz[i];
      if (rate <= 0.0) continue;
      if (t + 1e-9 * std::max(1.0, std::abs(t)) < t0 + static_cast<double>(emitted[i]) / rate) continue;
      // Due: sent, and the next one is the first multiple of the period after t.
      emitted[i] = static_cast<long>(std::floor((t - t0) * rate + 1e-6)) + 1;
      std::string sentence = build(k, r);
      if (sentence.empty()) continue;
      ++rep.sent[i];
      if (udp_out_) udp_out_->send(sentence);
      batch += sentence;
    }
    if (!batch.empty()) {
      net_log.clear();
      tcp_.broadcast(batch, net_log);
      for (const auto& l : net_log) say(l);
    }

    if (sitl_command) {
      sim_.step(*sitl_command);
      sitl_->reply(sitl_state_json(sim_.observation()));
      ++rep.sitl_frames;
      continue;
    }
    line.clear();
    const auto cmd = helm_.command(sim_.observation(), t, dt, line);
    if (!line.empty()) say(line);
    if (cmd) sim_.step(*cmd);
    else if (sim_.has_controller()) sim_.step();
    else sim_.step(sim_.command());
  }
  if (sim_.status() == sim::Status::kFailed) say(fmt::format("the run failed: {}", sim_.failure()));
  const auto end = Pacer::Clock::now();
  if (const std::string m = pacer.finish(end); !m.empty()) say(m);
  rep.wall_s = pacer.wall_s(end);
  rep.simulated_s = sim_.time() - t0;
  rep.lag_minutes = pacer.minutes();
  rep.mean_lag_s = pacer.mean_s();
  rep.worst_lag_s = pacer.worst_s();
  rep.slipped_s = pacer.slipped_s();
  rep.tcp_bytes = tcp_.bytes_sent();
  rep.commands_accepted = helm_.accepted();
  rep.commands_refused = helm_.refused();
  rep.watchdog_trips = helm_.watchdog_trips();
  rep.udp_failures = udp_out_ ? udp_out_->failures() : 0;
  return rep;
}

}  // namespace leeway::live
