#include "leeway/io/scenario_loader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/mission_loader.hpp"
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

// toml++ recurses once per level of nesting while it parses, without a limit for table headers
// and dotted keys: a deep enough input overflows the stack. Inputs are refused before toml++ sees
// them when larger than kMaxInputBytes or nested deeper than kMaxNesting levels.
constexpr std::size_t kMaxInputBytes = std::size_t{1} << 20;  // 1 MiB
constexpr int kMaxNesting = 32;

void require_size(std::size_t bytes, const std::string& source) {
  if (bytes > kMaxInputBytes)
    throw core::InputError(fmt::format("{}: larger than 1 MiB ({} bytes), the most a scenario file, boat "
                                       "file or --set override may have",
                                       source, kMaxInputBytes));
}

// The text of a file, read in chunks and refused once past the size limit. Chunks, not one
// buffer of the limit: zero-filling 1 MiB costs 256 page faults, a third of a short run's CPU.
std::string read_bounded(std::ifstream& in, const std::string& source) {
  std::string text;
  std::array<char, 16384> chunk;
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    require_size(text.size(), source);
  }
  return text;
}

// Counts the nesting of TOML text (table header parts, dotted key parts, arrays and inline
// tables, added up), starting from `base` levels, and refuses more than kMaxNesting naming the
// line. A lexer just good enough to tell keys from values, strings and comments: what is not
// TOML is left to toml++ to report (its nesting is then small enough for it).
void require_shallow(std::string_view text, const std::string& source, bool is_file, int base = 0) {
  struct Open {
    char kind;  // '[' array, '{' inline table
    int depth;  // the depth just inside it
  };
  std::vector<Open> open;
  int line = 1;
  int header_depth = base, depth = base;
  bool in_key = false, line_start = true;
  const auto check = [&] {
    if (depth > kMaxNesting)
      throw core::InputError(fmt::format(
          "{}{}: nested more than {} levels deep (table header parts, dotted key parts, arrays and "
          "inline tables together): flatten the structure",
          source, is_file ? fmt::format(":{}", line) : std::string(), kMaxNesting));
  };
  const std::size_t n = text.size();
  // Skips a string that starts at i (a quote), leaving i on its last byte.
  const auto skip_string = [&](std::size_t& i) {
    const char q = text[i];
    const bool basic = q == '"';
    if (text.substr(i, 3) == std::string(3, q)) {  // multi-line
      for (i += 3; i < n; ++i) {
        if (basic && text[i] == '\\') {
          if (i + 1 < n && text[i + 1] == '\n') ++line;
          ++i;
        } else if (text[i] == '\n') {
          ++line;
        } else if (text.substr(i, 3) == std::string(3, q)) {
          i += 2;
          while (i + 1 < n && text[i + 1] == q) ++i;  // up to two quotes end the content
          return;
        }
      }
      i = n - 1;
      return;
    }
    for (++i; i < n && text[i] != '\n'; ++i) {
      if (basic && text[i] == '\\') ++i;
      else if (text[i] == q) return;
    }
    if (i >= n || text[i] == '\n') --i;  // unterminated: toml++ reports it
  };
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      if (open.empty()) {
        line_start = true;
        in_key = false;
        depth = header_depth;
      }
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (c == '#') {
      while (i + 1 < n && text[i + 1] != '\n') ++i;
      continue;
    }
    if (line_start) {
      line_start = false;
      if (c == '[') {  // a table header: [a.b.c] or [[a.b.c]]
        header_depth = base + 1;
        for (++i; i < n && text[i] != '\n' && text[i] != ']'; ++i) {
          if (text[i] == '"' || text[i] == '\'') skip_string(i);
          else if (text[i] == '.') ++header_depth;
          depth = header_depth;
          check();
        }
        depth = header_depth;
        if (i < n && text[i] == '\n') --i;
        continue;
      }
      in_key = true;
      depth = header_depth + 1;
      check();
    }
    if (c == '"' || c == '\'') {
      skip_string(i);
      continue;
    }
    if (in_key) {
      if (c == '.') {
        ++depth;
        check();
      } else if (c == '=') {
        in_key = false;
      } else if (c == '}' && !open.empty() && open.back().kind == '{') {  // {} or {a = 1,}
        depth = open.back().depth - 1;
        open.pop_back();
        in_key = false;
      }
      continue;
    }
    if (c == '[' || c == '{') {
      ++depth;
      check();
      open.push_back({c, depth});
      in_key = c == '{';
    } else if (c == ',' && !open.empty()) {
      depth = open.back().depth;
      in_key = open.back().kind == '{';
    } else if ((c == ']' || c == '}') && !open.empty()) {
      depth = open.back().depth - 1;
      open.pop_back();
    }
  }
}

