#pragma once
// One epoch's fix assembled from the sentences of one time of day, whichever
// talkers sent them. The position comes from the best sentence of the epoch
// (GNS, then GGA, then RMC, then GLL; among several of one kind, a combined
// "GN" solution over a single constellation's, else the first), and each other
// field from the best sentence that has it: altitude and geoid separation,
// satellites and HDOP from GNS/GGA; the covariance from the epoch's GST (the
// parser falls back on DOP).

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "nmea_sentences.hpp"

namespace sf {

class FixEpoch {
 public:
  FixEpoch(TimeNs time_of_day_ns, TimeNs t_receive_ns)
      : time_of_day_ns_(time_of_day_ns), last_receive_ns_(t_receive_ns) {}

  TimeNs time_of_day_ns() const { return time_of_day_ns_; }
  TimeNs last_receive_ns() const { return last_receive_ns_; }

  /// `tag`: the sentence's first field, e.g. "GLGGA".
  void add_position(const nmea_gps::PositionReport& report, std::string_view tag);
  /// A GST's covariance for this epoch.
  void add_statistics(const Eigen::Matrix3d& cov_ned_m2) { statistics_ = cov_ned_m2; }
  /// Any sentence that belongs to the epoch: kept in the list of sources.
  void note(std::string_view tag, TimeNs t_receive_ns);

  bool has_position() const { return position_.has_value(); }
  const nmea_gps::PositionReport& position() const { return *position_; }
  bool position_is_combined() const { return position_combined_; }
  std::optional<double> altitude_msl_m() const { return altitude_msl_m_; }
  std::optional<double> geoid_separation_m() const { return separation_m_; }
  std::optional<int> satellites() const { return satellites_; }
  std::optional<double> hdop() const { return hdop_; }
  const std::optional<Eigen::Matrix3d>& statistics() const { return statistics_; }
  /// The sentences it came from, in order ("GNGGA GPGST GNRMC").
  std::string sources() const;

 private:
  TimeNs time_of_day_ns_, last_receive_ns_;
  std::optional<nmea_gps::PositionReport> position_;
  bool position_combined_ = false;  ///< from a "GN" talker
  // The sentence rank each field came from (lower is better).
  int altitude_rank_ = 99, satellites_rank_ = 99;
  std::optional<double> altitude_msl_m_, separation_m_, hdop_;
  std::optional<int> satellites_;
  std::optional<Eigen::Matrix3d> statistics_;
  // The tags seen, kept without allocating (the parser's hot path): a tag is
  // at most 5 letters in practice, 8 of them more than any receiver's cycle.
  static constexpr std::size_t kMaxTags = 8, kTagLength = 7;
  struct Tag {
    std::array<char, kTagLength> text{};
    std::size_t length = 0;
    std::string_view view() const { return {text.data(), length}; }
  };
  std::array<Tag, kMaxTags> tags_{};
  std::size_t tag_count_ = 0;
};

}  // namespace sf
