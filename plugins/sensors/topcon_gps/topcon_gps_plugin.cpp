// The Topcon HiPer (any NMEA 0183 GPS) sensor plugin: YAML parameters → parser.

#include <cmath>

#include "nmea_gps_parser.hpp"
#include "sf/plugin_export.hpp"

namespace sf {

namespace {

NmeaGpsConfig config_from_yaml(const YamlNode& node) {
  NmeaGpsConfig c;
  Params p(node);
  {
    Params uere(p.at("uere_m"));
    static constexpr FixType kTypes[] = {FixType::gps,       FixType::dgps,
                                         FixType::pps,       FixType::rtk_fixed,
                                         FixType::rtk_float, FixType::dead_reckoning,
                                         FixType::manual,    FixType::simulation};
    for (FixType t : kTypes) {
      auto& value = c.uere_m[static_cast<std::size_t>(t)];
      value = uere.get(std::string(to_string(t)), value, positive);
    }
    uere.finish();
  }
  c.vdop_over_hdop = p.get("vdop_over_hdop", c.vdop_over_hdop, positive);
  c.default_hdop = p.get("default_hdop", c.default_hdop, positive);
  c.sigma_velocity_mps = p.get("sigma_velocity_mps", c.sigma_velocity_mps, positive);
  c.geoid_separation_m = p.get("geoid_separation_m", c.geoid_separation_m);
  c.require_checksum = p.get("require_checksum", c.require_checksum);
  c.velocity_from = p.get<std::string>("velocity_from", c.velocity_from, [](const std::string& v) {
    return v == "auto" || v == "RMC" || v == "VTG" || v == "none" ? ""
                                                                  : "must be auto, RMC, VTG or none";
  });
  c.sigma_heading_deg = p.get("sigma_heading_deg", c.sigma_heading_deg, positive);
  p.finish();
  return c;
}

}  // namespace

class TopconGpsPlugin : public SensorPlugin {
 public:
  explicit TopconGpsPlugin(const SensorSetup& setup) : parser_(config_from_yaml(setup.params)) {}

  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns,
                SensorContext& context) override {
    parser_.feed(bytes, t_receive_ns, context);
  }
  void on_reconnect(SensorContext&) override { parser_.reset(); }
  void stop(SensorContext& context) override { parser_.flush(context); }

 private:
  NmeaGpsParser parser_;
};

}  // namespace sf

SF_SENSOR_PLUGIN("topcon_gps", sf::TopconGpsPlugin)
