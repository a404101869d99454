// Reading a run's forces from an observer: the simulator shows an Observer every step it asks
// for, with the forces part by part (sail, keel, rudder, hull damping, restoring, Coriolis) in
// the body frame, each signed as it enters M nu_dot = sum of parts. This one averages them over
// the second half of the built-in "course_control" run, once the boat has settled to its speed.
//
// Check: at a steady speed the surge parts cancel on average. Exactly, the surge row of eq 3 is
// (m - X_udot) du/dt = sum of parts, so over the window T their mean sum is (m - X_udot) du / T,
// du the net change of surge speed; the program prints both. The check asks for |mean sum| < 5 %
// of the mean sail drive: here 5 % of ~140 N is 7 N, which the 1760 kg surge mass needs a net
// du of 0.4 m/s over T = 100 s to reach, about the whole range the gusts give u in this run
// (2.11..2.57 m/s), so a boat at a steady speed passes; a part left out (the smallest, the
// rudder's -12 N, is 8 %) or a sign flipped fails.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>

#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/observer.hpp"
#include "leeway/sim/scenario.hpp"
#include "leeway/sim/simulator.hpp"

namespace {

using leeway::boat::ForceBreakdown;

// The mean of every part in every degree of freedom over the steps at or after `from_s`.
class MeanForces final : public leeway::sim::Observer {
 public:
  explicit MeanForces(double from_s) : from_s_(from_s) {}

  void on_step(const leeway::sim::StepView& step) override {
    if (step.t_s < from_s_ || step.forces == nullptr) return;
    const ForceBreakdown& f = *step.forces;
    if (n_ == 0) layout_ = f;  // names and units
    for (std::size_t i = 0; i < f.n_parts; ++i)
      for (std::size_t d = 0; d < f.n_dof; ++d) sum_[i][d] += f.values[i][d];
    ++n_;
  }
  bool needs_forces() const override { return true; }

  std::size_t samples() const { return n_; }
  const ForceBreakdown& layout() const { return layout_; }
  double mean(std::size_t part, std::size_t dof) const { return sum_[part][dof] / static_cast<double>(n_); }
  // The mean of the part called `name` in `dof` (0 when there is no such part).
  double mean(const char* name, std::size_t dof) const {
    for (std::size_t i = 0; i < layout_.n_parts; ++i)
      if (std::strcmp(layout_.part_names[i], name) == 0) return mean(i, dof);
    return 0.0;
  }
  double mean_total(std::size_t dof) const {
    double s = 0.0;
    for (std::size_t i = 0; i < layout_.n_parts; ++i) s += mean(i, dof);
    return s;
  }

 private:
  double from_s_;
  std::size_t n_ = 0;
  ForceBreakdown layout_;
  std::array<std::array<double, ForceBreakdown::kMaxDof>, ForceBreakdown::kMaxParts> sum_{};
};

}  // namespace

int main() {
  const leeway::sim::Scenario scenario = leeway::io::load_scenario("course_control");
  auto sim = leeway::sim::make_simulator(scenario);
  const double from_s = 0.5 * sim->end_time();
  MeanForces means(from_s);
  sim->add_observer(means, sim->settings().dt_s);  // every integration step
  sim->advance_to(from_s);
  const double u_from = sim->observation().surge_mps;
  sim->run();
  if (sim->status() == leeway::sim::Status::kFailed) {
    std::printf("FAIL: the run failed at t = %.2f s: %s\n", sim->failure_time(), sim->failure().c_str());
    return 1;
  }

  const ForceBreakdown& f = means.layout();
  constexpr std::size_t kSurge = 0, kSway = 1;
  std::printf("mean forces over t = %.0f..%.0f s (%zu steps), body frame\n", from_s, sim->end_time(),
              means.samples());
  std::printf("%-22s", "part");
  for (std::size_t d = 0; d < f.n_dof; ++d) {
    char head[32];
    std::snprintf(head, sizeof head, "%s_%s", f.dofs[d].name, f.dofs[d].unit);
    std::printf(" %12s", head);
  }
  std::printf("\n");
  for (std::size_t i = 0; i <= f.n_parts; ++i) {
    std::printf("%-22s", i < f.n_parts ? f.part_names[i] : "sum");
    for (std::size_t d = 0; d < f.n_dof; ++d)
      std::printf(" %12.1f", i < f.n_parts ? means.mean(i, d) : means.mean_total(d));
    std::printf("\n");
  }

  const double drive = means.mean("sail", kSurge);
  const double keel_side = means.mean("keel", kSway);
  const double residual = means.mean_total(kSurge);
  const auto& boat = scenario.boat.get<leeway::boat::wille4dof::Params>();
  const double du = sim->observation().surge_mps - u_from;
  const double newton = (boat.m - boat.X_udot) * du / (sim->end_time() - from_s);
  std::printf("mean sail drive (surge) %.1f N, mean keel side force (sway) %.1f N\n", drive, keel_side);
  std::printf("mean surge sum %.2f N = %.2f %% of the drive; (m - X_udot) du / T = %.2f N with du = %+.4f m/s\n",
              residual, 100.0 * residual / drive, newton, du);
  const bool ok = drive > 0.0 && std::abs(residual) < 0.05 * drive;
  std::printf("%s: |mean surge sum| %s 5 %% of the sail drive\n", ok ? "ok" : "FAIL", ok ? "<" : ">=");
  return ok ? 0 : 1;
}
