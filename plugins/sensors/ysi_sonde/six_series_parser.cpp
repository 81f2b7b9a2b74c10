#include "six_series_parser.hpp"

#include <cmath>
#include <utility>

#include "ysi_text.hpp"

namespace sf {

namespace {

// Two-digit years: the 6-series dates from the late 1990s, so 80–99 → 19xx, else 20xx.
constexpr int kTwoDigitYearPivot = 80;

struct CivilDate {
  int year = 0, month = 0, day = 0;
};

// The `#` prompt may precede output on the same line. It is blanked, not cut, and
// leading blanks stay: a fixed-width header pairs names and units by position.
std::string without_prompt(std::string_view line) {
  std::string out(line);
  for (char& c : out) {
    if (c == '#') {
      c = ' ';
    } else if (c != ' ' && c != '\t') {
      break;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '\t')) out.pop_back();
  return out;
}

// Splits "a<sep>b<sep>c" into three runs of digits.
bool three_numbers(std::string_view s, char sep, int out[3]) {
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? s.find(sep) : s.size();
    if (end == std::string_view::npos) return false;
    const std::string_view part = s.substr(0, end);
    if (!ysi::all_digits(part) || part.size() > 4) return false;
    out[i] = std::stoi(std::string(part));
    s = i < 2 ? s.substr(end + 1) : std::string_view{};
  }
  return true;
}

bool is_date_shape(std::string_view s) {
  int parts[3];
  return three_numbers(s, '/', parts);
}

bool is_time_shape(std::string_view s) {
  int parts[3];
  return three_numbers(s, ':', parts);
}

std::optional<CivilDate> parse_date(std::string_view s, DateOrder order) {
  int p[3];
  if (!three_numbers(s, '/', p)) return std::nullopt;
  CivilDate d;
  const int year_index = order == DateOrder::ymd ? 0 : 2;
  const std::size_t year_digits =
      order == DateOrder::ymd ? s.find('/') : s.size() - s.rfind('/') - 1;
  if (year_digits != 2 && year_digits != 4) return std::nullopt;
  d.year = p[year_index];
  if (year_digits == 2) d.year += d.year < kTwoDigitYearPivot ? 2000 : 1900;
  d.month = order == DateOrder::dmy ? p[1] : order == DateOrder::mdy ? p[0] : p[1];
  d.day = order == DateOrder::dmy ? p[0] : order == DateOrder::mdy ? p[1] : p[2];
  if (!days_from_civil(d.year, d.month, d.day)) return std::nullopt;
  return d;
}

std::optional<TimeNs> parse_time_of_day(std::string_view s) {
  int p[3];
  if (!three_numbers(s, ':', p) || p[0] > 23 || p[1] > 59 || p[2] > 59) return std::nullopt;
  return (p[0] * 3600 + p[1] * 60 + p[2]) * kNsPerSecond;
}

// What the sondes print in place of a value they cannot give (protocols.md §D.1
// task notes): "error"/"Error", a run of '*' (over range) or of '-' (no sensor).
bool is_error_marker(std::string_view s) {
  if (ysi::contains_ci(s, "error")) return true;
  if (s.size() < 2) return false;
  return s.find_first_not_of('*') == std::string_view::npos ||
         s.find_first_not_of('-') == std::string_view::npos;
}

bool is_name_like(std::string_view s) {
  if (s.empty() || ysi::parse_decimal(s)) return false;
  return s.find_first_of("/:()*") == std::string_view::npos;
}

bool is_names_line(const std::vector<TextField>& fields) {
  if (fields.size() < 2) return false;
  bool any_known = false;
  for (const auto& f : fields) {
    if (!is_name_like(f.text)) return false;
    any_known = any_known || is_known_column_name(f.text);
  }
  return any_known;
}

bool is_data_line(const std::vector<TextField>& fields) {
  if (fields.empty()) return false;
  const std::string_view first = fields.front().text;
  return is_date_shape(first) || is_time_shape(first) || ysi::parse_decimal(first).has_value();
}

std::string describe(const std::vector<ColumnMapping>& columns,
                     const std::vector<ColumnSpec>& specs) {
  std::string text;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) text += ", ";
    text += specs[i].name;
    if (!specs[i].unit.empty()) text += " [" + specs[i].unit + "]";
    if (columns[i].role != ColumnRole::parameter) continue;
    text += " -> " + columns[i].name + (columns[i].unit.empty() ? "" : " " + columns[i].unit);
    if (!columns[i].known) text += " (not in the YSI table: kept as sent)";
  }
  return text;
}

}  // namespace

