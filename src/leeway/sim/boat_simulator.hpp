#pragma once
// The simulator for one boat type: fixed-step RK4 on the boat's state, the controller at its own
// rate with a zero-order hold, the environment sampled at every integration stage, observers at
// their periods and a guard on every step. Works for any boat::BoatModel; the integration loop is
// compiled for the concrete boat, so only the per-period calls are virtual.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "leeway/boat/boat_model.hpp"
#include "leeway/boat/step_limit.hpp"
#include "leeway/core/state_vector.hpp"
#include "leeway/env/environment.hpp"
#include "leeway/sim/rk4.hpp"
#include "leeway/sim/simulator.hpp"

namespace leeway::sim {

// What a boat simulator is built from; the boat's parameters come as its Model.
struct SimulatorSetup {
  env::WindParams wind;
  env::CurrentParams current;
  boat::InitialConditions initial;
  RunSettings run;
  std::uint64_t seed = 1;
  std::string boat_kind;  // the registered name, for messages and snapshots
};

namespace detail {
// The boat's free functions whose names the simulator's members shadow.
template <class M>
std::span<const boat::StateField> fields_of(const M& m) { return state_fields(m); }

// What the model's observe() can hand back for the next RK4 step's first stage: M::Derivative
// (its k1 in member d) when the model has one.
template <class M>
struct KeptDerivative {
  struct None {};
  using type = None;
};
template <class M>
  requires requires { typename M::Derivative; }
struct KeptDerivative<M> {
  using type = typename M::Derivative;
};
}  // namespace detail

template <boat::BoatModel M>
class BoatSimulator final : public Simulator {
 public:
  using State = typename M::State;
  static constexpr std::size_t kStateSize = sizeof(State) / sizeof(double);
  static constexpr std::size_t kGroup = boat::kGroupSize;

  // Throws InputError for run settings or a start the boat refuses.
  BoatSimulator(M model, const SimulatorSetup& setup, std::unique_ptr<control::ControllerBase> controller)
      : BoatSimulator(std::make_shared<const M>(std::move(model)), setup, std::move(controller)) {}
  // The same with a model that other simulators may share (a model is read-only once built).
  BoatSimulator(std::shared_ptr<const M> model, const SimulatorSetup& setup,
                std::unique_ptr<control::ControllerBase> controller)
      : model_(std::move(model)), setup_(setup) {
    validate(setup_.run);
    check_step_limit();
    const RunSettings& s = setup_.run;
    n_steps_ = std::lround(s.duration_s / s.dt_s);
    control_every_ = std::lround(s.control_dt_s / s.dt_s);
    build_environment(setup_.seed);
    x0_ = initial_state(*model_, setup_.initial, env_->current_n());
    set_controller(std::move(controller));
    reset_to(x0_);
  }

  // With an environment made by the caller and a start state of the boat's own: for tests and
  // studies that build the pieces themselves. Such a simulator cannot draw a new environment
  // (reset with another seed throws std::logic_error).
  BoatSimulator(M model, env::Environment environment, const State& x0, const RunSettings& run,
                std::unique_ptr<control::ControllerBase> controller)
      : model_(std::make_shared<const M>(std::move(model))), env_(std::move(environment)), given_environment_(true) {
    setup_.run = run;
    validate(setup_.run);
    check_step_limit();
    n_steps_ = std::lround(run.duration_s / run.dt_s);
    control_every_ = std::lround(run.control_dt_s / run.dt_s);
    x0_ = x0;
    set_controller(std::move(controller));
    reset_to(x0_);
  }

  void reset() override { reset_to(x0_); }
  void reset(std::uint64_t seed) override {
    if (seed != setup_.seed) build_environment(seed);
    reset_to(x0_);
  }
  void reset(std::uint64_t seed, std::span<const double> initial) override {
    if (initial.size() != kStateSize)
      throw std::invalid_argument("reset: the state has " + std::to_string(initial.size()) +
                                  " values; the boat's has " + std::to_string(kStateSize));
    const State s = core::from_values<State>(initial);
    if constexpr (requires { check_start_state(*model_, s); }) check_start_state(*model_, s);
    if (seed != setup_.seed) build_environment(seed);
    reset_to(s);
  }

