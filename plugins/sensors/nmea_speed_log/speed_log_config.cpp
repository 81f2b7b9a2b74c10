#include "speed_log_config.hpp"

namespace sf {

std::string_view to_string(WaterSpeedSource source) { return source == WaterSpeedSource::vbw ? "VBW" : "VHW"; }

SpeedLogConfig speed_log_config_from_yaml(const YamlNode& params) {
  SpeedLogConfig c;
  Params p(params);
  const auto source = p.get<std::string>("source", "auto", one_of({"auto", "VBW", "VHW"}));
  if (source == "VBW") c.source = WaterSpeedSource::vbw;
  if (source == "VHW") c.source = WaterSpeedSource::vhw;
  c.calibration_factor = p.get("calibration_factor", c.calibration_factor, in_range(0.5, 2.0));
  c.sigma_mps = p.get("sigma_mps", c.sigma_mps, positive);
  c.sigma_fraction = p.get("sigma_fraction", c.sigma_fraction, in_range(0.0, 0.5));
  c.latency_ns = seconds_to_ns(p.get("latency_ms", 0.0, delay_ms) / 1000.0);
  c.require_checksum = p.get("require_checksum", c.require_checksum);
  p.finish();
  return c;
}

}  // namespace sf
