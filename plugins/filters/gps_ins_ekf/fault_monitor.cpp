#include "fault_monitor.hpp"

#include <cmath>

#include "sf/chi_square.hpp"

namespace sf::ins {

InnovationWindow::InnovationWindow(int dof, int window)
    : window_(static_cast<std::size_t>(window)),
      raise_(chi_square_quantile(0.9999, dof * window)),
      clear_(chi_square_quantile(0.99, dof * window)) {}

void InnovationWindow::add(double nis) {
  values_.push_back(nis);
  sum_ += nis;
  if (values_.size() > window_) {
    sum_ -= values_.front();
    values_.pop_front();
  }
  if (values_.size() < window_) return;
  if (!abnormal_ && sum_ > raise_) abnormal_ = true;
  if (abnormal_ && sum_ < clear_) abnormal_ = false;
}

ImuCrossCheck::ImuCrossCheck(double sigma_rate, double sigma_force, int window)
    : sigma_rate_(sigma_rate), sigma_force_(sigma_force), window_(static_cast<std::size_t>(window)) {}

void ImuCrossCheck::add(TimeNs t_ns, const Vector3& rate, const Vector3& force) {
  recent_.emplace_back(rate, force);
  sum_rate_ += rate;
  sum_force_ += force;
  if (recent_.size() > window_) {
    sum_rate_ -= recent_.front().first;
    sum_force_ -= recent_.front().second;
    recent_.pop_front();
  }
  ++samples_;
  const double dt = samples_ > 1 ? std::min(ns_to_seconds(t_ns - last_ns_), 1.0) : 0.0;
  last_ns_ = t_ns;
  // The slow mean: a 300 s first-order average, seeded by the first window, frozen in an alarm.
  if (samples_ == static_cast<long>(window_)) {
    slow_rate_ = sum_rate_ / static_cast<double>(window_);
    slow_force_ = sum_force_ / static_cast<double>(window_);
  } else if (samples_ > static_cast<long>(window_) && !disagree_) {
    const double a = dt / 300.0;
    slow_rate_ += a * (rate - slow_rate_);
    slow_force_ += a * (force - slow_force_);
  }
  if (recent_.size() < window_ || samples_ < 2 * static_cast<long>(window_)) return;
  const double n = static_cast<double>(window_);
  // The window mean's noise is σ/√n; 6σ keeps false alarms below 1e-8 per test.
  const Vector3 rate_dev = sum_rate_ / n - slow_rate_;
  const Vector3 force_dev = sum_force_ / n - slow_force_;
  const double rate_limit = 6.0 * sigma_rate_ / std::sqrt(n);
  const double force_limit = 6.0 * sigma_force_ / std::sqrt(n);
  const bool now = rate_dev.cwiseAbs().maxCoeff() > rate_limit || force_dev.cwiseAbs().maxCoeff() > force_limit;
  // Clear with hysteresis at half the limit.
  if (now)
    disagree_ = true;
  else if (rate_dev.cwiseAbs().maxCoeff() < 0.5 * rate_limit && force_dev.cwiseAbs().maxCoeff() < 0.5 * force_limit)
    disagree_ = false;
}

}  // namespace sf::ins
