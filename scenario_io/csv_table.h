// Reading numeric CSV files written by this program or edited by users (references,
// trajectories): a header row of column names, then rows of finite numbers. Errors name
// the file and line (`FILE:LINE: what`, InputError).
#pragma once

#include <string>
#include <vector>

namespace unthrottled {

struct CsvTable {
  std::string file;
  std::vector<std::string> names;             ///< header
  std::vector<std::vector<double>> columns;   ///< columns[c][row]
  std::vector<int> lines;                     ///< file line of each row (1-based)

  std::size_t rows() const { return lines.size(); }
  /// The column called `name`; throws `FILE:1: missing column 'name'`.
  const std::vector<double>& column(const std::string& name) const;
  bool has(const std::string& name) const;
};

/// Reads `file`; every cell must be a finite number and every row as long as the header.
CsvTable read_csv(const std::string& file);

}  // namespace unthrottled
