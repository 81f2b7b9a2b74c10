#include "evaluation/truth_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "evaluation/csv_table.hpp"

namespace sf {

namespace {

// Three columns that are given together or not at all in a row.
std::optional<Eigen::Vector3d> optional_triple(const CsvTable& t, std::size_t row, const int (&c)[3],
                                               const char* what) {
  int present = 0;
  for (int i : c) present += CsvTable::empty(t.at(row, i)) ? 0 : 1;
  if (present == 0) return std::nullopt;
  if (present < 3) {
    for (int i : c)
      if (CsvTable::empty(t.at(row, i)))
        throw std::runtime_error(t.where(row, i) + " is empty while the rest of the " + what +
                                 " is given: give all three or none");
  }
  return Eigen::Vector3d(t.at(row, c[0]), t.at(row, c[1]), t.at(row, c[2]));
}

}  // namespace

TruthTrajectory TruthTrajectory::load(const std::filesystem::path& file) {
  const CsvTable t = CsvTable::load(file, {"t_s", "lat_deg", "lon_deg", "h_m"});
  const int ct = t.column("t_s"), cp[3] = {t.column("lat_deg"), t.column("lon_deg"), t.column("h_m")};
  const int cv[3] = {t.column("vn"), t.column("ve"), t.column("vd")};
  const int ca[3] = {t.column("roll_deg"), t.column("pitch_deg"), t.column("yaw_deg")};
  std::vector<TruthSample> samples;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    t.require(r, {ct, cp[0], cp[1], cp[2]}, "a truth row needs t_s, lat_deg, lon_deg and h_m");
    TruthSample s;
    s.t_ns = seconds_to_ns(t.at(r, ct));
    s.lat_deg = t.at(r, cp[0]);
    s.lon_deg = t.at(r, cp[1]);
    s.height_m = t.at(r, cp[2]);
    s.v_ned_mps = optional_triple(t, r, cv, "velocity");
    s.rpy_deg = optional_triple(t, r, ca, "attitude");
    if (!samples.empty() && s.t_ns <= samples.back().t_ns)
      throw std::runtime_error(t.where(r, ct) + ": not after the previous row (truth rows go forward in time)");
    samples.push_back(s);
  }
  if (samples.size() < 2) throw std::runtime_error(file.string() + ": fewer than 2 truth rows");
  return TruthTrajectory(std::move(samples));
}

TruthTrajectory::TruthTrajectory(std::vector<TruthSample> samples)
    : samples_(std::move(samples)),
      plane_(samples_.front().lat_deg, samples_.front().lon_deg, samples_.front().height_m) {
  ned_m_.reserve(samples_.size());
  for (const auto& s : samples_) ned_m_.push_back(plane_.ned_from_lla_deg(s.lat_deg, s.lon_deg, s.height_m));
  std::vector<TimeNs> intervals;
  for (std::size_t i = 1; i < samples_.size(); ++i) intervals.push_back(samples_[i].t_ns - samples_[i - 1].t_ns);
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  max_gap_ns_ = intervals[intervals.size() / 2] * 5 / 2;
}

std::optional<TruthTrajectory::Pose> TruthTrajectory::at(TimeNs t_ns) const {
  if (t_ns < samples_.front().t_ns || t_ns > samples_.back().t_ns) return std::nullopt;
  auto it = std::lower_bound(samples_.begin(), samples_.end(), t_ns,
                             [](const TruthSample& s, TimeNs t) { return s.t_ns < t; });
  const std::size_t i1 = static_cast<std::size_t>(it - samples_.begin());
  const auto rad = [](const Eigen::Vector3d& deg) -> Eigen::Vector3d { return deg * (kPi / 180.0); };
  if (it->t_ns == t_ns) {  // a sample's own time: its own values
    Pose pose{ned_m_[i1], it->v_ned_mps, std::nullopt};
    if (it->rpy_deg) pose.rpy_rad = rad(*it->rpy_deg);
    return pose;
  }
  const std::size_t i0 = i1 - 1;
  const TruthSample &a = samples_[i0], &b = samples_[i1];
  if (b.t_ns - a.t_ns > max_gap_ns_) return std::nullopt;
  const double w = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  Pose pose;
  pose.p_ned_m = ned_m_[i0] + w * (ned_m_[i1] - ned_m_[i0]);
  if (a.v_ned_mps && b.v_ned_mps) pose.v_ned_mps = *a.v_ned_mps + w * (*b.v_ned_mps - *a.v_ned_mps);
  if (a.rpy_deg && b.rpy_deg) {
    Eigen::Vector3d d = *b.rpy_deg - *a.rpy_deg;
    d.x() = std::remainder(d.x(), 360.0);  // roll and heading wrap
    d.z() = std::remainder(d.z(), 360.0);
    pose.rpy_rad = rad(*a.rpy_deg + w * d);
  }
  return pose;
}

}  // namespace sf
