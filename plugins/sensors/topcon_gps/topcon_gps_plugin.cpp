// The Topcon HiPer (any NMEA 0183 GPS) sensor plugin: YAML parameters → parser.

#include <cmath>

#include "nmea_gps_parser.hpp"
#include "sf/plugin_export.hpp"

namespace sf {

namespace {

struct PluginConfig {
  NmeaGpsConfig parser;
  std::string geoid_model;  ///< GTX grid; empty: none
};

PluginConfig config_from_yaml(const YamlNode& node) {
  PluginConfig out;
  NmeaGpsConfig& c = out.parser;
  Params p(node);
  {
    Params uere(p.at("uere_m"));
    static constexpr FixType kTypes[] = {FixType::gps,       FixType::dgps,      FixType::pps,
                                         FixType::rtk_fixed, FixType::rtk_float, FixType::dead_reckoning,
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
  c.geoid_separation_m = p.optional<double>("geoid_separation_m");
  c.accept_simulation = p.get("accept_simulation", c.accept_simulation);
  c.require_checksum = p.get("require_checksum", c.require_checksum);
  c.velocity_from = p.get<std::string>("velocity_from", c.velocity_from, one_of({"auto", "RMC", "VTG", "none"}));
  c.sigma_heading_deg = p.get("sigma_heading_deg", c.sigma_heading_deg, positive);
  c.velocity_latency_ns = seconds_to_ns(1e-3 * p.get("velocity_latency_ms", 0.0, in_range(-500.0, 500.0)));
  out.geoid_model = p.get<std::string>("geoid_model", GeoidGrid::kEgm96Path);
  p.finish();
  return out;
}

}  // namespace

class TopconGpsPlugin : public SensorPlugin {
 public:
  explicit TopconGpsPlugin(const SensorSetup& setup) : TopconGpsPlugin(config_from_yaml(setup.params)) {}

  // The geoid grid is a file: read here, on the transport thread, not while the
  // vessel file is checked.
  void start(SensorContext& context) override {
    if (geoid_model_.empty()) return;
    try {
      parser_.set_geoid(std::make_shared<const GeoidGrid>(GeoidGrid::load_gtx(geoid_model_)));
    } catch (const std::exception& e) {
      context.log().warn(std::string(e.what()) + ": fixes without a geoid separation take geoid_separation_m, or 0");
    }
  }

  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) override {
    SensorContextSink sink(context);
    parser_.feed(bytes, t_receive_ns, sink);
  }
  void on_reconnect(SensorContext&) override { parser_.reset(); }
  void stop(SensorContext& context) override {
    SensorContextSink sink(context);
    parser_.flush(sink);
  }

 private:
  explicit TopconGpsPlugin(PluginConfig config) : parser_(config.parser), geoid_model_(std::move(config.geoid_model)) {}

  NmeaGpsParser parser_;
  std::string geoid_model_;
};

}  // namespace sf

SF_SENSOR_PLUGIN("topcon_gps", sf::TopconGpsPlugin)
