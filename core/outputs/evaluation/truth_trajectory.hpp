#pragma once
// A true trajectory (truth.csv of the dataset layout), looked up at any time
// near the latest one asked for: the file is read as the lookups move forward,
// so memory does not grow with its length.

#include <deque>
#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "evaluation/csv_reader.hpp"
#include "sf/geodesy.hpp"
#include "sf/time.hpp"

namespace sf {

struct TruthSample {
  TimeNs t_ns = 0;
  double lat_deg = 0, lon_deg = 0, height_m = 0;
  std::optional<Eigen::Vector3d> v_ned_mps;  ///< absent: the reference has no velocity here
  std::optional<Eigen::Vector3d> rpy_deg;    ///< absent: the reference has no attitude here
};

/// truth.csv of the dataset layout (docs/dataset-format.md): t_s (UTC seconds),
/// lat_deg, lon_deg, h_m, and optionally vn, ve, vd and roll_deg, pitch_deg,
/// yaw_deg (columns absent or fields empty where the reference has none; an RTK
/// or post-processed reference often has positions only).
class TruthTrajectory {
 public:
  /// How far back of the latest lookup samples are kept by default: more than
  /// any filter's states or fixes lag one another in a run.
  static constexpr TimeNs kDefaultKeepNs = 120 * kNsPerSecond;

  /// Checks the whole file once (so that a malformed row stops the caller before
  /// any work, naming its file, line and column) and learns its span and sample
  /// interval; rows are then read again as lookups reach them.
  static TruthTrajectory open(const std::filesystem::path& file, TimeNs keep_ns = kDefaultKeepNs);

  /// Position NED (m) in the plane(), velocity and attitude at t: a sample's own
  /// values at its time, linearly interpolated between two samples, nullopt
  /// outside the recorded span and inside a gap of the reference (an interval
  /// longer than max_interpolation_ns(): a reference with a hole in it says
  /// nothing about the hole). A time more than keep_ns before the latest one
  /// asked for is no longer held: nullopt, counted in forgotten_lookups().
  struct Pose {
    Eigen::Vector3d p_ned_m;
    std::optional<Eigen::Vector3d> v_ned_mps;
    std::optional<Eigen::Vector3d> rpy_rad;
  };
  std::optional<Pose> at(TimeNs t_ns);
  /// The time of the first sample after t, nullopt after the last: the truth's
  /// own instants, in order, for scoring at them.
  std::optional<TimeNs> sample_after(TimeNs t_ns);

  TimeNs first_ns() const { return first_ns_; }
  TimeNs last_ns() const { return last_ns_; }
  /// 2.5 times the median interval between samples (of the first 10 000).
  TimeNs max_interpolation_ns() const { return max_gap_ns_; }
  const LocalTangentPlane& plane() const { return plane_; }
  std::uint64_t forgotten_lookups() const { return forgotten_lookups_; }
  /// Samples held now (bounded by keep_ns and the file's rate).
  std::size_t held() const { return window_.size(); }

 private:
  struct Held {
    TruthSample sample;
    Eigen::Vector3d ned_m;
  };
  /// Column indices: t_s, then position, velocity and attitude triples.
  struct Columns {
    int t;
    int position[3], velocity[3], attitude[3];
    explicit Columns(const CsvReader& reader);
  };
  struct Summary;
  TruthTrajectory(const std::filesystem::path& file, const Summary& summary, TimeNs keep_ns);
  static Summary summarise(const std::filesystem::path& file);
  static TruthSample read_sample(const CsvReader& reader, const Columns& columns);
  bool read_until(TimeNs t_ns);  ///< reads until a held sample is at or after t; false at the end
  void forget_before(TimeNs t_ns);

  CsvReader reader_;
  Columns columns_;
  TimeNs keep_ns_;
  TimeNs first_ns_ = 0, last_ns_ = 0, max_gap_ns_ = 0;
  LocalTangentPlane plane_;
  std::deque<Held> window_;
  TimeNs latest_lookup_ns_ = 0;
  std::uint64_t forgotten_lookups_ = 0;
};

}  // namespace sf
