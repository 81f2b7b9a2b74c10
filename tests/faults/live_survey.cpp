#include "live_survey.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <malloc.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#if defined(__SANITIZE_ADDRESS__)
// From AddressSanitizer's runtime (GCC's packages ship no header for it).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

#include "sf/nmea.hpp"
#include "transport/capture_file.hpp"
#include "transport/transport.hpp"

namespace sf::test {

namespace {

constexpr TimeNs kGpsOutputDelayNs = 50'000'000;

void add_capture(std::vector<WireEvent>& out, const std::filesystem::path& file, const std::string& stream) {
  if (file.empty() || !std::filesystem::exists(file)) return;
  CaptureReader reader(file);
  while (auto r = reader.next()) out.push_back({r->t_receive_ns, stream, std::move(r->bytes)});
}

void add_nmea_epochs(std::vector<WireEvent>& out, const std::filesystem::path& file, TimeNs start_ns) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::int64_t day = start_ns / kNsPerDay;
  std::optional<TimeNs> last_tod;
  WireEvent epoch{0, "gps", {}};
  auto finish = [&] {
    if (!epoch.bytes.empty() && epoch.t_ns > 0) out.push_back(epoch);
    epoch.bytes.clear();
  };
  for (std::string line; std::getline(in, line);) {
    if (line.size() > 7 && line.compare(3, 3, "GGA") == 0) {
      finish();
      std::vector<std::string_view> fields;
      nmea::split_fields(std::string_view(line).substr(1), fields);
      const auto tod = nmea::parse_time_of_day(fields.at(1));
      if (!tod) throw std::runtime_error("GGA without a time: " + line);
      if (last_tod && *tod < *last_tod) ++day;  // past midnight
      last_tod = tod;
      epoch.t_ns = day * kNsPerDay + *tod + kGpsOutputDelayNs;
    }
    line += '\n';
    epoch.bytes.insert(epoch.bytes.end(), line.begin(), line.end());
  }
  finish();
}

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

std::vector<WireEvent> wire_events(const sim::SurveyFiles& files, TimeNs start_ns) {
  std::vector<WireEvent> events;
  add_nmea_epochs(events, files.gps, start_ns);
  add_capture(events, files.imu, "imu");
  add_capture(events, files.compass, "compass");
  add_capture(events, files.sonde, "sonde");
  std::stable_sort(events.begin(), events.end(),
                   [](const WireEvent& a, const WireEvent& b) { return a.t_ns < b.t_ns; });
  return events;
}

// --- PtyWire ---

PtyWire::PtyWire(std::filesystem::path link) : link_(std::move(link)) { open_pty(); }

PtyWire::~PtyWire() {
  unplug();
  std::error_code ec;
  std::filesystem::remove(link_, ec);
}

void PtyWire::open_pty() {
  termios raw{};
  cfmakeraw(&raw);
  char name[128];
  if (openpty(&master_, &slave_, name, &raw, nullptr) != 0) throw std::runtime_error("openpty failed");
  // A full buffer (the reader stalled) loses bytes as a UART overrun does,
  // instead of stalling every other device's player.
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  std::error_code ec;
  std::filesystem::remove(link_, ec);
  std::filesystem::create_symlink(name, link_);
}

void PtyWire::write(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard lock(mutex_);
  if (master_ < 0) {
    lost_ += bytes.size();
    return;
  }
  const ssize_t n = ::write(master_, bytes.data(), bytes.size());
  if (n < static_cast<ssize_t>(bytes.size())) lost_ += bytes.size() - static_cast<std::size_t>(std::max<ssize_t>(n, 0));
}

void PtyWire::unplug() {
  std::lock_guard lock(mutex_);
  // Closing both ends destroys the pseudo-terminal: the reader sees EIO, as
  // from a USB adapter pulled out, and the device's name goes with it (as
  // /dev/ttyUSB0 does). Left in place, the link would name /dev/pts/N, which the
  // next pseudo-terminal opened on the machine (another test's) takes: the reader
  // would "reconnect" to it at once, and miss the next unplug.
  if (master_ >= 0) close(master_);
  if (slave_ >= 0) close(slave_);
  master_ = slave_ = -1;
  std::error_code ec;
  std::filesystem::remove(link_, ec);
}

void PtyWire::plug() {
  std::lock_guard lock(mutex_);
  if (master_ < 0) open_pty();
}

// --- TcpServerWire ---

TcpServerWire::TcpServerWire() { listen_on(0); }

TcpServerWire::~TcpServerWire() { shut_down(); }

void TcpServerWire::listen_on(int port) {
  listener_ = socket(AF_INET, SOCK_STREAM, 0);
  const int one = 1;
  setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a = loopback(port);
  if (bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
    throw std::runtime_error(fmt::format("bind 127.0.0.1:{}: errno {}", port, errno));
  socklen_t len = sizeof a;
  getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  listen(listener_, 1);
  running_ = true;
  acceptor_ = std::thread([this] { accept_loop(); });
}

void TcpServerWire::accept_loop() {
  while (running_) {
    pollfd p{listener_, POLLIN, 0};
    if (poll(&p, 1, 50) <= 0) continue;
    const int c = accept(listener_, nullptr, nullptr);
    if (c < 0) continue;
    fcntl(c, F_SETFL, fcntl(c, F_GETFL) | O_NONBLOCK);
    std::lock_guard lock(mutex_);
    if (client_ >= 0) close(client_);
    client_ = c;
    ++connections_;
  }
}

void TcpServerWire::write(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard lock(mutex_);
  if (client_ < 0) {
    lost_ += bytes.size();
    return;
  }
  const ssize_t n = ::send(client_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  if (n < static_cast<ssize_t>(bytes.size())) lost_ += bytes.size() - static_cast<std::size_t>(std::max<ssize_t>(n, 0));
}

void TcpServerWire::shut_down() {
  running_ = false;
  if (acceptor_.joinable()) acceptor_.join();
  std::lock_guard lock(mutex_);
  if (client_ >= 0) close(client_);
  if (listener_ >= 0) close(listener_);
  client_ = listener_ = -1;
}

void TcpServerWire::restart() {
  if (running_) return;
  listen_on(port_);
}

// --- UdpWire ---

UdpWire::UdpWire(int port) : socket_(socket(AF_INET, SOCK_DGRAM, 0)), port_(port) {}

UdpWire::~UdpWire() {
  if (socket_ >= 0) close(socket_);
}

void UdpWire::write(const std::vector<std::uint8_t>& bytes) {
  const sockaddr_in a = loopback(port_);
  if (sendto(socket_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a) < 0)
    lost_ += bytes.size();
}

int free_udp_port() {
  const int s = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a = loopback(0);
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ntohs(a.sin_port);
}

// --- WirePlayer ---

WirePlayer::WirePlayer(std::vector<WireEvent> events, std::map<std::string, Wire*> wires, Edit edit)
    : events_(std::move(events)), wires_(std::move(wires)), edit_(std::move(edit)) {
  thread_ = std::thread([this] { play(); });
}

WirePlayer::~WirePlayer() {
  stop_ = true;
  join();
}

void WirePlayer::join() {
  if (thread_.joinable()) thread_.join();
}

void WirePlayer::play() {
  for (WireEvent& e : events_) {
    if (stop_) return;
    auto wire = wires_.find(e.stream);
    if (wire == wires_.end()) continue;
    sleep_until_host(e.t_ns);
    if (edit_ && !edit_(e)) continue;
    wire->second->write(e.bytes);
    std::lock_guard lock(mutex_);
    ++written_[e.stream];
  }
}

std::uint64_t WirePlayer::written(const std::string& stream) const {
  std::lock_guard lock(mutex_);
  const auto it = written_.find(stream);
  return it == written_.end() ? 0 : it->second;
}

void sleep_until_host(TimeNs t_ns) {
  const TimeNs wait = t_ns - host_now_ns();
  if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
}

std::string retime_nmea(const std::string& line, TimeNs t_ns) {
  const auto star = line.find('*');
  if (line.empty() || line[0] != '$' || star == std::string::npos) return line;
  std::string body = line.substr(1, star - 1);
  std::vector<std::string> fields;
  for (std::size_t from = 0;;) {
    const auto comma = body.find(',', from);
    fields.push_back(body.substr(from, comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  const std::string type = fields[0].size() >= 5 ? fields[0].substr(2, 3) : "";
  if (type != "GGA" && type != "GST" && type != "RMC") return line;
  const TimeNs tod = t_ns % kNsPerDay;
  const std::int64_t centis = tod / 10'000'000;
  fields[1] =
      fmt::format("{:02}{:02}{:02}.{:02}", centis / 360000, centis / 6000 % 60, centis / 100 % 60, centis % 100);
  if (type == "RMC" && fields.size() > 9) {
    const std::string iso = format_iso8601(t_ns);  // YYYY-MM-DDThh:mm:ss…
    fields[9] = iso.substr(8, 2) + iso.substr(5, 2) + iso.substr(2, 2);
  }
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
  return nmea::with_checksum(out);  // ends in CR LF
}

std::uint64_t heap_in_use_bytes() {
#if defined(__SANITIZE_ADDRESS__)
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 m = mallinfo2();  // every arena, plus mmap'ed blocks
  return m.uordblks + m.hblkhd;
#endif
}

}  // namespace sf::test
