#include "calibrate/time_shift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace sf::calibrate {

namespace {

constexpr double kGridStepS = 0.005;
constexpr std::size_t kMinSegmentSamples = 8;

// A run of observed samples [begin, end) of one channel that shares an offset
// and a drift, and the block of the survey it falls in (for the jackknife).
struct Segment {
  std::size_t channel, begin, end;
  int block = 0;
};

// Whether the reference runs without a gap over [t − reach, t + reach].
bool reference_covers(const Series& y, double t, double reach, double max_gap) {
  const auto lo = std::lower_bound(y.t.begin(), y.t.end(), t - reach);
  const auto hi = std::upper_bound(y.t.begin(), y.t.end(), t + reach);
  if (lo == y.t.begin() || hi == y.t.end()) return false;
  for (auto it = lo; it != hi + 1; ++it)
    if (*it - *(it - 1) > max_gap) return false;
  return true;
}

// Segments: runs of observed samples whose reference is there whatever the
// shift, with no gap over max_gap, cut every segment_s.
std::vector<Segment> find_segments(std::span<const ShiftChannel> channels, const ShiftOptions& o) {
  std::vector<Segment> segments;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const Series& z = *channels[c].observed;
    const Series& y = *channels[c].reference;
    if (y.size() < 2) continue;
    std::size_t begin = 0;
    bool open = false;
    auto close = [&](std::size_t end) {
      if (open && end - begin >= kMinSegmentSamples) segments.push_back({c, begin, end});
      open = false;
    };
    for (std::size_t i = 0; i < z.size(); ++i) {
      if (!reference_covers(y, z.t[i], o.max_shift_s, o.max_gap_s)) {
        close(i);
        continue;
      }
      if (open && (z.t[i] - z.t[i - 1] > o.max_gap_s || z.t[i] - z.t[begin] >= o.segment_s)) close(i);
      if (!open) {
        begin = i;
        open = true;
      }
    }
    close(z.size());
  }
  // Blocks by time, so that leaving one out removes a stretch of the survey
  // from every channel at once.
  if (segments.empty()) return segments;
  double t0 = std::numeric_limits<double>::max(), t1 = -t0;
  for (const Segment& s : segments) {
    const Series& z = *channels[s.channel].observed;
    t0 = std::min(t0, z.t[s.begin]);
    t1 = std::max(t1, z.t[s.end - 1]);
  }
  for (Segment& s : segments) {
    const double mid = channels[s.channel].observed->t[(s.begin + s.end) / 2];
    s.block = std::min(o.jackknife_blocks - 1, static_cast<int>((mid - t0) / (t1 - t0 + 1e-9) * o.jackknife_blocks));
  }
  return segments;
}

// y at t, walking `hint` forward (the samples of a segment come in time order).
double interpolate(const Series& y, double t, std::size_t& hint) {
  if (hint == 0 || hint >= y.size() || y.t[hint - 1] > t)
    hint = static_cast<std::size_t>(std::upper_bound(y.t.begin(), y.t.end(), t) - y.t.begin());
  while (hint < y.size() - 1 && y.t[hint] < t) ++hint;
  hint = std::clamp<std::size_t>(hint, 1, y.size() - 1);
  const double t_a = y.t[hint - 1], t_b = y.t[hint], h = t_b - t_a;
  const double w = (t - t_a) / h;
  const double a = y.value[hint - 1], b = y.value[hint];
  if (y.rate.empty()) return a + w * (b - a);
  const double w2 = w * w, w3 = w2 * w;
  return (2 * w3 - 3 * w2 + 1) * a + (w3 - 2 * w2 + w) * h * y.rate[hint - 1] + (-2 * w3 + 3 * w2) * b +
         (w3 - w2) * h * y.rate[hint];
}

struct Cost {
  double sum_sq = 0;
  std::size_t samples = 0;
};

// Per segment, the sums that give inner products of the residual r and the
// regressors g with the segment's line (a + b x) projected out of both.
struct SegmentSums {
  using Vec3 = Eigen::Vector3d;  // r, g0, g1
  double n = 0, sx = 0, sxx = 0;
  Vec3 s = Vec3::Zero(), sxv = Vec3::Zero();
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();

  void add(double x, const Vec3& v) {
    n += 1;
    sx += x;
    sxx += x * x;
    s += v;
    sxv += x * v;
    cross += v * v.transpose();
  }
  // ⟨ũ, w̃⟩ for every pair of (r, g0, g1): Σuw − [Σu Σxu] M⁻¹ [Σw Σxw]ᵀ, M the
  // line's normal matrix.
  Eigen::Matrix3d projected() const {
    const double det = n * sxx - sx * sx;
    if (det <= 1e-12 * n * n) return cross - s * s.transpose() / n;  // one abscissa: an offset only
    const Eigen::Matrix<double, 2, 3> a = (Eigen::Matrix<double, 2, 3>() << s.transpose(), sxv.transpose()).finished();
    const Eigen::Matrix2d m_inv = (Eigen::Matrix2d() << sxx, -sx, -sx, n).finished() / det;
    return cross - a.transpose() * m_inv * a;
  }
};

