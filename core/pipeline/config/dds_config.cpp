#include "config/dds_config.hpp"

#include <algorithm>
#include <set>

#include "config/config_reading.hpp"
#include "config/dds_security_config.hpp"

namespace sf {

namespace {

using config::check_topic;
using config::choose_key;

const std::vector<std::pair<std::string, DdsTopicType>> kTopicTypes = {
    {"state", DdsTopicType::state},
    {"water_quality", DdsTopicType::water_quality},
    {"soundings", DdsTopicType::soundings},
    {"gnss_fix", DdsTopicType::gnss_fix},
    {"gnss_velocity", DdsTopicType::gnss_velocity},
    {"imu", DdsTopicType::imu},
    {"attitude", DdsTopicType::attitude},
    {"depth", DdsTopicType::depth},
    {"water_speed", DdsTopicType::water_speed},
    {"water_current", DdsTopicType::water_current},
    {"quantity", DdsTopicType::quantity},
    {"diagnostics", DdsTopicType::diagnostics},
    {"ros2_odom", DdsTopicType::ros2_odom},
    {"ros2_fix", DdsTopicType::ros2_fix},
    {"ros2_imu", DdsTopicType::ros2_imu},
};

bool is_ros2(DdsTopicType t) {
  return t == DdsTopicType::ros2_odom || t == DdsTopicType::ros2_fix || t == DdsTopicType::ros2_imu;
}

// The documented defaults, per topic type (docs/subscribing.md has the table).
TopicQos default_qos(DdsTopicType t) {
  switch (t) {
    case DdsTopicType::water_quality:
    case DdsTopicType::soundings:
      // A late joiner gets the survey so far.
      return TopicQos{.reliable = true, .history_depth = 100000, .transient_local = true};
    case DdsTopicType::depth:
    case DdsTopicType::water_speed:
    case DdsTopicType::water_current:
    case DdsTopicType::quantity:
      // Survey data, a few a second: every one delivered, but only from now on.
      return TopicQos{.reliable = true, .history_depth = 1000, .transient_local = false};
    case DdsTopicType::diagnostics:
      // A late joiner gets the latest health of every sensor and filter.
      return TopicQos{.reliable = true, .history_depth = 1, .transient_local = true};
    case DdsTopicType::ros2_odom:
    case DdsTopicType::ros2_fix:
    case DdsTopicType::ros2_imu:
      // ROS 2's default subscription is reliable, volatile, depth 10; a reliable
      // writer serves both it and best-effort ("sensor data") subscriptions.
      return TopicQos{.reliable = true, .history_depth = 10, .transient_local = false};
    default:
      // Navigation data is only useful fresh: never hold fusion back to resend.
      return TopicQos{.reliable = false, .history_depth = 1, .transient_local = false};
  }
}

std::string default_name(DdsTopicType t, const std::string& vessel) {
  std::string v = vessel;
  std::replace(v.begin(), v.end(), '-', '_');
  switch (t) {
    case DdsTopicType::ros2_odom: return "rt/" + v + "/odom";
    case DdsTopicType::ros2_fix: return "rt/" + v + "/fix";
    case DdsTopicType::ros2_imu: return "rt/" + v + "/imu";
    default: return "seafuse/" + v + "/" + std::string(to_string(t));
  }
}

void check_reference(Params& p, const std::string& key, const std::vector<std::string>& names,
                     const std::string& what) {
  const YamlNode node = p.at(key);
  if (!node.defined()) return;
  const auto value = Params::convert<std::string>(node);
  if (std::find(names.begin(), names.end(), value) != names.end()) return;
  std::string message = "names no " + what + " of this vessel";
  const std::string hint = closest_match(value, names);
  if (!hint.empty()) message += " (did you mean '" + hint + "'?)";
  node.fail(message);
}

DdsTopicConfig read_topic(YamlNode node, const DdsLinkConfig& link, const std::string& vessel,
                          const std::vector<std::string>& filters, const std::vector<std::string>& sensors) {
  Params p(node);
  DdsTopicConfig t;
  const YamlNode type = p.at("type");
  if (!type.defined()) p.missing("type");
  t.type = config::choose(type, Params::convert<std::string>(type), kTopicTypes);
  const bool shore = link.profile == DdsLinkConfig::Profile::shore;

  t.name = p.get<std::string>("name", default_name(t.type, vessel), check_topic);
  if (is_ros2(t.type) && t.name.rfind("rt/", 0) != 0)
    p.at("name").fail("a ROS 2 topic's DDS name starts with 'rt/' (ROS 2 topic /x is DDS topic rt/x)");

  check_reference(p, "filter", filters, "filter");
  check_reference(p, "sensor", sensors, "sensor");
  t.filter = p.get<std::string>("filter", "");
  t.sensor = p.get<std::string>("sensor", "");
  auto refuse = [&](const std::string& key, const std::string& why) {
    if (p.at(key).defined()) p.at(key).fail(why);
  };
  switch (t.type) {
    case DdsTopicType::state:
    case DdsTopicType::water_quality:
    case DdsTopicType::soundings:
    case DdsTopicType::diagnostics:
      refuse("sensor", "a " + std::string(to_string(t.type)) + " topic takes no 'sensor'");
      if (t.type != DdsTopicType::state)
        refuse("filter", "a " + std::string(to_string(t.type)) + " topic takes no 'filter'");
      break;
    case DdsTopicType::ros2_odom:
      refuse("sensor", "odometry comes from a filter: give 'filter'");
      if (t.filter.empty() && filters.size() == 1) t.filter = filters.front();
      if (t.filter.empty()) p.missing("filter");
      break;
    case DdsTopicType::ros2_fix:
      if (t.sensor.empty() == t.filter.empty())
        node.fail("a ros2_fix topic takes either 'sensor' (the receiver's fixes) or 'filter' (fused positions)");
      break;
    case DdsTopicType::ros2_imu:
      if (t.sensor.empty()) p.missing("sensor");
      break;
    default:  // raw measurements: one sensor, or every sensor of the kind
      refuse("filter", "a raw measurement topic takes 'sensor', not 'filter'");
      break;
  }

  // Decimation: a shore link carries the state at 1 Hz unless told otherwise.
  const double default_rate = shore && (t.type == DdsTopicType::state || t.type == DdsTopicType::ros2_odom) ? 1.0 : 0.0;
  t.rate_hz = p.get("rate_hz", default_rate, non_negative);
  if (t.type == DdsTopicType::water_quality || t.type == DdsTopicType::soundings || t.type == DdsTopicType::diagnostics)
    refuse("rate_hz",
           "every " + std::string(to_string(t.type)) + " sample is published (use period_s for diagnostics)");
  t.period_s = p.get("period_s", shore ? 5.0 : 1.0, positive);
  t.stale_after_s = p.get("stale_after_s", 2.0, positive);
  if (t.type != DdsTopicType::diagnostics) {
    refuse("period_s", "only a diagnostics topic has 'period_s'");
    refuse("stale_after_s", "only a diagnostics topic has 'stale_after_s'");
  }

  t.qos = default_qos(t.type);
  t.qos.reliable = choose_key<bool>(p, "reliability", t.qos.reliable, {{"best_effort", false}, {"reliable", true}});
  t.qos.transient_local =
      choose_key<bool>(p, "durability", t.qos.transient_local, {{"volatile", false}, {"transient_local", true}});
  // Behind a link cap every writer is asynchronous, through the cap's flow
  // controller, and Fast DDS 2.9 then loses most samples of a keep-last-1
  // best-effort writer although the link is idle: a shore link delivered 20 of
  // 55 states at 1 Hz (16 000 B/s), 40 of 115 at 10 Hz; keeping 10, all of them
  // (tests/e2e/collect_test.py checks the track it makes).
  if (!t.qos.reliable && link.participant.max_bytes_per_s > 0) t.qos.history_depth = std::max(t.qos.history_depth, 10);
  t.qos.history_depth = p.get<int>("history_depth", t.qos.history_depth,
                                   [](const int& v) { return v > 0 ? std::string() : "must be greater than 0"; });
  t.qos.deadline_ms = p.get("deadline_ms", 0.0, non_negative);
  t.qos.lifespan_ms = p.get("lifespan_ms", 0.0, non_negative);

  if (is_ros2(t.type)) {
    const char* frame = t.type == DdsTopicType::ros2_odom ? "map" : "";
    t.frame_id = p.get<std::string>("frame_id", *frame ? frame : (t.sensor.empty() ? "base_link" : t.sensor));
    t.child_frame_id = p.get<std::string>("child_frame_id", "base_link");
    if (t.type != DdsTopicType::ros2_odom) refuse("child_frame_id", "only odometry has a child frame");
  } else {
    refuse("frame_id", "only ROS 2 mirror topics have frame ids");
    refuse("child_frame_id", "only ROS 2 mirror topics have frame ids");
  }
  if (const YamlNode origin = p.at("origin"); origin.defined()) {
    if (t.type != DdsTopicType::ros2_odom) origin.fail("only a ros2_odom topic has an 'origin'");
    Params o(origin);
    GeodeticOrigin g;
    g.lat_deg = o.require<double>("lat_deg", [](const double& v) {
      return v >= -90 && v <= 90 ? std::string() : "must be a latitude in -90..90";
    });
    g.lon_deg = o.require<double>("lon_deg", [](const double& v) {
      return v >= -180 && v <= 360 ? std::string() : "must be a longitude in -180..360";
    });
    g.height_m = o.get("height_m", 0.0);
    o.finish();
    t.origin = g;
  }
  p.finish();
  return t;
}

DdsLinkConfig read_link(YamlNode node, const std::filesystem::path& base_dir, const std::string& vessel,
                        const std::vector<std::string>& filters, const std::vector<std::string>& sensors) {
  Params p(node);
  DdsLinkConfig link;
  link.name = p.get<std::string>("name", "boat", config::check_name);
  link.participant.name = "seafuse/" + vessel + "/" + link.name;
  link.profile = read_link_participant(p, node, base_dir, link.participant);

  const YamlNode topics = p.at("topics");
  if (!topics.defined()) p.missing("topics");
  link.topics = config::read_list<DdsTopicConfig>(
      topics, [&](YamlNode n) { return read_topic(n, link, vessel, filters, sensors); });
  if (link.topics.empty()) topics.fail("a link publishes at least one topic");
  std::set<std::string> names;
  for (std::size_t i = 0; i < link.topics.size(); ++i) {
    if (!names.insert(link.topics[i].name).second)
      YamlNode{topics.node[i], topics.file, topics.path + "[" + std::to_string(i) + "]"}.fail(
          "topic '" + link.topics[i].name + "' is published twice on this link");
  }
  p.finish();
  return link;
}

}  // namespace

DdsLinkConfig::Profile read_link_participant(Params& p, const YamlNode& node, const std::filesystem::path& base_dir,
                                             DdsParticipantOptions& o) {
  const auto profile = choose_key<DdsLinkConfig::Profile>(
      p, "profile", DdsLinkConfig::Profile::boat,
      {{"boat", DdsLinkConfig::Profile::boat}, {"shore", DdsLinkConfig::Profile::shore}});
  const bool shore = profile == DdsLinkConfig::Profile::shore;
  o.domain = p.get<int>("domain", 0, [](const int& v) {
    return v >= 0 && v <= 232 ? std::string() : "must be a DDS domain id in 0..232";
  });
  o.interfaces = p.get<std::vector<std::string>>("interfaces", {});
  o.peers = p.get<std::vector<std::string>>("peers", {});
  // Each announcement goes to this many ports per peer: few on a radio link.
  o.peer_participants = p.get<int>("peer_participants", shore ? 4 : 16, [](const int& v) {
    return v >= 1 && v <= 120 ? std::string() : "must be in 1..120";
  });
  // Shared memory never reaches the shore; a radio link has no use for it.
  o.shared_memory = p.get("shared_memory", !shore);
  // 16 000 B/s: a 128 kbit/s radio modem, the slow end of what survey boats carry.
  o.max_bytes_per_s = p.get<int>("max_bytes_per_s", shore ? 16000 : 0,
                                 [](const int& v) { return v >= 0 ? std::string() : "must be 0 (no cap) or more"; });
  o.discovery_servers = config::read_list<DdsDiscoveryServer>(p.at("discovery_servers"), [](YamlNode n) {
    Params s(n);
    DdsDiscoveryServer d;
    d.address = s.require<std::string>("address");
    d.port = s.get<int>("port", d.port, config::check_port);
    d.id = s.get<int>("id", 0, [](const int& v) { return v >= 0 && v <= 255 ? std::string() : "must be in 0..255"; });
    s.finish();
    return d;
  });
  if (const YamlNode security = p.at("security"); security.defined())
    o.security = read_dds_security(security, base_dir);
  if (shore && o.peers.empty() && o.discovery_servers.empty())
    node.fail("a shore link discovers by unicast: give 'peers' (the shore station's address) or 'discovery_servers'");
  if (auto profiles = p.optional<std::string>("profiles_file")) {
    const auto path = config::resolve(base_dir, *profiles);
    if (!config::is_file(path)) p.at("profiles_file").fail("profiles file '" + path.string() + "' does not exist");
    o.profiles_file = path.string();
    o.participant_profile = p.require<std::string>("participant_profile");
  }
  return profile;
}

std::string_view to_string(DdsTopicType type) {
  for (const auto& [name, t] : kTopicTypes)
    if (t == type) return name;
  return "?";
}

std::vector<DdsLinkConfig> read_dds_links(YamlNode node, const std::filesystem::path& base_dir,
                                          const std::string& vessel, const std::vector<std::string>& filters,
                                          const std::vector<std::string>& sensors) {
  if (node.node.IsMap()) node.fail("'dds' is a list of links: write '- name: boat' … (one entry per DDS participant)");
  auto links = config::read_list<DdsLinkConfig>(
      node, [&](YamlNode n) { return read_link(n, base_dir, vessel, filters, sensors); });
  std::set<std::string> names;
  for (std::size_t i = 0; i < links.size(); ++i)
    if (!names.insert(links[i].name).second)
      YamlNode{node.node[i], node.file, node.path + "[" + std::to_string(i) + "]"}.fail("duplicate link name '" +
                                                                                        links[i].name + "'");
  return links;
}

}  // namespace sf
