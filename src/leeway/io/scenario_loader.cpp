#include "leeway/io/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/toml_reader.hpp"
#include "leeway/sim/registry.hpp"

namespace leeway::io {

namespace {

constexpr const char* kScenarioDir = "scenarios/";
constexpr const char* kBoatDir = "data/boats/";

// toml++ mishandles some non-ASCII and control bytes: refuse them first, naming where they are.
void require_ascii(std::string_view text, const std::string& source) {
  int line = 1, col = 1;
  for (unsigned char c : text) {
    if (c == '\n') {
      ++line;
      col = 1;
      continue;
    }
    if (c >= 0x80 || (c < 0x20 && c != '\t' && c != '\r'))
      throw core::InputError(fmt::format("{}:{}:{}: byte 0x{:02X} is not allowed: scenario and "
                                         "boat files must be plain ASCII text",
                                         source, line, col, c));
    ++col;
  }
}

toml::table parse_toml(std::string_view text, const std::string& source) {
  require_ascii(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw core::InputError(fmt::format("{}: {}", where(e.source()), e.description()));
  }
}

// Puts the value of "a.b.c=value" into root, creating tables on the way.
void apply_override(toml::table& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw core::InputError(fmt::format("--set {}: expected key=value, e.g. wind.from_deg=310", text));
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  const std::string source = "--set " + text;
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, source);
  } catch (const toml::parse_error&) {
    // Not a TOML value: take it as a bare string (controller.type=open_loop), escaped so that
    // quotes and backslashes in it stay part of the string.
    require_ascii(value, source);
    std::string quoted = "\"";
    for (char ch : value) {
      if (ch == '"' || ch == '\\') quoted += '\\';
      quoted += ch;
    }
    quoted += '"';
    try {
      parsed = toml::parse("v = " + quoted, source);
    } catch (const toml::parse_error& e) {
      throw core::InputError(fmt::format("{}: the value is neither TOML nor a plain word ({})",
                                         source, e.description()));
    }
  }
  // Keys and tables the override creates carry its text as their source, for error messages.
  toml::node& value_node = *parsed.get("v");
  const toml::source_region region = value_node.source();
  toml::table* t = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot - start);
    if (part.empty()) throw core::InputError(source + ": empty part in key '" + key + "'");
    if (dot == std::string::npos) {
      // The value is moved: a copy would drop its source region.
      t->insert_or_assign(toml::key(part, region), std::move(value_node));
      return;
    }
    toml::node* next = t->get(part);
    if (!next) {
      toml::table created;
      next = &t->insert_or_assign(toml::key(part, region), std::move(created)).first->second;
    }
    if (!next->is_table())
      throw core::InputError(fmt::format("{}: '{}' is not a table", source, key.substr(0, dot)));
    t = next->as_table();
    start = dot + 1;
  }
}

// The text of a boat preset: a file on disk (relative to the scenario that names it) when one
// exists there, else the built-in data/boats/NAME.toml. `source` becomes its name in messages.
std::string preset_text(TomlReader& boat, const std::string& name, std::string& source) {
  const toml::node* n = boat.node("preset");
  if (n && (name.find('/') != std::string::npos || name.ends_with(".toml"))) {
    const std::string path = beside(name, n->source());
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw core::InputError(fmt::format("{}: boat.preset = \"{}\": no such file (looked for {})",
                                         where(n->source()), name, path));
    std::ostringstream ss;
    ss << in.rdbuf();
    source = path;
    return ss.str();
  }
  source = std::string(kBoatDir) + name + ".toml";
  try {
    return std::string(core::embedded_file(source));
  } catch (const std::out_of_range&) {
    std::vector<std::string> names;
    for (const auto& f : core::embedded_files())
      if (f.path.rfind(kBoatDir, 0) == 0 && f.path.ends_with(".toml"))
        names.emplace_back(f.path.substr(std::string_view(kBoatDir).size(),
                                         f.path.size() - std::string_view(kBoatDir).size() - 5));
    throw core::InputError(fmt::format("{}: boat.preset = \"{}\" is neither a built-in preset (known: {}) "
                                       "nor a .toml file",
                                       n ? where(n->source()) : std::string("boat"), name, fmt::join(names, ", ")));
  }
}

