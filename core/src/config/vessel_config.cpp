#include "config/vessel_config.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>

namespace sf {

namespace {

std::filesystem::path resolve(const std::filesystem::path& base_dir, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_absolute() ? path : (base_dir / path).lexically_normal();
}

template <class Enum>
Enum choose(const YamlNode& node, const std::string& value,
            const std::vector<std::pair<std::string, Enum>>& choices) {
  std::vector<std::string> names;
  for (const auto& [name, e] : choices) {
    if (name == value) return e;
    names.push_back(name);
  }
  std::string message = "unknown value '" + value + "'";
  const std::string hint = closest_match(value, names);
  if (!hint.empty()) {
    message += " (did you mean '" + hint + "'?)";
  } else {
    message += " (expected one of:";
    for (const auto& n : names) message += " " + n;
    message += ")";
  }
  node.fail(message);
}

std::string check_name(const std::string& name) {
  static const std::regex kName("[A-Za-z][A-Za-z0-9_-]*");
  return std::regex_match(name, kName) ? ""
                                       : "must start with a letter and hold only letters, "
                                         "digits, '_' and '-'";
}

// DDS topic names (OMG DDS 1.4, §2.2.2.3.2 TOPIC_NAME): [A-Za-z_/][A-Za-z0-9_/]*.
// Fast DDS accepts more (a '-'), but other vendors refuse such a topic outright.
std::string check_topic(const std::string& name) {
  static const std::regex kTopic("[A-Za-z_/][A-Za-z0-9_/]*");
  return std::regex_match(name, kTopic) ? ""
                                        : "is not a portable DDS topic name: use letters, digits, '_' "
                                          "and '/' only (Cyclone DDS and ROS 2 refuse '-')";
}

std::string check_port(const int& port) {
  return port > 0 && port < 65536 ? "" : "must be a port number in 1..65535";
}

TransportConfig read_transport(YamlNode node, const std::filesystem::path& base_dir) {
  Params p(node);
  TransportConfig t;
  t.mark = node.mark();
  const YamlNode type_node = p.at("type");
  if (!type_node.defined()) p.missing("type");
  t.type = choose<TransportConfig::Type>(type_node, Params::convert<std::string>(type_node),
                                         {{"serial", TransportConfig::Type::serial},
                                          {"udp", TransportConfig::Type::udp},
                                          {"tcp", TransportConfig::Type::tcp},
                                          {"replay", TransportConfig::Type::replay}});
  switch (t.type) {
    case TransportConfig::Type::serial:
      t.device = p.require<std::string>("device");
      t.baud = p.require<int>("baud", [](const int& b) {
        static const std::set<int> kRates{1200,  2400,  4800,   9600,   19200,  38400,
                                         57600, 115200, 230400, 460800, 921600};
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
    case TransportConfig::Type::replay: {
      const YamlNode file_node = p.at("file");
      if (!file_node.defined()) p.missing("file");
      t.file = resolve(base_dir, Params::convert<std::string>(file_node));
      if (!std::filesystem::is_regular_file(t.file))
        file_node.fail("replay file '" + t.file.string() + "' does not exist");
      t.speed = p.get("speed", 0.0, non_negative);
      t.chunk_bytes = static_cast<std::size_t>(p.get<int>("chunk_bytes", 4096, [](const int& n) {
        return n > 0 ? std::string() : "must be greater than 0";
      }));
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

SensorConfig read_sensor(YamlNode node, const std::filesystem::path& base_dir) {
  Params p(node);
  SensorConfig s;
  s.name = p.require<std::string>("name", check_name);
  const YamlNode plugin = p.at("plugin");
  s.plugin = p.require<std::string>("plugin", check_name);
  s.plugin_mark = plugin.mark();
  const YamlNode transport = p.at("transport");
  if (!transport.defined()) p.missing("transport");
  s.transport = read_transport(transport, base_dir);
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

DdsOutputConfig read_dds(YamlNode node, const std::filesystem::path& base_dir) {
  Params p(node);
  DdsOutputConfig d;
  d.domain = p.get<int>("domain", 0, [](const int& v) {
    return v >= 0 && v <= 232 ? std::string() : "must be a DDS domain id in 0..232";
  });
  d.interfaces = p.get<std::vector<std::string>>("interfaces", {});
  d.peers = p.get<std::vector<std::string>>("peers", {});
  d.shared_memory = p.get("shared_memory", true);
  d.state_topic = p.require<std::string>("state_topic", check_topic);
  d.water_quality_topic = p.get<std::string>("water_quality_topic", "", [](const std::string& t) {
    return t.empty() ? std::string() : check_topic(t);
  });
  d.water_quality_history = p.get<int>("water_quality_history", d.water_quality_history, [](const int& v) {
    return v > 0 ? std::string() : "must be greater than 0";
  });
  const YamlNode reliability = p.at("reliability");
  if (reliability.defined()) {
    d.reliable = choose<bool>(reliability, Params::convert<std::string>(reliability),
                              {{"best_effort", false}, {"reliable", true}});
  }
  d.history_depth = p.get<int>("history_depth", 10, [](const int& v) {
    return v > 0 ? std::string() : "must be greater than 0";
  });
  if (auto profiles = p.optional<std::string>("profiles_file")) {
    d.profiles_file = resolve(base_dir, *profiles);
    if (!std::filesystem::is_regular_file(*d.profiles_file))
      p.at("profiles_file").fail("profiles file '" + d.profiles_file->string() + "' does not exist");
    d.participant_profile = p.require<std::string>("participant_profile");
  }
  p.finish();
  return d;
}

FileOutputConfig read_file_output(YamlNode node, const std::filesystem::path& base_dir) {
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
        {{"states", FileOutputConfig::Content::states},
         {"measurements", FileOutputConfig::Content::measurements}});
  }
  if (f.format == FileOutputConfig::Format::csv &&
      f.content == FileOutputConfig::Content::measurements) {
    content.fail("measurements are written as jsonl only (their fields differ per kind)");
  }
  f.path = resolve(base_dir, p.require<std::string>("path"));
  p.finish();
  return f;
}

template <class T, class Read>
std::vector<T> read_list(YamlNode node, Read read) {
  std::vector<T> out;
  if (!node.defined()) return out;
  if (!node.node.IsSequence()) node.fail("expected a list");
  for (std::size_t i = 0; i < node.node.size(); ++i) {
    out.push_back(read(YamlNode{node.node[i], node.file, node.path + "[" + std::to_string(i) + "]"}));
  }
  return out;
}

void check_unique_names(const std::vector<SensorConfig>& sensors,
                        const std::vector<FilterConfig>& filters, const YamlNode& root) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    if (!seen.insert(sensors[i].name).second) {
      YamlNode{root.node["sensors"][i]["name"], root.file, "sensors[" + std::to_string(i) + "].name"}
          .fail("duplicate sensor name '" + sensors[i].name + "'");
    }
  }
  std::set<std::string> filter_names;
  for (std::size_t i = 0; i < filters.size(); ++i) {
    if (!filter_names.insert(filters[i].name).second) {
      YamlNode{root.node["filters"][i]["name"], root.file, "filters[" + std::to_string(i) + "].name"}
          .fail("duplicate filter name '" + filters[i].name + "'");
    }
  }
}

void check_filter_inputs(const std::vector<SensorConfig>& sensors,
                         const std::vector<FilterConfig>& filters, const YamlNode& root) {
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

VesselConfig load_vessel_config(const std::filesystem::path& file) {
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
    if (v.log_level != "debug" && v.log_level != "info" && v.log_level != "warn" &&
        v.log_level != "error") {
      choose<int>(log.at("level"), v.log_level,
                  {{"debug", 0}, {"info", 1}, {"warn", 2}, {"error", 3}});
    }
    v.stats_interval_s = log.get("stats_interval_s", 10.0, positive);
    log.finish();
  }
  for (const auto& dir : p.get<std::vector<std::string>>("plugin_path", {}))
    v.plugin_path.push_back(resolve(base_dir, dir));
  {
    Params q(p.at("queue"));
    v.queue.reorder_window_ms = q.get("reorder_window_ms", 100.0, non_negative);
    v.queue.capacity = q.get<int>("capacity", 65536, [](const int& c) {
      return c >= 16 ? std::string() : "must be at least 16";
    });
    q.finish();
  }

  const YamlNode sensors = p.at("sensors");
  if (!sensors.defined()) p.missing("sensors");
  v.sensors = read_list<SensorConfig>(sensors, [&](YamlNode n) { return read_sensor(n, base_dir); });
  if (v.sensors.empty()) sensors.fail("at least one sensor is needed");
  v.filters = read_list<FilterConfig>(p.at("filters"), read_filter);
  check_unique_names(v.sensors, v.filters, root);
  check_filter_inputs(v.sensors, v.filters, root);

  {
    Params out(p.at("outputs"));
    if (YamlNode dds = out.at("dds"); dds.defined()) v.dds = read_dds(dds, base_dir);
    v.files = read_list<FileOutputConfig>(out.at("files"), [&](YamlNode n) {
      return read_file_output(n, base_dir);
    });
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
      sp.finish();
      v.survey = c;
    }
    if (YamlNode truth = out.at("truth"); truth.defined()) {
      Params t(truth);
      const YamlNode truth_file = t.at("file");
      if (!truth_file.defined()) t.missing("file");
      v.truth = TruthConfig{resolve(base_dir, Params::convert<std::string>(truth_file))};
      if (!std::filesystem::is_regular_file(v.truth->file))
        truth_file.fail("truth file '" + v.truth->file.string() + "' does not exist");
      t.finish();
    }
    out.finish();
  }
  p.finish();
  return v;
}

}  // namespace sf
