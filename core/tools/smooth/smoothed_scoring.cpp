#include "smooth/smoothed_scoring.hpp"

#include "output/state_interpolation.hpp"

namespace sf {

namespace {

// Smoothed states further apart than this are not interpolated between: the
// record has a hole (the filter restarted, or was not aligned).
constexpr TimeNs kMaxInterpolationNs = kNsPerSecond;

}  // namespace

SmoothedScoring::SmoothedScoring(TruthEvaluator& evaluator, TimeSpan scored, const std::vector<Measurement>& fixes,
                                 std::string name, const std::filesystem::path& trajectory)
    : evaluator_(evaluator),
      scored_span_(scored),
      fixes_(fixes),
      name_(std::move(name)),
      trajectory_(trajectory.empty() ? nullptr : std::make_unique<CsvStateOutput>(trajectory)) {
  next_instant_ = evaluator_.truth().first_ns();
}

void SmoothedScoring::hand_fixes_until(TimeNs t) {
  while (next_fix_ < fixes_.size() && fixes_[next_fix_].header.t_valid_ns <= t)
    evaluator_.on_measurement(fixes_[next_fix_++]);
}

void SmoothedScoring::on_state(const FusedState& s) {
  TruthTrajectory& truth = evaluator_.truth();
  while (!truth_ended_ && next_instant_ && *next_instant_ <= s.t_ns) {
    const TimeNs t = *next_instant_;
    if (previous_ && t >= previous_->t_ns && s.t_ns - previous_->t_ns <= kMaxInterpolationNs &&
        scored_span_.contains(t)) {
      hand_fixes_until(t);
      FusedState at = interpolate_states(*previous_, s, t);
      at.filter = name_;
      evaluator_.on_state(at);
      if (trajectory_) trajectory_->on_state(at);
      ++scored_;
    }
    next_instant_ = truth.sample_after(t);
    truth_ended_ = !next_instant_;
  }
  previous_ = s;
}

void SmoothedScoring::finish() {
  hand_fixes_until(std::numeric_limits<TimeNs>::max());
  if (trajectory_) trajectory_->flush();
}

}  // namespace sf
