#include "evaluation/csv_reader.hpp"

#include <charconv>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace sf {

namespace {

std::string_view trimmed(std::string_view field) {
  while (!field.empty() && (field.back() == '\r' || field.back() == ' ' || field.back() == '\n'))
    field.remove_suffix(1);
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  return field;
}

// Calls `on_field(index, field)` for each comma-separated field of `line`, trimmed.
template <typename OnField>
std::size_t for_each_field(std::string_view line, OnField on_field) {
  std::size_t index = 0;
  while (true) {
    const std::size_t comma = line.find(',');
    on_field(index++, trimmed(line.substr(0, comma)));
    if (comma == std::string_view::npos) return index;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace

CsvReader::CsvReader(const std::filesystem::path& file, const std::vector<std::string>& required)
    : file_(file), in_(std::fopen(file.c_str(), "rb")) {
  if (!in_) throw std::runtime_error(file.string() + ": cannot open");
  std::string_view line;
  while (read_line(line)) {
    if (line_ == 1 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);  // a UTF-8 byte-order mark
    if (trimmed(line).empty() || line.front() == '#') continue;
    for_each_field(line, [&](std::size_t, std::string_view name) { names_.emplace_back(name); });
    for (const auto& r : required)
      if (column(r) < 0) throw std::runtime_error(where(-1) + ": missing column '" + r + "'");
    row_.resize(names_.size());
    return;
  }
  throw std::runtime_error(file.string() + ": empty (no header row)");
}

bool CsvReader::read_line(std::string_view& line) {
  const ssize_t n = ::getline(&buffer_->data, &buffer_->capacity, in_.get());
  if (n < 0) {
    if (std::ferror(in_.get())) throw std::runtime_error(where(-1) + ": read error");
    return false;
  }
  ++line_;
  line = std::string_view(buffer_->data, static_cast<std::size_t>(n));
  return true;
}

bool CsvReader::next() {
  std::string_view line;
  while (read_line(line)) {
    if (trimmed(line).empty() || line.front() == '#') continue;
    const std::size_t width = names_.size();
    const std::size_t fields = for_each_field(line, [&](std::size_t i, std::string_view field) {
      if (i >= width) return;
      double& value = row_[i];
      if (field.empty()) {
        value = std::numeric_limits<double>::quiet_NaN();
        return;
      }
      const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
      if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(value))
        throw std::runtime_error(where(-1) + ": column '" + names_[i] + "': '" + std::string(field) +
                                 "' is not a number");
    });
    if (fields != width)
      throw std::runtime_error(where(-1) + ": expected " + std::to_string(width) + " fields, got " +
                               std::to_string(fields));
    return true;
  }
  return false;
}

int CsvReader::column(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

std::string CsvReader::where(int line, int column) const {
  std::string out = file_.string() + ":" + std::to_string(line);
  if (column >= 0)
    out += ": column '" + names_[static_cast<std::size_t>(column)] + "' (" + std::to_string(column + 1) + ")";
  return out;
}

double CsvReader::time_s(int column) const {
  constexpr double kLimit_s = 4e9;
  const double t = at(column);
  if (!(std::abs(t) <= kLimit_s))
    throw std::runtime_error(where(column) + ": " + std::to_string(t) +
                             " s is outside ±4e9 s, the times of the dataset layout (seconds since 1970)");
  return t;
}

void CsvReader::require(std::span<const int> columns, std::string_view why) const {
  for (int c : columns)
    if (c >= 0 && empty(at(c))) throw std::runtime_error(where(c) + " is empty: " + std::string(why));
}

}  // namespace sf