  Status step() override {
    require_controller("step()");
    return advance(control_every_, nullptr);
  }
  Status step(const boat::Command& command) override { return advance(control_every_, &command); }
  void step_group(std::span<Simulator* const> group, std::span<const boat::Command* const> commands) override {
    check_group(group, commands);
    if constexpr (kGroups) {
      if (group.size() == kGroup && group[0] == this) {
        std::array<BoatSimulator*, kGroup> g{};
        bool ok = true;
        for (std::size_t i = 0; i < kGroup && ok; ++i) {
          // typeid, not dynamic_cast: the class is final, and this runs for every group of a batch step.
          ok = typeid(*group[i]) == typeid(*this);
          if (!ok) break;
          g[i] = static_cast<BoatSimulator*>(group[i]);
          ok = g[i]->model_ == model_ && g[i]->control_every_ == control_every_ && (commands[i] || g[i]->controller_);
          for (std::size_t j = 0; j < i && ok; ++j) ok = g[j] != g[i];
        }
        if (ok) {
          advance_group(g, commands);
          return;
        }
      }
    }
    Simulator::step_group(group, commands);
  }
  Status advance_to(double t_s) override {
    require_controller("advance_to()");
    const double steps = std::round((t_s - setup_.run.t0_s) / setup_.run.dt_s);
    const long target = steps >= static_cast<double>(n_steps_) ? n_steps_ + 1 : std::max(0L, static_cast<long>(steps));
    if (target > k_) advance(target - k_, nullptr);
    return status_;
  }
  Status run() override {
    require_controller("run()");
    while (status_ == Status::kRunning) advance(control_every_, nullptr);
    return status_;
  }

  double time() const override { return time_at(k_); }
  long step_index() const override { return k_; }
  double end_time() const override { return time_at(n_steps_); }
  Status status() const override { return status_; }
  const std::string& failure() const override { return failure_; }
  double failure_time() const override { return failure_time_; }

  const boat::Observation& observation() const override {
    if (obs_step_ != k_) {
      if constexpr (kObservesDeriv) {
        // Keep the derivative the observation computes: it is the next step's k1 when the
        // state, time and environment are still these (checked bit for bit there), rederived
        // there if the controller changes the command.
        obs_ = observe(*model_, time(), x_, command_, sample(), obs_deriv_);
        obs_deriv_x_ = x_;
        obs_deriv_command_ = command_;
        obs_deriv_t_ = time();
        obs_deriv_env_ = env_generation_;
      } else {
        obs_ = observe(*model_, time(), x_, command_, sample());
      }
      obs_step_ = k_;
    }
    return obs_;
  }
  std::span<const double> state() const override {
    state_buf_ = core::to_array(x_);
    return state_buf_;
  }
  std::span<const boat::StateField> state_fields() const override { return detail::fields_of(*model_); }
  const boat::Command& command() const override { return command_; }
  boat::ForceBreakdown forces() const override { return force_breakdown(*model_, x_, command_, sample()); }
  const RunSettings& settings() const override { return setup_.run; }
  std::uint64_t seed() const override { return setup_.seed; }
  const std::string& boat_kind() const override { return setup_.boat_kind; }

  void set_controller(std::unique_ptr<control::ControllerBase> controller) override {
    controller_ = std::move(controller);
    initial_memory_.assign(controller_ ? controller_->memory_size() : 0, std::byte{0});
    if (controller_ && !initial_memory_.empty()) controller_->save_memory(initial_memory_.data());
  }
  bool has_controller() const override { return controller_ != nullptr; }

  void add_observer(Observer& o, double period_s) override {
    const double period = period_s > 0.0 ? period_s : setup_.run.record_dt_s;
    const double n = period / setup_.run.dt_s;
    if (std::abs(n - std::round(n)) > 1e-9 * n || std::round(n) < 1)
      throw std::invalid_argument("add_observer: the period " + std::to_string(period) +
                                  " s is not a whole multiple of dt = " + std::to_string(setup_.run.dt_s) + " s");
    observers_.push_back({&o, std::lround(n), -1});
  }
  void remove_observer(Observer& o) override {
    std::erase_if(observers_, [&](const ObserverSlot& s) { return s.observer == &o; });
  }

