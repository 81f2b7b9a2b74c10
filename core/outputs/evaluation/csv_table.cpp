#include "evaluation/csv_table.hpp"

#include <stdexcept>

#include "evaluation/csv_reader.hpp"

namespace sf {

CsvTable CsvTable::load(const std::filesystem::path& file, const std::vector<std::string>& required) {
  CsvReader reader(file, required);
  CsvTable t;
  t.file_ = file;
  for (std::size_t i = 0; i < reader.columns(); ++i) t.names_.emplace_back(reader.name(static_cast<int>(i)));
  while (reader.next()) {
    std::vector<double>& row = t.values_.emplace_back(reader.columns());
    for (std::size_t i = 0; i < row.size(); ++i) row[i] = reader.at(static_cast<int>(i));
    t.line_of_row_.push_back(reader.line());
  }
  return t;
}

std::string CsvTable::where(std::size_t row, int column) const {
  std::string out = file_.string() + ":" + std::to_string(line_of_row_[row]);
  if (column >= 0)
    out += ": column '" + names_[static_cast<std::size_t>(column)] + "' (" + std::to_string(column + 1) + ")";
  return out;
}

void CsvTable::require(std::size_t row, const std::vector<int>& columns, const std::string& why) const {
  for (int c : columns)
    if (c >= 0 && empty(at(row, c))) throw std::runtime_error(where(row, c) + " is empty: " + why);
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace sf
