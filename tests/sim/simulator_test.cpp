// The stepping simulator (sim/simulator.hpp) on the built-in boats and scenarios: step(command)
// reproduces `leeway run` to the byte, snapshot/restore replays a run to the byte, stepping
// allocates nothing, reset(seed) draws the same or another environment, the forces part by part
// add up to what the mass matrix accelerates, and the time grid, the end and failures behave as
// the header says.

#include "leeway/sim/simulator.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/state_vector.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/sim/boat_simulator.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/registry.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/scenario.hpp"

// ---------------------------------------------------------------------------------------------
// Every allocation through operator new, counted while a window is open. All forms are replaced
// (plain, array, aligned, nothrow), so no allocation through new can slip past the count.

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* counted_new(std::size_t n, std::align_val_t al) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(al);
  const std::size_t size = ((n ? n : 1) + a - 1) / a * a;  // aligned_alloc wants a multiple of a
  if (void* p = std::aligned_alloc(a, size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, std::align_val_t a) { return counted_new(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new(n, a); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted_new(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted_new(n); } catch (...) { return nullptr; }
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try { return counted_new(n, a); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try { return counted_new(n, a); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace leeway {
namespace {

// Opens the counting window for its lifetime; count() is what was allocated in it so far.
class AllocationWindow {
 public:
  AllocationWindow() {
    g_allocations.store(0);
    g_counting.store(true);
  }
  ~AllocationWindow() { g_counting.store(false); }
  long count() const { return g_allocations.load(); }
};

// ---------------------------------------------------------------------------------------------
// Helpers.

std::string csv(const sim::Recording& rec) {
  std::ostringstream out;
  io::write_trajectory_csv(out, rec);
  return out.str();
}

// trajectory.csv rounds (3-5 decimals): the rows are also compared to the bit, every double of
// every observation and command (Record is doubles only, without padding).
::testing::AssertionResult same_bits(const sim::Recording& a, const sim::Recording& b) {
  static_assert(sizeof(sim::Record) == sizeof(boat::Observation) + sizeof(boat::Command));
  if (a.rows.size() != b.rows.size())
    return ::testing::AssertionFailure() << a.rows.size() << " rows against " << b.rows.size();
  for (std::size_t i = 0; i < a.rows.size(); ++i)
    if (std::memcmp(&a.rows[i], &b.rows[i], sizeof(sim::Record)) != 0)
      return ::testing::AssertionFailure() << "row " << i << " (t = " << a.rows[i].obs.t_s << " s against "
                                           << b.rows[i].obs.t_s << " s) differs";
  return ::testing::AssertionSuccess();
}

// The built-in controller of a scenario, as the registry builds it, with every command it gives
// kept in `commands` and the time of each in `times`.
class CapturingController final : public control::ControllerBase {
 public:
  CapturingController(std::unique_ptr<control::ControllerBase> inner, std::vector<boat::Command>& commands,
                      std::vector<double>& times)
      : inner_(std::move(inner)), commands_(commands), times_(times) {}
  boat::Command update(const boat::Observation& obs, double dt_s) override {
    const boat::Command c = inner_->update(obs, dt_s);
    commands_.push_back(c);
    times_.push_back(obs.t_s);
    return c;
  }
  std::size_t memory_size() const override { return inner_->memory_size(); }
  void save_memory(std::byte* out) const override { inner_->save_memory(out); }
  void load_memory(const std::byte* in) override { inner_->load_memory(in); }

 private:
  std::unique_ptr<control::ControllerBase> inner_;
  std::vector<boat::Command>& commands_;
  std::vector<double>& times_;
};

// An observer that allocates nothing: it folds what it is shown into a sum.
class SummingObserver final : public sim::Observer {
 public:
  explicit SummingObserver(bool wants_forces) : wants_forces_(wants_forces) {}
  void on_step(const sim::StepView& s) override {
    sum_ += s.t_s + s.state[0] + s.observation.north_m + s.command.rudder_rad;
    if (s.forces) {
      sum_ += s.forces->total(0);
      ++with_forces_;
    }
    ++calls_;
  }
  bool needs_forces() const override { return wants_forces_; }
  long calls() const { return calls_; }
  long with_forces() const { return with_forces_; }
  double sum() const { return sum_; }

 private:
  bool wants_forces_;
  double sum_ = 0.0;
  long calls_ = 0, with_forces_ = 0;
};

// A recording of `sim` from where it is to its end, at the scenario's record period.
sim::Recording run_recorded(sim::Simulator& sim) {
  sim::Recorder rec;
  sim.add_observer(rec);
  sim.run();
  sim.remove_observer(rec);
  return rec.take();
}

template <class State>
State state_of(const sim::Simulator& sim) {
  const auto span = sim.state();
  core::AsArray<State> a{};
  EXPECT_EQ(span.size(), a.size());
  std::copy(span.begin(), span.end(), a.begin());
  return core::from_array<State>(a);
}

// ---------------------------------------------------------------------------------------------
// Must show 1: step(command) reproduces `leeway run`'s trajectory.csv.

TEST(Simulator, StepWithTheBuiltInControllersCommandsReproducesLeewayRunByteForByte) {
  const sim::Scenario sc = io::load_scenario("course_control");  // 200 s, control every 0.01 s
  ASSERT_EQ(sc.controller.kind, "course_control");

  // A: the built-in controller, wrapped so that every command it gives is kept.
  std::vector<boat::Command> commands;
  std::vector<double> times;
  auto a = sim::make_simulator(sc);
  a->set_controller(std::make_unique<CapturingController>(
      sim::registry().controller(sc.controller.kind)->make(sc.controller), commands, times));
  sim::Recorder rec_a;
  a->add_observer(rec_a, sc.run.record_dt_s);
  ASSERT_EQ(a->run(), sim::Status::kFinished) << a->failure();

  // One command per control instant t = k control_dt, k = 0..N, the last at the end time.
  const long n_control = std::lround(sc.run.duration_s / sc.run.control_dt_s) + 1;
  ASSERT_EQ(static_cast<long>(commands.size()), n_control);
  EXPECT_EQ(times.front(), sc.run.t0_s);
  EXPECT_EQ(times.back(), a->end_time());

  // B: no built-in controller, stepped with those commands in order.
  auto b = sim::make_simulator(sc);
  b->set_controller(nullptr);
  ASSERT_FALSE(b->has_controller());
  sim::Recorder rec_b;
  b->add_observer(rec_b, sc.run.record_dt_s);
  for (std::size_t i = 0; i < commands.size(); ++i) {
    ASSERT_EQ(b->status(), sim::Status::kRunning) << "before command " << i;
    ASSERT_EQ(b->time(), times[i]) << "command " << i << " is given at another time than the controller's";
    b->step(commands[i]);
  }
  EXPECT_EQ(b->status(), sim::Status::kFinished);
  EXPECT_EQ(b->time(), b->end_time());

  // What `leeway run` writes: run_scenario's recording.
  const sim::ScenarioResult ref = sim::run_scenario(sc);
  ASSERT_FALSE(ref.failed) << ref.failure;
  ASSERT_EQ(ref.recording.rows.size(), static_cast<std::size_t>(std::lround(sc.run.duration_s / sc.run.record_dt_s)) + 1);

  const std::string csv_a = csv(rec_a.recording()), csv_b = csv(rec_b.recording()), csv_ref = csv(ref.recording);
  EXPECT_EQ(csv_a, csv_ref);
  EXPECT_EQ(csv_b, csv_ref);
  EXPECT_TRUE(same_bits(rec_a.recording(), ref.recording));
  EXPECT_TRUE(same_bits(rec_b.recording(), ref.recording));
  // The commands were not all alike: replaying them is a real test of the hold.
  EXPECT_NE(commands[10].rudder_rad, commands[5000].rudder_rad);
}

// ---------------------------------------------------------------------------------------------
// Snapshot, run to the end, restore, run again: the same bytes.

// `memory_matters`: the controller's memory at 100 s changes the rest of the run (checked by
// restoring the snapshot with the memory zeroed), so the replay proves it is restored.
void expect_snapshot_replays(const std::string& scenario, const std::vector<std::string>& overrides,
                             bool memory_matters) {
  SCOPED_TRACE(scenario);
  const sim::Scenario sc = io::load_scenario(scenario, overrides);
  auto sim = sim::make_simulator(sc);
  ASSERT_EQ(sim->advance_to(100.0), sim::Status::kRunning) << sim->failure();
  ASSERT_EQ(sim->step_index(), std::lround(100.0 / sc.run.dt_s));
  const sim::Snapshot snap = sim->snapshot();
  if (sc.controller.kind == "position_keeping") {
    EXPECT_FALSE(snap.controller.empty());  // it has memory
  }

  const sim::Recording a = run_recorded(*sim);
  ASSERT_EQ(sim->status(), sim::Status::kFinished) << sim->failure();
  sim->restore(snap);
  EXPECT_EQ(sim->step_index(), snap.step);
  EXPECT_EQ(sim->status(), sim::Status::kRunning);
  EXPECT_TRUE(std::equal(sim->state().begin(), sim->state().end(), snap.state.begin(), snap.state.end()));
  const sim::Recording b = run_recorded(*sim);

  ASSERT_FALSE(a.rows.empty());
  EXPECT_EQ(a.rows.front().obs.t_s, sim->settings().t0_s + snap.step * sim->settings().dt_s);
  EXPECT_EQ(a.rows.back().obs.t_s, sim->end_time());
  EXPECT_EQ(csv(a), csv(b));
  EXPECT_TRUE(same_bits(a, b));

  // The snapshot holds all that decides the rest: a fresh simulator of the scenario restored
  // from it continues the same way, and so did the run that never stopped at 100 s.
  auto fresh = sim::make_simulator(sc);
  fresh->restore(snap);
  EXPECT_TRUE(same_bits(run_recorded(*fresh), a));
  const sim::ScenarioResult straight = sim::run_scenario(sc);
  sim::Recording tail;
  for (const auto& row : straight.recording.rows)
    if (row.obs.t_s >= a.rows.front().obs.t_s) tail.rows.push_back(row);
  EXPECT_EQ(csv(tail), csv(a));
  EXPECT_TRUE(same_bits(tail, a));

  if (memory_matters) {
    ASSERT_FALSE(snap.controller.empty());
    sim::Snapshot forgetful = snap;
    std::fill(forgetful.controller.begin(), forgetful.controller.end(), std::byte{0});
    auto other = sim::make_simulator(sc);
    other->restore(forgetful);
    EXPECT_NE(csv(run_recorded(*other)), csv(a));
  }
}

TEST(Simulator, SnapshotRestoreReplaysTheSecondHalfToTheByteCourseControl) {
  expect_snapshot_replays("course_control", {}, true);  // memory: the filtered drift correction
}

// Paper 2's strategy remembers the tack, its branch and the 5 s mean wind direction. In the
// scenario's steady wind all of it is re-derived at the next update once the boat keeps its
// point, so the same run is also made with a swinging wind, where the filter's memory counts.
TEST(Simulator, SnapshotRestoreReplaysTheSecondHalfToTheByteThreeDofPositionKeeping) {
  expect_snapshot_replays("position_keeping", {}, false);
  expect_snapshot_replays("position_keeping", {"wind.from_amplitude_deg=30", "wind.from_frequency_hz=0.05"}, true);
}

TEST(Simulator, RestoreRefusesASnapshotOfAnotherBoat) {
  auto four = sim::make_simulator(io::load_scenario("course_control", {"run.duration_s=1"}));
  auto three = sim::make_simulator(io::load_scenario("position_keeping", {"run.duration_s=1"}));
  EXPECT_THROW(four->restore(three->snapshot()), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Stepping allocates nothing.

TEST(Simulator, TheAllocationCounterSeesAllocations) {
  // Without this, a counter that never counts would pass the tests below.
  void* (*volatile allocate)(std::size_t) = &::operator new;
  AllocationWindow w;
  void* p = allocate(64);
  const long n = w.count();
  ::operator delete(p);
  EXPECT_EQ(n, 1);
}

void expect_steps_allocate_nothing(const std::string& scenario, bool external_command) {
  SCOPED_TRACE(scenario + (external_command ? ", step(command)" : ", step()"));
  const sim::Scenario sc = io::load_scenario(scenario);
  for (int observers = 0; observers < 3; ++observers) {
    SCOPED_TRACE(observers == 0 ? "no observer" : observers == 1 ? "an observer without forces" : "an observer with forces");
    auto sim = sim::make_simulator(sc);
    if (external_command) sim->set_controller(nullptr);
    SummingObserver obs(observers == 2);
    if (observers > 0) sim->add_observer(obs, sc.run.record_dt_s);
    const boat::Command command{0.05, 0.3};
    const auto step = [&] { return external_command ? sim->step(command) : sim->step(); };
    step();  // warm up (the start check, first observation)
    long allocations = 0;
    {
      AllocationWindow w;
      for (int i = 0; i < 1000; ++i) step();
      allocations = w.count();
    }
    EXPECT_EQ(allocations, 0);
    ASSERT_EQ(sim->status(), sim::Status::kRunning) << sim->failure();
    EXPECT_EQ(sim->step_index(), 1001 * std::lround(sc.run.control_dt_s / sc.run.dt_s));
    if (observers > 0) {
      EXPECT_GE(obs.calls(), 100);  // 10 s at 0.1 s: the observer was really called
      EXPECT_EQ(obs.with_forces(), observers == 2 ? obs.calls() : 0);
      EXPECT_TRUE(std::isfinite(obs.sum()));
    }
  }
}

TEST(Simulator, StepAllocatesNothingFourDof) { expect_steps_allocate_nothing("course_control", false); }
TEST(Simulator, StepWithCommandAllocatesNothingFourDof) { expect_steps_allocate_nothing("course_control", true); }
TEST(Simulator, StepAllocatesNothingThreeDof) { expect_steps_allocate_nothing("position_keeping", false); }
TEST(Simulator, StepWithCommandAllocatesNothingThreeDof) { expect_steps_allocate_nothing("position_keeping", true); }

// ---------------------------------------------------------------------------------------------
// reset(seed) and reset(seed, state).

TEST(Simulator, ResetWithTheSameSeedRepeatsTheRunAndAnotherSeedChangesTheGusts) {
  const sim::Scenario sc = io::load_scenario("course_control", {"run.duration_s=60"});  // NORSOK gusts, seed 1
  ASSERT_EQ(sc.seed, 1u);
  auto sim = sim::make_simulator(sc);
  const std::string first = csv(run_recorded(*sim));

  sim->reset(1);
  EXPECT_EQ(sim->time(), sim->settings().t0_s);
  EXPECT_EQ(sim->status(), sim::Status::kRunning);
  EXPECT_EQ(csv(run_recorded(*sim)), first);

  sim->reset(2);
  EXPECT_EQ(sim->seed(), 2u);
  const sim::Recording two = run_recorded(*sim);
  EXPECT_NE(csv(two), first);
  // The difference is the wind's: the true wind differs from the start, and the seed-2 run is
  // what a simulator made with run.seed = 2 gives.
  auto seeded = sim::make_simulator(io::load_scenario("course_control", {"run.duration_s=60", "run.seed=2"}));
  EXPECT_EQ(csv(run_recorded(*seeded)), csv(two));

  sim->reset(2);
  EXPECT_EQ(csv(run_recorded(*sim)), csv(two));
  sim->reset(1);
  EXPECT_EQ(csv(run_recorded(*sim)), first);
  sim->reset();  // keeps seed 1
  EXPECT_EQ(csv(run_recorded(*sim)), first);
}

// A state given whole may not put an actuator where it never goes: refused, naming the field and
// the boat's limit, and the simulator is left as it was.
TEST(Simulator, ResetWithAStateRefusesARudderOrBoomBeyondItsLimit) {
  auto sim = sim::make_simulator(io::load_scenario("course_control", {"run.duration_s=20"}));
  //                                 x    y    phi  psi  u    v    p    r    sigma lambda
  const std::vector<double> rudder{0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 10.0, 0.0};
  const std::vector<double> boom{0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -2.0};
  const std::vector<double> before(sim->state().begin(), sim->state().end());
  for (const auto* s : {&rudder, &boom}) {
    try {
      sim->reset(1, *s);
      FAIL() << "accepted";
    } catch (const core::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(s == &rudder ? "rudder_rad = 10 rad" : "sail_rad = -2 rad"), std::string::npos) << m;
      EXPECT_NE(m.find(s == &rudder ? "[-35, 35] deg (boat.sigma_sat_deg)" : "[-110, 110] deg (boat.lambda_sat_deg)"),
                std::string::npos)
          << m;
    }
  }
  EXPECT_TRUE(std::equal(sim->state().begin(), sim->state().end(), before.begin(), before.end()));
}

TEST(Simulator, ResetWithAStateStartsThereAtTimeZero) {
  const sim::Scenario sc = io::load_scenario("course_control", {"run.duration_s=20"});
  auto sim = sim::make_simulator(sc);
  sim->advance_to(5.0);
  ASSERT_EQ(sim->state_fields().size(), 10u);
  //                             x     y     phi   psi  u    v     p    r     sigma lambda
  const std::vector<double> start{12.0, -3.0, 0.05, 0.3, 2.0, -0.1, 0.0, 0.01, 0.02, 0.4};
  sim->reset(1, start);
  EXPECT_EQ(sim->time(), 0.0);
  EXPECT_EQ(sim->step_index(), 0);
  EXPECT_EQ(sim->status(), sim::Status::kRunning);
  EXPECT_TRUE(std::equal(sim->state().begin(), sim->state().end(), start.begin(), start.end()));
  EXPECT_EQ(sim->observation().north_m, 12.0);
  EXPECT_EQ(sim->observation().east_m, -3.0);
  EXPECT_EQ(sim->observation().t_s, 0.0);
  sim->step();
  EXPECT_NEAR(sim->state()[0], 12.0 + 2.0 * std::cos(0.3) * sc.run.control_dt_s, 1e-3);  // sailing on from there
  // Another seed and a state at once.
  sim->reset(3, start);
  EXPECT_EQ(sim->seed(), 3u);
  EXPECT_TRUE(std::equal(sim->state().begin(), sim->state().end(), start.begin(), start.end()));
  // A state of the wrong length is refused.
  EXPECT_THROW(sim->reset(1, std::vector<double>(6, 0.0)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Forces part by part.

bool has_part(const boat::ForceBreakdown& f, const std::string& name) {
  for (std::size_t i = 0; i < f.n_parts; ++i)
    if (name == f.part_names[i]) return true;
  return false;
}

// The parts summed in each degree of freedom against (M nu_dot)_dof. The check is relative to
// the sum of the magnitudes that meet in that row (the parts, and M's row times nu_dot): the two
// sides differ only by rounding in the parts' order of summation and in M (M^-1 total), i.e. a
// few ulps times cond(M) (about 10 for Appendix A's masses), so 1e-9 leaves a factor of 1e4 and
// a missing or doubled part (an error of order 1 in that scale) cannot pass.
TEST(Simulator, FourDofForcePartsAddUpToTheMassMatrixTimesTheAcceleration) {
  using namespace boat::wille4dof;
  const sim::Scenario sc = io::load_scenario("course_control", {"run.duration_s=60"});
  auto sim = sim::make_simulator(sc);
  const auto* bs = dynamic_cast<const sim::BoatSimulator<Model>*>(sim.get());
  ASSERT_NE(bs, nullptr);
  for (double t : {0.0, 7.5, 30.0, 59.0}) {
    SCOPED_TRACE(t);
    sim->advance_to(t);
    const boat::ForceBreakdown f = sim->forces();
    ASSERT_EQ(f.n_dof, 4u);
    for (const char* part : {"sail", "keel", "rudder", "hull_damping", "restoring"}) EXPECT_TRUE(has_part(f, part)) << part;
    const State s = state_of<State>(*sim);
    const StateDot d = deriv(bs->model(), s, sim->command(), bs->environment(), sim->time());
    const core::Vec4 nu_dot{d.u, d.v, d.p, d.r};
    const core::Vec4 M_nu_dot = bs->model().mass() * nu_dot;
    for (std::size_t dof = 0; dof < 4; ++dof) {
      double scale = (bs->model().mass().row(dof).cwiseAbs() * nu_dot.cwiseAbs())(0);
      for (std::size_t i = 0; i < f.n_parts; ++i) scale += std::abs(f.values[i][dof]);
      ASSERT_GT(scale, 0.0);
      EXPECT_NEAR(f.total(dof), M_nu_dot[dof], 1e-9 * scale) << f.dofs[dof].name;
    }
    if (t > 0) {  // under way: sail, keel and rudder each push
      for (std::size_t i = 0; i < 3; ++i) EXPECT_NE(f.values[i][1], 0.0) << f.part_names[i];
    }
  }
}

TEST(Simulator, FourDofForcesAreAllZeroAtRestInCalmAir) {
  const sim::Scenario sc = io::load_scenario(
      "course_control", {"run.duration_s=1", "wind.speed_10m_mps=0", "wind.gusts=false", "initial.surge_mps=0"});
  auto sim = sim::make_simulator(sc);
  const boat::ForceBreakdown f = sim->forces();
  ASSERT_GE(f.n_parts, 5u);
  for (std::size_t i = 0; i < f.n_parts; ++i)
    for (std::size_t d = 0; d < f.n_dof; ++d) EXPECT_EQ(f.values[i][d], 0.0) << f.part_names[i] << " " << f.dofs[d].name;
}

// Paper 2's equations 4-6 divide the same numerators by p9 and p10; the tolerance is that of the
// 4-DOF test (the sums differ only in the order of the additions).
TEST(Simulator, ThreeDofForcePartsOverTheMassAreTheAcceleration) {
  using namespace boat::melin3dof;
  const sim::Scenario sc = io::load_scenario("position_keeping", {"run.duration_s=60"});
  auto sim = sim::make_simulator(sc);
  const auto* bs = dynamic_cast<const sim::BoatSimulator<Model>*>(sim.get());
  ASSERT_NE(bs, nullptr);
  const Params& P = bs->model().params();
  for (double t : {0.0, 10.0, 30.0, 59.0}) {
    SCOPED_TRACE(t);
    sim->advance_to(t);
    const boat::ForceBreakdown f = sim->forces();
    ASSERT_EQ(f.n_dof, 3u);
    const State s = state_of<State>(*sim);
    const StateDot d = deriv(bs->model(), s, sim->command(), bs->environment(), sim->time());
    const double expected[3] = {d.v * P.p9, d.u * P.p9, d.omega * P.p10};
    const double mass[3] = {P.p9, P.p9, P.p10};
    // deriv() projects the wind with vectors, the breakdown with angles (atan2, sin, cos): at
    // rest, facing the wind, the sway parts are the rounding of a projection of the hull's wind
    // force p1 a_tw^2 onto a perpendicular axis (~1e-16 of it, either sign), so that force
    // joins the scale the tolerance is relative to.
    const double a_tw = bs->environment().sample(sim->time(), wind_height(bs->model(), s)).wind_n.norm();
    for (std::size_t dof = 0; dof < 3; ++dof) {
      double scale = std::abs(expected[dof]) + P.p1 * a_tw * a_tw;
      for (std::size_t i = 0; i < f.n_parts; ++i) scale += std::abs(f.values[i][dof]);
      EXPECT_NEAR(f.total(dof) / mass[dof], expected[dof] / mass[dof], 1e-9 * scale / mass[dof]) << f.dofs[dof].name;
    }
    if (t > 0) {
      EXPECT_NE(f.total(0), 0.0);
    }
  }
}

TEST(Simulator, ThreeDofForcesAreAllZeroAtRestInCalmAir) {
  const sim::Scenario sc = io::load_scenario("position_keeping", {"run.duration_s=1", "wind.speed_mps=0"});
  auto sim = sim::make_simulator(sc);
  const boat::ForceBreakdown f = sim->forces();
  for (std::size_t i = 0; i < f.n_parts; ++i)
    for (std::size_t d = 0; d < f.n_dof; ++d) EXPECT_EQ(f.values[i][d], 0.0) << f.part_names[i] << " " << f.dofs[d].name;
}

// ---------------------------------------------------------------------------------------------
// The time grid, the end, and what needs a controller.

TEST(Simulator, AdvanceToLandsOnTheGridAndNeverPastTheEnd) {
  const sim::Scenario sc = io::load_scenario("course_control", {"run.duration_s=20"});
  auto sim = sim::make_simulator(sc);
  EXPECT_EQ(sim->end_time(), 20.0);
  sim->advance_to(3.1449);  // 314.49 steps: rounds to 314
  EXPECT_EQ(sim->step_index(), 314);
  EXPECT_EQ(sim->time(), 314 * sc.run.dt_s);  // t0 + k dt, not a running sum
  sim->advance_to(3.1451);  // 314.51: 315
  EXPECT_EQ(sim->step_index(), 315);
  sim->advance_to(1.0);  // earlier: stays
  EXPECT_EQ(sim->step_index(), 315);
  EXPECT_EQ(sim->status(), sim::Status::kRunning);
  sim->advance_to(-5.0);
  EXPECT_EQ(sim->step_index(), 315);

  sim::Recorder rec;
  sim->add_observer(rec);
  EXPECT_EQ(sim->advance_to(1e9), sim::Status::kFinished);
  EXPECT_TRUE(sim->done());
  EXPECT_EQ(sim->step_index(), 2000);
  EXPECT_EQ(sim->time(), sim->end_time());
  ASSERT_FALSE(rec.recording().rows.empty());
  EXPECT_EQ(rec.recording().rows.back().obs.t_s, sim->end_time());  // the last step was shown
  // Nothing moves once done.
  EXPECT_EQ(sim->step(), sim::Status::kFinished);
  EXPECT_EQ(sim->step(boat::Command{}), sim::Status::kFinished);
  EXPECT_EQ(sim->step_index(), 2000);
}

TEST(Simulator, AdvanceToTheEndTimeFinishes) {
  auto sim = sim::make_simulator(io::load_scenario("course_control", {"run.duration_s=5"}));
  EXPECT_EQ(sim->advance_to(sim->end_time()), sim::Status::kFinished);
  EXPECT_EQ(sim->time(), sim->end_time());
}

TEST(Simulator, StepIsOneControlPeriodAndRunReachesTheEnd) {
  const sim::Scenario sc = io::load_scenario("course_control", {"run.duration_s=5", "run.control_dt_s=0.1"});
  auto sim = sim::make_simulator(sc);
  sim->step();
  EXPECT_EQ(sim->step_index(), 10);
  sim->step(boat::Command{0.1, 0.2});
  EXPECT_EQ(sim->step_index(), 20);
  EXPECT_EQ(sim->command().rudder_rad, 0.1);
  EXPECT_FALSE(sim->done());
  EXPECT_EQ(sim->run(), sim::Status::kFinished);
  EXPECT_TRUE(sim->done());
  EXPECT_EQ(sim->time(), sim->end_time());
  EXPECT_TRUE(sim->failure().empty());
}

TEST(Simulator, WithoutAControllerOnlyStepWithACommandWorks) {
  auto sim = sim::make_simulator(io::load_scenario("course_control", {"run.duration_s=5"}));
  ASSERT_TRUE(sim->has_controller());
  sim->set_controller(nullptr);
  EXPECT_FALSE(sim->has_controller());
  EXPECT_THROW(sim->step(), std::logic_error);
  EXPECT_THROW(sim->advance_to(1.0), std::logic_error);
  EXPECT_THROW(sim->run(), std::logic_error);
  EXPECT_EQ(sim->step_index(), 0);
  EXPECT_EQ(sim->step(boat::Command{0.0, 0.3}), sim::Status::kRunning);
  EXPECT_EQ(sim->step_index(), 1);
}

TEST(Simulator, ACapsizeFailsTheRunSayingWhenAndWhyWithTheRecordingUpToIt) {
  // A real capsize: heeled 70 deg in a 40 m/s wind, the boat goes over in about 2 s.
  const sim::Scenario sc = io::load_scenario(
      "close_hauled_pd", {"wind.speed_10m_mps=40", "initial.roll_deg=70", "run.duration_s=60", "run.metrics_from_s=0"});
  auto sim = sim::make_simulator(sc);
  sim::Recorder rec;
  sim->add_observer(rec);
  EXPECT_EQ(sim->run(), sim::Status::kFailed);
  EXPECT_TRUE(sim->done());
  EXPECT_NE(sim->failure().find("capsized"), std::string::npos) << sim->failure();
  EXPECT_GT(sim->failure_time(), 0.0);
  EXPECT_LT(sim->failure_time(), sim->end_time());
  ASSERT_FALSE(rec.recording().rows.empty());
  EXPECT_LE(rec.recording().rows.back().obs.t_s, sim->failure_time());
  // The last row is the last sound state, where the simulator stopped.
  EXPECT_EQ(rec.recording().rows.back().obs.t_s, sim->time());
  EXPECT_DOUBLE_EQ(sim->time() + sc.run.dt_s, sim->failure_time());
  // A failed run stays failed.
  EXPECT_EQ(sim->step(), sim::Status::kFailed);
  // run_scenario reports the same.
  const sim::ScenarioResult r = sim::run_scenario(sc);
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.failure, sim->failure());
  EXPECT_EQ(r.failure_time_s, sim->failure_time());
}

}  // namespace
}  // namespace leeway
