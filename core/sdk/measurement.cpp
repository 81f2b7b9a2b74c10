#include "sf/measurement.hpp"

namespace sf {

std::string_view to_string(FixType fix) {
  switch (fix) {
    case FixType::none: return "none";
    case FixType::gps: return "gps";
    case FixType::dgps: return "dgps";
    case FixType::pps: return "pps";
    case FixType::rtk_fixed: return "rtk_fixed";
    case FixType::rtk_float: return "rtk_float";
    case FixType::dead_reckoning: return "dead_reckoning";
    case FixType::manual: return "manual";
    case FixType::simulation: return "simulation";
  }
  return "unknown";
}

std::string_view to_string(GeoidSource source) {
  switch (source) {
    case GeoidSource::receiver: return "receiver";
    case GeoidSource::model: return "model";
    case GeoidSource::configured: return "configured";
  }
  return "unknown";
}

std::string_view to_string(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::gnss_fix: return "gnss_fix";
    case MeasurementKind::gnss_velocity: return "gnss_velocity";
    case MeasurementKind::imu: return "imu";
    case MeasurementKind::attitude: return "attitude";
    case MeasurementKind::water_quality: return "water_quality";
    case MeasurementKind::depth: return "depth";
    case MeasurementKind::water_speed: return "water_speed";
    case MeasurementKind::water_current: return "water_current";
    case MeasurementKind::quantity: return "quantity";
  }
  return "unknown";
}

}  // namespace sf
