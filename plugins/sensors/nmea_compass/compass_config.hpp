#pragma once
// The nmea_compass plugin's parameters: one struct with its defaults, and the one
// strict reader from the vessel file's `params` mapping.

#include <cstdint>
#include <optional>
#include <string_view>

#include "deviation_table.hpp"
#include "sf/params.hpp"
#include "sf/time.hpp"

namespace sf {

/// The sentence types that carry a heading (docs/compass.md §3, §4.2, §5).
enum class HeadingSource : std::uint8_t { hdg, hdt, hdm, ptnthpr, os5000 };

/// "HDG", "HDT", "HDM", "PTNTHPR", "OS5000": the spelling of `heading_from`.
std::string_view to_string(HeadingSource source);
std::optional<HeadingSource> heading_source_from_string(std::string_view name);

struct CompassConfig {
  /// The one sentence type that produces measurements; nullopt ("auto") takes the
  /// first type that carries a heading in the stream.
  std::optional<HeadingSource> heading_from;
  /// Magnetic → true, east positive. nullopt: not configured (HDG's variation
  /// field is used when present, else 0 with a warning).
  std::optional<double> declination_deg;
  /// Corrections from a compass swing, applied to magnetic headings.
  DeviationTable deviation_table;
  double sigma_heading_deg = 1.0;
  double sigma_roll_pitch_deg = 1.0;
  /// The compass's output delay: t_valid = t_receive − latency.
  TimeNs latency_ns = 0;
  /// When false, sentences without `*hh` are accepted (a bad `*hh` never is).
  bool require_checksum = true;
};

/// Reads heading_from, declination_deg, deviation_table, sigma_heading_deg,
/// sigma_roll_pitch_deg, latency_ms and require_checksum; throws sf::ConfigError
/// naming the key for a bad value or an unknown key.
CompassConfig compass_config_from_yaml(const YamlNode& params);

}  // namespace sf
