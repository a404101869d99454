#pragma once
// Scenario files (TOML) to validated sim::Scenario, with --set key=value overrides.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "leeway/core/param_reader.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::io {

// Loads `path` from disk, or, when no such file exists and `path` has no '/', the built-in
// scenario of that name (scenarios/NAME.toml compiled into the binary). `overrides` are
// "dotted.key=value" strings, the value in TOML syntax (bare words are taken as strings).
// Throws core::InputError naming the file, line, column, key, value and the allowed range.
sim::Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Parses scenario text; `source` names it in messages.
sim::Scenario parse_scenario(std::string_view text, const std::string& source,
                             const std::vector<std::string>& overrides = {});
// The same with `varied`, a sweep's combination (`leeway sweep --vary`), applied after
// `overrides` and named "--vary key=value" in messages.
sim::Scenario parse_scenario(std::string_view text, const std::string& source,
                             const std::vector<std::string>& overrides, const std::vector<std::string>& varied);

// Sections of a scenario outside the physics, read by the part of Leeway that uses them ([geo]
// and [live] by `leeway live`). The loaders above accept these tables unread; given a reader
// here, each is read (an empty table when absent) after the rest of the scenario, with the same
// messages (file, line, key, value, range).
inline constexpr const char* kExtraSections[] = {"geo", "live"};
struct SectionReader {
  std::string name;  // one of kExtraSections
  std::function<void(core::ParamReader& section, const sim::Scenario& scenario)> read;
};
sim::Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                            const std::vector<SectionReader>& sections);

// The parameters of a boat preset (data/boats/NAME.toml, or a .toml file) for the registered
// boat model `model` ("wille4dof", "melin3dof", ...), validated.
core::AnyParams load_boat_preset(const std::string& name, const std::string& model = "wille4dof");

// Throws InputError if an override sets one of `owned` (a key, or a table prefix ending in '.'),
// which `what` (a reproduction) sets itself.
void reject_overrides_of(const std::vector<std::string>& overrides,
                         const std::vector<std::string>& owned, const std::string& what);

// Names of the built-in scenarios.
std::vector<std::string> builtin_scenarios();

// The built-in scenario run when `leeway run` is given none.
inline constexpr const char* kDefaultScenario = "course_control";

}  // namespace leeway::io
