// The DDS bus tools: topics, record, echo. They listen only; where they listen
// comes from a vessel file's link or from domain, interfaces and peers.

#include <cstdio>
#include <memory>

#include <spdlog/spdlog.h>

#include "cli/bus_tools.hpp"
#include "cli/echo.hpp"
#include "commands.hpp"
#include "config/vessel_config.hpp"

namespace seafuse_app {

namespace {

struct BusArgs {
  std::string vessel, link;
  int domain = 0;
  std::vector<std::string> interfaces{"127.0.0.1"}, peers{"127.0.0.1"};
  bool all_interfaces = false;

  void add(CLI::App* cmd, bool with_link = true) {
    cmd->add_option("--vessel", vessel, "Take domain and network from this vessel file's link")
        ->check(CLI::ExistingFile);
    if (with_link) cmd->add_option("--link", link, "Which of the vessel's DDS links (default: the first)");
    cmd->add_option("--domain", domain, "DDS domain id")->capture_default_str();
    cmd->add_option("--interface", interfaces, "Interface address to use (repeatable)")->capture_default_str();
    cmd->add_option("--peer", peers, "Unicast discovery peer (repeatable)")->capture_default_str();
    cmd->add_flag("--all-interfaces", all_interfaces, "Use every interface and multicast discovery");
  }

  // Without a vessel file: the domain and network given.
  sf::DdsParticipantOptions given(const std::string& name) const {
    sf::DdsParticipantOptions o;
    o.domain = domain;
    o.interfaces = all_interfaces ? std::vector<std::string>{} : interfaces;
    o.peers = all_interfaces ? std::vector<std::string>{} : peers;
    o.name = name;
    return o;
  }

  sf::DdsParticipantOptions options(const std::string& name) const {
    if (vessel.empty()) return given(name);
    const sf::VesselConfig v = sf::load_vessel_config(vessel);
    const sf::DdsLinkConfig* l = link.empty() ? (v.dds.empty() ? nullptr : &v.dds.front()) : v.find_link(link);
    if (!l) throw std::runtime_error(vessel + ": no DDS link" + (link.empty() ? "" : " '" + link + "'"));
    sf::DdsParticipantOptions o = l->participant;
    o.max_bytes_per_s = 0;  // a listener sends nothing worth capping
    o.name = name;
    return o;
  }
};

}  // namespace

Command add_topics(CLI::App& app) {
  auto* cmd = app.add_subcommand("topics", "List the topics on the DDS bus (name, type, writers, QoS)");
  auto bus = std::make_shared<BusArgs>();
  auto listen_s = std::make_shared<double>(2);
  bus->add(cmd);
  cmd->add_option("--listen", *listen_s, "Seconds to listen for announcements")->capture_default_str();
  return {cmd, [bus, listen_s] {
            const auto n = sf::list_topics(bus->options("seafuse-topics"), *listen_s, stdout);
            spdlog::info("{} topics", n);
            return 0;
          }};
}

namespace {
struct RecordArgs {
  BusArgs bus;
  sf::BusReadOptions options;
  std::string file, format = "jsonl";
};
}  // namespace

Command add_record(CLI::App& app) {
  auto* cmd = app.add_subcommand("record", "Record DDS topics to JSON lines or CSV");
  auto a = std::make_shared<RecordArgs>();
  a->bus.add(cmd);
  cmd->add_option("topics", a->options.topics, "Topics to record")->required();
  cmd->add_option("-o,--output", a->file, "Output file")->required();
  cmd->add_option("--format", a->format, "jsonl or csv (one topic)")
      ->check(CLI::IsMember({"jsonl", "csv"}))
      ->capture_default_str();
  cmd->add_option("--count", a->options.count, "Exit after N samples");
  cmd->add_option("--timeout", a->options.timeout_s, "Exit after this many seconds");
  cmd->add_option("--idle-exit", a->options.idle_exit_s, "Exit once no data came for this many seconds");
  cmd->add_option("--discover", a->options.discover_s, "Seconds to wait for each topic's writer")
      ->capture_default_str();
  return {cmd, [a] {
            a->options.dds = a->bus.options("seafuse-record");
            const auto n = sf::record_topics(a->options, a->file,
                                             a->format == "csv" ? sf::RecordFormat::csv : sf::RecordFormat::jsonl);
            spdlog::info("recorded {} samples in {}", n, a->file);
            return 0;
          }};
}

namespace {

struct EchoArgs {
  BusArgs bus;
  std::vector<std::string> topics;
  sf::EchoOptions options;
};

// Any seafuse topics as JSON lines.
int echo_as_json(EchoArgs& a) {
  sf::BusReadOptions o;
  o.dds = a.bus.options("seafuse-echo");
  o.topics = a.topics;
  o.count = a.options.count;
  o.timeout_s = a.options.timeout_s;
  o.idle_exit_s = a.options.idle_exit_s;
  const auto n = sf::echo_topics(o, stdout);
  spdlog::info("received {} samples", n);
  return 0;
}

// Fused states as a table: with a vessel file, the first link that publishes
// states gives the participant settings and the topic.
int echo_states(EchoArgs& a) {
  sf::EchoOptions& o = a.options;
  if (!a.bus.vessel.empty()) {
    const sf::VesselConfig v = sf::load_vessel_config(a.bus.vessel);
    const sf::DdsLinkConfig* link = nullptr;
    for (const auto& l : v.dds)
      if (!link && l.find(sf::DdsTopicType::state)) link = &l;
    if (!link) throw std::runtime_error(a.bus.vessel + ": the vessel publishes no fused states on DDS");
    const sf::DdsTopicConfig& topic = *link->find(sf::DdsTopicType::state);
    o.dds = link->participant;
    o.reliable = o.reliable || topic.qos.reliable;
    if (o.topic.empty()) o.topic = topic.name;
  } else {
    o.dds = a.bus.given("seafuse-echo");
  }
  if (o.topic.empty()) throw std::runtime_error("echo: give --topic or --vessel");
  o.dds.name = "seafuse-echo";
  const auto n = sf::echo_states(o, stdout);
  spdlog::info("received {} fused states", n);
  return 0;
}

}  // namespace

Command add_echo(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("echo", "Print DDS samples: fused states as a table, or any seafuse topic as JSON lines");
  auto a = std::make_shared<EchoArgs>();
  a->options.topic = "";
  cmd->add_option("topics", a->topics, "Topics to print as JSON lines (any seafuse type; see `seafuse topics`)");
  a->bus.add(cmd, /*with_link=*/false);
  cmd->add_option("--topic", a->options.topic, "Fused-state topic (table)");
  cmd->add_flag("--json", a->options.json, "JSON lines instead of a table");
  cmd->add_flag("--reliable", a->options.reliable, "Reliable reader (the writer must be reliable)");
  cmd->add_option("--every", a->options.every, "Print one sample in N")->check(CLI::PositiveNumber);
  cmd->add_option("--count", a->options.count, "Exit after N samples");
  cmd->add_option("--timeout", a->options.timeout_s, "Exit after this many seconds");
  cmd->add_option("--idle-exit", a->options.idle_exit_s, "Exit once no data came for this many seconds");
  return {cmd, [a] { return a->topics.empty() ? echo_states(*a) : echo_as_json(*a); }};
}

}  // namespace seafuse_app
