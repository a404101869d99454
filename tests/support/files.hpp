#pragma once
// Small file and shell helpers shared by the tests that read outputs or spawn the CLI.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace leeway::testing {

// The whole content of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `s` quoted for sh: inside single quotes, each ' written as '\''.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace leeway::testing
