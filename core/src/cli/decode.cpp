#include "cli/decode.hpp"

#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "cli/feed_file.hpp"
#include "json/json_conversion.hpp"
#include "plugins/plugin_loader.hpp"
#include "runtime/plugin_log_sink.hpp"
#include "sf/validate.hpp"

namespace sf {

namespace {

class PrintingContext : public SensorContext {
 public:
  PrintingContext(std::string name, std::FILE* out) : name_(std::move(name)), out_(out), log_(name_) {}

  void emit(Measurement m) override {
    // The contract run applies (SensorChannel::emit), with run's reason: what run
    // would not fuse is not printed as a measurement.
    if (const auto why = contract_violation(m))
      return parse_error("measurement breaks the SDK contract (not fused)", *why);
    m.header.sensor = name_;
    m.header.seq = result.measurements++;
    fmt::print(out_, "{}\n", to_json(m).dump());
  }
  void write(std::span<const std::uint8_t>) override {}
  void parse_error(std::string_view what, std::string_view detail) override {
    ++result.parse_errors;
    ++reasons[std::string(what)];
    fmt::print(out_, "{}\n", nlohmann::json{{"error", what}, {"detail", printable(detail)}}.dump());
  }
  PluginLog& log() override { return log_; }

  DecodeResult result;
  std::map<std::string, std::uint64_t> reasons;

 private:
  static std::string printable(std::string_view raw) {
    std::string s;
    for (const char c : raw) s += (c >= 0x20 && c < 0x7f) ? c : '?';
    return s;
  }
  std::string name_;
  std::FILE* out_;
  PluginLogSink log_;
};

}  // namespace

DecodeResult decode_capture(const DecodeOptions& options, std::FILE* out) {
  std::vector<std::filesystem::path> path = options.plugin_path;
  for (auto& dir : PluginLoader::default_search_path()) path.push_back(dir);
  PluginLoader loader(path);
  auto library = loader.load(options.plugin, PluginKind::sensor);

  YAML::Node params;
  if (!options.params_yaml.empty()) {
    try {
      params = YAML::Load(options.params_yaml);
    } catch (const YAML::ParserException& e) {
      throw ConfigError({"--params", e.mark.line + 1, e.mark.column + 1}, e.msg);
    }
  }
  SensorSetup setup{"decode", Mounting{}, YamlNode{params, "--params", ""}};
  auto plugin = library->descriptor().make_sensor(setup);

  PrintingContext context("decode", out);
  plugin->start(context);
  context.result.bytes = feed_file(options.capture, *plugin, context);
  plugin->stop(context);
  plugin.reset();
  spdlog::info("{}: {} bytes, {} measurements, {} parse errors", options.capture.string(), context.result.bytes,
               context.result.measurements, context.result.parse_errors);
  for (const auto& [why, n] : context.reasons) spdlog::info("  {}: {}", why, n);
  return context.result;
}

}  // namespace sf
