// The digital-compass sensor plugin (generic NMEA heading, Honeywell HMR3000,
// OceanServer OS5000; docs/compass.md): YAML parameters → parser.

#include "compass_config.hpp"
#include "nmea_compass_parser.hpp"
#include "sf/plugin_export.hpp"

namespace sf {

class NmeaCompassPlugin : public SensorPlugin {
 public:
  explicit NmeaCompassPlugin(const SensorSetup& setup) : parser_(compass_config_from_yaml(setup.params)) {}

  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) override {
    SensorContextSink sink(context);
    parser_.feed(bytes, t_receive_ns, sink);
  }
  void on_reconnect(SensorContext&) override { parser_.reset(); }

 private:
  NmeaCompassParser parser_;
};

}  // namespace sf

SF_SENSOR_PLUGIN("nmea_compass", sf::NmeaCompassPlugin)
