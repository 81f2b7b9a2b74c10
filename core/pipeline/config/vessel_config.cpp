#include "config/vessel_config.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include "config/config_reading.hpp"
#include "config/dds_config.hpp"

namespace sf {

namespace {

using config::check_name;
using config::check_port;
using config::check_topic;
using config::choose;
using config::read_list;
using config::resolve;

TransportConfig read_transport(YamlNode node, const std::filesystem::path& base_dir, VesselUse use) {
  Params p(node);
  TransportConfig t;
  t.mark = node.mark();
  const YamlNode type_node = p.at("type");
  if (!type_node.defined()) p.missing("type");
  t.type = choose<TransportConfig::Type>(type_node, Params::convert<std::string>(type_node),
                                         {{"serial", TransportConfig::Type::serial},
                                          {"udp", TransportConfig::Type::udp},
                                          {"tcp", TransportConfig::Type::tcp},
                                          {"replay", TransportConfig::Type::replay},
                                          {"dds", TransportConfig::Type::dds}});
  switch (t.type) {
    case TransportConfig::Type::serial:
      t.device = p.require<std::string>("device");
      t.baud = p.require<int>("baud", [](const int& b) {
        static const std::set<int> kRates{1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};
        return kRates.contains(b) ? std::string() : "is not a standard baud rate";
      });
      break;
    case TransportConfig::Type::udp:
      t.host = p.get<std::string>("bind", "127.0.0.1");
      t.port = p.require<int>("port", check_port);
      break;
    case TransportConfig::Type::tcp:
      t.host = p.require<std::string>("host");
      t.port = p.require<int>("port", check_port);
      break;
    case TransportConfig::Type::dds:
      t.dds_link = p.get<std::string>("link", "boat");
      t.dds_topic = p.require<std::string>("topic", check_topic);
      t.dds_kind = choose<MeasurementKind>(p.at("kind"), p.require<std::string>("kind"),
                                           {{"gnss_fix", MeasurementKind::gnss_fix},
                                            {"gnss_velocity", MeasurementKind::gnss_velocity},
                                            {"imu", MeasurementKind::imu},
                                            {"attitude", MeasurementKind::attitude}});
      t.dds_sensor = p.get<std::string>("sensor", "");
      break;
    case TransportConfig::Type::none: break;  // not a value `type` takes
    case TransportConfig::Type::replay: {
      const YamlNode file_node = p.at("file");
      if (!file_node.defined()) p.missing("file");
      t.file = resolve(base_dir, Params::convert<std::string>(file_node));
      if (use == VesselUse::run && !config::is_file(t.file))
        file_node.fail("replay file '" + t.file.string() + "' does not exist");
      t.speed = p.get("speed", 0.0, non_negative);
      t.chunk_bytes = static_cast<std::size_t>(p.get<int>(
          "chunk_bytes", 4096, [](const int& n) { return n > 0 ? std::string() : "must be greater than 0"; }));
      break;
    }
  }
  p.finish();
  return t;
}

Mounting read_mounting(YamlNode node) {
  Mounting m;
  Params p(node);
  m.lever_arm_b_m = p.get<Eigen::Vector3d>("lever_arm_m", Eigen::Vector3d::Zero());
  m.rpy_deg = p.get<Eigen::Vector3d>("rpy_deg", Eigen::Vector3d::Zero());
  p.finish();
  return m;
}

SensorConfig read_sensor(YamlNode node, const std::filesystem::path& base_dir, VesselUse use) {
  Params p(node);
  SensorConfig s;
  s.name = p.require<std::string>("name", check_name);
  const YamlNode transport = p.at("transport");
  if (transport.defined()) {
    s.transport = read_transport(transport, base_dir, use);
  } else if (use == VesselUse::run) {
    p.missing("transport");
  } else {
    s.transport.type = TransportConfig::Type::none;
    s.transport.mark = node.mark();
  }
  const YamlNode plugin = p.at("plugin");
  if (s.transport.type == TransportConfig::Type::dds) {
    // Typed samples need no decoding: the runtime's own DDS input takes them.
    if (plugin.defined()) plugin.fail("a sensor with a dds transport takes no plugin (its samples are already typed)");
  } else {
    s.plugin = p.require<std::string>("plugin", check_name);
    s.plugin_mark = plugin.mark();
  }
  s.mounting = read_mounting(p.at("mounting"));
  s.params = p.at("params");
  p.finish();
  return s;
}

FilterConfig read_filter(YamlNode node) {
  Params p(node);
  FilterConfig f;
  f.name = p.require<std::string>("name", check_name);
  const YamlNode plugin = p.at("plugin");
  f.plugin = p.require<std::string>("plugin", check_name);
  f.plugin_mark = plugin.mark();
  f.inputs = p.require<std::vector<std::string>>("inputs");
  if (f.inputs.empty()) node.fail("'inputs' must name at least one sensor");
  f.params = p.at("params");
  p.finish();
  return f;
}

FileOutputConfig read_file_output(YamlNode node, const std::filesystem::path& base_dir,
                                  const std::vector<FilterConfig>& filters) {
  Params p(node);
  FileOutputConfig f;
  const YamlNode type = p.at("type");
  if (!type.defined()) p.missing("type");
  f.format = choose<FileOutputConfig::Format>(
      type, Params::convert<std::string>(type),
      {{"csv", FileOutputConfig::Format::csv}, {"jsonl", FileOutputConfig::Format::jsonl}});
  const YamlNode content = p.at("content");
  if (content.defined()) {
    f.content = choose<FileOutputConfig::Content>(
        content, Params::convert<std::string>(content),
        {{"states", FileOutputConfig::Content::states}, {"measurements", FileOutputConfig::Content::measurements}});
  }
  if (f.format == FileOutputConfig::Format::csv && f.content == FileOutputConfig::Content::measurements) {
    content.fail("measurements are written as jsonl only (their fields differ per kind)");
  }
  f.path = resolve(base_dir, p.require<std::string>("path"));
  const YamlNode filter = p.at("filter"), rate = p.at("rate_hz");
  f.filter = p.get<std::string>("filter", "");
  if (filter.defined() &&
      std::none_of(filters.begin(), filters.end(), [&](const FilterConfig& c) { return c.name == f.filter; }))
    filter.fail("names no filter of this vessel");
  f.rate_hz = p.get("rate_hz", 0.0, positive);
  if (f.content == FileOutputConfig::Content::measurements) {
    if (filter.defined()) filter.fail("applies to content: states only");
    if (rate.defined()) rate.fail("applies to content: states only");
  }
  p.finish();
  return f;
}

void check_unique_names(const std::vector<SensorConfig>& sensors, const std::vector<FilterConfig>& filters,
                        const YamlNode& root) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    if (!seen.insert(sensors[i].name).second) {
      YamlNode{root.node["sensors"][i]["name"], root.file, "sensors[" + std::to_string(i) + "].name"}.fail(
          "duplicate sensor name '" + sensors[i].name + "'");
    }
  }
  std::set<std::string> filter_names;
  for (std::size_t i = 0; i < filters.size(); ++i) {
    if (!filter_names.insert(filters[i].name).second) {
      YamlNode{root.node["filters"][i]["name"], root.file, "filters[" + std::to_string(i) + "].name"}.fail(
          "duplicate filter name '" + filters[i].name + "'");
    }
  }
}

