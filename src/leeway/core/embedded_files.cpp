#include "leeway/core/embedded_files.hpp"

#include <stdexcept>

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

}  // namespace leeway::core
