#include "run/diagnostics.hpp"

#include "Diagnostics.h"
#include "DiagnosticsPubSubTypes.h"
#include "dds/topic.hpp"

namespace sf {

SensorHealth assess_sensor(const std::string& sensor, const SensorCounters& now, const SensorCounters& before,
                           double interval_s, TimeNs now_ns, double stale_after_s, bool isolated, bool disconnected) {
  SensorHealth h;
  h.sensor = sensor;
  h.counters = now;
  h.rate_hz = interval_s > 0 ? static_cast<double>(now.messages - before.messages) / interval_s : 0;
  if (now.last_message_host_ns != 0) h.age_s = ns_to_seconds(now_ns - now.last_message_host_ns);
  if (isolated || now.plugin_disabled) {
    h.state = "faulty";
  } else if (disconnected) {
    h.state = "disconnected";
  } else if (now.errors_since_message >= SensorChannel::kNoValidDataErrors && now.parse_errors > before.parse_errors &&
             now_ns - now.first_error_since_message_host_ns > static_cast<TimeNs>(stale_after_s * 1e9)) {
    // Bytes arrive and fail to parse (errors this period, several since the last
    // measurement), and nothing valid came for the stale time: not silence, and not
    // a device that has nothing to say (a receiver without a fix sends valid
    // sentences, no errors).
    h.state = "garbled";
  } else if (now.last_message_host_ns == 0) {
    h.state = "waiting";
  } else if (h.age_s > stale_after_s) {
    h.state = "stale";
  } else {
    h.state = "ok";
  }
  return h;
}

struct DiagnosticsWriter::Writers {
  Writers(eprosima::fastdds::dds::DomainParticipant& p, const DdsTopicConfig& t)
      // Keyed by sensor and by filter: "keep last 1" keeps the latest of each.
      : sensors(p, t.name + "/sensors", t.qos),
        filters(p, t.name + "/filters", t.qos),
        outputs(p, t.name + "/outputs", t.qos) {}
  TopicWriter<msg::SensorDiagnostics, msg::SensorDiagnosticsPubSubType> sensors;
  TopicWriter<msg::FilterDiagnostics, msg::FilterDiagnosticsPubSubType> filters;
  TopicWriter<msg::OutputDiagnostics, msg::OutputDiagnosticsPubSubType> outputs;
};

DiagnosticsWriter::DiagnosticsWriter(eprosima::fastdds::dds::DomainParticipant& participant,
                                     const DdsTopicConfig& topic, std::string vessel)
    : writers_(std::make_unique<Writers>(participant, topic)), topic_(topic), vessel_(std::move(vessel)) {}

DiagnosticsWriter::~DiagnosticsWriter() = default;

void DiagnosticsWriter::write(const std::vector<SensorHealth>& sensors, const std::vector<FilterStatus>& filters,
                              const std::vector<OutputSet::Report>& outputs, TimeNs now_ns) {
  for (const auto& s : sensors) {
    msg::SensorDiagnostics m;
    m.vessel(vessel_);
    m.sensor(s.sensor);
    m.t_ns(now_ns);
    m.state(s.state);
    m.rate_hz(s.rate_hz);
    m.age_s(s.age_s);
    m.messages(s.counters.messages);
    m.bytes(s.counters.bytes);
    m.parse_errors(s.counters.parse_errors);
    m.dropped(s.counters.dropped_late + s.counters.dropped_overflow);
    m.reconnects(s.counters.reconnects);
    writers_->sensors.write(m);
  }
  for (const auto& f : filters) {
    msg::FilterDiagnostics m;
    m.vessel(vessel_);
    m.filter(f.filter);
    m.t_ns(now_ns);
    m.states_out(f.states_out);
    m.failures(f.failures);
    if (f.latest) {
      m.last_state_t_ns(f.latest->t_ns);
      m.status(f.latest->status);
      m.dead_reckoning(f.latest->has(kDeadReckoning));
      m.faulty_inputs(f.latest->faulty_inputs);
      m.position_cov_trace_m2(f.latest->cov.topLeftCorner<3, 3>().trace());
      m.h95_m(horizontal_95_m(f.latest->cov.topLeftCorner<2, 2>()));
    }
    for (const auto& a : f.health.aiding) {
      msg::AidingDiagnostics d;
      d.type(a.type);
      d.accepted(a.accepted);
      d.rejected(a.rejected);
      d.rejection_streak(a.rejection_streak);
      d.last_test_ratio(a.last_test_ratio);
      d.since_accepted_s(a.last_accepted_ns == 0 || !f.latest ? -1.0
                                                              : ns_to_seconds(f.latest->t_ns - a.last_accepted_ns));
      d.mean_nis_per_dof(a.mean_nis_per_dof);
      d.noise_scale(a.noise_scale);
      m.aiding().push_back(d);
    }
    m.resets(f.health.resets);
    m.since_reset_s(f.health.resets == 0 || !f.latest ? -1.0 : ns_to_seconds(f.latest->t_ns - f.health.last_reset_ns));
    m.last_reset_reason(f.health.last_reset_reason);
    writers_->filters.write(m);
  }
  for (const auto& o : outputs) {
    msg::OutputDiagnostics m;
    m.vessel(vessel_);
    m.output(o.output);
    m.t_ns(now_ns);
    m.state(o.health.state);
    m.written(o.written);
    m.held(o.health.held);
    m.lost(o.health.lost);
    m.dropped(o.dropped);
    m.errors(o.errors);
    m.last_error(o.health.last_error);
    writers_->outputs.write(m);
  }
}

}  // namespace sf
