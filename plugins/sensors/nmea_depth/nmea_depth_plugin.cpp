// The echo-sounder plugin (NMEA DPT, DBT, DBS, MTW; docs/nmea-depth.md): YAML
// parameters → parser, parser → the runtime. Written against the installed SDK
// only, as a plugin author outside seafuse would write it.

#include <cmath>
#include <cstdio>
#include <string>

#include "depth_config.hpp"
#include "nmea_depth_parser.hpp"
#include "sf/plugin_export.hpp"

namespace sf {

namespace {
std::string metres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f m", v);
  return buffer;
}
}  // namespace

class NmeaDepthPlugin : public SensorPlugin {
 public:
  explicit NmeaDepthPlugin(const SensorSetup& setup) : parser_(depth_config_from_yaml(setup.params)) {}

  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) override {
    SensorContextSink sink(context);
    const auto source = parser_.source();
    parser_.feed(bytes, t_receive_ns, sink);
    report_changes(source, context);
  }
  void on_reconnect(SensorContext&) override { parser_.reset(); }

 private:
  void report_changes(std::optional<DepthSource> source, SensorContext& context) {
    if (parser_.source() != source)
      context.log().info("soundings from " + std::string(to_string(*parser_.source())) + " sentences");
    // DBS − DBT moves by the sentences' rounding from ping to ping: only a real change is news.
    const auto draft = parser_.draft_m();
    if (draft && (!logged_draft_m_ || std::abs(*draft - *logged_draft_m_) > kDraftChangeM)) {
      context.log().info("transducer draft " + metres(*draft));
      logged_draft_m_ = draft;
    }
    const auto stated = parser_.stream_draft_m();
    if (!warned_draft_ && stated && draft && std::abs(*stated - *draft) > kDraftChangeM) {
      warned_draft_ = true;
      context.log().warn("the sounder states a draft of " + metres(*stated) + ", the vessel file " +
                         metres(*parser_.draft_m()) + ": soundings use the vessel file's");
    }
  }

  static constexpr double kDraftChangeM = 0.05;
  NmeaDepthParser parser_;
  bool warned_draft_ = false;
  std::optional<double> logged_draft_m_;  ///< the draft last logged
};

}  // namespace sf

SF_SENSOR_PLUGIN("nmea_depth", sf::NmeaDepthPlugin)
