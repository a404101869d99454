#pragma once
// Small file and shell helpers shared by the tests that read outputs or spawn the CLI.

#include <sys/wait.h>

#include <cstdlib>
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

// Runs the leeway binary under test with `args` (sh syntax) in the folder `dir`, its output in
// dir/out.txt and dir/err.txt; the exit code (1000 + the status when it did not exit).
inline int run_leeway_in(const std::filesystem::path& dir, const std::string& args) {
  const std::string cmd = "cd " + quote(dir.string()) + " && " + quote(LEEWAY_BINARY) + " " + args + " >out.txt 2>err.txt";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + status;
}

}  // namespace leeway::testing
