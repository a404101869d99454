#include "leeway/sim/batch_simulator.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::sim {

const std::array<const char*, kObservationSize>& observation_field_names() {
  static const std::array<const char*, kObservationSize> names{
      "t_s", "north_m", "east_m", "heading_rad", "course_rad", "speed_over_ground_mps",
      "surge_mps", "surge_accel_mps2", "sway_mps", "surge_water_mps", "sway_water_mps",
      "roll_rad", "roll_rate_rps", "yaw_rate_rps", "apparent_wind_speed_mps",
      "apparent_wind_angle_rad", "true_wind_speed_mps", "true_wind_from_rad", "rudder_rad",
      "sail_rad"};
  return names;
}

void observation_to_values(const boat::Observation& o, double* out) {
  // Observation is kObservationSize doubles in this order; the copy field by field keeps the
  // order explicit should the struct grow.
  static_assert(sizeof(boat::Observation) == kObservationSize * sizeof(double));
  const double v[kObservationSize] = {
      o.t_s, o.north_m, o.east_m, o.heading_rad, o.course_rad, o.speed_over_ground_mps,
      o.surge_mps, o.surge_accel_mps2, o.sway_mps, o.surge_water_mps, o.sway_water_mps,
      o.roll_rad, o.roll_rate_rps, o.yaw_rate_rps, o.apparent_wind_speed_mps,
      o.apparent_wind_angle_rad, o.true_wind_speed_mps, o.true_wind_from_rad, o.rudder_rad,
      o.sail_rad};
  for (std::size_t i = 0; i < kObservationSize; ++i) out[i] = v[i];
}

BatchSimulator::BatchSimulator(const Scenario& scenario, std::vector<BatchBoat> boats)
    : scenario_(scenario), boats_(std::move(boats)) {
  if (boats_.empty()) throw std::invalid_argument("BatchSimulator: a batch needs at least one boat");
  scenario_.text.clear();
  sims_.reserve(boats_.size());
  for (std::size_t k = 0; k < boats_.size(); ++k) sims_.push_back(make(boats_[k], k));
  state_size_ = sims_.front()->state().size();
}

std::unique_ptr<Simulator> BatchSimulator::make(const BatchBoat& b, std::size_t k) const {
  Scenario sc = scenario_;
  sc.seed = b.seed;
  const bool speed = !std::isnan(b.wind_speed_mps), from = !std::isnan(b.wind_from_rad);
  // The loader's range for wind.from_deg, in the degrees the caller gave.
  const double from_deg = b.wind_from_rad * 180.0 / std::numbers::pi;
  if (from && !(std::abs(from_deg) <= 360.0 * (1.0 + 1e-12)))
    throw core::InputError(
        fmt::format("batch: boat {}: wind_from_deg = {:g} is outside the allowed range [-360, 360] deg", k, from_deg));
  std::visit(
      [&](auto& w) {
        using W = std::decay_t<decltype(w)>;
        // The loader's ranges: NORSOK speed_10m_mps in [0, 40], scripted speed_mps in [0, 60].
        const double max_speed = std::is_same_v<W, env::NorsokWindParams> ? 40.0 : 60.0;
        if (speed && !(b.wind_speed_mps >= 0.0 && b.wind_speed_mps <= max_speed))
          throw core::InputError(fmt::format(
              "batch: boat {}: wind_speed_mps = {} is outside the allowed range [0, {}] m/s", k, b.wind_speed_mps,
              max_speed));
        if constexpr (std::is_same_v<W, env::NorsokWindParams>) {
          if (speed) w.U_m10 = b.wind_speed_mps;
          if (from) w.from_rad = b.wind_from_rad;
        } else {
          if (speed && w.speed_amplitude > b.wind_speed_mps)
            throw core::InputError(fmt::format(
                "batch: boat {}: wind_speed_mps = {} is below the scenario's speed amplitude {} m/s", k,
                b.wind_speed_mps, w.speed_amplitude));
          if (speed) w.speed_mean = b.wind_speed_mps;
          if (from) w.from_mean_rad = b.wind_from_rad;
        }
      },
      sc.wind);
  // One model for the whole batch: N copies of its tables would leave the caches.
  auto sim = sims_.empty() ? make_simulator(sc) : make_simulator(sc, *sims_.front());
  if (!b.initial_state.empty()) sim->reset(b.seed, b.initial_state);
  return sim;
}

void BatchSimulator::reset() {
  for (std::size_t k = 0; k < sims_.size(); ++k) {
    if (boats_[k].initial_state.empty()) sims_[k]->reset(boats_[k].seed);
    else sims_[k]->reset(boats_[k].seed, boats_[k].initial_state);
  }
}

