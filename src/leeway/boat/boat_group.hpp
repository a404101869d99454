#pragma once
// How many boats a group derivative takes at once: a boat model may offer
//   deriv_group(model, states, commands, samples)  (std::arrays of kGroupSize)
// the derivatives of kGroupSize boats, each bit for bit deriv's, computed side by side so that
// the core overlaps their dependency chains; the simulator then steps the boats of a batch in
// groups of this size (sim/boat_simulator.hpp). Four: two boats leave the 3-DOF step's chains
// half hidden (2.8 -> 4.0 M boat-steps/s in a raw loop), four hide more (7.3 M), and the stages
// of four boats still fit the registers and the core's reorder window.

#include <cstddef>

namespace leeway::boat {

inline constexpr std::size_t kGroupSize = 4;

}  // namespace leeway::boat