SixSeriesParser::SixSeriesParser(const YsiConfig& config)
    : time_source_(config.time_source),
      utc_offset_ns_(config.utc_offset_ns),
      latency_ns_(config.latency_ns),
      date_order_override_(config.date_order),
      emitter_(config.lag_ns),
      specs_(config.columns) {
  for (const auto& c : specs_) columns_.push_back(map_column(c));
}

void SixSeriesParser::on_line(std::string_view raw, TimeNs t_receive_ns, SensorContext& context) {
  const std::string text = without_prompt(raw);
  const std::string_view line = text;
  if (ysi::trim(line).empty() || ysi::contains_ci(line, "stabiliz")) return;
  if (is_rule_line(line)) return;
  const auto fields = split_fields(line);
  if (pending_names_) {
    if (!is_data_line(fields)) return on_units_line(line, context);
    context.parse_error("header names line without a units line", *pending_names_);
    pending_names_.reset();
  }
  if (is_data_line(fields)) return on_data_line(line, fields, t_receive_ns, context);
  if (is_names_line(fields)) {
    pending_names_ = std::string(line);
    return;
  }
  if (ysi::contains_ci(line, "error")) context.parse_error("sonde error message", line);
}

void SixSeriesParser::on_units_line(std::string_view line, SensorContext& context) {
  const std::string names = std::move(*pending_names_);
  pending_names_.reset();
  std::string why;
  auto specs = pair_header(names, line, why);
  if (!specs) {
    return context.parse_error("header units do not line up with its names",
                               why + ": " + names + " / " + std::string(line));
  }
  set_columns(std::move(*specs), "the sonde's header", context);
}

void SixSeriesParser::set_columns(std::vector<ColumnSpec> specs, std::string_view origin,
                                  SensorContext& context) {
  if (specs == specs_) return;  // the same header again (a run restarted): nothing new
  const bool replacing = !specs_.empty();
  specs_ = std::move(specs);
  columns_.clear();
  for (const auto& c : specs_) columns_.push_back(map_column(c));
  context.log().info(std::string(replacing ? "column map replaced by " : "columns from ") +
                     std::string(origin) + ": " + describe(columns_, specs_));
}

std::optional<DateOrder> SixSeriesParser::date_order(std::size_t column) const {
  return date_order_override_ ? date_order_override_ : columns_[column].date_order;
}

void SixSeriesParser::on_data_line(std::string_view line, const std::vector<TextField>& fields,
                                   TimeNs t_receive_ns, SensorContext& context) {
  if (columns_.empty()) {
    if (!warned_no_columns_) {
      context.log().warn(
          "data lines arrive but the sonde sent no header: set `columns` in the vessel file "
          "(the sonde's Report setup order, protocols.md §D.1)");
      warned_no_columns_ = true;
    }
    return context.parse_error("data line before any header", line);
  }
  if (fields.size() != columns_.size()) return context.parse_error("wrong column count", line);

  parameters_.clear();
  std::optional<CivilDate> date;
  std::optional<TimeNs> time_of_day_ns;
  bool date_seen = false;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string_view text = fields[i].text;
    const ColumnMapping& c = columns_[i];
    if (is_error_marker(text)) return context.parse_error("sonde error value", line);
    switch (c.role) {
      case ColumnRole::date: {
        date_seen = true;
        const auto order = date_order(i);
        if (!is_date_shape(text) || (order && !(date = parse_date(text, *order))))
          return context.parse_error("malformed date", line);
        break;
      }
      case ColumnRole::time:
        if (!(time_of_day_ns = parse_time_of_day(text)))
          return context.parse_error("malformed time", line);
        break;
      case ColumnRole::parameter: {
        const auto value = ysi::parse_decimal(text);
        if (!value) return context.parse_error("non-numeric value", line);
        const double normalised = *value * c.scale + c.offset;
        // A 300-digit "value" times a unit scale (mS/cm → µS/cm) is infinite (found with
        // the fuzz target's checks): not a reading; it must not reach the survey database.
        if (!std::isfinite(normalised)) return context.parse_error("value out of range", line);
        parameters_.push_back({c.name, c.unit, normalised});
        break;
      }
    }
  }

  TimeNs t_reading_ns = t_receive_ns - latency_ns_;
  if (time_source_ == TimeSource::sonde) {
    if (!date_seen || !time_of_day_ns)
      return context.parse_error("no sonde date and time columns for time_source: sonde", line);
    if (!date) return context.parse_error("sonde date order unknown: set date_order", line);
    const auto t_local_ns = utc_to_ns(date->year, date->month, date->day, 0, 0, 0.0);
    if (!t_local_ns) return context.parse_error("malformed date", line);
    t_reading_ns = *t_local_ns + *time_of_day_ns - utc_offset_ns_;
  }
  emitter_.emit(parameters_, t_reading_ns, t_receive_ns, context);
}

}  // namespace sf