toml::table parse_toml(std::string_view text, const std::string& source) {
  require_size(text.size(), source);
  require_ascii(text, source);
  require_shallow(text, source, true);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw core::InputError(fmt::format("{}: {}", where(e.source()), e.description()));
  }
}

// An override is one line of plain ASCII text: a newline would end the value early and let the
// rest be read as more TOML (run.duration_s=20\nbogus = 1), and toml++ must not see other bytes.
void require_override_text(const std::string& text, const std::string& source) {
  require_size(text.size(), source);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80 || c < 0x20 || c == 0x7F)
      throw core::InputError(fmt::format(
          "{}: byte 0x{:02X}{} at column {} is not allowed: a --set override is one line of plain "
          "ASCII text (give one --set per key)",
          source, c, c == '\n' ? " (a newline)" : c == '\t' ? " (a tab)" : "", i + 1));
  }
}

// Puts the value of "a.b.c=value" into root, creating tables on the way. `flag` is the option
// that gave it ("--set", or "--vary" for a sweep's combination), for the messages.
void apply_override(toml::table& root, const std::string& text, const char* flag) {
  // Every message about the override, and every key and table it creates, names its text
  // (shortened when long).
  std::string shown;  // control bytes shown as \xNN, so that the message stays one line
  for (const char ch : abbreviate(text))
    shown += static_cast<unsigned char>(ch) < 0x20 || ch == 0x7F
                 ? fmt::format("\\x{:02X}", static_cast<unsigned char>(ch))
                 : std::string(1, ch);
  const std::string source = std::string(flag) + " " + shown;
  require_override_text(text, source);
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw core::InputError(fmt::format("{}: expected key=value, e.g. wind.from_deg=310", source));
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  // The key's parts are tables the value sits in: they count towards its nesting.
  const int key_parts = static_cast<int>(std::count(key.begin(), key.end(), '.')) + 1;
  if (key_parts > kMaxNesting)
    throw core::InputError(fmt::format("{}: the key has {} parts, more than the {} levels of nesting allowed",
                                       source, key_parts, kMaxNesting));
  require_shallow("v = " + value, source, false, key_parts - 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, source);
  } catch (const toml::parse_error&) {
    // Not a TOML value: take it as a bare string (controller.type=open_loop), escaped so that
    // quotes and backslashes in it stay part of the string.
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
    if (part.empty()) throw core::InputError(source + ": empty part in key '" + abbreviate(key) + "'");
    if (dot == std::string::npos) {
      // The value is moved: a copy would drop its source region.
      t->insert_or_assign(toml::key(part, region), std::move(value_node));
      return;
    }
    toml::node* next = t->get(part);
    if (!next) {
      // Parsed rather than default-made, so that the table carries the override's text as its
      // source too (a message about a key missing from it names the --set, not "<input>:0:0").
      toml::table holder = toml::parse("v = {}", source);
      next = &t->insert_or_assign(toml::key(part, region), std::move(*holder.get("v"))).first->second;
    }
    if (!next->is_table())
      throw core::InputError(fmt::format("{}: '{}' is not a table", source, abbreviate(key.substr(0, dot))));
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
    source = path;
    return read_bounded(in, path);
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
// `origin` names where [boat] was written, for what concerns the whole boat.
core::AnyParams read_boat(toml::table boat_table, std::string& preset_name, const std::string& origin) {
  TomlReader boat(boat_table, "boat");
  const auto& reg = sim::registry();
  const std::string model = boat.string("model", reg.boat_names(), "wille4dof");
  const sim::BoatEntry& entry = *reg.boat(model);
  toml::table merged;
  preset_name = boat.string("preset", {}, entry.default_preset);
  std::string preset_source, preset_body;
  if (!preset_name.empty()) {
    preset_body = preset_text(boat, preset_name, preset_source);
    merged = parse_toml(preset_body, preset_source);
  }
  // The preset, then every other key of [boat] on top of it.
  for (auto&& [k, v] : boat_table)
    if (k.str() != "model" && k.str() != "preset") merged.insert_or_assign(k, std::move(v));

  // The merged table's own position is the preset's: [boat]'s, or `origin`, stands for it.
  TomlReader r(merged, "boat", origin);
  r.mark_read({"model", "preset"});
  try {
    core::AnyParams p{model, entry.read(r)};
    r.reject_unknown();
    return p;
  } catch (const core::InputError& e) {
    // A preset of another boat model reads as a key missing or unknown: say whose it is.
    for (const auto& other : reg.boat_names()) {
      if (other == model || preset_name.empty()) continue;
      toml::table alone = parse_toml(preset_body, preset_source);
      TomlReader check(alone, "boat", preset_source);
      try {
        (void)reg.boat(other)->read(check);
        check.reject_unknown();
      } catch (const core::InputError&) {
        continue;
      }
      throw core::InputError(fmt::format("{}: boat.preset = \"{}\" is a preset of boat.model = \"{}\", not of \"{}\": "
                                         "set boat.model = \"{}\" too, or choose a preset of \"{}\" ({})",
                                         where(boat_table.source()), preset_name, other, model, other, model,
                                         e.what()));
    }
    throw;
  }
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
// (U(t + N/f_max) = -U(t)): a run must end before that, so it needs ceil(duration x f_max)
// lines. Absent, N grows to fit the run. Either way at most kMaxGustLines: a run that needs more
// is refused, saying what to change.
constexpr long long kDefaultGustLines = 1000, kMaxGustLines = 100000;

int gust_lines(TomlReader& r, double f_max_hz, double duration_s, const std::string& duration_at) {
  const long long needed = static_cast<long long>(std::ceil(duration_s * f_max_hz));
  if (needed > kMaxGustLines)
    throw core::InputError(fmt::format(
        "{}: run.duration_s = {} s with wind.gust_f_max_hz = {} Hz needs {} gust frequency lines "
        "(duration x f_max), more than the {} Leeway synthesises: shorten the run to at most {:g} s, "
        "lower wind.gust_f_max_hz to at most {:g} Hz, or set wind.gusts = false",
        duration_at, duration_s, f_max_hz, needed, kMaxGustLines,
        std::floor(static_cast<double>(kMaxGustLines) / f_max_hz),
        static_cast<double>(kMaxGustLines) / duration_s));
  if (!r.node("gust_frequencies")) return static_cast<int>(std::max(kDefaultGustLines, needed));
  const long long n = r.integer("gust_frequencies", 1, kMaxGustLines);
  if (n < needed)
    throw core::InputError(fmt::format(
        "{}: wind.gust_frequencies = {} is too few for run.duration_s = {} s: with gust_f_max_hz = {} "
        "the gust record changes sign after {} / {} = {:g} s; give at least {} (up to {})",
        where(r.node("gust_frequencies")->source()), n, duration_s, f_max_hz, n, f_max_hz,
        static_cast<double>(n) / f_max_hz, needed, kMaxGustLines));
  return static_cast<int>(n);
}

env::WindParams read_wind(TomlReader r, double duration_s, double dt_s, const std::string& duration_at) {
  const std::string model = r.string("model", {"norsok", "scripted"}, "norsok");
  env::WindParams out;
  if (model == "norsok") {
    env::NorsokWindParams w;
    w.U_m10 = r.number("speed_10m_mps", 0, 40, "m/s");
    w.from_rad = r.degrees("from_deg", -360, 360);
    w.gusts = r.boolean("gusts", true);
    w.gust_f_max_hz = r.number("gust_f_max_hz", 0.01, 5, "Hz", 0.4);
    // No gusts, no limit.
    w.gust_frequencies = gust_lines(r, w.gust_f_max_hz, w.gusts ? duration_s : 0.0, duration_at);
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
    // A sine the time step cannot follow (fewer than two steps a period) would be sampled as
    // anything from a constant to a slow beat: refused, with the bound.
    for (const auto& [key, f, amplitude] : {std::tuple{"speed_frequency_hz", w.speed_frequency_hz, w.speed_amplitude},
                                            std::tuple{"from_frequency_hz", w.from_frequency_hz, w.from_amplitude_rad}})
      if (amplitude > 0.0 && f * dt_s > 0.5)
        throw core::InputError(fmt::format(
            "{}: wind.{} = {:g} Hz is too fast for run.dt_s = {:g} s: allowed 0 to {:g} Hz (at least two steps a "
            "period); give a smaller run.dt_s or a lower frequency",
            r.where(key), key, f, dt_s, 0.5 / dt_s));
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
  s.duration_s = r.number("duration_s", 1e-3, sim::kMaxDurationS, "s", 200.0);
  s.dt_s = r.number("dt_s", 1e-5, 1.0, "s", 0.01);
  s.control_dt_s = r.number("control_dt_s", 1e-5, 100.0, "s", 0.1);
  s.record_dt_s = r.number("record_dt_s", 1e-5, 1e4, "s", 0.1);
  try {
    sim::validate(s);
  } catch (const core::InputError& e) {
    // Where each key the message names was given, in the message's order: a check between two
    // keys ("run.duration_s = 10 s must be a whole multiple of run.dt_s = 0.03 s") names both
    // places, either of which (a file's line, a --set, a --vary) may hold the value to change.
    const std::string what = e.what();
    std::vector<std::pair<std::size_t, std::string>> places;
    for (const char* k : {"control_dt_s", "record_dt_s", "dt_s", "duration_s"}) {
      const std::size_t pos = what.find(std::string("run.") + k + " ");
      if (pos == std::string::npos) continue;
      if (const toml::node* n = r.node(k)) places.emplace_back(pos, where(n->source()));
    }
    std::sort(places.begin(), places.end());
    std::string at;
    for (const auto& [pos, place] : places)
      if (at.find(place) == std::string::npos) at += (at.empty() ? "" : " and ") + place;
    throw core::InputError((at.empty() ? where(r.raw().source()) : at) + ": " + what);
  }
  return s;
}

std::string stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

}  // namespace

namespace {

sim::Scenario parse_with(std::string_view text, const std::string& source, const std::vector<std::string>& overrides,
                         const std::vector<SectionReader>& sections, const std::vector<std::string>& varied = {}) {
  toml::table root = parse_toml(text, source);
  for (const auto& o : overrides) apply_override(root, o, "--set");
  for (const auto& o : varied) apply_override(root, o, "--vary");

  TomlReader r(root, "");
  sim::Scenario sc;
  std::string duration_at;  // where run.duration_s was given, for the limits that depend on it
  sc.source = source;
  sc.name = stem(source);
  sc.text = std::string(text);
  sc.overrides = overrides;
  sc.overrides.insert(sc.overrides.end(), varied.begin(), varied.end());
  {
    TomlReader run = r.table("run");
    sc.run = read_run(run);
    duration_at = run.where("duration_s");
    sc.seed = static_cast<std::uint64_t>(run.integer("seed", 0, std::numeric_limits<long long>::max(), 1));
    sc.metrics_from_s = run.number("metrics_from_s", 0, sc.run.duration_s, "s", 0.0);
    sc.record_forces = run.boolean("record_forces", false);
    run.reject_unknown();
  }
  {
    // Where [boat] was written: its header, else the key an override created it with.
    std::string boat_at = source + ": [boat]";
    if (auto it = root.find("boat"); it != root.end())
      boat_at = where(it->second.source().path ? it->second.source() : it->first.source());
    toml::table boat_table;
    if (toml::table* b = root.get_as<toml::table>("boat")) boat_table = std::move(*b);
    else r.table("boat");  // reports a [boat] that is not a table
    r.mark_read({"boat"});
    sc.boat = read_boat(std::move(boat_table), sc.boat_preset, boat_at);
  }
  sc.initial = read_initial(r.table("initial"));
  sc.wind = read_wind(r.table("wind", true), sc.run.duration_s, sc.run.dt_s, duration_at);
  sc.current = read_current(r.table("current"));
  sc.controller = read_controller(r.table("controller", true), sc.boat);
  sc.mission = read_mission(r);
  for (const char* extra : kExtraSections) r.mark_read({extra});
  r.reject_unknown();
  for (const auto& s : sections) {
    TomlReader section = r.table(s.name);
    s.read(section, sc);
  }
  return sc;
}

}  // namespace

sim::Scenario parse_scenario(std::string_view text, const std::string& source,
                             const std::vector<std::string>& overrides) {
  return parse_with(text, source, overrides, {});
}

sim::Scenario parse_scenario(std::string_view text, const std::string& source,
                             const std::vector<std::string>& overrides, const std::vector<std::string>& varied) {
  return parse_with(text, source, overrides, {}, varied);
}

core::AnyParams load_boat_preset(const std::string& name, const std::string& model) {
  toml::table boat;
  boat.insert("model", model);
  boat.insert("preset", name);
  std::string preset;
  return read_boat(std::move(boat), preset, "boat preset " + name);
}

void reject_overrides_of(const std::vector<std::string>& overrides,
                         const std::vector<std::string>& owned, const std::string& what) {
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    for (const auto& k : owned)
      if (k.ends_with('.') ? key.rfind(k, 0) == 0 : key == k)
        throw core::InputError(fmt::format("--set {}: {} sets {} itself (it sets: {})", abbreviate(o), what, abbreviate(key),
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
  return load_scenario(path, overrides, {});
}

sim::Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                            const std::vector<SectionReader>& sections) {
  if (std::filesystem::is_directory(path))
    throw core::InputError(path + ": is a folder, not a scenario file");
  if (std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw core::InputError(path + ": cannot be read");
    const std::string text = read_bounded(in, path);
    return parse_with(text, path, overrides, sections);
  }
  const std::string name = path.ends_with(".toml") ? path.substr(0, path.size() - 5) : path;
  const std::string builtin = std::string(kScenarioDir) + name + ".toml";
  if (path.find('/') == std::string::npos) {
    for (const auto& f : core::embedded_files())
      if (f.path == builtin) {
        sim::Scenario sc = parse_with(f.content, "built-in:" + name, overrides, sections);
        sc.name = name;
        return sc;
      }
  }
  throw core::InputError(fmt::format("{}: no such file, nor a built-in scenario (built-in: {})",
                                     path, fmt::join(builtin_scenarios(), ", ")));
}

}  // namespace leeway::io
