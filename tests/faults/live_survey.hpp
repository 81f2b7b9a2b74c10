#pragma once
// A simulated survey played live: the simulator's recordings written at their
// recorded times into real pseudo-terminals and sockets, as the devices would,
// while the test injects faults (a device unplugged, a server restarted,
// garbage, bad timestamps) into what goes on the wire.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sf/time.hpp"
#include "sim/survey_simulator.hpp"

namespace sf::test {

/// One write on one device's wire, at a host time.
struct WireEvent {
  TimeNs t_ns = 0;
  std::string stream;  ///< "gps", "imu", "compass" or "sonde"
  std::vector<std::uint8_t> bytes;
};

/// The simulator's files as wire events in time order. GPS lines (a plain NMEA
/// file) go out 50 ms after their epoch, as a receiver's do; the captures at
/// their recorded receive times.
std::vector<WireEvent> wire_events(const sim::SurveyFiles& files, TimeNs start_ns);

/// Where one stream's bytes go.
class Wire {
 public:
  virtual ~Wire() = default;
  /// Bytes the device could not deliver (unplugged, buffer full) are counted, not queued.
  virtual void write(const std::vector<std::uint8_t>& bytes) = 0;
  std::uint64_t lost_bytes() const { return lost_.load(); }

 protected:
  std::atomic<std::uint64_t> lost_{0};
};

/// A serial device: a pseudo-terminal in raw mode reached through a stable name
/// (a symlink, as udev's /dev/serial/by-id), which can be unplugged and plugged
/// back in (a new pseudo-terminal under the same name).
class PtyWire : public Wire {
 public:
  explicit PtyWire(std::filesystem::path link);
  ~PtyWire() override;
  const std::filesystem::path& path() const { return link_; }
  void write(const std::vector<std::uint8_t>& bytes) override;
  void unplug();
  void plug();

 private:
  void open_pty();
  std::filesystem::path link_;
  std::mutex mutex_;
  int master_ = -1, slave_ = -1;
};

/// A TCP server on 127.0.0.1 (a sonde or GPS behind a serial-to-Ethernet
/// converter) that serves its one client; it can be restarted on the same port.
class TcpServerWire : public Wire {
 public:
  TcpServerWire();
  ~TcpServerWire() override;
  int port() const { return port_; }
  void write(const std::vector<std::uint8_t>& bytes) override;
  /// Closes the listener and the client's connection.
  void shut_down();
  /// Listens again on the same port.
  void restart();
  std::uint64_t connections() const { return connections_.load(); }

 private:
  void listen_on(int port);
  void accept_loop();
  int port_ = 0;
  std::mutex mutex_;
  int listener_ = -1, client_ = -1;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> connections_{0};
  std::thread acceptor_;
};

/// Datagrams to 127.0.0.1:port, one per write.
class UdpWire : public Wire {
 public:
  explicit UdpWire(int port);
  ~UdpWire() override;
  void write(const std::vector<std::uint8_t>& bytes) override;

 private:
  int socket_ = -1;
  int port_;
};

/// A UDP port free on 127.0.0.1 now.
int free_udp_port();

/// Plays wire events at their host times on a thread. `edit` may change or
/// drop (return false) each event as it is due: the fault injection.
class WirePlayer {
 public:
  using Edit = std::function<bool(WireEvent&)>;
  WirePlayer(std::vector<WireEvent> events, std::map<std::string, Wire*> wires, Edit edit = {});
  ~WirePlayer();
  void join();
  /// Events written per stream so far.
  std::uint64_t written(const std::string& stream) const;

 private:
  void play();
  std::vector<WireEvent> events_;
  std::map<std::string, Wire*> wires_;
  Edit edit_;
  mutable std::mutex mutex_;
  std::map<std::string, std::uint64_t> written_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// Sleeps until a host time (UTC ns).
void sleep_until_host(TimeNs t_ns);

/// Rewrites an NMEA sentence's time of day (GGA, GST, RMC field 1) and RMC's date
/// to `t_ns`, with a fresh checksum: a receiver reporting a wrong time.
std::string retime_nmea(const std::string& line, TimeNs t_ns);

/// Heap bytes this process has allocated and not freed: what a backlog or a
/// leak grows. (Not the resident set, which allocator caches and
/// AddressSanitizer's quarantine of freed blocks inflate.)
std::uint64_t heap_in_use_bytes();

}  // namespace sf::test
