#pragma once
// Health of sensors and filters, assessed from the runtime's counters and the
// filters' latest states, and published on a diagnostics topic.

#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include "config/dds_config.hpp"
#include "fusion/sensor_channel.hpp"
#include "output/output_set.hpp"
#include "sf/filter_health.hpp"
#include "sf/fused_state.hpp"

namespace sf {

struct SensorHealth {
  std::string sensor;
  std::string state;  ///< ok | waiting | stale | disconnected | faulty
  double rate_hz = 0;
  double age_s = -1;  ///< -1: no message yet
  SensorCounters counters;
};

/// `before` is the snapshot one `interval_s` earlier; `isolated`: a filter
/// reports this sensor as faulty; `disconnected`: its device or connection is
/// down (being reopened).
SensorHealth assess_sensor(const std::string& sensor, const SensorCounters& now, const SensorCounters& before,
                           double interval_s, TimeNs now_ns, double stale_after_s, bool isolated,
                           bool disconnected = false);

struct FilterStatus {
  std::string filter;
  std::uint64_t states_out = 0;
  std::uint64_t failures = 0;
  std::optional<FusedState> latest;
  FilterHealthReport health;
};

class DiagnosticsWriter {
 public:
  DiagnosticsWriter(eprosima::fastdds::dds::DomainParticipant& participant, const DdsTopicConfig& topic,
                    std::string vessel);
  ~DiagnosticsWriter();
  void write(const std::vector<SensorHealth>& sensors, const std::vector<FilterStatus>& filters,
             const std::vector<OutputSet::Report>& outputs, TimeNs now_ns);
  const DdsTopicConfig& topic() const { return topic_; }

 private:
  struct Writers;
  std::unique_ptr<Writers> writers_;
  DdsTopicConfig topic_;
  std::string vessel_;
};

}  // namespace sf
