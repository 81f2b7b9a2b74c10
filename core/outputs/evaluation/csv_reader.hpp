#pragma once
// A numeric CSV file with a header row, read one row at a time by column name:
// the dataset layout (docs/dataset-format.md) and the simulator's truth files.
// Memory does not grow with the file: one line and one row of values are held,
// both reused from row to row.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

class CsvReader {
 public:
  /// Opens `file` and reads its header row (lines that are empty or start with
  /// '#' are skipped, a UTF-8 byte-order mark too). Throws std::runtime_error
  /// "file: cannot open", "file: empty (no header row)" or "file:line: missing
  /// column 'name'".
  CsvReader(const std::filesystem::path& file, const std::vector<std::string>& required);

  /// Reads the next data row; false at the end of the file. Throws
  /// "file:line: …" for a row of the wrong width or a field that is not a number.
  bool next();

  /// Index of a column, or -1.
  int column(std::string_view name) const;
  std::size_t columns() const { return names_.size(); }
  const std::string& name(int column) const { return names_[static_cast<std::size_t>(column)]; }
  /// The current row's value: NaN for an empty field ("no data") and for a
  /// column that is not there (column −1).
  double at(int column) const { return column < 0 ? std::nan("") : row_[static_cast<std::size_t>(column)]; }
  static bool empty(double v) { return std::isnan(v); }

  /// The current row's line in the file (comments and the header counted).
  int line() const { return line_; }
  const std::filesystem::path& file() const { return file_; }
  /// "file:line: column 'name' (n)" for a field of the current row, for error
  /// messages (the column 1-based; without it for column −1).
  std::string where(int column) const { return where(line_, column); }
  std::string where(int line, int column) const;
  /// The current row's time (seconds since 1970, UTC) in `column`: throws
  /// "file:line: column 'name' (n): … outside …" beyond ±4e9 s (the years 1843 to
  /// 2096), so that every difference of two times stays a valid nanosecond count.
  double time_s(int column) const;
  /// Throws "file:line: column 'name' (n) is empty: <why>" if any of `columns` is.
  void require(std::span<const int> columns, std::string_view why) const;
  void require(std::initializer_list<int> columns, std::string_view why) const {
    require(std::span<const int>(columns.begin(), columns.size()), why);
  }

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  struct LineBuffer {
    char* data = nullptr;
    std::size_t capacity = 0;
    ~LineBuffer() { std::free(data); }
  };

  bool read_line(std::string_view& line);

  std::filesystem::path file_;
  std::unique_ptr<std::FILE, Closer> in_;
  std::unique_ptr<LineBuffer> buffer_ = std::make_unique<LineBuffer>();
  std::vector<std::string> names_;
  std::vector<double> row_;
  int line_ = 0;
};

}  // namespace sf
