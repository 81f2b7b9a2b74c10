#include "fusion/filter_channel.hpp"

#include <spdlog/spdlog.h>

namespace sf {

FilterChannel::FilterChannel(std::string name, std::shared_ptr<PluginLibrary> library,
                             std::unique_ptr<FilterPlugin> plugin, StateHandler on_state)
    : name_(std::move(name)),
      library_(std::move(library)),
      plugin_(std::move(plugin)),
      on_state_(std::move(on_state)),
      log_(name_) {}

FilterChannel::~FilterChannel() { plugin_.reset(); }

template <class Call>
void FilterChannel::guarded(const char* call, const Measurement* measurement, Call&& f) {
  if (disabled_) return;
  try {
    f();
  } catch (const std::exception& e) {
    failed(call, measurement, e.what());
  } catch (...) {
    failed(call, measurement, "an exception not derived from std::exception");
  }
}

void FilterChannel::failed(const char* call, const Measurement* m, const char* what) {
  const std::uint64_t n = ++failures_;
  if (n <= 5 || n % 100 == 0) {
    if (m)
      spdlog::error("{}: failed in {}() on a {} from {}: {} ({} so far)", name_, call, to_string(m->kind()),
                    m->header.sensor, what, n);
    else
      spdlog::error("{}: failed in {}(): {} ({} so far)", name_, call, what, n);
  }
  if (n >= kMaxFailures) {
    disabled_ = true;
    spdlog::error(
        "{}: failed {} times: the filter is no longer called and publishes no more states; the other "
        "filters go on",
        name_, n);
  }
}

void FilterChannel::process(const Measurement& measurement) {
  guarded("process", &measurement, [&] { plugin_->process(measurement, *this); });
}

void FilterChannel::finish() {
  guarded("finish", nullptr, [&] { plugin_->finish(*this); });
}

std::optional<FusedState> FilterChannel::predict(TimeNs t_ns) {
  std::optional<FusedState> out;
  guarded("predict", nullptr, [&] { out = plugin_->predict(t_ns); });
  return out;
}

FilterHealthReport FilterChannel::health() {
  FilterHealthReport out;
  guarded("health", nullptr, [&] { out = plugin_->health(); });
  return out;
}

void FilterChannel::publish(const FusedState& state) {
  FusedState named = state;
  named.filter = name_;
  ++states_out_;
  on_state_(named);
}

}  // namespace sf
