// Tables for the compare tests, made in memory as read_csv would read them from a file.
#pragma once

#include <string>
#include <vector>

#include "unthrottled/scenario/csv_table.h"

namespace unthrottled::testing {

/// `rows` (each as long as `names`) of a file called `file`, its data from line 2.
inline CsvTable csv_table(const std::string& file, const std::vector<std::string>& names,
                          const std::vector<std::vector<double>>& rows) {
  CsvTable t;
  t.file = file;
  t.names = names;
  t.columns.assign(names.size(), {});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < names.size(); ++c) t.columns[c].push_back(rows[r][c]);
    t.lines.push_back(static_cast<int>(r) + 2);
  }
  return t;
}

}  // namespace unthrottled::testing
