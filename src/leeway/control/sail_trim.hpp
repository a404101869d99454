#pragma once
// Leeway's sail trim law for the 4-DOF boat (paper 1 used one from a publication not in our
// texts; docs/model-notes.md). For the apparent wind the vane reports it picks the boom angle
// whose angle of attack gives the most forward drive by the controller's own sail polar, on the
// leeward side, then eases the sheet in proportion to heel beyond a limit.

#include <cstddef>
#include <numbers>
#include <vector>

#include "leeway/boat/observation.hpp"
#include "leeway/foil/foil.hpp"

namespace leeway::control {

struct SailTrimParams {
  double heel_limit_rad = std::numbers::pi / 9;  // easing starts beyond this heel, 20 deg (rad)
  double ease_gain = 2.0;                // boom eased per unit of heel beyond the limit (rad/rad)
  double search_step_rad = std::numbers::pi / 360; // resolution of the search over angle of attack, 0.5 deg
};

class SailTrim {
 public:
  // `sail` is the controller's model of the sail; lambda_sat the boom's limit (rad).
  SailTrim(foil::Foil sail, double lambda_sat, const SailTrimParams& params);

  // Forward-drive coefficient C_X = C_L sin(awa) - C_D cos(awa) of a sail at angle of attack
  // alpha for the apparent wind from awa (paper 1, eq 29's x-row with beta_ws = awa + pi).
  double drive_coefficient(double alpha_rad, double awa_rad) const;

  // The boom setpoint lambda_d (rad) for what the sensors report.
  double boom_angle(const boat::Observation& obs) const;

 private:
  foil::Foil sail_;
  double lambda_sat_;
  SailTrimParams p_;
  // The search's candidate angles of attack a >= 0 and the polar at +a and -a.
  struct Candidate {
    double a;
    foil::Coefficients plus, minus;
  };
  std::vector<Candidate> candidates_;
  // The extremes of C_L and C_D over each run of kBlock consecutive candidates, per side (NaN
  // when a member is not finite): they bound the drive of every member, so boom_angle() skips a
  // run that cannot beat the best found so far.
  static constexpr std::size_t kBlock = 8;
  struct Extremes {
    double cl_min, cl_max, cd_min, cd_max;
  };
  std::vector<Extremes> plus_blocks_, minus_blocks_;
};

}  // namespace leeway::control
