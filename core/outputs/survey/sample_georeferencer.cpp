#include "survey/sample_georeferencer.hpp"

#include <cmath>
#include <limits>

#include "sf/geodesy.hpp"

namespace sf {

namespace {

constexpr TimeNs kGapNs = 2 * kNsPerSecond;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

bool georeferenced(const Measurement& m) { return is_survey_record(m.kind()); }

// A record's values as columns, before the placement adds a sounding's derived ones.
GeoreferencedSample record_of(const Measurement& m) {
  GeoreferencedSample g;
  g.sensor = std::string(m.header.sensor);
  g.seq = m.header.seq;
  g.t_ns = m.header.t_valid_ns;
  if (const auto* w = m.get_if<WaterQualitySample>()) {
    g.parameters = w->parameters;
  } else if (const auto* d = m.get_if<DepthSounding>()) {
    g.record = SurveyRecord::sounding;
    g.parameters = {{"depth_below_transducer", "m", d->depth_m}, {"sounder_sigma", "m", d->sigma_m}};
  } else if (const auto* c = m.get_if<WaterCurrent>()) {
    // A current is a quantity with three components; its σ from the covariance's diagonal.
    g.record = SurveyRecord::quantity;
    constexpr const char* kAxes[] = {"water_current_north", "water_current_east", "water_current_down"};
    for (int i = 0; i < 3; ++i) {
      g.parameters.push_back({kAxes[i], "m/s", c->v_ned_mps(i)});
      g.parameters.push_back({std::string(kAxes[i]) + "_sigma", "m/s", std::sqrt(c->cov_ned_m2ps2(i, i))});
    }
    if (c->depth_m) g.parameters.push_back({"water_current_depth", "m", *c->depth_m});
  } else if (const auto* q = m.get_if<Quantity>()) {
    g.record = SurveyRecord::quantity;
    const bool several = q->values.size() > 1;
    for (std::size_t i = 0; i < q->values.size(); ++i) {
      const std::string name = several ? q->name + "_" + std::to_string(i) : q->name;
      g.parameters.push_back({name, q->unit, q->values[i]});
      if (i < q->sigmas.size()) g.parameters.push_back({name + "_sigma", q->unit, q->sigmas[i]});
    }
  }
  return g;
}

// A sounding's depth below the water surface: the draft plus the beam's vertical
// part (`beam_n`, the depth along the body's down axis rotated to NED), with
// `variance_down` that part's variance (the sounder's σ and the tilt's).
void add_depth_below_surface(const DepthSounding& d, const Eigen::Vector3d& beam_n, double variance_down,
                             GeoreferencedSample& g) {
  if (!d.draft_m) return;  // unknown: only the bottom's height and the raw depth are known
  g.parameters.push_back({"depth", "m", *d.draft_m + beam_n.z()});
  g.parameters.push_back({"sigma_depth", "m", std::sqrt(variance_down)});
  g.parameters.push_back({"draft", "m", *d.draft_m});
}

}  // namespace

SampleGeoreferencer::SampleGeoreferencer(std::string filter, double max_wait_s, double history_s,
                                         std::function<Eigen::Vector3d(std::string_view)> lever_arm, Predictor predict,
                                         Sink sink)
    : filter_(std::move(filter)),
      max_wait_ns_(seconds_to_ns(max_wait_s)),
      history_ns_(seconds_to_ns(history_s)),
      lever_arm_(std::move(lever_arm)),
      predict_(std::move(predict)),
      sink_(std::move(sink)) {}

void SampleGeoreferencer::on_state(const FusedState& state) {
  if (state.filter != filter_ || !state.has(kPositionValid)) return;
  states_.push_back(state);
  states_.back().filter = {};  // the view may not outlive the call; the name is filter_
  latest_ns_ = std::max(latest_ns_, state.t_ns);
  release_ready();
  // Keep what pending and lagged samples may need: the history window, from just
  // before the oldest pending sample, and always the newest two.
  TimeNs keep_from = state.t_ns - history_ns_;
  if (!pending_.empty()) keep_from = std::min(keep_from, pending_.front().header.t_valid_ns);
  while (states_.size() > 2 && states_[1].t_ns <= keep_from) states_.pop_front();
}

void SampleGeoreferencer::on_sample(const Measurement& m) {
  if (!georeferenced(m)) return;
  Measurement copy = m;
  pending_.push_back(std::move(copy));
  release_ready();
}

void SampleGeoreferencer::on_time(TimeNs t) {
  latest_ns_ = std::max(latest_ns_, t);
  release_ready();
}

void SampleGeoreferencer::release_ready() {
  while (!pending_.empty()) {
    const Measurement& m = pending_.front();
    const TimeNs t = m.header.t_valid_ns;
    if (!states_.empty() && states_.back().t_ns >= t) {
      // The bracketing pair: the last state at or before t and the first after it.
      const FusedState* before = nullptr;
      const FusedState* after = nullptr;
      for (const FusedState& s : states_) {
        if (s.t_ns <= t) before = &s;
        if (s.t_ns >= t) {
          after = &s;
          break;
        }
      }
      place(m, before, after, false);
    } else if (latest_ns_ > t && latest_ns_ - t > max_wait_ns_) {  // (no time seen yet: min())
      place(m, states_.empty() ? nullptr : &states_.back(), nullptr, true);
    } else {
      return;  // still waiting for a state after it
    }
    pending_.pop_front();
  }
}

void SampleGeoreferencer::flush() {
  while (!pending_.empty()) {
    place(pending_.front(), states_.empty() ? nullptr : &states_.back(), nullptr, true);
    pending_.pop_front();
  }
}

void SampleGeoreferencer::place(const Measurement& m, const FusedState* before, const FusedState* after,
                                bool extrapolate) {
  const TimeNs t = m.header.t_valid_ns;
  std::uint32_t flags = 0;
  std::optional<FusedState> state;
  if (before && after) {
    state = interpolate_states(*before, *after, t);
    if (after->t_ns - before->t_ns > kGapNs) flags |= kSampleStateGap;
  } else if (after) {
    // The sample precedes every state kept (it came before the filter's first
    // state): carried back from the first state at its velocity, with the
    // velocity's uncertainty, if it is within max_wait of it; else it has no place.
    if (after->t_ns - t > max_wait_ns_) return emit(m, std::nullopt, 0);
    state = carried_back(*after, t);
    flags |= kSampleExtrapolated;
    if (after->t_ns - t > kGapNs) flags |= kSampleStateGap;
  } else if (before && extrapolate) {
    state = predict_ ? predict_(t) : std::nullopt;
    if (!state || state->t_ns != t) state = *before;
    flags |= kSampleExtrapolated;
  }
  emit(m, state, flags);
}

void SampleGeoreferencer::emit(const Measurement& m, const std::optional<FusedState>& state, std::uint32_t flags) {
  GeoreferencedSample g = record_of(m);
  g.filter = filter_;
  const DepthSounding* sounding = m.get_if<DepthSounding>();
  // The point placed: the sensor's lever arm, and for a sounding the depth along
  // the beam (the body's down axis) beyond it.
  const Eigen::Vector3d beam_b(0.0, 0.0, sounding ? sounding->depth_m : 0.0);
  const Eigen::Vector3d l_b = (lever_arm_ ? lever_arm_(m.header.sensor) : Eigen::Vector3d::Zero()) + beam_b;
  const double sounder_var = sounding ? sounding->sigma_m * sounding->sigma_m : 0.0;
  if (!state) {
    g.flags = flags | kSampleNoFix;
    g.lat_deg = g.lon_deg = g.height_m = kNaN;
    g.sigma_north_m = g.sigma_east_m = g.sigma_down_m = g.h95_m = g.v95_m = kNaN;
    if (sounding) add_depth_below_surface(*sounding, beam_b, sounder_var, g);  // taken level
    sink_(g);
    return;
  }
  const FusedState& s = *state;
  if (s.has(kDeadReckoning)) flags |= kSampleDeadReckoning;
  // Point = reference + C_nb l. With the attitude error ψ (NED), the point moves by
  // −[(C l)×] ψ, so its covariance is J P Jᵀ with J = [I, 0, −[(C l)×]].
  Eigen::Vector3d offset_n;
  Eigen::Vector3d beam_n = beam_b;  // level unless the attitude says otherwise
  Eigen::Matrix3d cov;
  double depth_var = sounder_var;
  if (s.has(kAttitudeValid) && s.has(kHeadingValid)) {
    const Eigen::Matrix3d C = s.q_nb.toRotationMatrix();
    offset_n = C * l_b;
    beam_n = C * beam_b;
    Eigen::Matrix<double, 3, 9> J = Eigen::Matrix<double, 3, 9>::Zero();
    J.leftCols<3>().setIdentity();
    J.rightCols<3>() = -skew(offset_n);
    cov = J * s.cov * J.transpose();
    // Depth below the surface moves with the beam's tilt only, not with the position.
    const Eigen::RowVector3d tilt = -skew(beam_n).row(2);
    depth_var = sounder_var * (C.col(2).z() * C.col(2).z()) + tilt * s.cov.bottomRightCorner<3, 3>() * tilt.transpose();
    if (sounding) cov += C.col(2) * C.col(2).transpose() * sounder_var;
  } else if (s.has(kHeadingValid)) {
    // Heading only: the boat taken as level; the yaw uncertainty swings the arm.
    const double yaw = deg_to_rad(s.rpy_deg.z());
    offset_n = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * l_b;
    cov = s.cov.topLeftCorner<3, 3>();
    const Eigen::Vector3d swing(-offset_n.y(), offset_n.x(), 0.0);  // ∂offset/∂yaw
    cov += swing * swing.transpose() * s.cov(8, 8);
    cov(2, 2) += sounder_var;
    if (sounding) flags |= kSampleNoAttitude;  // the beam's tilt is unknown
  } else {
    // Unknown attitude: only the arm's vertical part can be applied; its horizontal
    // length becomes uncertainty in every direction.
    offset_n = {0.0, 0.0, l_b.z()};
    cov = s.cov.topLeftCorner<3, 3>();
    const double arm2 = l_b.head<2>().squaredNorm();
    cov(0, 0) += arm2;
    cov(1, 1) += arm2;
    cov(2, 2) += sounder_var;
    if (arm2 > 0 || sounding) flags |= kSampleNoAttitude;
  }
  if (sounding) add_depth_below_surface(*sounding, beam_n, depth_var, g);
  // The horizontal offset as arcs at the point's own height (a sounding's is tens
  // of metres below the reference: the reference's radius would be off by d/R).
  const double lat = deg_to_rad(s.lat_deg);
  g.height_m = s.height_m - offset_n.z();
  const double M = wgs84::meridian_radius_m(lat) + g.height_m;
  const double N = wgs84::prime_vertical_radius_m(lat) + g.height_m;
  g.lat_deg = s.lat_deg + rad_to_deg(offset_n.x() / M);
  g.lon_deg = s.lon_deg + rad_to_deg(offset_n.y() / (N * std::cos(lat)));
  g.sigma_north_m = std::sqrt(cov(0, 0));
  g.sigma_east_m = std::sqrt(cov(1, 1));
  g.sigma_down_m = std::sqrt(cov(2, 2));
  g.h95_m = horizontal_95_m(cov.topLeftCorner<2, 2>());
  g.v95_m = vertical_95_m(cov(2, 2));
  g.flags = flags;
  sink_(g);
}

}  // namespace sf
