#pragma once
// A description of each numeric parameter of a struct: its key in files, unit, allowed range and
// meaning. One list per Params struct serves loading, validation, overrides and documentation.

#include <span>
#include <string>
#include <vector>

#include "leeway/core/angles.hpp"
#include "leeway/core/param_reader.hpp"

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

// A parameter as listings show it, whatever struct it belongs to.
struct ParamInfo {
  std::string key;      // key in files
  std::string unit;     // the file's unit
  double min, max;      // allowed range, in that unit
  std::string meaning;
};

template <class P>
std::vector<ParamInfo> describe(std::span<const ParamSpec<P>> specs) {
  std::vector<ParamInfo> out;
  for (const auto& s : specs) out.push_back({s.key, s.unit, s.min, s.max, s.meaning});
  return out;
}

// Throws InputError: "boat parameter KEY = VALUE UNIT is outside [MIN, MAX] (MEANING)".
[[noreturn]] void throw_param_out_of_range(const char* key, double shown, const char* unit,
                                           double min, double max, const char* meaning);

// Throws InputError naming the first parameter of `p` outside its spec's range.
template <class P>
void validate_params(const P& p, std::span<const ParamSpec<P>> specs) {
  for (const auto& s : specs) {
    const double v = p.*(s.member);
    const double shown = s.degrees ? core::rad2deg(v) : v;
    if (!(shown >= s.min && shown <= s.max))
      throw_param_out_of_range(s.key, shown, s.unit, s.min, s.max, s.meaning);
  }
}

// Every parameter of `specs` from `r`, required, range-checked, degrees converted.
template <class P>
void read_params(P& p, std::span<const ParamSpec<P>> specs, core::ParamReader& r) {
  for (const auto& s : specs) {
    const double v = r.number(s.key, s.min, s.max, s.unit);
    p.*(s.member) = s.degrees ? core::deg2rad(v) : v;
  }
}

// The parameters of `specs` that `r` gives, on top of `p`; all keys count as known.
template <class P>
void override_params(P& p, std::span<const ParamSpec<P>> specs, core::ParamReader& r) {
  for (const auto& s : specs) {
    if (r.has(s.key)) {
      const double v = r.number(s.key, s.min, s.max, s.unit);
      p.*(s.member) = s.degrees ? core::deg2rad(v) : v;
    }
    r.mark_read({s.key});  // so that an unknown key's message lists them all
  }
}

}  // namespace leeway::boat
