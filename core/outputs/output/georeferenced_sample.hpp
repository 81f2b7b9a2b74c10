#pragma once
// A survey record — a water-quality sample, a depth sounding or any other
// quantity — tied to where and when it was taken.

#include <cstdint>
#include <string>
#include <vector>

#include "sf/iho_s44.hpp"
#include "sf/measurement.hpp"

namespace sf {

/// Quality flags of a georeferenced sample (a bit set: 0 is a clean sample).
enum SampleFlag : std::uint32_t {
  kSampleNoFix = 1u << 0,          ///< no valid position existed: position fields are NaN
  kSampleExtrapolated = 1u << 1,   ///< no state after (or before) it: predicted forward (or carried back)
  kSampleDeadReckoning = 1u << 2,  ///< the filter was dead reckoning (no recent GPS)
  kSampleNoAttitude = 1u << 3,     ///< the lever arm could not be rotated: its horizontal part
                                   ///< is counted as uncertainty instead
  kSampleStateGap = 1u << 4,       ///< the bracketing states were more than 2 s apart
};

/// What a georeferenced record holds; each has a layer of its own in the survey
/// database ("samples", "soundings", "quantities").
enum class SurveyRecord : std::uint8_t { water_quality, sounding, quantity };

std::string_view layer_name(SurveyRecord record);

struct GeoreferencedSample {
  SurveyRecord record = SurveyRecord::water_quality;
  std::string sensor;
  std::uint64_t seq = 0;
  TimeNs t_ns = 0;  ///< time of validity (after the sensor's lag)
  /// Its values, a column each. A sounding's: depth_below_transducer and
  /// sounder_sigma, and with a known draft depth (below the water surface),
  /// sigma_depth and draft, all in m. A Quantity's: its name (name_0, name_1, … for
  /// several values) and name_sigma where given.
  std::vector<WaterQualityParameter> parameters;
  /// Where it was taken, WGS-84; NaN without a fix: the probe's position (its
  /// mounting lever arm applied) — for a sounding the sounded point on the bottom
  /// (the transducer's lever arm plus the depth along the beam), so height_m is
  /// the bottom's height above the ellipsoid and sigma_down_m/v95_m its vertical
  /// uncertainty (the position's, the attitude's and the sounder's).
  double lat_deg = 0, lon_deg = 0, height_m = 0;
  double sigma_north_m = 0, sigma_east_m = 0, sigma_down_m = 0;  ///< 1σ
  double h95_m = 0, v95_m = 0;                                   ///< 95 % horizontal radius and vertical bound
  std::uint32_t flags = 0;
  std::string filter;  ///< whose states placed it

  bool has(SampleFlag f) const { return (flags & f) != 0; }
};

std::string sample_flags_text(std::uint32_t flags);

/// The depth an IHO S-44 limit grows with: the record's own, below the surface
/// (a sounding's "depth", else its depth below the transducer; a sonde's
/// "depth"); NaN when it has none (the limits' fixed parts apply).
double record_depth_m(const GeoreferencedSample& s);

/// The most stringent IHO S-44 order the record's h95_m meets at its depth.
IhoOrder iho_s44_order_of(const GeoreferencedSample& s);

}  // namespace sf
