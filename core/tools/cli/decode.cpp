#include "cli/decode.hpp"

#include <mutex>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "fusion/capture_replay.hpp"
#include "json/json_conversion.hpp"
#include "plugins/plugin_loader.hpp"
#include "sf/config_error.hpp"

namespace sf {

namespace {

// Prints what the pipeline releases, and each parse error as it happens: one JSON
// object per line. Measurements come from the fusion thread, errors from the
// replay thread, hence the lock.
class Printer : public FusionConsumer {
 public:
  explicit Printer(std::FILE* out) : out_(out) {}

  void on_measurement(const Measurement& m) override {
    std::lock_guard lock(mutex_);
    ++measurements;
    fmt::print(out_, "{}\n", to_json(m).dump());
  }
  void error(std::string_view what, std::string_view detail) {
    std::lock_guard lock(mutex_);
    fmt::print(out_, "{}\n", nlohmann::json{{"error", what}, {"detail", printable(detail)}}.dump());
  }

  std::uint64_t measurements = 0;

 private:
  static std::string printable(std::string_view raw) {
    std::string s;
    for (const char c : raw) s += (c >= 0x20 && c < 0x7f) ? c : '?';
    return s;
  }
  std::FILE* out_;
  std::mutex mutex_;
};

YAML::Node parse_params(const std::string& text) {
  if (text.empty()) return {};
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError({"--params", e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

}  // namespace

CapturePlugin make_capture_plugin(const DecodeOptions& options, const std::string& sensor_name) {
  std::vector<std::filesystem::path> path = options.plugin_path;
  for (auto& dir : PluginLoader::default_search_path()) path.push_back(dir);
  PluginLoader loader(path);
  CapturePlugin p;
  p.library = loader.load(options.plugin, PluginKind::sensor);
  SensorSetup setup{sensor_name, Mounting{}, YamlNode{parse_params(options.params_yaml), "--params", ""}};
  p.plugin = p.library->descriptor().make_sensor(setup);
  return p;
}

DecodeResult decode_capture(const DecodeOptions& options, std::FILE* out) {
  CapturePlugin p = make_capture_plugin(options, "decode");
  Printer printer(out);
  const CaptureReplayResult replay =
      replay_capture("decode", p.library, std::move(p.plugin), options.capture, printer,
                     [&printer](std::string_view what, std::string_view detail) { printer.error(what, detail); });
  const SensorCounters& c = replay.counters;
  const DecodeResult result{c.bytes, printer.measurements, c.parse_errors};
  spdlog::info("{}: {} bytes, {} measurements, {} parse errors{}", options.capture.string(), result.bytes,
               result.measurements, result.parse_errors,
               c.plugin_errors ? fmt::format(", {} plugin exceptions", c.plugin_errors) : "");
  for (const auto& [why, n] : c.errors_by_reason) spdlog::info("  {}: {}", why, n);
  if (replay.queue.late > 0)
    spdlog::warn("  {} measurements older than one already released: run would drop them too", replay.queue.late);
  return result;
}

}  // namespace sf
