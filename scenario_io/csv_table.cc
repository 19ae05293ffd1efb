#include "unthrottled/scenario/csv_table.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "unthrottled/scenario/input_error.h"

namespace unthrottled {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return columns[c];
  throw InputError(file + ":1: missing column '" + name + "'");
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

CsvTable read_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open file");
  CsvTable table;
  table.file = file;
  std::string line;
  int number = 0;
  if (!std::getline(in, line)) throw InputError(file + ":1: empty file, expected a header row");
  ++number;
  table.names = split(line);
  for (const auto& name : table.names)
    if (name.empty()) throw InputError(file + ":1: empty column name in the header");
  table.columns.resize(table.names.size());
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line);
    if (cells.size() != table.names.size())
      throw InputError(file + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                     " values, the header has " + std::to_string(table.names.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double value = 0.0;
      const char* begin = cells[c].data();
      const char* end = begin + cells[c].size();
      const auto r = std::from_chars(begin, end, value);
      if (r.ec != std::errc() || r.ptr != end || !std::isfinite(value))
        throw InputError(file + ":" + std::to_string(number) + ": column '" + table.names[c] +
                       "': '" + cells[c] + "' is not a finite number");
      table.columns[c].push_back(value);
    }
    table.lines.push_back(number);
  }
  return table;
}

}  // namespace unthrottled
