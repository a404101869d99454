#pragma once
// A run as an object a caller steps (as MuJoCo's mj_step or an odeint stepper): the boat, its
// state and time, the environment, the actuators and, optionally, a controller. `leeway run` is
// one caller; a user's own controller, a test, the Python module or a live server are others.
//
//   auto sim = sim::make_simulator(io::load_scenario("course_control"));
//   while (!sim->done()) sim->step(my_controller(sim->observation()));
//
// Time runs on the grid t = t0 + k dt. The controller acts at every multiple of the control
// period with a zero-order hold; step() and step(command) each advance one control period. The
// control instants are 0, dt_c, ..., duration, the last one included, as `leeway run` has them:
// when the clock reaches the end the run still reports kRunning, and one more step (or step
// (command)) takes the last command, shows the final state to the observers with it and
// finishes without integrating. That command never acts; it is recorded beside the final state.
// Everything that decides the future of a run is in a Snapshot: restored, the run continues
// with the same bytes. Stepping allocates nothing.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "leeway/boat/boat_group.hpp"
#include "leeway/boat/boat_model.hpp"
#include "leeway/boat/command.hpp"
#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/control/controller.hpp"
#include "leeway/sim/observer.hpp"
#include "leeway/sim/run_settings.hpp"

namespace leeway::sim {

struct Scenario;

enum class Status {
  kRunning,   // more steps to go
  kFinished,  // the run reached its duration
  kFailed,    // the state went bad (NaN, divergence, capsize): see failure()
};

// Everything that decides the rest of a run. Opaque to callers; restore() takes one made by a
// simulator of the same boat.
struct Snapshot {
  long step = 0;                       // k: t = t0 + k dt
  std::vector<double> state;           // the boat's state (actuator positions included)
  boat::Command command;               // the setpoints in force
  long phase_done_step = -1;           // the last step whose control and observers have run
  std::vector<std::byte> controller;   // the controller's memory
  std::uint64_t seed = 0;              // the environment's random record
  Status status = Status::kRunning;
  double failure_time_s = 0.0;
  std::string failure;
};

class Simulator {
 public:
  virtual ~Simulator() = default;

  // Back to the start: the scenario's initial state, time t0, a fresh controller memory, the
  // command at zero. With a seed, the environment's random record is drawn anew from it; with a
  // state (in the order of state_fields()), the run starts there.
  virtual void reset() = 0;
  virtual void reset(std::uint64_t seed) = 0;
  virtual void reset(std::uint64_t seed, std::span<const double> initial_state) = 0;

  // One control period with the built-in controller (std::logic_error without one).
  virtual Status step() = 0;
  // One control period with `command` held (the built-in controller, if any, is not asked).
  virtual Status step(const boat::Command& command) = 0;
  // step(*commands[i]) (step() when null) on each simulator group[i] in turn, this one being
  // group[0]: how a batch steps its boats. When the group has boat::kGroupSize distinct
  // simulators of this type and boat model, and the model has a group derivative
  // (boat/boat_group.hpp), their RK4 stages are interleaved, so that the core overlaps their
  // dependency chains: faster, and the same bits. std::invalid_argument (nothing stepped) for
  // spans of different sizes.
  virtual void step_group(std::span<Simulator* const> group, std::span<const boat::Command* const> commands) {
    check_group(group, commands);
    for (std::size_t i = 0; i < group.size(); ++i) commands[i] ? group[i]->step(*commands[i]) : group[i]->step();
  }
  // With the built-in controller up to time t (s), rounded to the integration grid and capped at
  // the run's end.
  virtual Status advance_to(double t_s) = 0;
  // To the end with the built-in controller.
  virtual Status run() = 0;

  virtual double time() const = 0;             // t (s)
  virtual long step_index() const = 0;         // k
  virtual double end_time() const = 0;         // t0 + duration (s)
  virtual Status status() const = 0;
  bool done() const { return status() != Status::kRunning; }
  virtual const std::string& failure() const = 0;  // why the run failed, when it did
  virtual double failure_time() const = 0;         // when (s)

  // What the sensors report now, with the command in force until now. The reference is valid
  // until the next call that steps, resets or restores.
  virtual const boat::Observation& observation() const = 0;
  // The boat's state now, in the order of state_fields(); valid like observation().
  virtual std::span<const double> state() const = 0;
  virtual std::span<const boat::StateField> state_fields() const = 0;
  virtual const boat::Command& command() const = 0;  // the setpoints in force
  // The forces now, under the command in force, part by part in the body frame.
  virtual boat::ForceBreakdown forces() const = 0;
  virtual const RunSettings& settings() const = 0;
  virtual std::uint64_t seed() const = 0;
  virtual const std::string& boat_kind() const = 0;  // the registered boat name

  // Replaces the built-in controller (null removes it); reset() restores the memory it had here.
  virtual void set_controller(std::unique_ptr<control::ControllerBase> controller) = 0;
  virtual bool has_controller() const = 0;

  // `observer` (kept by reference; it must outlive the simulator or be removed) is shown every
  // `period_s` (a multiple of dt; 0 takes the scenario's record period).
  virtual void add_observer(Observer& observer, double period_s = 0.0) = 0;
  virtual void remove_observer(Observer& observer) = 0;

  virtual Snapshot snapshot() const = 0;
  // Throws std::invalid_argument for a snapshot of another boat or controller.
  virtual void restore(const Snapshot& snapshot) = 0;

 protected:
  static void check_group(std::span<Simulator* const> group, std::span<const boat::Command* const> commands) {
    if (group.size() != commands.size())
      throw std::invalid_argument("step_group: " + std::to_string(group.size()) + " simulators and " +
                                  std::to_string(commands.size()) + " commands");
  }
};

// The simulator for a loaded scenario: its boat and controller as registered
// (sim/registry.hpp). Throws InputError for parameters the boat or controller refuses.
std::unique_ptr<Simulator> make_simulator(const Scenario& scenario);
// The same with the boat's model (parameters, foil and hull tables: read-only once built) of
// `model_of`, a simulator made by make_simulator from a scenario with the same [boat] section:
// the boats of a batch then keep one copy of it in the caches. Throws std::invalid_argument when
// `model_of` sails another boat model.
std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const Simulator& model_of);

}  // namespace leeway::sim