  Snapshot snapshot() const override {
    Snapshot s;
    s.step = k_;
    const auto a = core::to_array(x_);
    s.state.assign(a.begin(), a.end());
    s.command = command_;
    s.phase_done_step = phase_done_;
    s.controller.resize(controller_ ? controller_->memory_size() : 0);
    if (!s.controller.empty()) controller_->save_memory(s.controller.data());
    s.seed = setup_.seed;
    s.status = status_;
    s.failure_time_s = failure_time_;
    s.failure = failure_;
    return s;
  }
  void restore(const Snapshot& s) override {
    if (s.state.size() != kStateSize || s.controller.size() != (controller_ ? controller_->memory_size() : 0))
      throw std::invalid_argument("restore: the snapshot is of another boat or controller than this " +
                                  setup_.boat_kind + " simulator's");
    if (s.seed != setup_.seed) build_environment(s.seed);
    x_ = core::from_values<State>(s.state);
    k_ = s.step;
    command_ = s.command;
    phase_done_ = s.phase_done_step;
    if (!s.controller.empty()) controller_->load_memory(s.controller.data());
    status_ = s.status;
    failure_time_ = s.failure_time_s;
    failure_ = s.failure;
    obs_step_ = -1;
    for (auto& o : observers_) o.last_step = -1;
  }

  const M& model() const { return *model_; }
  const std::shared_ptr<const M>& shared_model() const { return model_; }
  const env::Environment& environment() const { return *env_; }

 private:
  struct ObserverSlot {
    Observer* observer;
    long every;      // notified when k % every == 0
    long last_step;  // the last k it saw
  };

  double time_at(long k) const { return setup_.run.t0_s + static_cast<double>(k) * setup_.run.dt_s; }  // never t += dt
  env::EnvSample sample() const { return env_->sample(time(), wind_height(*model_, x_)); }

  void build_environment(std::uint64_t seed) {
    if (given_environment_)
      throw std::logic_error("this simulator was given its environment: it cannot draw one for another seed");
    setup_.seed = seed;
    env_.emplace(setup_.wind, setup_.current, setup_.run.t0_s + setup_.run.duration_s, wind_heights(*model_), seed);
    ++env_generation_;
  }

  // Boats that know their fastest mode refuse a step RK4 cannot integrate stably.
  void check_step_limit() const {
    if constexpr (requires { max_stable_step(*model_); }) boat::check_step(max_stable_step(*model_), setup_.run.dt_s);
  }

  void require_controller(const char* what) const {
    if (!controller_) throw std::logic_error(std::string(what) + " needs a controller: give a command with step(command)");
  }

  void reset_to(const State& x) {
    x_ = x;
    k_ = 0;
    command_ = {};
    phase_done_ = -1;
    obs_step_ = -1;
    status_ = Status::kRunning;
    failure_.clear();
    failure_time_ = 0.0;
    if (controller_ && !initial_memory_.empty()) controller_->load_memory(initial_memory_.data());
    for (auto& o : observers_) o.last_step = -1;
    start_checked_ = false;
  }

  // The start is checked when the run first steps, so that observers added after construction
  // or reset see a start that fails.
  void check_start() {
    start_checked_ = true;
    if (!core::all_finite(x_)) {
      fail(setup_.run.t0_s, "the initial state is not finite");
    } else if (auto why = check(*model_, x_); !why.empty()) {
      fail(setup_.run.t0_s, "initial state: " + why);
      keep_last();
    }
  }

  // Up to `steps` integration steps (each preceded by the control and observers due at its
  // start), the first under `external` when given. Reaching the run's end leaves the last step's
  // control and observers for the next call, which runs them and finishes.
  Status advance(long steps, const boat::Command* external) {
    if (!start_checked_ && k_ == 0) check_start();
    for (long i = 0; i < steps && status_ == Status::kRunning; ++i)
      if (phase_then_running(i == 0 ? external : nullptr, external == nullptr)) integrate();
    return status_;
  }

