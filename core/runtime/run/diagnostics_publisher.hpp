#pragma once
// Publishes the diagnostics topics of a run, each on its own period (Asio
// timers), from the sensors' counters and what the filters last reported. As a
// consumer of the pipeline it keeps each filter's latest state and, when a
// period asks, reads the filters' health between two measurements (filters are
// single-threaded: only the fusion thread may call them).

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "config/vessel_config.hpp"
#include "fusion/pipeline.hpp"
#include "fusion/sensor_channel.hpp"
#include "output/decimator.hpp"
#include "run/diagnostics.hpp"

namespace sf {

class DiagnosticsPublisher : public FusionConsumer {
 public:
  DiagnosticsPublisher(const std::vector<std::unique_ptr<SensorChannel>>& sensors, const Pipeline& pipeline,
                       const std::vector<FilterConfig>& filters);
  ~DiagnosticsPublisher() override;

  void add_writer(std::unique_ptr<DiagnosticsWriter> writer) { writers_.push_back(std::move(writer)); }
  /// The run's outputs, whose health goes on ".../outputs" (they outlive the timers).
  void set_outputs(const OutputSet& outputs) { outputs_ = &outputs; }
  bool empty() const { return writers_.empty(); }
  /// Starts one timer per topic on `io`; cancel() on the Asio thread stops them.
  void start(boost::asio::io_context& io);
  void cancel();
  /// Destroys the writers (before their participants).
  void close();

  // FusionConsumer (fusion thread)
  /// Each filter's latest state, kept at 10 Hz of data time: diagnostics publish
  /// at 1 Hz or less, so it is never more than 0.1 s older than the filter.
  bool wants_state(std::string_view filter, TimeNs t_ns) const override;
  void on_state(const FusedState& state) override;
  void on_measurement(const Measurement& m) override;

 private:
  void schedule(std::size_t topic);
  void publish(std::size_t topic);
  /// The sensors some filter reports faulty (bit s: sensors_[s]); latest_mutex_ held.
  std::uint64_t isolated_sensors() const;

  const std::vector<std::unique_ptr<SensorChannel>>& sensors_;
  const Pipeline& pipeline_;
  const std::vector<FilterConfig>& filter_configs_;
  std::vector<std::unique_ptr<DiagnosticsWriter>> writers_;
  const OutputSet* outputs_ = nullptr;
  std::vector<std::unique_ptr<boost::asio::steady_timer>> timers_;
  bool cancelled_ = false;                           // the Asio thread only (SensorRateLog::cancel() says why)
  std::vector<std::vector<SensorCounters>> before_;  // by topic, by sensor

  std::mutex latest_mutex_;
  std::map<std::string, FusedState, std::less<>> latest_states_;
  Decimator latest_rate_{10.0};                    ///< fusion thread only
  std::vector<FilterHealthReport> filter_health_;  // by filter, as of the last request
  std::atomic<bool> health_wanted_{false};         // set by a topic's timer
};

}  // namespace sf
