#include "leeway/io/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"

namespace leeway::io {

const toml::table TomlReader::kEmpty{};

namespace {
// The source of a value given on the command line ("--set k=v", "--vary k=v"), not in a file.
bool from_command_line(const std::string& source) {
  return source.rfind("--set ", 0) == 0 || source.rfind("--vary ", 0) == 0;
}
}  // namespace

std::string where(const toml::source_region& src) {
  const std::string path = src.path ? *src.path : std::string("<input>");
  if (from_command_line(path)) return path;
  return fmt::format("{}:{}:{}", path, src.begin.line, src.begin.column);
}

std::string beside(const std::string& path, const toml::source_region& given_at) {
  namespace fs = std::filesystem;
  const std::string origin = given_at.path ? *given_at.path : std::string();
  const bool in_a_file = !origin.empty() && !from_command_line(origin) &&
                         origin.rfind("built-in:", 0) != 0 && !core::is_embedded(origin);
  if (!in_a_file || fs::path(path).is_absolute()) return path;
  return (fs::path(origin).parent_path() / path).string();
}

std::string abbreviate(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  return fmt::format("{}... ({} bytes)", text.substr(0, max), text.size());
}

namespace {

std::string describe(const toml::node& n) {
  std::ostringstream os;
  if (n.is_string()) os << '"' << abbreviate(*n.value<std::string>()) << '"';
  else if (n.is_table()) os << "a table";
  else if (n.is_array()) os << "an array";
  else if (n.is_boolean()) os << (*n.value<bool>() ? "true" : "false");
  else if (n.is_integer()) os << *n.value<long long>();
  else if (n.is_floating_point()) os << fmt::format("{}", *n.value<double>());
  else os << n.type();
  return os.str();
}

const char* type_name(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  if (n.is_boolean()) return "a boolean";
  if (n.is_integer()) return "an integer";
  if (n.is_floating_point()) return "a number";
  return "a date or time";
}

}  // namespace

TomlReader::TomlReader(const toml::table& table, std::string path, std::string origin)
    : table_(&table), path_(std::move(path)), origin_(std::move(origin)) {}

std::string TomlReader::dotted(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool TomlReader::has(const std::string& key) const { return table_->contains(key); }

const toml::node* TomlReader::node(const std::string& key) const { return table_->get(key); }

std::string TomlReader::where(const std::string& key) const {
  const toml::node* n = key.empty() ? nullptr : node(key);
  if (n) return io::where(n->source());
  if (!origin_.empty()) return origin_;
  return io::where(table_->source());
}

void TomlReader::fail(const std::string& key, const std::string& what) const {
  throw core::InputError(fmt::format("{}: {} {}", where(key), dotted(key), what));
}

double TomlReader::number(const std::string& key, double min, double max, const char* unit,
                          std::optional<double> fallback) {
  read_.insert(key);
  const toml::node* n = node(key);
  if (!n) {
    if (fallback) return *fallback;
    fail(key, fmt::format("is missing: give a number in [{}, {}] {}", min, max, unit));
  }
  if (!n->is_number())
    fail(key, fmt::format("= {} must be a number in [{}, {}] {}, not {}", describe(*n), min, max,
                          unit, type_name(*n)));
  const double v = *n->value<double>();
  if (!std::isfinite(v) || v < min || v > max)
    fail(key, fmt::format("= {} is outside the allowed range [{}, {}] {}", describe(*n), min, max,
                          unit));
  return v;
}

double TomlReader::degrees(const std::string& key, double min_deg, double max_deg,
                           std::optional<double> fallback_deg) {
  return core::deg2rad(number(key, min_deg, max_deg, "deg", fallback_deg));
}

long long TomlReader::integer(const std::string& key, long long min, long long max,
                              std::optional<long long> fallback) {
  read_.insert(key);
  const toml::node* n = node(key);
  if (!n) {
    if (fallback) return *fallback;
    fail(key, fmt::format("is missing: give an integer in [{}, {}]", min, max));
  }
  if (!n->is_integer())
    fail(key, fmt::format("= {} must be an integer in [{}, {}], not {}", describe(*n), min, max,
                          type_name(*n)));
  const long long v = *n->value<long long>();
  if (v < min || v > max)
    fail(key, fmt::format("= {} is outside the allowed range [{}, {}]", v, min, max));
  return v;
}

bool TomlReader::boolean(const std::string& key, std::optional<bool> fallback) {
  read_.insert(key);
  const toml::node* n = node(key);
  if (!n) {
    if (fallback) return *fallback;
    fail(key, "is missing: give true or false");
  }
  if (!n->is_boolean())
    fail(key, fmt::format("= {} must be true or false, not {}", describe(*n), type_name(*n)));
  return *n->value<bool>();
}

std::string TomlReader::string(const std::string& key, const std::vector<std::string>& allowed,
                               std::optional<std::string> fallback) {
  read_.insert(key);
  const toml::node* n = node(key);
  const std::string choices =
      allowed.empty() ? std::string("a string") : fmt::format("one of \"{}\"", fmt::join(allowed, "\", \""));
  if (!n) {
    if (fallback) return *fallback;
    fail(key, "is missing: give " + choices);
  }
  if (!n->is_string())
    fail(key, fmt::format("= {} must be {}, not {}", describe(*n), choices, type_name(*n)));
  std::string v = *n->value<std::string>();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end())
    fail(key, fmt::format("= \"{}\" is not allowed: give {}", abbreviate(v), choices));
  return v;
}

std::string TomlReader::data_file(const std::string& key, std::optional<std::string> fallback) {
  const std::string given = string(key, {}, std::move(fallback));
  if (core::is_embedded(given)) return given;
  // A path on disk, relative to the file the key was written in.
  const toml::node* n = node(key);
  const std::string path = n ? beside(given, n->source()) : given;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail(key, fmt::format("= \"{}\" is neither a data file built into Leeway nor a file on disk (looked for {})",
                          abbreviate(given), abbreviate(path)));
  return path;
}

std::unique_ptr<core::ParamReader> TomlReader::section(const std::string& key, bool required) {
  return std::make_unique<TomlReader>(table(key, required));
}

TomlReader TomlReader::table(const std::string& key, bool required) {
  read_.insert(key);
  const toml::node* n = node(key);
  if (!n) {
    if (required) fail(key, "is missing: give a table [" + dotted(key) + "]");
    return TomlReader(kEmpty, dotted(key));
  }
  if (!n->is_table()) fail(key, fmt::format("= {} must be a table, not {}", describe(*n), type_name(*n)));
  return TomlReader(*n->as_table(), dotted(key));
}

void TomlReader::reject_unknown() const {
  std::vector<std::string> known(read_.begin(), read_.end());
  for (auto&& [k, v] : *table_) {
    const std::string key(k.str());
    if (!read_.count(key))
      throw core::InputError(fmt::format("{}: unknown key '{}' (known keys here: {})",
                                         io::where(k.source()), abbreviate(dotted(key)), fmt::join(known, ", ")));
  }
}

}  // namespace leeway::io
