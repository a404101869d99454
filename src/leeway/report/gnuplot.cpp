#include "leeway/report/gnuplot.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::report {

std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

namespace {

// A path for /bin/sh: single-quoted, embedded single quotes closed, escaped and reopened.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string png_preamble(const std::string& png_path, int width_px, int height_px) {
  return fmt::format(
      "set terminal pngcairo size {},{} font 'Sans,13' linewidth 1.5\n"
      "set output {}\n"
      "set datafile separator ','\n"
      "set grid lc rgb '#d0d0d0'\n"
      "set key box opaque\n"
      "set border lw 1\n",
      width_px, height_px, gp_quote(png_path));
}

void FigureBatch::add(const std::string& script_path, const std::string& script) {
  {
    std::ofstream out(script_path, std::ios::binary);
    if (!out) throw core::OutputError(script_path + ": cannot be written");
    out << script;
    out.close();
    if (!out) throw core::OutputError(script_path + ": cannot be written");
  }
  scripts_.push_back(script_path);
}

void FigureBatch::draw() {
  if (scripts_.empty()) return;
  const std::vector<std::string> scripts = std::move(scripts_);
  scripts_.clear();
  // gnuplot runs its arguments in order, `-e` commands and files alike, and stops at the first
  // error with a message naming the file and line. Its messages go to a log beside the first
  // script, quoted here if it fails.
  std::string cmd = "gnuplot";
  for (const auto& s : scripts) cmd += " -e reset " + shell_quote(s);
  const std::string log = scripts.front() + ".log";
  cmd += " > " + shell_quote(log) + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (status != 0) {
    std::ifstream in(log);
    std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (said.size() > 600) said = "..." + said.substr(said.size() - 600);
    throw core::OutputError(fmt::format(
        "gnuplot failed on {}{} (status {}); is gnuplot installed? scripts/setup.sh installs it. gnuplot said: {}",
        scripts.front(), scripts.size() > 1 ? fmt::format(" and {} more scripts", scripts.size() - 1) : "",
        status, said));
  }
  std::filesystem::remove(log);
}

void run_gnuplot(const std::string& script_path, const std::string& script) {
  FigureBatch batch;
  batch.add(script_path, script);
  batch.draw();
}

}  // namespace leeway::report
