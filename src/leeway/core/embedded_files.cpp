#include "leeway/core/embedded_files.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "leeway/core/error.hpp"

namespace leeway::core {

std::string_view embedded_file(std::string_view path) {
  std::string known;
  for (const auto& f : embedded_files()) {
    if (f.path == path) return f.content;
    known += "\n  ";
    known += f.path;
  }
  throw std::out_of_range("no embedded file '" + std::string(path) + "'; embedded files are:" +
                          known);
}

bool is_embedded(std::string_view path) {
  for (const auto& f : embedded_files())
    if (f.path == path) return true;
  return false;
}

std::string read_data_file(const std::string& path) {
  for (const auto& f : embedded_files())
    if (f.path == path) return std::string(f.content);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": no such data file (neither on disk nor built into Leeway)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot be read");
  return ss.str();
}

}  // namespace leeway::core
