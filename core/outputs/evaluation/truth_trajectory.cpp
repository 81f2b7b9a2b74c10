#include "evaluation/truth_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

namespace sf {

namespace {

/// b − a for a < b, saturated at the largest TimeNs (times far apart overflow a difference).
TimeNs interval_ns(TimeNs a, TimeNs b) {
  const std::uint64_t d = static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a);
  return d > static_cast<std::uint64_t>(std::numeric_limits<TimeNs>::max()) ? std::numeric_limits<TimeNs>::max()
                                                                            : static_cast<TimeNs>(d);
}

const std::vector<std::string> kRequiredColumns{"t_s", "lat_deg", "lon_deg", "h_m"};

// Three columns that are given together or not at all in a row.
std::optional<Eigen::Vector3d> optional_triple(const CsvReader& r, const int (&c)[3], const char* what) {
  int present = 0;
  for (int i : c) present += CsvReader::empty(r.at(i)) ? 0 : 1;
  if (present == 0) return std::nullopt;
  if (present < 3) {
    for (int i : c)
      if (CsvReader::empty(r.at(i)))
        throw std::runtime_error(r.where(i) + " is empty while the rest of the " + what +
                                 " is given: give all three or none");
  }
  return Eigen::Vector3d(r.at(c[0]), r.at(c[1]), r.at(c[2]));
}

Eigen::Vector3d radians(const Eigen::Vector3d& deg) { return deg * (kPi / 180.0); }

}  // namespace

TruthTrajectory::Columns::Columns(const CsvReader& r)
    : t(r.column("t_s")),
      position{r.column("lat_deg"), r.column("lon_deg"), r.column("h_m")},
      velocity{r.column("vn"), r.column("ve"), r.column("vd")},
      attitude{r.column("roll_deg"), r.column("pitch_deg"), r.column("yaw_deg")} {}

struct TruthTrajectory::Summary {
  TruthSample first;
  TimeNs last_ns = 0;
  TimeNs max_gap_ns = 0;
};

TruthSample TruthTrajectory::read_sample(const CsvReader& r, const Columns& c) {
  r.require({c.t, c.position[0], c.position[1], c.position[2]}, "a truth row needs t_s, lat_deg, lon_deg and h_m");
  TruthSample s;
  s.t_ns = seconds_to_ns(r.time_s(c.t));
  s.lat_deg = r.at(c.position[0]);
  s.lon_deg = r.at(c.position[1]);
  s.height_m = r.at(c.position[2]);
  s.v_ned_mps = optional_triple(r, c.velocity, "velocity");
  s.rpy_deg = optional_triple(r, c.attitude, "attitude");
  return s;
}

