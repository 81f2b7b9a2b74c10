#include "collect/shore_config.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "config/config_reading.hpp"
#include "config/dds_config.hpp"
#include "sf/params.hpp"

namespace sf {

namespace {

// A vessel's default topic names are the vessel file's defaults (docs/subscribing.md).
std::string default_topic(const std::string& vessel, const char* type) {
  std::string v = vessel;
  std::replace(v.begin(), v.end(), '-', '_');
  return "seafuse/" + v + "/" + type;
}

ShoreVessel read_vessel(YamlNode node) {
  Params p(node);
  ShoreVessel v;
  v.id = p.require<std::string>("id", config::check_name);
  const auto topic = [&](const char* key) {
    return p.get<std::string>(key, default_topic(v.id, key), [](const std::string& name) {
      return name.empty() ? std::string() : config::check_topic(name);
    });
  };
  v.water_quality = topic("water_quality");
  v.soundings = topic("soundings");
  v.state = topic("state");
  v.diagnostics = topic("diagnostics");
  p.finish();
  return v;
}

void read_database(YamlNode node, ShoreConfig& c) {
  if (!node.defined()) node.fail("missing 'database': the PostgreSQL connection the samples go to");
  Params p(node);
  c.connection = p.require<std::string>("connection");
  c.schema = p.get<std::string>("schema", c.schema, [](const std::string& s) {
    const bool ok = !s.empty() && s.size() <= 63 && std::all_of(s.begin(), s.end(), [](char ch) {
      return config::is_letter(ch) || config::is_digit(ch) || ch == '_';
    }) && !config::is_digit(s.front());
    return ok ? std::string() : "must be a plain identifier: letters, digits and '_', at most 63";
  });
  const auto at_least_one = [](const int& v) { return v >= 1 ? std::string() : "must be at least 1"; };
  c.batch_rows = static_cast<std::size_t>(p.get<int>("batch_rows", static_cast<int>(c.batch_rows), at_least_one));
  c.buffer_rows = static_cast<std::size_t>(p.get<int>("buffer_rows", static_cast<int>(c.buffer_rows), at_least_one));
  c.retry_s = p.get("retry_s", c.retry_s, positive);
  p.finish();
}

}  // namespace

ShoreConfig load_shore_config(const std::filesystem::path& file) {
  const std::string file_name = file.string();
  std::ifstream in(file);
  if (!in) throw ConfigError({file_name, 0, 0}, "cannot open the shore file");
  YAML::Node doc;
  try {
    doc = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw ConfigError({file_name, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  const YamlNode root{doc, file_name, ""};
  if (!root.defined() || !doc.IsMap()) root.fail("expected a mapping with 'database', 'dds' and 'vessels'");
  const std::filesystem::path base_dir = std::filesystem::absolute(file).parent_path();

  ShoreConfig c;
  c.file = file;
  Params p(root);
  c.station = p.get<std::string>("station", c.station, config::check_name);
  if (p.at("log").defined()) {
    Params log(p.at("log"));
    c.log_level = log.get<std::string>("level", "info", one_of({"debug", "info", "warn", "error"}));
    log.finish();
  }
  c.status_period_s = p.get("status_period_s", c.status_period_s, positive);
  read_database(p.at("database"), c);

  const YamlNode dds = p.at("dds");
  if (!dds.defined()) p.missing("dds");
  Params d(dds);
  c.dds.name = "seafuse/shore/" + c.station;
  read_link_participant(d, dds, base_dir, c.dds);
  d.finish();

  const YamlNode vessels = p.at("vessels");
  if (!vessels.defined()) p.missing("vessels");
  c.vessels = config::read_list<ShoreVessel>(vessels, read_vessel);
  if (c.vessels.empty()) vessels.fail("list at least one vessel to collect");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < c.vessels.size(); ++i)
    if (!ids.insert(c.vessels[i].id).second)
      YamlNode{vessels.node[i], vessels.file, vessels.path + "[" + std::to_string(i) + "]"}.fail(
          "vessel '" + c.vessels[i].id + "' is listed twice");
  p.finish();
  return c;
}

}  // namespace sf
