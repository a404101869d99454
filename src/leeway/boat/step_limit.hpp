#pragma once
// How large an integration step a boat allows. Explicit RK4 is stable for a mode with
// eigenvalue lambda only while |lambda| dt stays below about 2.78 (2.785 on the negative real
// axis, 2.83 on the imaginary one), so the fastest mode a boat's parameters give sets dt's
// bound. A step beyond it makes the state blow up within a few steps, which would otherwise be
// reported as a capsize or a divergence long after the cause.

#include <string>

namespace leeway::boat {

// RK4's stability bound on |lambda| dt, rounded down over its stability region's boundary.
inline constexpr double kRk4StabilityBound = 2.78;

struct StepLimit {
  double max_dt_s;   // the largest stable step (s)
  std::string mode;  // the fastest mode, for the message: "rudder lag at 5 1/s (set by boat.T_sigma = 0.2 s)"
};

// Throws InputError naming run.dt_s, its value, the bound and the mode when dt_s exceeds it.
void check_step(const StepLimit& limit, double dt_s);

}  // namespace leeway::boat