TruthTrajectory::Summary TruthTrajectory::summarise(const std::filesystem::path& file) {
  CsvReader reader(file, kRequiredColumns);
  const Columns columns(reader);
  Summary summary;
  std::vector<TimeNs> intervals;
  std::size_t rows = 0;
  while (reader.next()) {
    const TruthSample s = read_sample(reader, columns);
    if (rows == 0) {
      summary.first = s;
    } else {
      if (s.t_ns <= summary.last_ns)
        throw std::runtime_error(reader.where(columns.t) +
                                 ": not after the previous row (truth rows go forward in time)");
      if (intervals.size() < 10'000) intervals.push_back(interval_ns(summary.last_ns, s.t_ns));
    }
    summary.last_ns = s.t_ns;
    ++rows;
  }
  if (rows < 2) throw std::runtime_error(file.string() + ": fewer than 2 truth rows");
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  // 2.5 median intervals, saturated: a file whose rows are centuries apart must not overflow.
  const TimeNs median = intervals[intervals.size() / 2];
  constexpr TimeNs kMax = std::numeric_limits<TimeNs>::max();
  summary.max_gap_ns = median > kMax / 5 ? kMax : median * 5 / 2;
  return summary;
}

TruthTrajectory TruthTrajectory::open(const std::filesystem::path& file, TimeNs keep_ns) {
  return TruthTrajectory(file, summarise(file), keep_ns);
}

TruthTrajectory::TruthTrajectory(const std::filesystem::path& file, const Summary& summary, TimeNs keep_ns)
    : reader_(file, kRequiredColumns),
      columns_(reader_),
      keep_ns_(keep_ns),
      first_ns_(summary.first.t_ns),
      last_ns_(summary.last_ns),
      max_gap_ns_(summary.max_gap_ns),
      plane_(summary.first.lat_deg, summary.first.lon_deg, summary.first.height_m),
      latest_lookup_ns_(first_ns_) {}

bool TruthTrajectory::read_until(TimeNs t_ns) {
  while (window_.empty() || window_.back().sample.t_ns < t_ns) {
    if (!reader_.next()) return false;
    TruthSample s = read_sample(reader_, columns_);
    const Eigen::Vector3d ned = plane_.ned_from_lla_deg(s.lat_deg, s.lon_deg, s.height_m);
    window_.push_back({std::move(s), ned});
  }
  return true;
}

void TruthTrajectory::forget_before(TimeNs t_ns) {
  // The sample before t stays: it brackets t with the one after.
  while (window_.size() > 2 && window_[1].sample.t_ns <= t_ns) window_.pop_front();
}

std::optional<TimeNs> TruthTrajectory::sample_after(TimeNs t_ns) {
  if (t_ns >= last_ns_ || !read_until(t_ns + 1)) return std::nullopt;
  const auto it =
      std::upper_bound(window_.begin(), window_.end(), t_ns, [](TimeNs t, const Held& h) { return t < h.sample.t_ns; });
  return it == window_.end() ? std::nullopt : std::optional<TimeNs>(it->sample.t_ns);
}

std::optional<TruthTrajectory::Pose> TruthTrajectory::at(TimeNs t_ns) {
  if (t_ns < first_ns_ || t_ns > last_ns_ || !read_until(t_ns)) return std::nullopt;
  if (t_ns > latest_lookup_ns_) {
    latest_lookup_ns_ = t_ns;
    constexpr TimeNs kMin = std::numeric_limits<TimeNs>::min();
    forget_before(t_ns < kMin + keep_ns_ ? kMin : t_ns - keep_ns_);
  }
  if (t_ns < window_.front().sample.t_ns) {
    if (forgotten_lookups_++ == 0)
      spdlog::warn("truth: a lookup {:.1f} s before the latest one, more than the {:.0f} s held: not scored",
                   ns_to_seconds(interval_ns(t_ns, latest_lookup_ns_)), ns_to_seconds(keep_ns_));
    return std::nullopt;
  }
  const auto it =
      std::lower_bound(window_.begin(), window_.end(), t_ns, [](const Held& h, TimeNs t) { return h.sample.t_ns < t; });
  const TruthSample& b = it->sample;
  if (b.t_ns == t_ns) {  // a sample's own time: its own values
    Pose pose{it->ned_m, b.v_ned_mps, std::nullopt};
    if (b.rpy_deg) pose.rpy_rad = radians(*b.rpy_deg);
    return pose;
  }
  const Held& before = *(it - 1);
  const TruthSample& a = before.sample;
  if (interval_ns(a.t_ns, b.t_ns) > max_gap_ns_) return std::nullopt;
  const double w = static_cast<double>(interval_ns(a.t_ns, t_ns)) / static_cast<double>(interval_ns(a.t_ns, b.t_ns));
  Pose pose;
  pose.p_ned_m = before.ned_m + w * (it->ned_m - before.ned_m);
  if (a.v_ned_mps && b.v_ned_mps) pose.v_ned_mps = *a.v_ned_mps + w * (*b.v_ned_mps - *a.v_ned_mps);
  if (a.rpy_deg && b.rpy_deg) {
    Eigen::Vector3d d = *b.rpy_deg - *a.rpy_deg;
    d.x() = std::remainder(d.x(), 360.0);  // roll and heading wrap
    d.z() = std::remainder(d.z(), 360.0);
    pose.rpy_rad = radians(*a.rpy_deg + w * d);
  }
  return pose;
}

}  // namespace sf
