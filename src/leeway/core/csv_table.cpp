#include "leeway/core/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::core {

namespace {

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

const std::vector<double>& CsvTable::column(std::string_view name) const {
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return columns[j];
  throw InputError(fmt::format("{}:{}: no column '{}' in the header (columns: {})", source, header_line,
                               name, fmt::join(names, ", ")));
}

std::string CsvTable::where(std::size_t row) const {
  return row < row_lines.size() ? fmt::format("{}:{}", source, row_lines[row]) : source;
}

CsvTable parse_csv(std::string_view text, const std::string& source,
                   const std::vector<std::string>& text_columns) {
  CsvTable table;
  table.source = source;
  std::vector<bool> is_text;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (line.front() == '#') {
      table.comments.emplace_back(trim(line.substr(1)));
      continue;
    }
    const auto cells = split_commas(line);
    if (table.names.empty()) {
      for (auto c : cells) {
        table.names.emplace_back(trim(c));
        is_text.push_back(std::find(text_columns.begin(), text_columns.end(),
                                    table.names.back()) != text_columns.end());
      }
      table.columns.resize(table.names.size());
      table.header_line = line_no;
      continue;
    }
    // A trailing free-text comment column may itself contain commas: extra cells beyond the
    // header are allowed only when the last column is a text column.
    if (cells.size() < table.names.size() || (cells.size() > table.names.size() && !is_text.back()))
      throw InputError(fmt::format("{}:{}: expected {} values, found {}", source, line_no,
                                   table.names.size(), cells.size()));
    for (std::size_t j = 0; j < table.names.size(); ++j) {
      if (is_text[j]) continue;
      const std::string_view cell = trim(cells[j]);
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      if (ec != std::errc() || ptr != cell.data() + cell.size() || !std::isfinite(value))
        throw InputError(fmt::format("{}:{}: column {} ('{}'): '{}' is not a finite number", source,
                                     line_no, j + 1, table.names[j], cell));
      table.columns[j].push_back(value);
    }
    ++table.row_count;
    table.row_lines.push_back(line_no);
  }
  if (table.names.empty()) throw InputError(source + ": no header line");
  return table;
}

}  // namespace leeway::core
