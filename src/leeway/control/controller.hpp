#pragma once
// What a controller is to the rest of Leeway. A controller sees only the observation, keeps its
// parameters apart from its memory (what it carries from one update to the next), and exposes
// that memory so a snapshot can hold it (as Drake's Context or MuJoCo's mjData hold state apart
// from the model). The built-in controllers meet the concept; the simulator holds any controller
// behind ControllerBase, which a user's own controller may also implement directly.

#include <concepts>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/mission/mission.hpp"

namespace leeway::control {

template <class C>
concept Controller =
    std::is_trivially_copyable_v<typename C::Memory> &&
    requires(C c, const C& cc, const boat::Observation& o, double dt, const typename C::Memory& m) {
      { c.update(o, dt) } -> std::same_as<boat::Command>;
      { cc.memory() } -> std::convertible_to<typename C::Memory>;
      c.restore(m);
    };

// Any controller, as the simulator holds it. Memory travels as bytes so that a snapshot needs to
// know nothing of the controller's type.
class ControllerBase {
 public:
  virtual ~ControllerBase() = default;
  // The command for what the sensors report, at the control period dt (s).
  virtual boat::Command update(const boat::Observation& obs, double dt_s) = 0;
  // False for a controller whose command ignores the observation (open loop): the simulator
  // then skips computing one at control steps that nothing else looks at.
  virtual bool reads_observation() const { return true; }
  // The scenario's mission, handed over before the run to a controller that sails one (a route
  // follower); others ignore it and are only scored against it.
  virtual void set_mission(const mission::Mission&) {}
  // The size of the memory in bytes, and copies of it out and in; none by default.
  virtual std::size_t memory_size() const { return 0; }
  virtual void save_memory(std::byte*) const {}
  virtual void load_memory(const std::byte*) {}
};

// A controller that meets the concept, behind ControllerBase.
template <Controller C>
class ControllerAdapter final : public ControllerBase {
 public:
  template <class... Args>
  explicit ControllerAdapter(Args&&... args) : c_(std::forward<Args>(args)...) {}
  boat::Command update(const boat::Observation& obs, double dt_s) override { return c_.update(obs, dt_s); }
  bool reads_observation() const override {
    if constexpr (requires { C::kReadsObservation; }) return C::kReadsObservation;
    return true;
  }
  void set_mission(const mission::Mission& m) override {
    if constexpr (requires { c_.set_mission(m); }) c_.set_mission(m);
  }
  std::size_t memory_size() const override {
    return std::is_empty_v<typename C::Memory> ? 0 : sizeof(typename C::Memory);
  }
  void save_memory(std::byte* out) const override {
    const typename C::Memory m = c_.memory();
    if (memory_size()) std::memcpy(out, &m, sizeof m);
  }
  void load_memory(const std::byte* in) override {
    typename C::Memory m{};
    if (memory_size()) std::memcpy(&m, in, sizeof m);
    c_.restore(m);
  }
  C& get() { return c_; }
  const C& get() const { return c_; }

 private:
  C c_;
};

}  // namespace leeway::control
