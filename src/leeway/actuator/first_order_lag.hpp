#pragma once
// An actuator as a first-order lag toward a saturated setpoint (paper 1, section 2.1,
// "Actuators"): x_dot = (clamp(x_d, -limit, limit) - x) / T.

#include <algorithm>

namespace leeway::actuator {

struct FirstOrderLag {
  double time_constant_s;  // T (s), > 0 (the boats' parameter ranges ensure it)
  double limit;            // |x| <= limit, in the actuator's unit

  // Rate of the actuator position x for setpoint x_d.
  double rate(double x, double x_d) const {
    return (std::clamp(x_d, -limit, limit) - x) / time_constant_s;
  }
};

}  // namespace leeway::actuator
