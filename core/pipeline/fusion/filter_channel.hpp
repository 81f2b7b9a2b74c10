#pragma once
// One filter instance at run time; it is the plugin's FilterContext.

#include <functional>
#include <memory>
#include <string>

#include "fusion/plugin_log_sink.hpp"
#include "plugins/plugin_loader.hpp"
#include "sf/filter_plugin.hpp"

namespace sf {

class FilterChannel : public FilterContext {
 public:
  using StateHandler = std::function<void(const FusedState&)>;
  /// Whether anything takes a state of the filter named so at a time.
  using StateDemand = std::function<bool(std::string_view filter, TimeNs t_ns)>;

  FilterChannel(std::string name, std::shared_ptr<PluginLibrary> library, std::unique_ptr<FilterPlugin> plugin,
                StateHandler on_state);
  ~FilterChannel() override;

  /// A filter that threw this many times is no longer called (as a sensor plugin,
  /// SensorChannel::kMaxPluginErrors): its states stop, the other filters go on.
  static constexpr std::uint64_t kMaxFailures = 100;

  /// On the fusion thread. An exception from any call into the plugin is logged and
  /// counted, never allowed to stop fusion.
  void process(const Measurement& measurement);
  void finish();
  /// The plugin's prediction to t (on the fusion thread); nullopt if it threw.
  std::optional<FusedState> predict(TimeNs t_ns);
  /// Fusion thread only, between measurements; an empty report if it threw.
  FilterHealthReport health();

  const std::string& name() const { return name_; }
  std::uint64_t states_out() const { return states_out_; }
  std::uint64_t failures() const { return failures_; }
  bool disabled() const { return disabled_; }

  /// Set by the pipeline that runs it; without one every state is wanted.
  void set_state_demand(StateDemand demand) { demand_ = std::move(demand); }

  // FilterContext
  void publish(const FusedState& state) override;
  PluginLog& log() override { return log_; }
  bool wants_state(TimeNs t_ns) const override { return !demand_ || demand_(name_, t_ns); }

 private:
  std::string name_;
  std::shared_ptr<PluginLibrary> library_;  // outlives plugin_
  std::unique_ptr<FilterPlugin> plugin_;
  StateHandler on_state_;
  StateDemand demand_;
  PluginLogSink log_;
  /// Runs one call into the plugin: an exception is counted and logged (the first
  /// few, then every hundredth), and after kMaxFailures the plugin is no longer called.
  template <class Call>
  void guarded(const char* call, const Measurement* measurement, Call&& f);
  void failed(const char* call, const Measurement* measurement, const char* what);

  std::uint64_t states_out_ = 0;
  std::uint64_t failures_ = 0;
  bool disabled_ = false;
};

}  // namespace sf
