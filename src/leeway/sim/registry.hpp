#pragma once
// Boats and controllers by the names scenarios use. Each entry carries how to read its scenario
// section (through core::ParamReader, so no file format is involved) and how to build it. The
// built-in ones are registered in src/leeway/builtin/builtin.cpp; a user's own are added with
// registry().add(...) before the scenario that names them is loaded:
//
//   sim::registry().add(sim::boat_entry<my::Model>("my_boat", "", "my test boat", my::read_params));
//   sim::registry().add(sim::controller_entry<my::Pid, my::PidParams>("my_pid", "PID heading hold",
//       [](core::ParamReader& r, const core::AnyParams&) { return my::read_pid(r); }));

#include <any>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "leeway/boat/boat_model.hpp"
#include "leeway/boat/param_spec.hpp"
#include "leeway/control/controller.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/core/param_reader.hpp"
#include "leeway/sim/boat_simulator.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::sim {

struct BoatEntry {
  std::string name;            // boat.model in scenario files
  std::string default_preset;  // data/boats/NAME.toml used when boat.preset is absent ("" : none)
  std::string description;
  std::vector<boat::ParamInfo> parameters;  // its numeric [boat] keys, for listings
  // The [boat] section, its preset merged in, to the boat's Params (in a std::any).
  std::function<std::any(core::ParamReader&)> read;
  // The simulator for a scenario whose boat is this one, with `controller` (may be null), and
  // the model of `model_of` when given (see make_simulator).
  std::function<std::unique_ptr<Simulator>(const Scenario&, std::unique_ptr<control::ControllerBase>,
                                           const Simulator* model_of)>
      make;
};

struct ControllerEntry {
  std::string name;  // controller.type in scenario files
  std::string description;
  // The [controller] section to the controller's Params, given the plant's parameters.
  std::function<std::any(core::ParamReader&, const core::AnyParams& plant)> read;
  std::function<std::unique_ptr<control::ControllerBase>(const core::AnyParams&)> make;
  // It sails the scenario's [mission] (handed over by ControllerBase::set_mission), so a scenario
  // without one is an error.
  bool needs_mission = false;
};

class Registry {
 public:
  // Adds or replaces the entry of that name.
  void add(BoatEntry entry);
  void add(ControllerEntry entry);
  // Null when no entry has that name.
  const BoatEntry* boat(const std::string& name) const;
  const ControllerEntry* controller(const std::string& name) const;
  std::vector<std::string> boat_names() const;        // in registration order
  std::vector<std::string> controller_names() const;

 private:
  std::vector<BoatEntry> boats_;
  std::vector<ControllerEntry> controllers_;
};

// The process's registry, with the built-in boats and controllers in it. Adding entries is not
// thread-safe: add before runs start on other threads.
Registry& registry();

// An entry for boat model M read by `read` (the [boat] section to M::Params), listing
// `parameters`.
template <boat::BoatModel M>
BoatEntry boat_entry(std::string name, std::string default_preset, std::string description,
                     std::function<typename M::Params(core::ParamReader&)> read,
                     std::vector<boat::ParamInfo> parameters = {}) {
  BoatEntry e;
  e.name = name;
  e.default_preset = std::move(default_preset);
  e.description = std::move(description);
  e.parameters = std::move(parameters);
  e.read = [read = std::move(read)](core::ParamReader& r) { return std::any(read(r)); };
  e.make = [name](const Scenario& sc, std::unique_ptr<control::ControllerBase> controller,
                  const Simulator* model_of) -> std::unique_ptr<Simulator> {
    std::shared_ptr<const M> model;
    if (model_of) {
      const auto* other = dynamic_cast<const BoatSimulator<M>*>(model_of);
      if (!other) throw std::invalid_argument("make_simulator: the simulator to share a model with is not a " + name);
      model = other->shared_model();
    } else {
      model = std::make_shared<const M>(sc.boat.get<typename M::Params>());
    }
    const SimulatorSetup setup{sc.wind, sc.current, sc.initial, sc.run, sc.seed, name};
    return std::make_unique<BoatSimulator<M>>(std::move(model), setup, std::move(controller));
  };
  return e;
}

// An entry for controller C built from Params P, read by `read`.
template <control::Controller C, class P>
ControllerEntry controller_entry(std::string name, std::string description,
                                 std::function<P(core::ParamReader&, const core::AnyParams& plant)> read) {
  ControllerEntry e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.read = [read = std::move(read)](core::ParamReader& r, const core::AnyParams& plant) {
    return std::any(read(r, plant));
  };
  e.make = [](const core::AnyParams& p) -> std::unique_ptr<control::ControllerBase> {
    return std::make_unique<control::ControllerAdapter<C>>(p.get<P>());
  };
  return e;
}

}  // namespace leeway::sim
