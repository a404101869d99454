#pragma once
// Strict reading of one TOML table: every key read is checked for type and range, and keys left
// unread are errors. Messages name the file, line and column, the dotted key, the value and what
// is allowed.

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace leeway::io {

// "file:line:col" for a node, or its override's text ("--set wind.from_deg=400").
std::string where(const toml::source_region& src);

class TomlReader {
 public:
  // `path` is the dotted name of the table ("wind"), empty for the root.
  TomlReader(const toml::table& table, std::string path);

  bool has(const std::string& key) const;
  // A number in [min, max] (unit for messages); integers are accepted as numbers.
  double number(const std::string& key, double min, double max, const char* unit,
                std::optional<double> fallback = std::nullopt);
  // An angle given in degrees in [min_deg, max_deg], returned in radians.
  double degrees(const std::string& key, double min_deg, double max_deg,
                 std::optional<double> fallback_deg = std::nullopt);
  long long integer(const std::string& key, long long min, long long max,
                    std::optional<long long> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  // A string, one of `allowed` unless that is empty.
  std::string string(const std::string& key, const std::vector<std::string>& allowed = {},
                     std::optional<std::string> fallback = std::nullopt);
  // A sub-table; an empty one when absent and optional.
  TomlReader table(const std::string& key, bool required = false);

  // Counts keys as read that another part of the loader handles.
  void mark_read(std::initializer_list<const char*> keys) { read_.insert(keys.begin(), keys.end()); }
  // Throws InputError for the first key never read, listing the keys this table knows.
  void reject_unknown() const;
  const std::string& path() const { return path_; }
  std::string dotted(const std::string& key) const;
  const toml::node* node(const std::string& key) const;
  const toml::table& raw() const { return *table_; }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const toml::table* table_;
  std::string path_;
  std::set<std::string> read_;
  static const toml::table kEmpty;
};

}  // namespace leeway::io
