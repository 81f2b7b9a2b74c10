#pragma once
// The SDI-12 side of a YSI sonde (6-series or EXO; docs/ysi-sonde.md §3):
// drives the measurement exchange and turns its responses into
// sf::WaterQualitySample. Pure: lines in, commands out through context.write().
//
// The exchange, for address a (`<CR><LF>` ends every response):
//   host `aM!`  → sonde `atttn`   ttt s until ready, n values (at most 9)
//   (ttt > 0)   → sonde `a`       service request: the data is ready
//   host `aD0!` → sonde `a+v+v-v…` sign-delimited values; then aD1!, aD2!, … until n
//   all n in    → emit one reading, and `aM!` again.
// It reacts only to the responses it sees, so a recording of such a conversation
// without the commands (a replay, where writes go nowhere) parses the same. Echoed
// commands (`aM!` seen on a shared half-duplex line, alone or before the response
// on the same line) are skipped.
//
// Errors, each counted with parse_error(): a response from another address (skipped,
// the exchange goes on: another logger may share the bus); a value that is not a
// number, more values than announced, or a data set that ends early (an empty D
// response) — the set is dropped and `aM!` starts a new one; so does a measurement
// announcing no values (`atttn` with n = 0). A data set whose count
// differs from the configured `columns` is dropped too: its values cannot be named.
//
// The SDK gives a plugin no timer, so a response that never comes stalls the polling
// until the next reconnect (on_reconnect() starts a new measurement).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lagged_sample_emitter.hpp"
#include "sf/sensor_plugin.hpp"
#include "ysi_config.hpp"

namespace sf {

class Sdi12Session {
 public:
  explicit Sdi12Session(const YsiConfig& config);

  /// Writes `aM!`.
  void start(SensorContext& context) { request_measurement(context); }
  void on_line(std::string_view line, TimeNs t_receive_ns, SensorContext& context);
  /// After a reconnect: drops the exchange in progress and writes `aM!`.
  void reset(SensorContext& context) { request_measurement(context); }

 private:
  enum class State {
    awaiting_measurement,  ///< `aM!` sent: the `atttn` reply is next
    awaiting_service,      ///< `atttn` with ttt > 0 seen: the `a` service request is next
    collecting,            ///< `aDk!` responses are arriving
  };

  void on_measurement_reply(std::string_view body, SensorContext& context);
  void on_data(std::string_view line, std::string_view body, TimeNs t_receive_ns, SensorContext& context);
  void on_complete(TimeNs t_receive_ns, SensorContext& context);
  void request_measurement(SensorContext& context);
  void request_data(SensorContext& context);
  void abandon(std::string_view reason, std::string_view detail, SensorContext& context);
  void write(const std::string& command, SensorContext& context);

  char address_;
  std::vector<ColumnMapping> columns_;
  TimeNs latency_ns_;
  LaggedSampleEmitter emitter_;

  State state_ = State::awaiting_measurement;
  int announced_ = 0;  ///< n of the current measurement
  int next_data_ = 0;  ///< k of the next aDk!
  std::vector<double> values_;
  bool warned_count_ = false;
};

}  // namespace sf
