#pragma once
// YSI sonde text → sf::WaterQualitySample: the 6-series run/discrete output over
// RS-232 (docs/ysi-sonde.md §2) and the files of the same data that EcoWatch and KorEXO
// export (docs/ysi-sonde.md §4). Pure: lines and receive times in, measurements
// and error reports out through a MeasurementSink; no I/O, no clock.
//
// The column map comes from the header — a names line and a units line, optionally
// between `===` and `---` rules, fixed-width or comma/quoted; or one line whose
// fields hold their units (KorEXO: "Cond µS/cm", "Date (MM/DD/YYYY)") — or, until a
// header arrives, from the configured `columns` (a sonde with its header disabled).
// A later header that differs replaces the map (one info log line).
//
// How a line is read, in this order (leading `#` prompt characters are dropped
// first, since the prompt may precede output on the same line):
//  1. "Stabilizing…" (the discrete-sample countdown): counted, not read.
//  2. a rule line (only `=`/`-`, blanks, quotes, commas): counted, not read.
//  3. a file preamble line: `sep=;` (sets the separator; with ';' values may carry a
//     decimal comma), KorEXO's title, and its "Label:,value" lines.
//  4. after a names line, the next line is its units line, unless it is data: then
//     the names line was a header on its own (names without units, or KorEXO's).
//  5. a header line: a one-line header with units inside its fields, or a names line
//     (two or more name-like fields, at least one a known column name).
//  6. a data line: its first field is a date, a time or a number. Its fields must
//     match the column map in count (empty trailing fields aside) and kind.
//  7. anything else is text (menus, prompts, messages): not read, except that a text
//     line containing "error" is counted as a sonde error message.
// Every line lands in the YsiLineTally with what it was or why it was rejected.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lagged_sample_emitter.hpp"
#include "sf/measurement_sink.hpp"
#include "six_series_fields.hpp"
#include "ysi_config.hpp"
#include "ysi_line_tally.hpp"

namespace sf {

class SixSeriesParser {
 public:
  explicit SixSeriesParser(const YsiConfig& config);

  void on_line(std::string_view line, TimeNs t_receive_ns, MeasurementSink& sink);
  /// A line the framer cut off as too long (`start`: its first characters).
  void on_overlong_line(std::string_view start, MeasurementSink& sink) { reject("line too long", start, sink); }
  /// After a reconnect: forgets a names line waiting for its units line. The column
  /// map stays: the sonde prints its header only when a run starts.
  void reset() { pending_names_.reset(); }

  /// The columns now in use (from the header or the configuration); empty if none.
  const std::vector<ColumnSpec>& columns() const { return specs_; }
  const YsiLineTally& tally() const { return tally_; }

 private:
  bool on_preamble_line(std::string_view line, const std::vector<TextField>& fields);
  bool on_header_line(std::string_view line, const std::vector<TextField>& fields, MeasurementSink& sink);
  void on_units_line(std::string_view line, MeasurementSink& sink);
  void on_pending_names_then_data(MeasurementSink& sink);
  void set_columns(std::vector<ColumnSpec> specs, std::string_view origin, MeasurementSink& sink);
  void on_data_line(std::string_view line, const std::vector<TextField>& fields, TimeNs t_receive_ns,
                    MeasurementSink& sink);
  std::optional<DateOrder> date_order(std::size_t column) const;
  std::optional<double> number(std::string_view text);
  void reject(std::string_view reason, std::string_view line, MeasurementSink& sink);

  TimeSource time_source_;
  TimeNs utc_offset_ns_;
  TimeNs latency_ns_;
  std::optional<DateOrder> date_order_override_;
  LaggedSampleEmitter emitter_;

  char separator_ = 0;  ///< 0: commas when a line has one, else blanks
  std::vector<ColumnSpec> specs_;
  std::vector<ColumnMapping> columns_;
  std::vector<bool> warned_text_in_column_;
  std::optional<std::string> pending_names_;
  std::vector<WaterQualityParameter> parameters_;  // reused per line
  std::string decimal_point_text_;                 // reused per value with a decimal comma
  bool warned_no_columns_ = false;
  YsiLineTally tally_;
};

}  // namespace sf
