#include "run/diagnostics_publisher.hpp"

namespace sf {

DiagnosticsPublisher::DiagnosticsPublisher(const std::vector<std::unique_ptr<SensorChannel>>& sensors,
                                           const Pipeline& pipeline, const std::vector<FilterConfig>& filters)
    : sensors_(sensors), pipeline_(pipeline), filter_configs_(filters) {}

DiagnosticsPublisher::~DiagnosticsPublisher() = default;

void DiagnosticsPublisher::start(boost::asio::io_context& io) {
  before_.assign(writers_.size(), std::vector<SensorCounters>(sensors_.size()));
  for (std::size_t d = 0; d < writers_.size(); ++d) {
    timers_.push_back(std::make_unique<boost::asio::steady_timer>(io));
    schedule(d);
  }
}

void DiagnosticsPublisher::cancel() {
  cancelled_ = true;
  for (auto& t : timers_) t->cancel();
}

void DiagnosticsPublisher::close() {
  timers_.clear();
  writers_.clear();
}

bool DiagnosticsPublisher::wants_state(std::string_view filter, TimeNs t_ns) const {
  return latest_rate_.would_admit(filter, t_ns);
}

void DiagnosticsPublisher::on_state(const FusedState& state) {
  if (!latest_rate_.admit(state.filter, state.t_ns)) return;
  std::lock_guard lock(latest_mutex_);
  latest_states_.insert_or_assign(std::string(state.filter), state);
}

void DiagnosticsPublisher::on_measurement(const Measurement&) {
  if (!health_wanted_.exchange(false, std::memory_order_relaxed)) return;
  const auto& filters = pipeline_.filters();
  std::lock_guard lock(latest_mutex_);
  filter_health_.resize(filters.size());
  for (std::size_t f = 0; f < filters.size(); ++f) filter_health_[f] = filters[f]->health();
}

void DiagnosticsPublisher::schedule(std::size_t d) {
  auto& timer = *timers_[d];
  timer.expires_after(std::chrono::milliseconds(static_cast<std::int64_t>(writers_[d]->topic().period_s * 1000)));
  timer.async_wait([this, d](const boost::system::error_code& ec) {
    if (ec || cancelled_) return;
    publish(d);
    schedule(d);
  });
}

std::uint64_t DiagnosticsPublisher::isolated_sensors() const {
  std::uint64_t mask = 0;
  for (std::size_t f = 0; f < filter_configs_.size(); ++f) {
    auto it = latest_states_.find(filter_configs_[f].name);
    if (it == latest_states_.end()) continue;
    // faulty_inputs: bit i is the filter's i-th input.
    const auto& inputs = filter_configs_[f].inputs;
    for (std::size_t i = 0; i < inputs.size() && i < 32; ++i) {
      if (!(it->second.faulty_inputs & (1u << i))) continue;
      for (std::size_t s = 0; s < sensors_.size() && s < 64; ++s)
        if (sensors_[s]->name() == inputs[i]) mask |= 1ull << s;
    }
  }
  return mask;
}

void DiagnosticsPublisher::publish(std::size_t d) {
  DiagnosticsWriter& writer = *writers_[d];
  const TimeNs now = host_now_ns();
  const auto& channels = pipeline_.filters();
  std::vector<FilterStatus> filters;
  std::uint64_t isolated = 0;
  {
    std::lock_guard lock(latest_mutex_);
    for (std::size_t f = 0; f < channels.size(); ++f) {
      FilterStatus h{channels[f]->name(), channels[f]->states_out(), channels[f]->failures(), {}, {}};
      if (f < filter_health_.size()) h.health = filter_health_[f];
      if (auto it = latest_states_.find(h.filter); it != latest_states_.end()) h.latest = it->second;
      filters.push_back(std::move(h));
    }
    isolated = isolated_sensors();
  }
  std::vector<SensorHealth> sensors;
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    const SensorCounters c = sensors_[s]->counters();
    sensors.push_back(assess_sensor(sensors_[s]->name(), c, before_[d][s], writer.topic().period_s, now,
                                    writer.topic().stale_after_s, s < 64 && (isolated >> s) & 1u,
                                    !sensors_[s]->transport().connected()));
    before_[d][s] = c;
  }
  writer.write(sensors, filters, outputs_ ? outputs_->reports() : std::vector<OutputSet::Report>{}, now);
  health_wanted_ = true;  // fresh filter health for the next period
}

}  // namespace sf
