#pragma once
// An output's states narrowed to one filter's, decimated by
// data time (outputs.files `filter:` and `rate_hz:`). Measurements and samples pass
// through unchanged.

#include <memory>
#include <string>

#include "output/decimator.hpp"
#include "output/output.hpp"

namespace sf {

class StateSelection : public Output {
 public:
  StateSelection(std::unique_ptr<Output> inner, std::string filter, double rate_hz)
      : inner_(std::move(inner)), filter_(std::move(filter)), rate_hz_(rate_hz), decimator_(rate_hz) {}

  StateDemand state_demand() const override {
    return inner_->state_demand().states ? StateDemand{true, filter_, rate_hz_} : StateDemand{false, "", 0};
  }
  void on_state(const FusedState& state) override {
    if (!filter_.empty() && state.filter != filter_) return;
    if (decimator_.admit(state.filter, state.t_ns)) inner_->on_state(state);
  }
  void on_measurement(const Measurement& m) override { inner_->on_measurement(m); }
  bool wants_measurements() const override { return inner_->wants_measurements(); }
  void on_sample(const GeoreferencedSample& s) override { inner_->on_sample(s); }
  bool wants_samples() const override { return inner_->wants_samples(); }
  void flush() override { inner_->flush(); }
  std::string describe() const override { return inner_->describe() + (filter_.empty() ? "" : " (" + filter_ + ")"); }

 private:
  std::unique_ptr<Output> inner_;
  std::string filter_;
  double rate_hz_;
  Decimator decimator_;
};

}  // namespace sf
