#include "cli/bus_tools.hpp"

#include <atomic>
#include <csignal>
#include <fstream>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "cli/topic_catalog.hpp"

namespace sf {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_bus_interrupted{false};
extern "C" void on_bus_signal(int) { g_bus_interrupted = true; }

/// Subscribes to every topic and hands each sample (with "topic") to `sink`
/// until a stop condition; returns the count.
std::uint64_t read_bus(const BusReadOptions& options, const std::function<void(json&)>& sink) {
  TopicDiscovery discovery;
  auto participant = make_participant(options.dds, &discovery);
  std::mutex mutex;
  std::uint64_t received = 0;
  Clock::time_point last_data = Clock::now();
  std::vector<std::unique_ptr<JsonTopicReader>> readers;
  for (const auto& name : options.topics) {
    auto topic = discovery.wait_for(name, std::chrono::duration<double>(options.discover_s));
    if (!topic)
      throw std::runtime_error(
          fmt::format("no writer of '{}' found in {} s on domain {} (`seafuse topics` lists "
                      "what is on the bus)",
                      name, options.discover_s, options.dds.domain));
    spdlog::info("reading '{}' ({}, {}, {})", name, topic->type, topic->reliable ? "reliable" : "best effort",
                 topic->transient_local ? "transient local" : "volatile");
    readers.push_back(make_json_reader(*participant, *topic, [&, name](json j) {
      std::lock_guard lock(mutex);
      if (options.count > 0 && received >= options.count) return;
      ++received;
      last_data = Clock::now();
      j["topic"] = name;
      sink(j);
    }));
  }
  std::signal(SIGINT, on_bus_signal);
  std::signal(SIGTERM, on_bus_signal);
  const auto start = Clock::now();
  while (!g_bus_interrupted) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::lock_guard lock(mutex);
    const auto now = Clock::now();
    if (options.count > 0 && received >= options.count) break;
    if (options.timeout_s > 0 && now - start > std::chrono::duration<double>(options.timeout_s)) break;
    if (options.idle_exit_s > 0 && received > 0 && now - last_data > std::chrono::duration<double>(options.idle_exit_s))
      break;
  }
  readers.clear();
  std::lock_guard lock(mutex);
  return received;
}

void flatten(const std::string& prefix, const json& j, json& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(prefix.empty() ? it.key() : prefix + "_" + it.key(), *it, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten(prefix + "_" + std::to_string(i), j[i], out);
  } else {
    out[prefix] = j;
  }
}

std::string csv_cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string quoted = "\"";
    for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  }
  return v.dump();
}

}  // namespace

std::size_t list_topics(const DdsParticipantOptions& dds, double listen_s, std::FILE* out) {
  TopicDiscovery discovery;
  auto participant = make_participant(dds, &discovery);
  std::this_thread::sleep_for(std::chrono::duration<double>(listen_s));
  const auto topics = discovery.topics();
  fmt::print(out, "{:<48} {:<40} {:>7}  {}\n", "topic", "type", "writers", "qos");
  for (const auto& t : topics) {
    const bool ours = std::find(readable_types().begin(), readable_types().end(), t.type) != readable_types().end();
    fmt::print(out, "{:<48} {:<40} {:>7}  {}, {}{}\n", t.name, t.type, t.writers,
               t.reliable ? "reliable" : "best effort", t.transient_local ? "transient local" : "volatile",
               ours ? "" : "  (not a seafuse type)");
  }
  std::fflush(out);
  return topics.size();
}

std::uint64_t echo_topics(const BusReadOptions& options, std::FILE* out) {
  return read_bus(options, [out](json& j) {
    fmt::print(out, "{}\n", j.dump());
    std::fflush(out);
  });
}

std::uint64_t record_topics(const BusReadOptions& options, const std::filesystem::path& file, RecordFormat format) {
  if (format == RecordFormat::csv && options.topics.size() != 1)
    throw std::runtime_error("record: CSV holds one topic (each type has its own columns); use JSON lines for more");
  std::ofstream os(file);
  if (!os) throw std::runtime_error(file.string() + ": cannot write");
  std::vector<std::string> columns;
  const auto n = read_bus(options, [&](json& j) {
    if (format == RecordFormat::jsonl) {
      os << j.dump() << '\n';
    } else {
      json flat = json::object();
      flatten("", j, flat);
      if (columns.empty()) {
        for (auto it = flat.begin(); it != flat.end(); ++it) columns.push_back(it.key());
        for (std::size_t i = 0; i < columns.size(); ++i) os << (i ? "," : "") << columns[i];
        os << '\n';
      }
      for (std::size_t i = 0; i < columns.size(); ++i)
        os << (i ? "," : "") << (flat.contains(columns[i]) ? csv_cell(flat[columns[i]]) : "");
      os << '\n';
    }
    // Flushed per sample: a recording stopped by SIGKILL keeps what came before.
    os.flush();
  });
  return n;
}

}  // namespace sf
