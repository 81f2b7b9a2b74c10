// The speed-log plugin (NMEA VBW, VHW; docs/nmea-speed-log.md): YAML parameters →
// parser, parser → the runtime. Written against the installed SDK only.

#include <string>

#include "nmea_speed_log_parser.hpp"
#include "sf/plugin_export.hpp"
#include "speed_log_config.hpp"

namespace sf {

class NmeaSpeedLogPlugin : public SensorPlugin {
 public:
  explicit NmeaSpeedLogPlugin(const SensorSetup& setup) : parser_(speed_log_config_from_yaml(setup.params)) {}

  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) override {
    SensorContextSink sink(context);
    const auto source = parser_.source();
    parser_.feed(bytes, t_receive_ns, sink);
    if (parser_.source() != source)
      context.log().info("water speed from " + std::string(to_string(*parser_.source())) + " sentences");
  }
  void on_reconnect(SensorContext&) override { parser_.reset(); }

 private:
  NmeaSpeedLogParser parser_;
};

}  // namespace sf

SF_SENSOR_PLUGIN("nmea_speed_log", sf::NmeaSpeedLogPlugin)
