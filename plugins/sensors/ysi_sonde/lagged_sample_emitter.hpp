#pragma once
// Turns one sonde reading (a 6-series line or a complete SDI-12 data set) into
// measurements, honouring each sensor's response lag: a parameter with lag L was true
// L before the reading's time, so the reading becomes one measurement per distinct
// lag — the parameters without lag in one, each lag group in its own with t_valid
// moved back by its lag — emitted in time order (largest lag first).

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sf/measurement.hpp"
#include "sf/measurement_sink.hpp"

namespace sf {

class LaggedSampleEmitter {
 public:
  explicit LaggedSampleEmitter(std::map<std::string, TimeNs, std::less<>> lag_ns) : lag_ns_(std::move(lag_ns)) {}

  /// `parameters` in column order (kept within each measurement); `t_reading_ns` is
  /// the reading's time of validity before any lag.
  void emit(const std::vector<WaterQualityParameter>& parameters, TimeNs t_reading_ns, TimeNs t_receive_ns,
            MeasurementSink& sink) const;

 private:
  std::map<std::string, TimeNs, std::less<>> lag_ns_;
};

}  // namespace sf