  // advance(control_every_, commands[i]) on each boat of g (one model and control period), each
  // integration step of the group taken together while all of them run.
  static void advance_group(const std::array<BoatSimulator*, kGroup>& g, std::span<const boat::Command* const> commands) {
    for (BoatSimulator* b : g)
      if (!b->start_checked_ && b->k_ == 0) b->check_start();
    for (long i = 0; i < g[0]->control_every_; ++i) {
      std::array<bool, kGroup> runs{};
      std::size_t running = 0;
      for (std::size_t j = 0; j < kGroup; ++j) {
        runs[j] = g[j]->status_ == Status::kRunning &&
                  g[j]->phase_then_running(i == 0 ? commands[j] : nullptr, commands[j] == nullptr);
        running += runs[j];
      }
      if (running == kGroup) {
        integrate_group(g);
      } else {
        if (running == 0) break;
        for (std::size_t j = 0; j < kGroup; ++j)
          if (runs[j]) g[j]->integrate();
      }
    }
  }

  // The control and observers due at step k, then whether an integration step follows (false:
  // the run has reached its end and is now finished).
  bool phase_then_running(const boat::Command* external, bool builtin_control) {
    phase(external, builtin_control);
    if (k_ < n_steps_) return true;
    status_ = Status::kFinished;
    return false;
  }

  // The control and observers due at step k, once per step.
  void phase(const boat::Command* external, bool builtin_control) {
    if (phase_done_ == k_) {
      if (external) command_ = *external;
      return;
    }
    const bool last = k_ == n_steps_;
    const bool control = builtin_control && controller_ && k_ % control_every_ == 0;
    bool notify = false;
    for (const auto& o : observers_) notify = notify || last || k_ % o.every == 0;
    // With the command in force until now; not for a controller that ignores it (it then sees
    // the last observation made).
    if ((control && controller_->reads_observation()) || notify || last) observation();
    if (control) command_ = controller_->update(obs_, setup_.run.control_dt_s);
    if (external) command_ = *external;
    if (notify) notify_observers(last, false);
    phase_done_ = k_;
  }

  void notify_observers(bool all, bool unseen_only) {
    bool forces_ready = false;
    state_buf_ = core::to_array(x_);
    for (auto& o : observers_) {
      if (o.last_step == k_ || (!all && !unseen_only && k_ % o.every != 0)) continue;
      const boat::ForceBreakdown* f = nullptr;
      if (o.observer->needs_forces()) {
        if (!forces_ready) forces_buf_ = forces();
        forces_ready = true;
        f = &forces_buf_;
      }
      o.observer->on_step({time(), state_buf_, state_fields(), obs_, command_, f});
      o.last_step = k_;
    }
  }

  void integrate() {
    const double t = time(), dt = setup_.run.dt_s;
    const auto rhs = [&](double ts, const State& s) { return deriv(*model_, s, command_, *env_, ts); };
    if constexpr (kObservesDeriv) {
      if (reusable_k1()) {
        accept(rk4_step_from(rhs, t, x_, dt, obs_deriv_.d));
        return;
      }
    }
    accept(rk4_step(rhs, t, x_, dt));
  }

  // integrate() on each boat of g (one model), their RK4 stages interleaved.
  static void integrate_group(const std::array<BoatSimulator*, kGroup>& g) {
    const M& m = *g[0]->model_;
    std::array<boat::Command, kGroup> c;
    std::array<double, kGroup> t, dt;
    std::array<State, kGroup> x;
    for (std::size_t j = 0; j < kGroup; ++j) {
      c[j] = g[j]->command_;
      t[j] = g[j]->time();
      dt[j] = g[j]->setup_.run.dt_s;
      x[j] = g[j]->x_;
    }
    const auto rhs = [&](const std::array<double, kGroup>& ts, const std::array<State, kGroup>& s) {
      // deriv(model, s, command, environment, t) of each boat, the group's way
      std::array<env::EnvSample, kGroup> e;
      for (std::size_t j = 0; j < kGroup; ++j) e[j] = g[j]->env_->sample(ts[j], wind_height(m, s[j]));
      return deriv_group(m, s, c, e);
    };
    const auto next = rk4_steps(rhs, t, x, dt);
    for (std::size_t j = 0; j < kGroup; ++j) g[j]->accept(next[j]);
  }

