#pragma once
// A numeric CSV file with a header row, read by column name: what the dataset
// layout (docs/dataset-format.md) and the simulator's truth files are.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace sf {

class CsvTable {
 public:
  /// Reads the whole file. Throws std::runtime_error "file:line: message" for a
  /// missing required column, a row of the wrong width or a non-numeric field.
  /// Empty fields read as NaN ("no data").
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
