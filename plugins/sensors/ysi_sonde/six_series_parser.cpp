#include "six_series_parser.hpp"

#include <cmath>
#include <utility>

#include "ysi_text.hpp"
#include "ysi_timestamps.hpp"

namespace sf {

namespace {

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

// What the sondes print in place of a value they cannot give (docs/ysi-sonde.md §2
// task notes): "error"/"Error", a run of '*' (over range) or of '-' (no sensor).
bool is_error_marker(std::string_view s) {
  if (ysi::contains_ci(s, "error")) return true;
  if (s.size() < 2) return false;
  return s.find_first_not_of('*') == std::string_view::npos || s.find_first_not_of('-') == std::string_view::npos;
}

// An empty field, or KorEXO's "NA": this row has no reading of this parameter.
bool is_no_reading(std::string_view s) {
  const std::string lower = ysi::to_lower(s);
  return lower.empty() || lower == "na" || lower == "n/a";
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
    // A text column ("Site", "Station") alone does not make a YSI header.
    any_known =
        any_known || (is_known_column_name(f.text) && map_column({std::string(f.text), ""}).role != ColumnRole::text);
  }
  return any_known;
}

bool is_data_line(const std::vector<TextField>& fields) {
  if (fields.empty()) return false;
  const std::string_view first = fields.front().text;
  return ysi::is_date_shape(first) || ysi::is_time_shape(first) || ysi::is_datetime_shape(first) ||
         ysi::parse_decimal(first).has_value();
}

bool has_any_unit(const std::vector<ColumnSpec>& specs) {
  for (const auto& s : specs)
    if (!s.unit.empty()) return true;
  return false;
}

std::string describe(const std::vector<ColumnMapping>& columns, const std::vector<ColumnSpec>& specs) {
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
      specs_(config.columns),
      columns_(map_columns(specs_)) {
  warned_text_in_column_.assign(columns_.size(), false);
}

void SixSeriesParser::reject(std::string_view reason, std::string_view line, MeasurementSink& sink) {
  tally_.reject(reason);
  sink.reject(reason, line);
}

void SixSeriesParser::on_line(std::string_view raw, TimeNs t_receive_ns, MeasurementSink& sink) {
  const std::string text = without_prompt(raw);
  const std::string_view line = text;
  if (ysi::trim(line).empty()) return;
  if (line.find('\0') != std::string_view::npos) return reject("NUL bytes in line", {}, sink);
  if (ysi::contains_ci(line, "stabiliz")) {
    ++tally_.stabilizing_lines;
    return;
  }
  if (is_rule_line(line)) {
    ++tally_.rule_lines;
    return;
  }
  const auto fields = split_fields(line, separator_);
  const bool data = is_data_line(fields);
  if (pending_names_) {
    if (!data) return on_units_line(line, sink);
    on_pending_names_then_data(sink);
  }
  if (data) return on_data_line(line, fields, t_receive_ns, sink);
  if (on_preamble_line(line, fields) || on_header_line(line, fields, sink)) return;
  if (ysi::contains_ci(line, "error")) return reject("sonde error message", line, sink);
  tally_.text(line);
}

bool SixSeriesParser::on_preamble_line(std::string_view line, const std::vector<TextField>& fields) {
  // Excel's separator declaration, which European exports carry: with ';' the
  // values may use a decimal comma.
  const std::string lower = ysi::to_lower(ysi::trim(line));
  if (lower.starts_with("sep=") && lower.size() == 5) {
    separator_ = lower[4];
    ++tally_.preamble_lines;
    return true;
  }
  // KorEXO's title line and its "Label:,value" lines (file creation time, sensor
  // serial numbers, the MEAN VALUE / STANDARD DEVIATION rows under the data).
  bool labelled = ysi::contains_ci(line, "korexo") || ysi::contains_ci(line, "kor export");
  for (const auto& f : fields) labelled = labelled || f.text.ends_with(':');
  if (labelled) ++tally_.preamble_lines;
  return labelled;
}

bool SixSeriesParser::on_header_line(std::string_view line, const std::vector<TextField>& fields,
                                     MeasurementSink& sink) {
  auto one_line = header_with_units_in_names(fields);
  if (one_line && has_any_unit(*one_line)) {
    ++tally_.header_lines;
    set_columns(std::move(*one_line), "the file's header", sink);
    return true;
  }
  if (!one_line && !is_names_line(fields)) return false;
  ++tally_.header_lines;
  pending_names_ = std::string(line);
  return true;
}

void SixSeriesParser::on_units_line(std::string_view line, MeasurementSink& sink) {
  const std::string names = std::move(*pending_names_);
  pending_names_.reset();
  std::string why;
  auto specs = pair_header(names, line, separator_, why);
  if (!specs) {
    return reject("header units do not line up with its names", why + ": " + names + " / " + std::string(line), sink);
  }
  ++tally_.header_lines;
  set_columns(std::move(*specs), "the sonde's header", sink);
}

void SixSeriesParser::on_pending_names_then_data(MeasurementSink& sink) {
  const std::string names = std::move(*pending_names_);
  pending_names_.reset();
  // A header of names only (a spreadsheet's "DateTime,Temp,SpCond"): the names are
  // the columns, without units.
  auto specs = header_with_units_in_names(split_fields(names, separator_));
  if (!specs) return reject("header names line without a units line", names, sink);
  set_columns(std::move(*specs), "the file's header", sink);
}

void SixSeriesParser::set_columns(std::vector<ColumnSpec> specs, std::string_view origin, MeasurementSink& sink) {
  if (specs == specs_) return;  // the same header again (a run restarted): nothing new
  const bool replacing = !specs_.empty();
  specs_ = std::move(specs);
  columns_ = map_columns(specs_);
  warned_text_in_column_.assign(columns_.size(), false);
  sink.note(LogLevel::info, std::string(replacing ? "column map replaced by " : "columns from ") + std::string(origin) +
                                ": " + describe(columns_, specs_));
}

std::optional<DateOrder> SixSeriesParser::date_order(std::size_t column) const {
  return date_order_override_ ? date_order_override_ : columns_[column].date_order;
}

std::optional<double> SixSeriesParser::number(std::string_view text) {
  if (separator_ != ';' || text.find(',') == std::string_view::npos) return ysi::parse_decimal(text);
  decimal_point_text_.assign(text);
  for (char& c : decimal_point_text_)
    if (c == ',') c = '.';
  return ysi::parse_decimal(decimal_point_text_);
}

void SixSeriesParser::on_data_line(std::string_view line, const std::vector<TextField>& fields, TimeNs t_receive_ns,
                                   MeasurementSink& sink) {
  if (columns_.empty()) {
    if (!warned_no_columns_) {
      sink.note(LogLevel::warn,
                "data lines arrive but no header was recognised: set `columns` in the vessel file "
                "(the sonde's Report setup order, docs/ysi-sonde.md)");
      warned_no_columns_ = true;
    }
    return reject("data line before any header", line, sink);
  }
  // Spreadsheets pad rows with empty fields; anything else must match the header.
  std::size_t count = fields.size();
  while (count > columns_.size() && fields[count - 1].text.empty()) --count;
  if (count != columns_.size()) return reject("wrong column count", line, sink);

  parameters_.clear();
  std::optional<ysi::CivilDate> date;
  std::optional<double> seconds_of_day;
  std::optional<TimeNs> datetime_ns;
  double fraction = 0.0;
  bool date_seen = false, order_unknown = false;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string_view text = fields[i].text;
    const ColumnMapping& c = columns_[i];
    switch (c.role) {
      case ColumnRole::date:
      case ColumnRole::datetime: {
        date_seen = true;
        const bool joint = c.role == ColumnRole::datetime;
        if (!(joint ? ysi::is_datetime_shape(text) : ysi::is_date_shape(text)))
          return reject(joint ? "malformed date and time" : "malformed date", line, sink);
        auto order = date_order(i);
        if (!order && ysi::is_year_first(text)) order = DateOrder::ymd;
        if (!order) {
          order_unknown = true;
          break;
        }
        const bool read = joint ? (datetime_ns = ysi::parse_datetime(text, *order)).has_value()
                                : (date = ysi::parse_date(text, *order)).has_value();
        if (read) break;
        const std::string date_text(text.substr(0, text.find_first_of(" T")));
        if (const auto other = ysi::order_that_reads(date_text); other && *other != *order) {
          return reject("date not in the header's order",
                        date_text + " reads as " + std::string(to_string(*other)) + ", not as " +
                            std::string(to_string(*order)) + ": set date_order: " + std::string(to_string(*other)) +
                            " (KorEXO writes dates in the exporting computer's locale)",
                        sink);
        }
        return reject(joint ? "malformed date and time" : "malformed date", line, sink);
      }
      case ColumnRole::time:
        if (!(seconds_of_day = ysi::parse_time_of_day(text))) return reject("malformed time", line, sink);
        break;
      case ColumnRole::time_fraction: {
        const auto f = text.empty() ? std::optional<double>(0.0) : number(text);
        if (!f || *f < 0.0 || *f >= 1.0) return reject("malformed time fraction", line, sink);
        fraction = *f;
        break;
      }
      case ColumnRole::text: break;
      case ColumnRole::parameter: {
        if (is_no_reading(text)) break;  // e.g. a sensor added mid-file
        if (is_error_marker(text)) return reject("sonde error value", line, sink);
        const auto value = number(text);
        if (!value && !c.known) {
          // A column the table does not know, holding text: not a parameter.
          if (!warned_text_in_column_[i]) {
            sink.note(LogLevel::warn, "column '" + specs_[i].name + "' holds text ('" + std::string(text) +
                                          "'): not read as a parameter");
            warned_text_in_column_[i] = true;
          }
          break;
        }
        if (!value) return reject("non-numeric value", line, sink);
        const double normalised = *value * c.scale + c.offset;
        // A 300-digit "value" times a unit scale (mS/cm → µS/cm) is infinite (found with
        // the fuzz target's checks): not a reading; it must not reach the survey database.
        if (!std::isfinite(normalised)) return reject("value out of range", line, sink);
        parameters_.push_back({c.name, c.unit, normalised});
        break;
      }
    }
  }
  if (parameters_.empty()) return reject("line without any value", line, sink);

  TimeNs t_reading_ns = t_receive_ns - latency_ns_;
  if (time_source_ == TimeSource::sonde) {
    if (!datetime_ns && !order_unknown && (!date_seen || !seconds_of_day))
      return reject("no sonde date and time columns for time_source: sonde", line, sink);
    if (order_unknown) return reject("sonde date order unknown: set date_order", line, sink);
    const auto t_local_ns = datetime_ns ? std::optional<TimeNs>(*datetime_ns + seconds_to_ns(fraction))
                                        : ysi::to_time_ns(*date, *seconds_of_day + fraction);
    if (!t_local_ns) return reject("malformed date", line, sink);
    t_reading_ns = *t_local_ns - utc_offset_ns_;
  }
  ++tally_.sample_lines;
  emitter_.emit(parameters_, t_reading_ns, t_receive_ns, sink);
}

}  // namespace sf
