#include "lagged_sample_emitter.hpp"

namespace sf {

void LaggedSampleEmitter::emit(const std::vector<WaterQualityParameter>& parameters, TimeNs t_reading_ns,
                               TimeNs t_receive_ns, MeasurementSink& sink) const {
  std::map<TimeNs, WaterQualitySample> by_lag;
  for (const auto& p : parameters) {
    const auto lag = lag_ns_.find(p.name);
    by_lag[lag == lag_ns_.end() ? 0 : lag->second].parameters.push_back(p);
  }
  // Largest lag first: its t_valid is the earliest.
  for (auto it = by_lag.rbegin(); it != by_lag.rend(); ++it) {
    Measurement m;
    m.header.t_valid_ns = t_reading_ns - it->first;
    m.header.t_receive_ns = t_receive_ns;
    m.data = std::move(it->second);
    sink.emit(std::move(m));
  }
}

}  // namespace sf
