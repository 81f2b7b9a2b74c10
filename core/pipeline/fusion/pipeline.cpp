#include "fusion/pipeline.hpp"

#include <algorithm>

namespace sf {

Pipeline::Pipeline(MeasurementQueue::Options options) : queue_(options) {}

Pipeline::~Pipeline() = default;

FilterChannel::StateHandler Pipeline::state_handler() {
  return [this](const FusedState& state) { on_state(state); };
}

void Pipeline::add_filter(std::unique_ptr<FilterChannel> filter, const std::vector<std::string>& inputs) {
  for (const std::string& sensor : inputs) {
    auto route = std::find_if(routes_.begin(), routes_.end(), [&](const Route& r) { return r.sensor == sensor; });
    if (route == routes_.end()) route = routes_.insert(routes_.end(), Route{sensor, {}});
    // A sensor listed twice would otherwise have each of its measurements fused twice.
    if (std::find(route->filters.begin(), route->filters.end(), filter.get()) == route->filters.end())
      route->filters.push_back(filter.get());
  }
  last_route_ = nullptr;  // routes_ may have moved
  filter->set_state_demand([this](std::string_view name, TimeNs t) { return state_wanted(name, t); });
  filters_.push_back(std::move(filter));
}

void Pipeline::add_consumer(FusionConsumer& consumer) { consumers_.push_back(&consumer); }

const Pipeline::Route* Pipeline::route_for(std::string_view sensor) {
  if (last_route_ != nullptr && last_route_->sensor == sensor) return last_route_;
  for (const Route& r : routes_) {
    if (r.sensor == sensor) return last_route_ = &r;
  }
  return nullptr;
}

bool Pipeline::state_wanted(std::string_view filter, TimeNs t_ns) const {
  return std::any_of(consumers_.begin(), consumers_.end(),
                     [&](const FusionConsumer* c) { return c->wants_state(filter, t_ns); });
}

void Pipeline::on_state(const FusedState& state) {
  ++stats_.states_out;
  for (FusionConsumer* c : consumers_) c->on_state(state);
}

void Pipeline::fuse_one(const Measurement& m) {
  ++stats_.measurements_in;
  for (FusionConsumer* c : consumers_) c->before_fusing(m);
  if (const Route* route = route_for(m.header.sensor)) {
    for (FilterChannel* f : route->filters) f->process(m);
  }
  for (FusionConsumer* c : consumers_) c->on_measurement(m);
}

void Pipeline::fuse() {
  using Clock = std::chrono::steady_clock;
  Clock::duration busy{};
  // Taken many at a time: one lock for up to kBatch measurements, and one
  // hand-over to each output thread (a wake-up) per batch. Live, a batch is what
  // is releasable, a few items; a replay at speed 0 fills it. 1024 rather than
  // 64 took the 10-hour replay from 1.01 M to 1.14 M measurements/s with DDS
  // off and from 650 k to 780 k with it (scripts/bench-replay, 2 cores).
  constexpr std::size_t kBatch = 1024;
  std::vector<MeasurementQueue::Released> batch;
  batch.reserve(kBatch);
  while (queue_.pop_batch(batch, kBatch) > 0) {
    const auto start = Clock::now();
    for (const auto& item : batch) fuse_one(item.measurement);
    for (FusionConsumer* c : consumers_) c->on_batch_end();
    busy += Clock::now() - start;
  }
  stats_.busy_s = std::chrono::duration<double>(busy).count();
  for (FusionConsumer* c : consumers_) c->on_end_of_data();
  for (auto& f : filters_) f->finish();
  for (FusionConsumer* c : consumers_) c->on_finished();
}

}  // namespace sf
