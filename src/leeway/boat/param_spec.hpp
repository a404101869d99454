#pragma once
// A description of each numeric parameter of a struct: its key in files, unit, allowed range and
// meaning. One list per Params struct serves loading, validation, overrides and documentation.

#include <span>
#include <string>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway::boat {

template <class P>
struct ParamSpec {
  const char* key;       // key in TOML files, e.g. "m" or "sigma_sat_deg"
  double P::*member;     // where it is stored (always SI, radians)
  double min;            // allowed range, in the file's unit
  double max;
  const char* unit;      // the file's unit
  bool degrees;          // the file gives degrees, stored as radians
  const char* meaning;
};

// Throws InputError naming the first parameter of `p` outside its spec's range.
template <class P>
void validate_params(const P& p, std::span<const ParamSpec<P>> specs) {
  for (const auto& s : specs) {
    const double v = p.*(s.member);
    const double shown = s.degrees ? core::rad2deg(v) : v;
    if (!(shown >= s.min && shown <= s.max))
      throw core::InputError(fmt::format("boat parameter {} = {} {} is outside [{}, {}] ({})", s.key,
                                         shown, s.unit, s.min, s.max, s.meaning));
  }
}


}  // namespace leeway::boat
