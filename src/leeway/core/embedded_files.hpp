#pragma once
// Files from data/ and scenarios/ compiled into the library (see cmake/embed_files.cmake).

#include <string>
#include <string_view>
#include <vector>

namespace leeway::core {

struct EmbeddedFile {
  std::string_view path;     // relative to the source root, e.g. "data/foils/naca0015.csv"
  std::string_view content;  // the file's bytes
};

// Every embedded file, in a fixed order.
const std::vector<EmbeddedFile>& embedded_files();

// The content of the embedded file at `path`; throws std::out_of_range naming the path and the
// files that do exist.
std::string_view embedded_file(std::string_view path);

// True when `path` names an embedded file.
bool is_embedded(std::string_view path);

// A data file's text: the embedded file of that name, else the file on disk at `path`. Throws
// InputError naming the path when neither exists or the file cannot be read.
std::string read_data_file(const std::string& path);

}  // namespace leeway::core
