#include "runtime/filter_channel.hpp"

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

void FilterChannel::process(const Measurement& measurement) {
  try {
    plugin_->process(measurement, *this);
  } catch (const std::exception& e) {
    if (failures_++ < 5)
      spdlog::error("{}: failed on a {} from {}: {}", name_, to_string(measurement.kind()), measurement.header.sensor,
                    e.what());
  }
}

void FilterChannel::finish() {
  try {
    plugin_->finish(*this);
  } catch (const std::exception& e) {
    spdlog::error("{}: failed to finish: {}", name_, e.what());
  }
}

void FilterChannel::publish(const FusedState& state) {
  FusedState named = state;
  named.filter = name_;
  ++states_out_;
  on_state_(named);
}

}  // namespace sf
