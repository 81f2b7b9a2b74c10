#include "live_vessel.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "config/vessel_config.hpp"
#include "transport/transport.hpp"

namespace sf::test {

namespace {

std::vector<nlohmann::json> read_json_lines(const std::filesystem::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

std::string serial(const std::filesystem::path& device) {
  return "{type: serial, device: " + device.string() + ", baud: 115200}";
}

}  // namespace

LiveVessel::LiveVessel(LiveVesselOptions options) : options_(std::move(options)) {
  // The survey starts on a whole second a little ahead, so the runtime is up
  // and every device open before the first byte; its times are the host's.
  start_ns = (host_now_ns() / kNsPerSecond + 3) * kNsPerSecond;
  sim::SurveyConfig survey;
  survey.write_dataset = false;
  survey.scenario.seed = 11;
  survey.scenario.start_ns = start_ns;
  survey.scenario.path.duration_s = options_.duration_s;
  if (options_.scenario) options_.scenario(survey);
  files = sim::write_survey(survey, dir.path());

  std::string gps;
  if (options_.gps_transport == "serial") {
    wires["gps"] = std::make_unique<PtyWire>(dir / "gps");
    gps = serial(dir / "gps");
  } else if (options_.gps_transport == "tcp") {
    auto server = std::make_unique<TcpServerWire>();
    gps = "{type: tcp, host: 127.0.0.1, port: " + std::to_string(server->port()) + "}";
    wires["gps"] = std::move(server);
  } else {
    udp_port = free_udp_port();
    wires["gps"] = std::make_unique<UdpWire>(udp_port);
    gps = "{type: udp, bind: 127.0.0.1, port: " + std::to_string(udp_port) + "}";
  }
  wires["imu"] = std::make_unique<PtyWire>(dir / "imu");
  wires["compass"] = std::make_unique<PtyWire>(dir / "compass");
  std::string sonde;
  if (options_.sonde) {
    wires["sonde"] = std::make_unique<PtyWire>(dir / "sonde");
    sonde = "  - {name: sonde, plugin: ysi_sonde, transport: " + serial(dir / "sonde") +
            ", mounting: {lever_arm_m: [0.5, 0, 0.6]}, params: {latency_ms: 100}}\n";
  }

  const auto yaml = dir.write("boat.yaml", R"(vessel: fault-boat
log: {level: info, stats_interval_s: 3600}
queue: {)" + options_.queue + R"(}
sensors:
  - {name: gps, plugin: topcon_gps, transport: )" +
                                               gps + R"(, mounting: {lever_arm_m: [0, 0, -1.2]}}
  - {name: imu, plugin: microstrain_gx2, transport: )" +
                                               serial(dir / "imu") + R"(, params: {command: 0xCB}}
  - name: compass
    plugin: nmea_compass
    transport: )" + serial(dir / "compass") + R"(
    params: {declination_deg: 2.5, sigma_heading_deg: 0.55, latency_ms: 20}
)" + sonde + R"(filters:
  - {name: ekf, plugin: gps_ins_ekf, inputs: [imu, gps, compass], params: {heading_source: compass}}
outputs:
)" +
                                               std::string(options_.json_files ? R"(  files:
    - {type: jsonl, content: states, path: states.jsonl}
    - {type: jsonl, content: measurements, path: measurements.jsonl}
)"
                                                                               : "") +
                                               (options_.truth ? "  truth: {file: truth.csv}\n" : "") +
                                               options_.outputs);
  vessel_file_ = yaml;
  if (!options_.in_child_process) runtime_ = std::make_unique<Runtime>(load_vessel_config(yaml));
}

RunSummary LiveVessel::run(WirePlayer::Edit edit) {
  if (options_.in_child_process) {
    run_child(std::move(edit));
    return {};
  }
  RunSummary summary;
  std::thread running([&] { summary = runtime_->run(); });
  std::map<std::string, Wire*> targets;
  for (auto& [name, w] : wires) targets[name] = w.get();
  player_ = std::make_unique<WirePlayer>(wire_events(files, start_ns), targets, std::move(edit));
  player_->join();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  runtime_->stop();
  running.join();
  return summary;
}

void LiveVessel::run_child(WirePlayer::Edit edit) {
  // Everything exec needs is built before fork: after it, in a threaded
  // process, the child may only make async-signal-safe calls.
  const std::string program = SF_SEAFUSE, log = (dir / "run.log").string(), file = vessel_file_.string();
  std::vector<std::string> environment = options_.child_environment;
  const auto overridden = [&](std::string_view entry) {
    const auto name = entry.substr(0, entry.find('=') + 1);
    return std::any_of(options_.child_environment.begin(), options_.child_environment.end(),
                       [&](const std::string& mine) { return mine.starts_with(name); });
  };
  for (char** e = environ; *e; ++e)
    if (!overridden(*e)) environment.emplace_back(*e);
  std::vector<char*> envp,
      argv{const_cast<char*>(program.c_str()), const_cast<char*>("run"), const_cast<char*>(file.c_str()), nullptr};
  for (auto& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid > 0) child_pid = pid;
  if (pid == 0) {
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(out, 2);
    // Nothing of this process's: a pseudo-terminal's master held open here
    // would keep its device alive when the test unplugs it.
    close_range(3, ~0u, 0);
    execve(program.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  std::map<std::string, Wire*> targets;
  for (auto& [name, w] : wires) targets[name] = w.get();
  player_ = std::make_unique<WirePlayer>(wire_events(files, start_ns), targets, std::move(edit));
  player_->join();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGTERM);
  // SIGTERM flushes and closes every output; 20 s is far beyond what that takes.
  for (int i = 0; i < 200; ++i) {
    if (waitpid(pid, &child_status, WNOHANG) == pid) return void(child_pid = 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &child_status, 0);
  child_pid = 0;
}

std::string LiveVessel::child_log() const {
  std::ifstream in(dir / "run.log");
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<nlohmann::json> LiveVessel::states() const { return read_json_lines(dir / "states.jsonl"); }

std::vector<nlohmann::json> LiveVessel::measurements(const std::string& sensor) const {
  std::vector<nlohmann::json> out;
  for (auto& m : read_json_lines(dir / "measurements.jsonl"))
    if (m["sensor"] == sensor) out.push_back(std::move(m));
  return out;
}

const RunSummary::Sensor& LiveVessel::sensor(const RunSummary& s, const std::string& name) const {
  for (const auto& x : s.sensors)
    if (x.name == name) return x;
  throw std::out_of_range("no sensor " + name);
}

const AidingHealth* aiding(const RunSummary::Filter& f, const std::string& type) {
  for (const auto& a : f.health.aiding)
    if (a.type == type) return &a;
  return nullptr;
}

double largest_receive_gap_s(const std::vector<nlohmann::json>& measurements, TimeNs from, TimeNs to) {
  double largest = 0;
  std::optional<TimeNs> previous;
  for (const auto& m : measurements) {
    const TimeNs t = m["t_receive_ns"].get<TimeNs>();
    if (t < from || t > to) continue;
    if (previous) largest = std::max(largest, static_cast<double>(t - *previous) * 1e-9);
    previous = t;
  }
  return largest;
}

}  // namespace sf::test
