#include "output/output_set.hpp"

#include <algorithm>

namespace sf {

namespace {
// Entries each output may hold before it drops (live: 80 s of states at 100 Hz
// to ride out a stalled disk or link) or makes fusion wait (replay: enough to
// keep the output's thread busy; more only takes memory, 800 bytes an entry).
constexpr std::size_t kLiveOutputQueueCapacity = 8192;
constexpr std::size_t kReplayOutputQueueCapacity = 2048;
}  // namespace

void OutputSet::add(std::unique_ptr<Output> output) {
  gates_.emplace_back(output->state_demand());
  outputs_.push_back(std::make_unique<AsyncOutput>(
      std::move(output), replay_ ? kReplayOutputQueueCapacity : kLiveOutputQueueCapacity, replay_));
}

void OutputSet::close() {
  for (auto& o : outputs_) o->close();
}

std::vector<OutputSet::Tally> OutputSet::tallies() const {
  std::vector<Tally> out;
  for (const auto& o : outputs_) out.push_back({o->describe(), o->written(), o->dropped()});
  return out;
}

std::vector<OutputSet::Report> OutputSet::reports() const {
  std::vector<Report> out;
  for (const auto& o : outputs_) out.push_back({o->describe(), o->health(), o->written(), o->dropped(), o->errors()});
  return out;
}

bool OutputSet::wants_state(std::string_view filter, TimeNs t_ns) const {
  return std::any_of(gates_.begin(), gates_.end(), [&](const StateGate& g) { return g.would_take(filter, t_ns); });
}

void OutputSet::on_state(const FusedState& state) {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (!gates_[i].would_take(state.filter, state.t_ns)) continue;
    gates_[i].decimator.admit(state.filter, state.t_ns);
    outputs_[i]->on_state(state);
  }
}

void OutputSet::on_measurement(const Measurement& m) {
  for (auto& o : outputs_) o->on_measurement(m);
}

void OutputSet::on_sample(const GeoreferencedSample& sample) {
  for (auto& o : outputs_) o->on_sample(sample);
}

void OutputSet::on_batch_end() {
  for (auto& o : outputs_) o->hand_over();
}

}  // namespace sf