// `boat_table` is the scenario's [boat], moved in so its entries keep their file positions
// (toml++ copies drop them). The boat's registered reader reads the preset with [boat] on top.
core::AnyParams read_boat(toml::table boat_table, std::string& preset_name) {
  TomlReader boat(boat_table, "boat");
  const auto& reg = sim::registry();
  const std::string model = boat.string("model", reg.boat_names(), "wille4dof");
  const sim::BoatEntry& entry = *reg.boat(model);
  toml::table merged;
  preset_name = boat.string("preset", {}, entry.default_preset);
  if (!preset_name.empty()) {
    std::string source;
    const std::string text = preset_text(boat, preset_name, source);
    merged = parse_toml(text, source);
  }
  // The preset, then every other key of [boat] on top of it.
  for (auto&& [k, v] : boat_table)
    if (k.str() != "model" && k.str() != "preset") merged.insert_or_assign(k, std::move(v));

  TomlReader r(merged, "boat");
  r.mark_read({"model", "preset"});
  core::AnyParams p{model, entry.read(r)};
  r.reject_unknown();
  return p;
}

sim::InitialConditions read_initial(TomlReader r) {
  sim::InitialConditions ic;
  ic.north_m = r.number("north_m", -1e7, 1e7, "m", 0.0);
  ic.east_m = r.number("east_m", -1e7, 1e7, "m", 0.0);
  ic.heading_rad = r.degrees("heading_deg", -360, 360, 0.0);
  ic.roll_rad = r.degrees("roll_deg", -80, 80, 0.0);
  ic.surge_mps = r.number("surge_mps", -10, 30, "m/s", 0.0);
  ic.sway_mps = r.number("sway_mps", -10, 10, "m/s", 0.0);
  ic.roll_rate_rps = r.degrees("roll_rate_dps", -180, 180, 0.0);
  ic.yaw_rate_rps = r.degrees("yaw_rate_dps", -180, 180, 0.0);
  ic.rudder_rad = r.degrees("rudder_deg", -90, 90, 0.0);
  ic.sail_rad = r.degrees("sail_deg", -180, 180, 0.0);
  r.reject_unknown();
  return ic;
}

// Gusts from N midpoint lines in (0, f_max] change sign after N / f_max seconds
// (U(t + N/f_max) = -U(t)): a run must end before that. Absent, N grows to fit the run.
int gust_lines(TomlReader& r, double f_max_hz, double duration_s) {
  constexpr long long kDefault = 1000, kMax = 100000;
  const long long needed = static_cast<long long>(std::ceil(duration_s * f_max_hz));
  if (!r.node("gust_frequencies")) return static_cast<int>(std::min(std::max(kDefault, needed), kMax));
  const long long n = r.integer("gust_frequencies", 1, kMax);
  if (n < needed)
    throw core::InputError(fmt::format(
        "{}: wind.gust_frequencies = {} is too few for run.duration_s = {} s: with gust_f_max_hz = {} "
        "the gust record changes sign after {} / {} = {:g} s; give at least {} (up to {})",
        where(r.node("gust_frequencies")->source()), n, duration_s, f_max_hz, n, f_max_hz,
        static_cast<double>(n) / f_max_hz, needed, kMax));
  return static_cast<int>(n);
}

env::WindParams read_wind(TomlReader r, double duration_s) {
  const std::string model = r.string("model", {"norsok", "scripted"}, "norsok");
  env::WindParams out;
  if (model == "norsok") {
    env::NorsokWindParams w;
    w.U_m10 = r.number("speed_10m_mps", 0, 40, "m/s");
    w.from_rad = r.degrees("from_deg", -360, 360);
    w.gusts = r.boolean("gusts", true);
    w.gust_f_max_hz = r.number("gust_f_max_hz", 0.01, 5, "Hz", 0.4);
    w.gust_frequencies = gust_lines(r, w.gust_f_max_hz, w.gusts ? duration_s : 0.0);  // no gusts, no limit
    w.direction_noise = r.degrees("direction_noise_deg_per_sqrt_s", 0, 10, 0.0);
    w.direction_limit_rad = r.degrees("direction_limit_deg", 0, 45, 5.0);
    out = w;
  } else {
    env::ScriptedWindParams w;
    w.speed_mean = r.number("speed_mps", 0, 60, "m/s");
    w.speed_amplitude = r.number("speed_amplitude_mps", 0, 60, "m/s", 0.0);
    w.speed_frequency_hz = r.number("speed_frequency_hz", 0, 100, "Hz", 1.0);
    w.from_mean_rad = r.degrees("from_deg", -360, 360);
    w.from_amplitude_rad = r.degrees("from_amplitude_deg", 0, 180, 0.0);
    w.from_frequency_hz = r.number("from_frequency_hz", 0, 100, "Hz", 1.0);
    if (w.speed_amplitude > w.speed_mean)
      throw core::InputError(fmt::format(
          "{}: wind.speed_amplitude_mps = {} exceeds wind.speed_mps = {}: the speed would go negative",
          where(r.node("speed_amplitude_mps")->source()), w.speed_amplitude, w.speed_mean));
    out = w;
  }
  r.reject_unknown();
  return out;
}

