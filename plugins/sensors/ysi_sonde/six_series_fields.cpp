#include "six_series_fields.hpp"

#include "ysi_text.hpp"

namespace sf {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view unquote(std::string_view s) {
  s = ysi::trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return ysi::trim(s);
}

}  // namespace

bool is_comma_line(std::string_view line) { return line.find(',') != std::string_view::npos; }

std::vector<TextField> split_fields(std::string_view line, char separator) {
  std::vector<TextField> fields;
  if (separator == 0 && is_comma_line(line)) separator = ',';
  if (separator != 0) {
    std::size_t begin = 0;
    while (true) {
      const std::size_t comma = line.find(separator, begin);
      const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
      fields.push_back({unquote(line.substr(begin, end - begin)), end});
      if (comma == std::string_view::npos) break;
      begin = comma + 1;
    }
    return fields;
  }
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > begin) fields.push_back({line.substr(begin, i - begin), i});
  }
  return fields;
}

bool is_rule_line(std::string_view line) {
  int rule_chars = 0;
  for (char c : line) {
    if (c == '=' || c == '-') {
      ++rule_chars;
    } else if (!is_blank(c) && c != '"' && c != ',' && c != ';') {
      return false;
    }
  }
  return rule_chars >= 3;
}

std::optional<std::vector<ColumnSpec>> header_with_units_in_names(const std::vector<TextField>& fields) {
  if (fields.size() < 2) return std::nullopt;
  std::vector<ColumnSpec> specs;
  int known = 0, known_with_unit = 0;
  bool has_time = false;
  for (const auto& f : fields) {
    if (f.text.empty() || ysi::parse_decimal(f.text)) return std::nullopt;
    ColumnSpec spec = split_name_and_unit(f.text);
    const ColumnMapping m = map_column(spec);
    known += m.role != ColumnRole::text && (m.known || is_known_column_name(spec.name));
    known_with_unit += m.known && m.role == ColumnRole::parameter && !spec.unit.empty();
    has_time = has_time || m.role == ColumnRole::time || m.role == ColumnRole::datetime;
    specs.push_back(std::move(spec));
  }
  if (known < 2 || (known_with_unit == 0 && !has_time)) return std::nullopt;
  return specs;
}

std::optional<std::vector<ColumnSpec>> pair_header(std::string_view names_line, std::string_view units_line,
                                                   char separator, std::string& why) {
  const auto names = split_fields(names_line, separator);
  const auto units = split_fields(units_line, separator);
  std::vector<ColumnSpec> columns;
  for (const auto& n : names) columns.push_back({std::string(n.text), ""});

  if (separator != 0 || is_comma_line(names_line) || is_comma_line(units_line)) {
    if (names.size() != units.size()) {
      why = std::to_string(names.size()) + " names but " + std::to_string(units.size()) + " units";
      return std::nullopt;
    }
    for (std::size_t i = 0; i < names.size(); ++i) columns[i].unit = std::string(units[i].text);
    return columns;
  }

  std::vector<bool> has_unit(names.size(), false);
  for (const auto& u : units) {
    const std::size_t last = u.end - 1;
    std::size_t column = 0;
    // Column i spans (names[i-1].end, names[i].end]; the last character decides.
    while (column < names.size() && last >= names[column].end) ++column;
    if (column == names.size()) {
      why = "unit '" + std::string(u.text) + "' ends right of the last name";
      return std::nullopt;
    }
    if (has_unit[column]) {
      why = "two units under '" + columns[column].name + "'";
      return std::nullopt;
    }
    has_unit[column] = true;
    columns[column].unit = std::string(u.text);
  }
  return columns;
}

}  // namespace sf
