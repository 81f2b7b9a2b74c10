#pragma once
// One filter instance at run time; it is the plugin's FilterContext.

#include <functional>
#include <memory>
#include <string>

#include "plugins/plugin_loader.hpp"
#include "runtime/plugin_log_sink.hpp"
#include "sf/filter_plugin.hpp"

namespace sf {

class FilterChannel : public FilterContext {
 public:
  using StateHandler = std::function<void(const FusedState&)>;

  FilterChannel(std::string name, std::shared_ptr<PluginLibrary> library, std::unique_ptr<FilterPlugin> plugin,
                StateHandler on_state);
  ~FilterChannel() override;

  /// On the fusion thread. An exception from the plugin is logged and counted,
  /// never allowed to stop fusion.
  void process(const Measurement& measurement);
  void finish();
  /// The plugin's prediction to t (on the fusion thread).
  std::optional<FusedState> predict(TimeNs t_ns) const { return plugin_->predict(t_ns); }
  /// Fusion thread only, between measurements.
  FilterHealthReport health() const { return plugin_->health(); }

  const std::string& name() const { return name_; }
  std::uint64_t states_out() const { return states_out_; }
  std::uint64_t failures() const { return failures_; }

  // FilterContext
  void publish(const FusedState& state) override;
  PluginLog& log() override { return log_; }

 private:
  std::string name_;
  std::shared_ptr<PluginLibrary> library_;  // outlives plugin_
  std::unique_ptr<FilterPlugin> plugin_;
  StateHandler on_state_;
  PluginLogSink log_;
  std::uint64_t states_out_ = 0;
  std::uint64_t failures_ = 0;
};

}  // namespace sf
