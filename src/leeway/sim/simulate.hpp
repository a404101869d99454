#pragma once
// A whole run of a boat model from a given state in a given environment, in one call: the
// stepping simulator with a recorder, for tests and studies that build the pieces themselves.
// The controller is borrowed, so the caller can look at it afterwards.

#include <string>

#include "leeway/sim/boat_simulator.hpp"
#include "leeway/sim/recorder.hpp"

namespace leeway::sim {

template <class State>
struct RunResult {
  Recording recording;
  State final_state{};
  boat::Observation final_observation;
  bool failed = false;      // the run stopped early (NaN, capsize)
  double failure_time_s = 0.0;
  std::string failure;      // why, when failed
};

namespace detail {
// A controller the caller keeps, behind ControllerBase (its memory is not snapshotted).
template <class C>
class Borrowed final : public control::ControllerBase {
 public:
  explicit Borrowed(C& c) : c_(&c) {}
  boat::Command update(const boat::Observation& obs, double dt_s) override { return c_->update(obs, dt_s); }

 private:
  C* c_;
};
}  // namespace detail

// Runs from x0 for settings.duration_s, recording every settings.record_dt_s. Never throws on a
// run that goes bad: the result then says when and why, and holds everything recorded up to the
// last sound state. Throws InputError for bad settings.
template <boat::BoatModel M, class Ctl>
RunResult<typename M::State> simulate(const M& model, const typename M::State& x0, Ctl& controller,
                                      const env::Environment& env, const RunSettings& settings) {
  BoatSimulator<M> sim(model, env, x0, settings, std::make_unique<detail::Borrowed<Ctl>>(controller));
  Recorder recorder(false, static_cast<std::size_t>(settings.duration_s / settings.record_dt_s) + 2);
  sim.add_observer(recorder, settings.record_dt_s);
  sim.run();
  RunResult<typename M::State> r;
  r.recording = recorder.take();
  r.final_state = core::from_values<typename M::State>(sim.state());
  r.final_observation = sim.observation();
  r.failed = sim.status() == Status::kFailed;
  r.failure_time_s = sim.failure_time();
  r.failure = sim.failure();
  return r;
}

}  // namespace leeway::sim
