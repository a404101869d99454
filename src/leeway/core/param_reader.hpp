#pragma once
// The reading side of one section of a scenario file, as boats and controllers see it: every key
// read is checked for type and range, and every error names where the value came from (file, line
// and column, or the --set text). Boats and controllers read their own sections through this
// interface, so they do not depend on the file format (io/toml_reader.hpp implements it for TOML).

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace leeway::core {

class ParamReader {
 public:
  virtual ~ParamReader() = default;

  virtual bool has(const std::string& key) const = 0;
  // A number in [min, max] (unit for messages); integers are accepted as numbers.
  virtual double number(const std::string& key, double min, double max, const char* unit,
                        std::optional<double> fallback = std::nullopt) = 0;
  // An angle given in degrees in [min_deg, max_deg], returned in radians.
  virtual double degrees(const std::string& key, double min_deg, double max_deg,
                         std::optional<double> fallback_deg = std::nullopt) = 0;
  virtual long long integer(const std::string& key, long long min, long long max,
                            std::optional<long long> fallback = std::nullopt) = 0;
  virtual bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt) = 0;
  // A string, one of `allowed` unless that is empty.
  virtual std::string string(const std::string& key, const std::vector<std::string>& allowed = {},
                             std::optional<std::string> fallback = std::nullopt) = 0;
  // A data file named by `key`: a file built into Leeway ("data/foils/x.csv") or a path on disk,
  // relative to the file the key was written in (to the working folder for --set values). The
  // file must exist; the result is the embedded name or the resolved path.
  virtual std::string data_file(const std::string& key,
                                std::optional<std::string> fallback = std::nullopt) = 0;
  // A sub-section; an empty one when absent and optional.
  virtual std::unique_ptr<ParamReader> section(const std::string& key, bool required = false) = 0;

  // Counts keys as read that another part of the reader handles.
  virtual void mark_read(std::initializer_list<const char*> keys) = 0;
  // Throws InputError for the first key never read, listing the keys this section knows.
  virtual void reject_unknown() const = 0;
  // Where `key` was written ("file:line:col", or the --set text), or where the section was when
  // the key is absent: the prefix of an error about it.
  virtual std::string where(const std::string& key) const = 0;
  // The key with its section's path: "controller.d_T_m".
  virtual std::string dotted(const std::string& key) const = 0;
};

}  // namespace leeway::core