void check_filter_inputs(const std::vector<SensorConfig>& sensors, const std::vector<FilterConfig>& filters,
                         const YamlNode& root) {
  std::vector<std::string> names;
  for (const auto& s : sensors) names.push_back(s.name);
  for (std::size_t i = 0; i < filters.size(); ++i) {
    for (std::size_t j = 0; j < filters[i].inputs.size(); ++j) {
      const std::string& input = filters[i].inputs[j];
      if (std::find(names.begin(), names.end(), input) != names.end()) continue;
      std::string message = "filter input '" + input + "' names no sensor";
      const std::string hint = closest_match(input, names);
      if (!hint.empty()) message += " (did you mean '" + hint + "'?)";
      YamlNode{root.node["filters"][i]["inputs"][j], root.file,
               "filters[" + std::to_string(i) + "].inputs[" + std::to_string(j) + "]"}
          .fail(message);
    }
  }
}

}  // namespace

VesselConfig load_vessel_config(const std::filesystem::path& file, VesselUse use) {
  const std::string file_name = file.string();
  std::ifstream in(file);
  if (!in) throw ConfigError({file_name, 0, 0}, "cannot open the vessel file");
  YAML::Node doc;
  try {
    doc = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw ConfigError({file_name, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  const YamlNode root{doc, file_name, ""};
  if (!root.defined() || !doc.IsMap()) root.fail("expected a mapping with at least 'vessel' and 'sensors'");

  const std::filesystem::path base_dir = std::filesystem::absolute(file).parent_path();
  VesselConfig v;
  v.file = file;
  Params p(root);
  v.vessel = p.require<std::string>("vessel", check_name);

  {
    Params log(p.at("log"));
    v.log_level = log.get<std::string>("level", "info");
    if (v.log_level != "debug" && v.log_level != "info" && v.log_level != "warn" && v.log_level != "error") {
      choose<int>(log.at("level"), v.log_level, {{"debug", 0}, {"info", 1}, {"warn", 2}, {"error", 3}});
    }
    v.stats_interval_s = log.get("stats_interval_s", 10.0, positive);
    log.finish();
  }
  for (const auto& dir : p.get<std::vector<std::string>>("plugin_path", {}))
    v.plugin_path.push_back(resolve(base_dir, dir));
  {
    Params q(p.at("queue"));
    v.queue.reorder_window_ms = q.get("reorder_window_ms", 100.0, non_negative);
    v.queue.capacity =
        q.get<int>("capacity", 65536, [](const int& c) { return c >= 16 ? std::string() : "must be at least 16"; });
    v.queue.max_time_ahead_s = q.get("max_time_ahead_s", 1.0, [](const double& s) {
      return s > 0 && s <= 86400 ? std::string() : "must be in (0, 86400] s";
    });
    q.finish();
  }

  const YamlNode sensors = p.at("sensors");
  if (!sensors.defined()) p.missing("sensors");
  v.sensors = read_list<SensorConfig>(sensors, [&](YamlNode n) { return read_sensor(n, base_dir, use); });
  if (v.sensors.empty()) sensors.fail("at least one sensor is needed");
  v.filters = read_list<FilterConfig>(p.at("filters"), read_filter);
  check_unique_names(v.sensors, v.filters, root);
  check_filter_inputs(v.sensors, v.filters, root);

  {
    Params out(p.at("outputs"));
    if (YamlNode dds = out.at("dds"); dds.defined()) {
      std::vector<std::string> filter_names, sensor_names;
      for (const auto& f : v.filters) filter_names.push_back(f.name);
      for (const auto& s : v.sensors) sensor_names.push_back(s.name);
      v.dds = read_dds_links(dds, base_dir, v.vessel, filter_names, sensor_names);
    }
    v.files = read_list<FileOutputConfig>(out.at("files"),
                                          [&](YamlNode n) { return read_file_output(n, base_dir, v.filters); });
    if (YamlNode survey = out.at("survey"); survey.defined()) {
      Params sp(survey);
      SurveyOutputConfig c;
      const YamlNode filter = sp.at("filter");
      c.filter = sp.require<std::string>("filter");
      if (std::none_of(v.filters.begin(), v.filters.end(), [&](const FilterConfig& f) { return f.name == c.filter; }))
        filter.fail("names no filter of this vessel");
      c.max_wait_s = sp.get("max_wait_s", c.max_wait_s, positive);
      c.history_s = sp.get("history_s", c.history_s, positive);
      c.geopackage = resolve(base_dir, sp.require<std::string>("geopackage"));
      c.overwrite = sp.get("overwrite", c.overwrite);
      if (auto g = sp.optional<std::string>("geojson")) c.geojson = resolve(base_dir, *g);
      if (auto csv = sp.optional<std::string>("csv")) c.csv = resolve(base_dir, *csv);
      c.track_rate_hz = sp.get("track_rate_hz", c.track_rate_hz, positive);
      c.hold_records = sp.get<int>("hold_records", c.hold_records,
                                   [](const int& n) { return n >= 1 ? std::string() : "must be at least 1"; });
      sp.finish();
      v.survey = c;
    }
    if (YamlNode truth = out.at("truth"); truth.defined()) {
      Params t(truth);
      const YamlNode truth_file = t.at("file");
      if (!truth_file.defined()) t.missing("file");
      v.truth = TruthConfig{resolve(base_dir, Params::convert<std::string>(truth_file))};
      if (use == VesselUse::run && !config::is_file(v.truth->file))
        truth_file.fail("truth file '" + v.truth->file.string() + "' does not exist");
      t.finish();
    }
    out.finish();
  }
  for (const auto& s : v.sensors) {
    if (s.transport.type == TransportConfig::Type::dds && v.find_link(s.transport.dds_link) == nullptr)
      throw ConfigError(s.transport.mark, "transport: link '" + s.transport.dds_link +
                                              "' is not one of outputs.dds (the link whose participant subscribes)");
  }
  p.finish();
  return v;
}

}  // namespace sf
