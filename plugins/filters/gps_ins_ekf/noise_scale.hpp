#pragma once
// How much noisier an aiding sensor is than it says: learnt from its accepted
// innovations (innovation-based adaptive estimation of R, Mehra 1970), so that
// a receiver claiming 1.5 m while scattering 4.5 m, or a magnetometer in a
// disturbed field, is weighted for what it is instead of starving the filter
// through its gate or dragging it off. docs/gps_ins_ekf.md, "Gating and
// recovery".
//
// With R scaled by λ, a test's NIS times λ is, while R dominates the
// innovation covariance, the ratio of the innovation's size to the stated
// noise; its average over about `window` accepted tests (all of them while
// there are fewer) is λ's estimate, never
// below 1 (the stated noise is a floor: a sensor is never trusted more than it
// claims) and never above `max_scale`. Where the filter's own uncertainty
// dominates, the NIS is about its dof whatever R is, and λ stays put. Rejected
// tests never count: a jump cannot teach the filter to accept it.

namespace sf::ins {

class NoiseScale {
 public:
  /// `max_scale` ≤ 1: no adaptation (the scale stays 1).
  NoiseScale(int window, double max_scale);

  /// The factor on the stated R for the next test.
  double value() const;
  /// An accepted test whose NIS was computed with value()·R.
  void record(double nis, int dof);

 private:
  int window_;
  double max_;
  static constexpr int kPriorTests = 5;
  int count_ = kPriorTests;
  double estimate_ = 1.0;
};

}  // namespace sf::ins