void BatchSimulator::reset(std::size_t k, const BatchBoat& boat) {
  if (k >= sims_.size()) throw std::out_of_range(fmt::format("reset: boat {} of a batch of {}", k, sims_.size()));
  const BatchBoat& old = boats_[k];
  const auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
  if (same(old.wind_speed_mps, boat.wind_speed_mps) && same(old.wind_from_rad, boat.wind_from_rad)) {
    if (!boat.initial_state.empty() && boat.initial_state.size() != state_size_)
      throw std::invalid_argument(fmt::format("reset: the state has {} values; the boat's has {}",
                                              boat.initial_state.size(), state_size_));
    boats_[k] = boat;
    reset(k, boat.seed);
    return;
  }
  auto sim = make(boat, k);  // throws before anything changes
  sims_[k] = std::move(sim);
  boats_[k] = boat;
}

void BatchSimulator::reset(std::size_t k, std::uint64_t seed) {
  if (k >= sims_.size()) throw std::out_of_range(fmt::format("reset: boat {} of a batch of {}", k, sims_.size()));
  boats_[k].seed = seed;
  if (boats_[k].initial_state.empty()) sims_[k]->reset(seed);
  else sims_[k]->reset(seed, boats_[k].initial_state);
}

void BatchSimulator::step(std::span<const double> commands) {
  if (commands.size() != 2 * sims_.size())
    throw std::invalid_argument(fmt::format("step: {} command values for {} boats; give (rudder, sail) for each, {} values",
                                            commands.size(), sims_.size(), 2 * sims_.size()));
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (!std::isfinite(commands[i]))
      throw std::invalid_argument(fmt::format("step: boat {}'s {} command is {}: commands must be finite (rad)", i / 2,
                                              i % 2 == 0 ? "rudder" : "sail", commands[i]));
  step_running(commands.data());
}

void BatchSimulator::step() {
  if (!has_controller()) throw std::logic_error("step() needs a controller: give commands with step(commands)");
  step_running(nullptr);
}

void BatchSimulator::step_running(const double* commands) {
  // In groups of boat::kGroupSize running boats (Simulator::step_group), so the core overlaps
  // their integrations; the few left over step alone.
  constexpr std::size_t G = boat::kGroupSize;
  std::array<Simulator*, G> group{};
  std::array<boat::Command, G> command{};
  std::array<const boat::Command*, G> given{};
  std::size_t filled = 0;
  for (std::size_t k = 0; k < sims_.size(); ++k) {
    if (sims_[k]->done()) continue;
    group[filled] = sims_[k].get();
    if (commands) command[filled] = {commands[2 * k], commands[2 * k + 1]};
    given[filled] = commands ? &command[filled] : nullptr;
    if (++filled < G) continue;
    group[0]->step_group(group, given);
    filled = 0;
  }
  for (std::size_t i = 0; i < filled; ++i) given[i] ? group[i]->step(*given[i]) : group[i]->step();
}

void BatchSimulator::statuses(std::span<std::int8_t> out) const {
  if (out.size() != sims_.size())
    throw std::invalid_argument(fmt::format("statuses: room for {} values, the batch has {} boats", out.size(), sims_.size()));
  for (std::size_t k = 0; k < sims_.size(); ++k) out[k] = static_cast<std::int8_t>(sims_[k]->status());
}

bool BatchSimulator::all_done() const {
  for (const auto& s : sims_)
    if (!s->done()) return false;
  return true;
}

void BatchSimulator::check_size(std::span<const double> out, std::size_t width, const char* what) const {
  if (out.size() != width * sims_.size())
    throw std::invalid_argument(fmt::format("{}: room for {} values, the batch needs {} x {} = {}", what, out.size(),
                                            sims_.size(), width, width * sims_.size()));
}

void BatchSimulator::observations(std::span<double> out) const {
  check_size(out, kObservationSize, "observations");
  for (std::size_t k = 0; k < sims_.size(); ++k) observation_to_values(sims_[k]->observation(), &out[k * kObservationSize]);
}

void BatchSimulator::states(std::span<double> out) const {
  check_size(out, state_size_, "states");
  for (std::size_t k = 0; k < sims_.size(); ++k) {
    const auto s = sims_[k]->state();
    for (std::size_t i = 0; i < state_size_; ++i) out[k * state_size_ + i] = s[i];
  }
}

void BatchSimulator::commands(std::span<double> out) const {
  check_size(out, 2, "commands");
  for (std::size_t k = 0; k < sims_.size(); ++k) {
    out[2 * k] = sims_[k]->command().rudder_rad;
    out[2 * k + 1] = sims_[k]->command().sail_rad;
  }
}

void BatchSimulator::times(std::span<double> out) const {
  check_size(out, 1, "times");
  for (std::size_t k = 0; k < sims_.size(); ++k) out[k] = sims_[k]->time();
}

}  // namespace leeway::sim
