#pragma once
// Paper 1's controller stack for the 4-DOF boat: the feedback-linearising heading controller
// (eqs 46-51) steering psi_d = chi_d - beta_b, where beta_b is the drift correction of eqs 52-59
// (zero for the plain heading controller) or Leeway's correction over the ground, with Leeway's
// sail trim law on the sheet.

#include <limits>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/control/course_correction.hpp"
#include "leeway/control/heading_fl.hpp"
#include "leeway/control/sail_trim.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/core/param_reader.hpp"

namespace leeway::control {

enum class CourseMode {
  kHeading,         // beta_b = 0: holds the heading chi_d (Table 2, "heading controller")
  kCourse,          // beta_b from eq 57 (Table 2, "course controller")
  kCourseWithDrag,  // beta_b from eq 56, the drag terms the paper drops kept
  kOverGround,      // beta_b from the measured drift over the ground (Leeway's; current too)
};

struct CourseControlParams {
  double course_rad = 0.0;  // chi_d, desired course over ground (rad)
  CourseMode mode = CourseMode::kCourse;
  HeadingFlGains gains;
  CourseCorrectionParams correction;  // its `force` follows `mode`
  // beta_b is low-pass filtered with this time constant (s); 0 uses it raw. F_U of eqs 56-57
  // contains the rudder's own side force, so an unfiltered beta_b closes a fast loop through the
  // rudder (docs/model-notes.md gives its gain, about 10 with Appendix A's K_p).
  double correction_filter_s = 5.0;
  GroundCorrectionParams ground;  // mode kOverGround
  SailTrimParams sail;
  boat::wille4dof::Params model;      // the controller's own copy of the boat
};

class CourseControl {
 public:
  // What the controller remembers between updates: all that a snapshot must hold.
  struct Memory {
    bool started = false;  // an update has run (the filter starts from the first raw value)
    double beta_b = 0.0;   // the filtered drift correction (rad)
    GroundCorrectionState ground;  // mode kOverGround
  };

  explicit CourseControl(const CourseControlParams& params);
  boat::Command update(const boat::Observation& obs, double dt_s);
  double last_correction() const { return m_.beta_b; }  // beta_b of the last update (rad)
  const Memory& memory() const { return m_; }
  void restore(const Memory& m) { m_ = m; }

 private:
  CourseControlParams p_;
  HeadingFl fl_;
  SailTrim trim_;
  Memory m_;
  // The filter's factor exp(-dt / correction_filter_s) for the last dt (NaN: none yet): the
  // step rarely changes, the exp need not be taken again. Not memory: it follows from dt.
  double keep_dt_ = std::numeric_limits<double>::quiet_NaN();
  double keep_ = 0.0;
};

// The [controller] section of type "course_control" for the boat `plant` (which must be paper
// 1's 4-DOF boat: the controller keeps a copy of it, with [controller.model] on top).
CourseControlParams read_course_control_params(core::ParamReader& r, const core::AnyParams& plant);

}  // namespace leeway::control
