#pragma once
// How many boats a group derivative takes at once: a boat model may offer
//   deriv_group(model, states, commands, samples)  (std::arrays of kGroupSize)
// the derivatives of kGroupSize boats, each bit for bit deriv's, computed side by side so that
// the core overlaps their dependency chains; the simulator then steps the boats of a batch in
// groups of this size (sim/boat_simulator.hpp). Four: an RK4 loop of the 3-DOF boat ran 4.3 M
// boat-steps/s one boat at a time, 5.9 M two at a time and 7.3 M four at a time
// (docs/performance.md).

#include <cstddef>

namespace leeway::boat {

inline constexpr std::size_t kGroupSize = 4;

}  // namespace leeway::boat
