#pragma once
// Strict reading of one TOML table: every key read is checked for type and range, and keys left
// unread are errors. Messages name the file, line and column, the dotted key, the value and what
// is allowed.

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "leeway/core/param_reader.hpp"

namespace leeway::io {

// "file:line:col" for a node, or its override's text ("--set wind.from_deg=400").
std::string where(const toml::source_region& src);

// A path given in a file, made relative to that file's folder; as it is when absolute or given
// by an override or a text built into Leeway (relative to the working folder then).
std::string beside(const std::string& path, const toml::source_region& given_at);

// A value as echoed in a message: as it is up to `max` bytes, else its first `max` bytes and
// "... (N bytes)", so that a huge bad value does not flood the terminal.
std::string abbreviate(std::string_view text, std::size_t max = 80);

// The TOML implementation of core::ParamReader (see there for each call).
class TomlReader final : public core::ParamReader {
 public:
  // `path` is the dotted name of the table ("wind"), empty for the root. `origin`, when given,
  // is where("") and where() of an absent key instead of the table's own position: for a table
  // merged from several (a boat preset with the scenario's [boat] on top), where the user wrote it.
  TomlReader(const toml::table& table, std::string path, std::string origin = {});

  bool has(const std::string& key) const override;
  double number(const std::string& key, double min, double max, const char* unit,
                std::optional<double> fallback = std::nullopt) override;
  double degrees(const std::string& key, double min_deg, double max_deg,
                 std::optional<double> fallback_deg = std::nullopt) override;
  long long integer(const std::string& key, long long min, long long max,
                    std::optional<long long> fallback = std::nullopt) override;
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt) override;
  std::string string(const std::string& key, const std::vector<std::string>& allowed = {},
                     std::optional<std::string> fallback = std::nullopt) override;
  std::string data_file(const std::string& key, std::optional<std::string> fallback = std::nullopt) override;
  std::unique_ptr<core::ParamReader> section(const std::string& key, bool required = false) override;
  // A sub-table; an empty one when absent and optional.
  TomlReader table(const std::string& key, bool required = false);

  void mark_read(std::initializer_list<const char*> keys) override { read_.insert(keys.begin(), keys.end()); }
  void reject_unknown() const override;
  std::string where(const std::string& key) const override;
  const std::string& path() const { return path_; }
  std::string dotted(const std::string& key) const override;
  const toml::node* node(const std::string& key) const;
  const toml::table& raw() const { return *table_; }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const toml::table* table_;
  std::string path_;
  std::string origin_;
  std::set<std::string> read_;
  static const toml::table kEmpty;
};

}  // namespace leeway::io
