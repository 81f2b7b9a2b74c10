// Fleet mode: vessels and a shore station find each other only through a Fast DDS
// discovery server (`fastdds discovery`, from Debian's fastdds-tools).

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dds/fused_state_topic.hpp"
#include "dds/participant.hpp"
#include "dds/participant_links.hpp"
#include "temp_dir.hpp"

extern char** environ;

namespace sf {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const auto candidate = std::filesystem::path(dir) / program;
    if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

// A UDP port on 127.0.0.1 that nothing holds right now.
int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
  ::close(fd);
  return ok ? ntohs(a.sin_port) : 0;
}

// `-l 127.0.0.1` only sets where the server listens for clients: its transports
// still open sockets on every interface. This profile keeps it on loopback.
constexpr const char* kLoopbackServerProfile = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="loopback_server" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>loopback_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
)";

// `fastdds discovery` as a child in its own process group: the command is a Python
// wrapper that runs fast-discovery-server as its own child, so stopping it means
// signalling the group, or the server would outlive the test.
class DiscoveryServerProcess {
 public:
  DiscoveryServerProcess(const std::string& fastdds, int id, int port, const std::filesystem::path& profile) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    const std::vector<std::string> args = {fastdds, "discovery",          "-i", std::to_string(id), "-l", "127.0.0.1",
                                           "-p",    std::to_string(port), "-x", profile.string()};
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, fastdds.c_str(), &actions, &attr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~DiscoveryServerProcess() {
    if (pid_ > 0) {
      ::kill(-pid_, SIGTERM);
      int status = 0;
      const auto deadline = Clock::now() + 3s;
      while (::waitpid(pid_, &status, WNOHANG) == 0) {
        if (Clock::now() > deadline) {
          ::kill(-pid_, SIGKILL);
          ::waitpid(pid_, &status, 0);
          break;
        }
        std::this_thread::sleep_for(10ms);
      }
      // The Python wrapper may be gone before its child: make sure of the group.
      ::kill(-pid_, SIGKILL);
    }
    if (out_ >= 0) ::close(out_);
  }
  DiscoveryServerProcess(const DiscoveryServerProcess&) = delete;
  DiscoveryServerProcess& operator=(const DiscoveryServerProcess&) = delete;

  /// Reads the output until a line contains `text` (true) or the timeout / end of
  /// output (false); everything read so far is in output().
  bool wait_for(const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (output_.find(text) == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      pollfd p{out_, POLLIN, 0};
      if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
      char buffer[4096];
      const ssize_t n = ::read(out_, buffer, sizeof buffer);
      if (n <= 0) return false;
      output_.append(buffer, static_cast<std::size_t>(n));
    }
    return true;
  }
  const std::string& output() const { return output_; }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string output_;
};

msg::FusedState state(const std::string& vessel, int i) {
  FusedState s;
  s.filter = "ekf";
  s.t_ns = 1781514000000000000 + i * 100'000'000LL;
  // Each vessel in its own place, so a mix-up shows in the values.
  s.lat_deg = vessel == "vessel-a" ? 46.49 + 1e-6 * i : -33.86 - 1e-6 * i;
  s.lon_deg = vessel == "vessel-a" ? 6.62 : 151.21;
  s.height_m = vessel == "vessel-a" ? 421.5 : 2.25;
  s.rpy_deg = {0.5, -0.25, vessel == "vessel-a" ? 10.0 + i : 200.0 - i};
  for (int r = 0; r < 9; ++r) s.cov(r, r) = 0.01 * (r + 1);
  s.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid;
  s.faulty_inputs = vessel == "vessel-a" ? 0u : 2u;
  return to_message(s, vessel);
}

DdsParticipantOptions fleet_client(int domain, const std::string& name, int port) {
  DdsParticipantOptions o = DdsParticipantOptions::loopback(domain);
  o.name = name;
  o.peers.clear();  // no initial peers: the server is the only way to be found
  o.discovery_servers = {DdsDiscoveryServer{"127.0.0.1", port, 0}};
  return o;
}

