#include "evaluation/csv_table.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace sf {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string field = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!field.empty() && (field.back() == '\r' || field.back() == ' ')) field.pop_back();
    while (!field.empty() && field.front() == ' ') field.erase(field.begin());
    out.push_back(field);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

CsvTable CsvTable::load(const std::filesystem::path& file, const std::vector<std::string>& required) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  CsvTable t;
  t.file_ = file;
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);  // a UTF-8 byte-order mark
    if (line.empty() || line[0] == '#') continue;
    if (t.names_.empty()) {
      t.names_ = split(line);
      for (const auto& r : required)
        if (t.column(r) < 0) fail("missing column '" + r + "'");
      continue;
    }
    const auto fields = split(line);
    if (fields.size() != t.names_.size())
      fail("expected " + std::to_string(t.names_.size()) + " fields, got " + std::to_string(fields.size()));
    std::vector<double> row(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i].empty()) {
        row[i] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      const auto [end, ec] = std::from_chars(fields[i].data(), fields[i].data() + fields[i].size(), row[i]);
      if (ec != std::errc() || end != fields[i].data() + fields[i].size() || !std::isfinite(row[i]))
        fail("column '" + t.names_[i] + "': '" + fields[i] + "' is not a number");
    }
    t.values_.push_back(std::move(row));
    t.line_of_row_.push_back(line_no);
  }
  if (t.names_.empty()) throw std::runtime_error(file.string() + ": empty (no header row)");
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
