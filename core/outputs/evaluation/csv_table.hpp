#pragma once
// A numeric CSV file with a header row held whole in memory, read by row and
// column: for tests and small tables. What reads a dataset streams it with
// CsvReader (csv_reader.hpp), whose rules (comments, empty fields) this shares.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace sf {

class CsvTable {
 public:
  /// Reads the whole file with CsvReader, whose errors it throws.
  static CsvTable load(const std::filesystem::path& file, const std::vector<std::string>& required);

  /// Index of a column, or -1.
  int column(const std::string& name) const;
  std::size_t rows() const { return values_.size(); }
  /// NaN for an empty field, and for a column that is not there (column −1).
  double at(std::size_t row, int column) const {
    return column < 0 ? std::nan("") : values_[row][static_cast<std::size_t>(column)];
  }
  static bool empty(double v) { return std::isnan(v); }
  const std::filesystem::path& file() const { return file_; }

  /// "file:line: column 'name' (n)" for a field, for error messages: the line
  /// is the file's (comments and the header counted), the column 1-based.
  std::string where(std::size_t row, int column) const;
  /// Throws "file:line: column 'name' (n) is empty: <why>" if any of `columns` is.
  void require(std::size_t row, const std::vector<int>& columns, const std::string& why) const;

 private:
  std::filesystem::path file_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> values_;
  std::vector<int> line_of_row_;
};

}  // namespace sf
