#pragma once
// The ysi_sonde plugin's parameters: one struct with its defaults, and the one strict
// reader from the vessel file's `params` mapping.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sf/params.hpp"
#include "sf/time.hpp"
#include "ysi_columns.hpp"

namespace sf {

/// How the sonde talks (docs/ysi-sonde.md §2, §3).
enum class YsiFormat {
  six_series,  ///< 6-series run/discrete ASCII lines over RS-232 (also the comma variant)
  sdi12,       ///< SDI-12 aM!/aD0! exchanges (6-series or EXO)
};

/// Where t_valid comes from.
enum class TimeSource {
  receive,  ///< t_receive − latency: the sonde's clock is not UTC-disciplined
  sonde,    ///< the sonde's Date/Time columns, shifted by utc_offset_h
};

struct YsiConfig {
  YsiFormat format = YsiFormat::six_series;
  /// SDI-12 address, one of 0–9, A–Z, a–z.
  char address = '0';
  /// Column order. six_series: used until (and unless) the sonde prints a header;
  /// sdi12: required, the order of the values in the D responses.
  std::vector<ColumnSpec> columns;
  /// nullopt: from the units line (or the Date column's unit in `columns`).
  std::optional<DateOrder> date_order;
  TimeSource time_source = TimeSource::receive;
  /// Sonde clock minus UTC, for time_source sonde.
  TimeNs utc_offset_ns = 0;
  /// The output delay: t_valid = t_receive − latency (time_source receive).
  TimeNs latency_ns = 0;
  /// Response lag per normalised parameter name: its value was true this long before
  /// the line's time.
  std::map<std::string, TimeNs, std::less<>> lag_ns;
};

/// Reads format, address, columns, date_order, time_source, utc_offset_h, latency_ms
/// and lag_s; throws sf::ConfigError naming file:line:col for a bad value, a key that
/// does not apply to the format, or an unknown key.
YsiConfig ysi_config_from_yaml(const YamlNode& params);

}  // namespace sf