TEST(DiscoveryServer, TheServerIdGivesTheGuidPrefixOfFastddsDiscovery) {
  // Given a loopback participant's QoS with initial peers,
  eprosima::fastdds::dds::DomainParticipantQos qos;
  qos.wire_protocol().builtin.initialPeersList.push_back(eprosima::fastrtps::rtps::Locator_t());
  // when it is made a client of servers 0 and 10,
  apply_discovery_servers(qos, {{"127.0.0.1", 14520, 0}, {"127.0.0.1", 14521, 10}});
  // then it is a CLIENT of both, with the prefixes `fastdds discovery -i 0` and
  // `-i 10` print ("Server GUID prefix"), and it has no peers left.
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 2u);
  std::vector<std::string> prefixes;
  for (const auto& s : discovery.m_DiscoveryServers) {
    std::ostringstream out;
    out << s.guidPrefix;
    prefixes.push_back(out.str());
    ASSERT_EQ(s.metatrafficUnicastLocatorList.size(), 1u);
  }
  EXPECT_EQ(prefixes[0], "44.53.00.5f.45.50.52.4f.53.49.4d.41");
  EXPECT_EQ(prefixes[1], "44.53.0a.5f.45.50.52.4f.53.49.4d.41");
  EXPECT_EQ(discovery.m_DiscoveryServers.back().metatrafficUnicastLocatorList.begin()->port, 14521u);
  EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty());
  EXPECT_THROW(apply_discovery_servers(qos, {{"127.0.0.1", 14520, 256}}), std::invalid_argument);
  EXPECT_THROW(apply_discovery_servers(qos, {{"shore.local", 14520, 0}}), std::invalid_argument);
  EXPECT_THROW(apply_discovery_servers(qos, {}), std::invalid_argument);
}

TEST(DiscoveryServer, TheShoreReceivesBothVesselsThroughTheServerOnly) {
  const std::string fastdds = find_on_path("fastdds");
  ASSERT_FALSE(fastdds.empty()) << "`fastdds` is not on PATH: install Debian's fastdds-tools (scripts/setup-deps does)";
  const int port = free_udp_port();
  ASSERT_GT(port, 0);
  const int domain = test::test_domain(33);

  // Given two vessels and a shore station, clients of a server on 127.0.0.1:port,
  auto vessel_a = make_participant(fleet_client(domain, "vessel-a", port));
  auto vessel_b = make_participant(fleet_client(domain, "vessel-b", port));
  auto shore = make_participant(fleet_client(domain, "shore", port));
  const std::string topic = "seafuse/fleet/state";
  const TopicQos qos{true, 10};
  std::mutex mutex;
  std::map<std::string, std::vector<msg::FusedState>> received;
  FusedStateReader reader(*shore, topic, qos, [&](const msg::FusedState& m) {
    std::lock_guard lock(mutex);
    received[m.vessel()].push_back(m);
  });
  FusedStateWriter writer_a(*vessel_a, topic, qos);
  FusedStateWriter writer_b(*vessel_b, topic, qos);

  // while no server runs, nobody finds anybody (there is no other way in);
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(reader.matched(), 0) << "matched without the discovery server";

  // when the server starts,
  test::TempDir dir;
  DiscoveryServerProcess server(fastdds, 0, port, dir.write("server.xml", kLoopbackServerProfile));
  ASSERT_TRUE(server.started()) << "cannot start " << fastdds;
  // It prints "### Server is running ###", then its id, prefix and addresses.
  ASSERT_TRUE(server.wait_for("Server Addresses", 10s)) << "`fastdds discovery` did not start:\n" << server.output();
  EXPECT_NE(server.output().find("44.53.00.5f.45.50.52.4f.53.49.4d.41"), std::string::npos) << server.output();
  for (int i = 0; i < 400 && (reader.matched() < 2 || writer_a.matched() == 0 || writer_b.matched() == 0); ++i)
    std::this_thread::sleep_for(50ms);
  ASSERT_EQ(reader.matched(), 2) << "the shore did not find both vessels through the server in 20 s";

  // and both vessels publish (10 Hz, until the shore has 5 states of each),
  auto enough = [&] {
    std::lock_guard lock(mutex);
    return received["vessel-a"].size() >= 5 && received["vessel-b"].size() >= 5;
  };
  for (int i = 0; i < 100 && !enough(); ++i) {
    writer_a.write(state("vessel-a", i));
    writer_b.write(state("vessel-b", i));
    std::this_thread::sleep_for(100ms);
  }

  // then the shore has each vessel's states, as each vessel sent them.
  std::lock_guard lock(mutex);
  EXPECT_EQ(received.size(), 2u);
  for (const std::string vessel : {"vessel-a", "vessel-b"}) {
    const auto& got = received[vessel];
    ASSERT_GE(got.size(), 5u) << vessel;
    for (const auto& m : got) {
      const int i = static_cast<int>((m.t_ns() - 1781514000000000000) / 100'000'000LL);
      const msg::FusedState sent = state(vessel, i);
      EXPECT_EQ(m.vessel(), vessel);
      EXPECT_EQ(m.filter(), "ekf");
      EXPECT_EQ(m.t_ns(), sent.t_ns());
      EXPECT_EQ(m.lat_deg(), sent.lat_deg());
      EXPECT_EQ(m.lon_deg(), sent.lon_deg());
      EXPECT_EQ(m.height_m(), sent.height_m());
      EXPECT_EQ(m.rpy_deg(), sent.rpy_deg());
      EXPECT_EQ(m.cov(), sent.cov());
      EXPECT_EQ(m.faulty_inputs(), sent.faulty_inputs());
    }
  }
}

}  // namespace
}  // namespace sf
