#pragma once
// The YSI water-quality sonde sensor plugin (docs/ysi-sonde.md): YAML parameters → the
// 6-series line parser or the SDI-12 session, fed line by line.
//
// Lifecycle (sensor_plugin.hpp), all calls on the transport thread: constructed while
// the vessel file is validated (parameters checked, no I/O); start() writes `aM!` for
// format sdi12 (nothing for six_series: the sonde is left in the run mode it was set
// to); on_bytes() decodes the text (UTF-16 files too), cuts lines and parses them;
// on_reconnect() drops a partial line and, for sdi12, starts a new measurement;
// stop() sends nothing (an SDI-12 sonde idles by itself) and logs what became of
// every line, with a hint when none became a sample.

#include <optional>
#include <string>

#include "line_framer.hpp"
#include "sdi12_session.hpp"
#include "sf/sensor_plugin.hpp"
#include "six_series_parser.hpp"
#include "text_decoder.hpp"
#include "ysi_config.hpp"

namespace sf {

class YsiSondePlugin : public SensorPlugin {
 public:
  explicit YsiSondePlugin(const SensorSetup& setup);
  explicit YsiSondePlugin(const YsiConfig& config);

  void start(SensorContext& context) override;
  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) override;
  void on_reconnect(SensorContext& context) override;
  void stop(SensorContext& context) override;

 private:
  void on_text(std::string_view text, TimeNs t_receive_ns, SensorContext& context);

  TextDecoder decoder_;
  std::string text_;  // reused per call
  bool encoding_logged_ = false;
  TimeNs last_receive_ns_ = 0;
  LineFramer framer_;
  std::optional<SixSeriesParser> six_series_;
  std::optional<Sdi12Session> sdi12_;
};

}  // namespace sf
