#include "output/output_set.hpp"

namespace sf {

namespace {
// Entries each output may hold before it drops (live) or makes fusion wait (replay).
constexpr std::size_t kOutputQueueCapacity = 8192;
}  // namespace

void OutputSet::add(std::unique_ptr<Output> output) {
  outputs_.push_back(std::make_unique<AsyncOutput>(std::move(output), kOutputQueueCapacity, replay_));
}

void OutputSet::close() {
  for (auto& o : outputs_) o->close();
}

std::vector<OutputSet::Tally> OutputSet::tallies() const {
  std::vector<Tally> out;
  for (const auto& o : outputs_) out.push_back({o->describe(), o->written(), o->dropped()});
  return out;
}

void OutputSet::on_state(const FusedState& state) {
  for (auto& o : outputs_) o->on_state(state);
}

void OutputSet::on_measurement(const Measurement& m) {
  for (auto& o : outputs_) o->on_measurement(m);
}

void OutputSet::on_sample(const GeoreferencedSample& sample) {
  for (auto& o : outputs_) o->on_sample(sample);
}

}  // namespace sf
