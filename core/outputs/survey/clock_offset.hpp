#pragma once
// The offset of a sonde's clock, found by matching its own log against the samples
// it streamed live (docs/ysi-sonde.md §8). A sonde that
// logs and streams the same readings writes the same values in both: a logged
// reading whose values equal exactly one live sample's votes for t_log − t_live;
// the median vote is the offset (a clock error plus the live path's latency error),
// its spread the median absolute deviation of the votes.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sf/time.hpp"

namespace sf {

/// One sample as values by survey column name, and its time.
struct TimedValues {
  TimeNs t_ns = 0;
  std::map<std::string, double> values;
};

struct ClockOffsetEstimate {
  double offset_s = 0;    ///< t_log − t_live: subtract it from the log's times
  double spread_s = 0;    ///< median absolute deviation of the votes
  std::size_t votes = 0;  ///< logged readings matched to exactly one live sample
};

/// nullopt when no logged reading matches a live one.
std::optional<ClockOffsetEstimate> estimate_clock_offset(const std::vector<TimedValues>& logged,
                                                         const std::vector<TimedValues>& live);

/// A key equal for two samples exactly when their values are (for matching).
std::string values_key(const std::map<std::string, double>& values);

}  // namespace sf
