#pragma once
// The error-state EKF core: the navigation state, its 21×21 error covariance,
// strapdown propagation and the generic measurement update. No I/O, no policy:
// which measurement to fuse, and when, is gps_ins_filter's business.

#include <cstdint>

#include "navigation_equations.hpp"

namespace sf::ins {

struct UpdateResult {
  bool ok = false;        ///< S was positive definite
  bool accepted = false;  ///< passed the gate and was applied
  double nis = 0;         ///< νᵀ S⁻¹ ν, S = H P Hᵀ + noise_scale·R
  double nis_stated = 0;  ///< the same with R as given (noise_scale 1)
  int dof = 0;
};

class ErrorStateKf;

/// Sees every update the filter applies and every propagation step, for a
/// smoother's record of the forward pass (smoothing_record.hpp). Both calls
/// come with the covariance at the mean's time.
class UpdateObserver {
 public:
  virtual ~UpdateObserver() = default;
  /// An update passed its gate and is about to be applied: kf holds the prior.
  virtual void before_update(ErrorStateKf& kf) = 0;
  /// The correction K ν just applied (x ⊕ dx).
  virtual void after_update(const ErrorVector& dx) = 0;
  /// The mean is about to move on from kf's state.
  virtual void before_propagation(const ErrorStateKf& kf) = 0;
};

/// The top nine rows of a transition matrix Φ: its bias and scale-factor rows
/// are those of the identity (those states are random walks or constants), so
/// they are not stored.
using TransitionRows = Eigen::Matrix<double, 9, kErrorStates>;

class ErrorStateKf {
 public:
  void initialise(const NavState& x, const ErrorMatrix& P) {
    x_ = x;
    P_ = P;
    pending_.dt_s = 0;
  }

  /// How much time of IMU samples the covariance may gather before it is
  /// propagated in one step (0: every sample). The mean is integrated at every
  /// sample whatever this is; P() and update() bring the covariance up to date
  /// first, so what a caller reads or updates is always at the mean's time.
  void set_covariance_interval(double interval_s) { covariance_interval_s_ = interval_s; }

  /// Integrates the navigation equations over dt with the sample u (second-order
  /// Runge–Kutta for position and velocity, the exact rotation-vector update for
  /// attitude), and the covariance with Φ = I + F dt + ½(F dt)² and the
  /// rectangular Q_d = G Q Gᵀ dt: at each sample, or over the samples of a
  /// covariance interval at once (set_covariance_interval), F and G taken at the
  /// interval's first state and its mean IMU input. At 100 Hz ‖F dt‖ ≤ 3e-3 (turn
  /// rate ≤ 0.3 rad/s; the Schuler and Earth-rate terms are 10⁴ times smaller),
  /// so Φ's truncation is (‖F dt‖)³/6 ≈ 5e-9 per step and Q_d's relative error
  /// about ‖F dt‖/2 ≈ 2e-3; over a 40 ms interval 3e-7 and 6e-3, still far below
  /// what anyone knows of a sensor's noise densities. Returns true when the
  /// covariance was propagated by this call.
  bool propagate(const ImuInput& u, double dt_s, const ImuNoise& noise);

  /// Innovation ν (M), its Jacobian H (M×21) and noise noise_scale·R: gates on
  /// νᵀS⁻¹ν ≤ gate (gate ≤ 0: no gate) and applies the update, with the
  /// covariance in Joseph form (I−KH)P(I−KH)ᵀ + KRKᵀ, evaluated through P Hᵀ so
  /// that it costs O(21²M).
  template <int M>
  UpdateResult update(const Eigen::Matrix<double, M, 1>& nu, const Eigen::Matrix<double, M, kErrorStates>& H,
                      const Eigen::Matrix<double, M, M>& R, double gate, double noise_scale = 1.0);

  /// Checks that P is symmetric positive definite; if not, repairs it (eigenvalues
  /// clamped) and returns false, so the caller can report it.
  bool check_covariance();

  const NavState& x() const { return x_; }
  NavState& x() { return x_; }
  /// The covariance at the mean's time (a gathered interval propagated first:
  /// reading it is what makes it due, hence the const member that updates it).
  const ErrorMatrix& P() const {
    bring_covariance_up_to_date();
    return P_;
  }
  ErrorMatrix& P() {
    bring_covariance_up_to_date();
    return P_;
  }
  /// The covariance as of the last propagation step, at most the covariance
  /// interval before the mean's time, without propagating the samples gathered
  /// since: what a state published at every IMU sample carries, so that
  /// publishing does not undo the gathering (docs/gps_ins_ekf.md says what it misses).
  const ErrorMatrix& P_at_last_step() const { return P_; }
  /// Propagates the samples gathered so far (P() does it before reading).
  void bring_covariance_up_to_date() const;

  /// Hands every update and propagation to `observer` (nullptr: none), and
  /// from then on multiplies up the transition Φ of the covariance steps (a
  /// 9×9 by 9×21 product a step, under 1 µs; nothing while none observes).
  /// Copies keep the observer: predict() clears it on its copy. The product
  /// starts at the state's time, so set it where no samples are gathered
  /// (after initialise() or take_transition()).
  void set_observer(UpdateObserver* observer);
  /// Φ from the last take_transition() (or set_observer()) to the mean's time,
  /// which restarts from the identity.
  TransitionRows take_transition();

 private:
  /// IMU samples whose covariance propagation is still to be done.
  struct PendingCovariance {
    NavState x_start;                        ///< the state at the interval's start: F and G are taken here
    Vector3 omega_dt_rad = Vector3::Zero();  ///< Σ ω dt of the samples
    Vector3 f_dt_mps = Vector3::Zero();      ///< Σ f dt
    double dt_s = 0;
    ImuNoise noise;
  };

  NavState x_;
  mutable ErrorMatrix P_ = ErrorMatrix::Identity();
  double covariance_interval_s_ = 0;
  mutable PendingCovariance pending_;
  UpdateObserver* observer_ = nullptr;
  mutable TransitionRows transition_ = TransitionRows::Identity();
};

/// Φ P Φᵀ + Q_d over dt, with F and G at the state x and the IMU input u; with
/// `transition`, also Φ's top rows, so that *transition becomes Φ · *transition.
void propagate_covariance(ErrorMatrix& P, const NavState& x, const ImuInput& u, double dt_s, const ImuNoise& noise,
                          TransitionRows* transition = nullptr);

extern template UpdateResult ErrorStateKf::update<1>(const Eigen::Matrix<double, 1, 1>&,
                                                     const Eigen::Matrix<double, 1, kErrorStates>&,
                                                     const Eigen::Matrix<double, 1, 1>&, double, double);
extern template UpdateResult ErrorStateKf::update<2>(const Eigen::Matrix<double, 2, 1>&,
                                                     const Eigen::Matrix<double, 2, kErrorStates>&,
                                                     const Eigen::Matrix<double, 2, 2>&, double, double);
extern template UpdateResult ErrorStateKf::update<3>(const Eigen::Matrix<double, 3, 1>&,
                                                     const Eigen::Matrix<double, 3, kErrorStates>&,
                                                     const Eigen::Matrix<double, 3, 3>&, double, double);

}  // namespace sf::ins