env::CurrentParams read_current(TomlReader r) {
  env::CurrentParams c;
  c.speed_mps = r.number("speed_mps", 0, 5, "m/s", 0.0);
  c.toward_rad = r.degrees("toward_deg", -360, 360, 0.0);
  r.reject_unknown();
  return c;
}

core::AnyParams read_controller(TomlReader r, const core::AnyParams& plant) {
  const auto& reg = sim::registry();
  const std::string type = r.string("type", reg.controller_names());
  core::AnyParams out{type, reg.controller(type)->read(r, plant)};
  r.reject_unknown();
  return out;
}

sim::RunSettings read_run(TomlReader& r) {
  sim::RunSettings s;
  s.duration_s = r.number("duration_s", 1e-3, 1e6, "s", 200.0);
  s.dt_s = r.number("dt_s", 1e-5, 1.0, "s", 0.01);
  s.control_dt_s = r.number("control_dt_s", 1e-5, 100.0, "s", 0.1);
  s.record_dt_s = r.number("record_dt_s", 1e-5, 1e4, "s", 0.1);
  try {
    sim::validate(s);
  } catch (const core::InputError& e) {
    const char* keys[] = {"control_dt_s", "record_dt_s", "dt_s", "duration_s"};
    const toml::node* at = nullptr;
    for (const char* k : keys)
      if (!at && std::string(e.what()).find(std::string("run.") + k) != std::string::npos) at = r.node(k);
    throw core::InputError((at ? where(at->source()) : where(r.raw().source())) + ": " + e.what());
  }
  return s;
}

std::string stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

}  // namespace

sim::Scenario parse_scenario(std::string_view text, const std::string& source,
                             const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, source);
  for (const auto& o : overrides) apply_override(root, o);

  TomlReader r(root, "");
  sim::Scenario sc;
  sc.source = source;
  sc.name = stem(source);
  sc.text = std::string(text);
  sc.overrides = overrides;
  {
    TomlReader run = r.table("run");
    sc.run = read_run(run);
    sc.seed = static_cast<std::uint64_t>(run.integer("seed", 0, std::numeric_limits<long long>::max(), 1));
    sc.metrics_from_s = run.number("metrics_from_s", 0, sc.run.duration_s, "s", 0.0);
    sc.record_forces = run.boolean("record_forces", false);
    run.reject_unknown();
  }
  {
    toml::table boat_table;
    if (toml::table* b = root.get_as<toml::table>("boat")) boat_table = std::move(*b);
    else r.table("boat");  // reports a [boat] that is not a table
    r.mark_read({"boat"});
    sc.boat = read_boat(std::move(boat_table), sc.boat_preset);
  }
  sc.initial = read_initial(r.table("initial"));
  sc.wind = read_wind(r.table("wind", true), sc.run.duration_s);
  sc.current = read_current(r.table("current"));
  sc.controller = read_controller(r.table("controller", true), sc.boat);
  r.reject_unknown();
  return sc;
}

core::AnyParams load_boat_preset(const std::string& name, const std::string& model) {
  toml::table boat;
  boat.insert("model", model);
  boat.insert("preset", name);
  std::string preset;
  return read_boat(std::move(boat), preset);
}

void reject_overrides_of(const std::vector<std::string>& overrides,
                         const std::vector<std::string>& owned, const std::string& what) {
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    for (const auto& k : owned)
      if (k.ends_with('.') ? key.rfind(k, 0) == 0 : key == k)
        throw core::InputError(fmt::format("--set {}: {} sets {} itself (it sets: {})", o, what, key,
                                           fmt::join(owned, ", ")));
  }
}

std::vector<std::string> builtin_scenarios() {
  std::vector<std::string> names;
  for (const auto& f : core::embedded_files())
    if (f.path.rfind(kScenarioDir, 0) == 0 && f.path.ends_with(".toml"))
      names.push_back(stem(std::string(f.path)));
  return names;
}

sim::Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (std::filesystem::is_directory(path))
    throw core::InputError(path + ": is a folder, not a scenario file");
  if (std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw core::InputError(path + ": cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_scenario(ss.str(), path, overrides);
  }
  const std::string name = path.ends_with(".toml") ? path.substr(0, path.size() - 5) : path;
  const std::string builtin = std::string(kScenarioDir) + name + ".toml";
  if (path.find('/') == std::string::npos) {
    for (const auto& f : core::embedded_files())
      if (f.path == builtin) {
        sim::Scenario sc = parse_scenario(f.content, "built-in:" + name, overrides);
        sc.name = name;
        return sc;
      }
  }
  throw core::InputError(fmt::format("{}: no such file, nor a built-in scenario (built-in: {})",
                                     path, fmt::join(builtin_scenarios(), ", ")));
}

}  // namespace leeway::io
