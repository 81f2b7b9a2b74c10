#pragma once
// The nmea_speed_log plugin's parameters: one struct with its defaults, and the
// one strict reader from the vessel file's `params` mapping (docs/nmea-speed-log.md §3).

#include <cstdint>
#include <optional>
#include <string_view>

#include "sf/params.hpp"
#include "sf/time.hpp"

namespace sf {

/// The sentences that carry a speed through the water, in the order `auto`
/// prefers them: VBW has the transverse component too, VHW only the forward one.
enum class WaterSpeedSource : std::uint8_t { vbw, vhw };

std::string_view to_string(WaterSpeedSource source);  ///< "VBW", "VHW"

struct SpeedLogConfig {
  /// The one sentence type that produces measurements; nullopt ("auto") takes the
  /// most preferred type seen so far.
  std::optional<WaterSpeedSource> source;
  /// Multiplies every speed: a log's calibration from runs over a measured mile.
  double calibration_factor = 1.0;
  /// 1σ of each component: √(sigma_mps² + (sigma_fraction · speed)²).
  double sigma_mps = 0.05;
  double sigma_fraction = 0.02;
  /// The log's output delay: t_valid = t_receive − latency.
  TimeNs latency_ns = 0;
  bool require_checksum = true;
};

/// Reads source, calibration_factor, sigma_mps, sigma_fraction, latency_ms and
/// require_checksum; throws sf::ConfigError naming the key for a bad value or an
/// unknown key.
SpeedLogConfig speed_log_config_from_yaml(const YamlNode& params);

}  // namespace sf
