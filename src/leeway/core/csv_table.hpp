#pragma once
// Reads the numeric CSV files of data/: lines starting with '#' are provenance and comments, the
// first other line names the columns, every further line holds one number per column.

#include <string>
#include <string_view>
#include <vector>

namespace leeway::core {

struct CsvTable {
  std::string source;                        // file name, for error messages
  std::vector<std::string> names;            // column names from the header
  std::vector<std::vector<double>> columns;  // columns[j][i]: row i of column j
  std::vector<std::string> comments;         // the '#' lines, without the '#'

  // The column called `name`; throws InputError naming the file and the columns it has.
  const std::vector<double>& column(std::string_view name) const;
  std::size_t rows() const { return row_count; }
  // "file:line" of data row i, for messages about it.
  std::string where(std::size_t row) const;
  std::size_t row_count = 0;                 // data lines read
  std::vector<int> row_lines;                // the file's line number of each data row
  int header_line = 0;                       // and of the header
};

// Parses `text`; errors name `source`, the line and the column. Cells that are not finite
// numbers (NaN and infinities included) are rejected, except in columns listed in
// `text_columns`, which are skipped.
CsvTable parse_csv(std::string_view text, const std::string& source,
                   const std::vector<std::string>& text_columns = {});

}  // namespace leeway::core