  // The integration step to `next`, unless it is not sound: then the run fails where it was.
  void accept(const State& next) {
    const double t = time(), dt = setup_.run.dt_s;
    if (!core::all_finite(next)) {
      fail(t + dt, "the state became NaN or infinite (numerical divergence; try a smaller dt_s)");
      keep_last();
    } else if (auto why = check(*model_, next); !why.empty()) {
      fail(t + dt, why);
      keep_last();
    } else {
      x_ = next;
      ++k_;
    }
  }

  void fail(double t, std::string why) {
    status_ = Status::kFailed;
    failure_time_ = t;
    failure_ = std::move(why);
  }

  // Whether obs_deriv_.d is f(t, x_) under command_ (then it is RK4's k1, saving a derivative):
  // kept at this very state, time and environment, and rederived by the model when the command
  // has changed since.
  bool reusable_k1() {
    if constexpr (kObservesDeriv) {
      if (obs_deriv_env_ != env_generation_ || std::bit_cast<std::uint64_t>(obs_deriv_t_) != std::bit_cast<std::uint64_t>(time()) ||
          std::memcmp(&obs_deriv_x_, &x_, sizeof x_) != 0)
        return false;
      if (std::memcmp(&obs_deriv_command_, &command_, sizeof command_) != 0) {
        rederive_for_command(*model_, x_, command_, obs_deriv_);
        obs_deriv_command_ = command_;
      }
      return true;
    }
    return false;
  }

  // The last sound state, shown to every observer that has not seen it, with the command in force.
  void keep_last() {
    obs_ = observe(*model_, time(), x_, command_, sample());
    obs_step_ = k_;
    notify_observers(true, true);
  }

  // Shared by the boats of a batch (sim/batch_simulator.hpp): one copy of the parameters and
  // tables in the caches for N boats.
  std::shared_ptr<const M> model_;
  SimulatorSetup setup_;
  std::optional<env::Environment> env_;
  bool given_environment_ = false;
  long n_steps_ = 0, control_every_ = 1;
  State x0_{}, x_{};
  long k_ = 0;
  boat::Command command_;
  long phase_done_ = -1;
  bool start_checked_ = false;
  Status status_ = Status::kRunning;
  std::string failure_;
  double failure_time_ = 0.0;
  std::unique_ptr<control::ControllerBase> controller_;
  std::vector<std::byte> initial_memory_;
  std::vector<ObserverSlot> observers_;
  mutable boat::Observation obs_;
  mutable long obs_step_ = -1;
  // Models whose observe() can hand back the derivative it computes (for the acceleration), kept
  // with what rederives it under another command.
  using KeptDerivative = typename detail::KeptDerivative<M>::type;
  static constexpr bool kObservesDeriv =
      requires(const M& m, const State& x, const boat::Command& c, const env::EnvSample& e, KeptDerivative& k) {
        observe(m, 0.0, x, c, e, k);
        rederive_for_command(m, x, c, k);
        { k.d } -> std::same_as<State&>;
      };
  mutable KeptDerivative obs_deriv_{};
  mutable State obs_deriv_x_{};
  mutable boat::Command obs_deriv_command_{};
  mutable double obs_deriv_t_ = 0.0;
  mutable long obs_deriv_env_ = -1;
  // Models with a group derivative step kGroup boats at a time (step_group). integrate_group
  // does not reuse an observation's k1, so a model that hands one back steps alone.
  static constexpr bool kGroups =
      !kObservesDeriv && requires(const M& m, const std::array<State, kGroup>& s,
                                  const std::array<boat::Command, kGroup>& c, const std::array<env::EnvSample, kGroup>& e) {
        { deriv_group(m, s, c, e) } -> std::same_as<std::array<State, kGroup>>;
      };
  long env_generation_ = 0;
  mutable core::AsArray<State> state_buf_{};
  boat::ForceBreakdown forces_buf_;
};

}  // namespace leeway::sim