// The residual sum of squares of z − y(t + τ) after an offset and a drift
// fitted per segment and the regressors' coefficients over all of them, over
// the segments not in block `left_out`.
Cost cost_at(double tau, std::span<const ShiftChannel> channels, const std::vector<Segment>& segments, int left_out) {
  Cost cost;
  Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
  bool any_regressors = false;
  for (const Segment& s : segments) {
    if (s.block == left_out) continue;
    const ShiftChannel& channel = channels[s.channel];
    const Series& z = *channel.observed;
    const Series& y = *channel.reference;
    any_regressors = any_regressors || channel.regressors != nullptr;
    std::size_t hint = 0;
    SegmentSums sums;
    for (std::size_t i = s.begin; i < s.end; ++i) {
      const double r = z.value[i] - interpolate(y, z.t[i] + tau, hint);
      const auto g = channel.regressors ? (*channel.regressors)[i] : std::array<double, 2>{0.0, 0.0};
      sums.add(z.t[i] - z.t[s.begin], {r, g[0], g[1]});
    }
    total += sums.projected();
    cost.samples += s.end - s.begin;
  }
  // What the regressors explain of what the lines left.
  double explained = 0;
  if (any_regressors) {
    const Eigen::Matrix2d gg = total.bottomRightCorner<2, 2>();
    const Eigen::Vector2d gr = total.col(0).tail<2>();
    const Eigen::LDLT<Eigen::Matrix2d> ldlt(gg);
    if (ldlt.info() == Eigen::Success && gg.determinant() > 1e-12 * gg.trace() * gg.trace())
      explained = gr.dot(ldlt.solve(gr));
  }
  cost.sum_sq = std::max(0.0, total(0, 0) - explained);
  return cost;
}

// The minimum of the cost within [lo, hi] by golden-section search.
double golden_minimum(double lo, double hi, std::span<const ShiftChannel> channels,
                      const std::vector<Segment>& segments, int left_out) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = cost_at(a, channels, segments, left_out).sum_sq, fb = cost_at(b, channels, segments, left_out).sum_sq;
  while (hi - lo > 1e-5) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = cost_at(a, channels, segments, left_out).sum_sq;
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = cost_at(b, channels, segments, left_out).sum_sq;
    }
  }
  return (lo + hi) / 2;
}

}  // namespace

ShiftEstimate estimate_shift(std::span<const ShiftChannel> channels, const ShiftOptions& options) {
  ShiftEstimate e;
  const std::vector<Segment> segments = find_segments(channels, options);
  e.segments = segments.size();
  if (segments.size() < 2) return e;

  const int steps = static_cast<int>(std::lround(options.max_shift_s / kGridStepS));
  int best = -steps;
  double best_cost = std::numeric_limits<double>::max();
  for (int k = -steps; k <= steps; ++k) {
    const double c = cost_at(k * kGridStepS, channels, segments, -1).sum_sq;
    if (c < best_cost) {
      best_cost = c;
      best = k;
    }
  }
  // At the edge the true minimum may lie beyond the search.
  if (std::abs(best) == steps) return e;
  e.shift_s = golden_minimum((best - 1) * kGridStepS, (best + 1) * kGridStepS, channels, segments, -1);
  const Cost at_best = cost_at(e.shift_s, channels, segments, -1);
  e.samples = at_best.samples;
  e.residual_rms = std::sqrt(at_best.sum_sq / static_cast<double>(std::max<std::size_t>(1, at_best.samples)));

  // Delete-a-block jackknife: each block's estimate from around the full one.
  std::vector<double> partial;
  for (int b = 0; b < options.jackknife_blocks; ++b) {
    const bool used = std::any_of(segments.begin(), segments.end(), [b](const Segment& s) { return s.block == b; });
    if (!used) continue;
    const double reach = 20 * kGridStepS;
    partial.push_back(golden_minimum(e.shift_s - reach, e.shift_s + reach, channels, segments, b));
  }
  if (partial.size() < 2) return e;
  double mean = 0;
  for (double p : partial) mean += p;
  mean /= static_cast<double>(partial.size());
  double ss = 0;
  for (double p : partial) ss += (p - mean) * (p - mean);
  const double k = static_cast<double>(partial.size());
  e.sigma_s = std::sqrt((k - 1) / k * ss);
  e.found = true;
  return e;
}

}  // namespace sf::calibrate
