#pragma once
// The nmea_depth plugin's parameters: one struct with its defaults, and the one
// strict reader from the vessel file's `params` mapping (docs/nmea-depth.md §3).

#include <cstdint>
#include <optional>
#include <string_view>

#include "sf/params.hpp"
#include "sf/time.hpp"

namespace sf {

/// The sentences that carry a depth, in the order `auto` prefers them: DPT is
/// relative to the transducer and says where the transducer is, DBT is relative
/// to the transducer, DBS to the surface.
enum class DepthSource : std::uint8_t { dpt, dbt, dbs };

std::string_view to_string(DepthSource source);  ///< "DPT", "DBT", "DBS"

struct DepthConfig {
  /// The one sentence type that produces soundings; nullopt ("auto") takes the
  /// most preferred type seen so far.
  std::optional<DepthSource> source;
  /// The transducer's depth below the waterline. nullopt: learnt from a DPT's
  /// positive offset or from DBS − DBT, else unknown.
  std::optional<double> draft_m;
  /// 1σ of a sounding: √(sigma_m² + (sigma_fraction · depth)²) — a fixed part
  /// (resolution, bottom roughness) and one proportional to depth (sound speed).
  double sigma_m = 0.05;
  double sigma_fraction = 0.005;
  /// Shallower than this is no sounding but the transducer's ringing (its
  /// blanking distance) or a lost bottom reported as 0.
  double min_depth_m = 0.3;
  /// The sounder's output delay: t_valid = t_receive − latency.
  TimeNs latency_ns = 0;
  bool require_checksum = true;
};

/// Reads source, draft_m, sigma_m, sigma_fraction, min_depth_m, latency_ms and
/// require_checksum; throws sf::ConfigError naming the key for a bad value or an
/// unknown key.
DepthConfig depth_config_from_yaml(const YamlNode& params);

}  // namespace sf
