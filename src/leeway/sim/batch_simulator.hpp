#pragma once
// N independent boats of one scenario stepped together, each with its own seed, start and wind:
// what reinforcement learning and Monte-Carlo studies need (one call steps every boat, so a
// caller in Python crosses the binding once per period, not once per boat). The data travel as
// flat row-major arrays (boat k's values at [k * width, (k + 1) * width)), so a NumPy array of
// shape (N, width) is passed without copying.
//
// Boat k is a Simulator of its own (sim/simulator.hpp) made from the scenario with boat k's seed,
// wind and start: stepping it in the batch is bit for bit the same as stepping that simulator
// alone. Boats step on the calling thread, four at a time (Simulator::step_group: the 3-DOF boat
// interleaves the group's RK4 stages, the same bits): the results do not depend on how the batch
// is cut. The boats share one boat model (parameters, foil and hull tables), which
// is read-only: what each boat owns is its state, controller and environment.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "leeway/boat/observation.hpp"
#include "leeway/sim/scenario.hpp"
#include "leeway/sim/simulator.hpp"

namespace leeway::sim {

// The fields of boat::Observation in declaration order, as the batch returns them (SI units,
// radians; the name carries the unit).
inline constexpr std::size_t kObservationSize = 20;
const std::array<const char*, kObservationSize>& observation_field_names();
// `obs` as kObservationSize values in the order of observation_field_names().
void observation_to_values(const boat::Observation& obs, double* out);

// What makes one boat of a batch differ from the scenario.
struct BatchBoat {
  std::uint64_t seed = 1;             // the environment's random record
  std::vector<double> initial_state;  // empty: the scenario's start; else in state_fields() order
  // NaN: the scenario's. Otherwise the mean wind speed (m/s; NORSOK U_m10 or the scripted mean)
  // and the direction it comes from (rad, clockwise from north; mean for scripted wind).
  double wind_speed_mps = std::numeric_limits<double>::quiet_NaN();
  double wind_from_rad = std::numeric_limits<double>::quiet_NaN();
};

class BatchSimulator {
 public:
  // One boat per entry of `boats` (at least one). Throws InputError for a wind the loader would
  // refuse (speed outside [0, 60] m/s, a direction that is not finite) and what make_simulator
  // throws; std::invalid_argument for a start of the wrong size.
  BatchSimulator(const Scenario& scenario, std::vector<BatchBoat> boats);

  std::size_t size() const { return sims_.size(); }
  std::size_t state_size() const { return state_size_; }
  std::span<const boat::StateField> state_fields() const { return sims_.front()->state_fields(); }
  bool has_controller() const { return sims_.front()->has_controller(); }
  const RunSettings& settings() const { return sims_.front()->settings(); }

  // Every boat back to its start (its own seed, state and wind).
  void reset();
  // Boat k anew, with another seed, start or wind (autoreset of a vectorised environment).
  void reset(std::size_t k, const BatchBoat& boat);
  // Boat k back to its start with another seed only (cheaper: no new simulator).
  void reset(std::size_t k, std::uint64_t seed);

  // One control period for every boat still running, boat k holding (commands[2k],
  // commands[2k+1]) = (rudder, sail) setpoints (rad). Boats that have finished or failed stay as
  // they are. Throws std::invalid_argument (nothing stepped) for a size other than 2 N or a
  // command that is not finite.
  void step(std::span<const double> commands);
  // One control period with the built-in controller (std::logic_error without one).
  void step();

  // Boat k's status, and all of them (0 running, 1 finished, 2 failed) into `out` (N values).
  Status status(std::size_t k) const { return sims_[k]->status(); }
  void statuses(std::span<std::int8_t> out) const;
  bool all_done() const;
  // The observations (N x kObservationSize), states (N x state_size()), commands in force
  // (N x 2) and times (N) into `out`; std::invalid_argument for another size.
  void observations(std::span<double> out) const;
  void states(std::span<double> out) const;
  void commands(std::span<double> out) const;
  void times(std::span<double> out) const;

  // The simulator of boat k, for what the batch does not carry (forces, snapshots, failures).
  Simulator& boat(std::size_t k) { return *sims_[k]; }
  const Simulator& boat(std::size_t k) const { return *sims_[k]; }
  const BatchBoat& setup(std::size_t k) const { return boats_[k]; }

 private:
  std::unique_ptr<Simulator> make(const BatchBoat& b, std::size_t k) const;  // k: for the messages
  // One control period for every running boat: boat k under (commands[2k], commands[2k+1]), or
  // its built-in controller when `commands` is null.
  void step_running(const double* commands);
  void check_size(std::span<const double> out, std::size_t width, const char* what) const;

  Scenario scenario_;  // its text dropped: the boats only need the parsed values
  std::vector<BatchBoat> boats_;
  std::vector<std::unique_ptr<Simulator>> sims_;
  std::size_t state_size_ = 0;
};

}  // namespace leeway::sim
