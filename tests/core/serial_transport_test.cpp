// The serial transport over real pseudo-terminals.

#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>

#include "temp_dir.hpp"
#include "transport/serial_transport.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

/// A pseudo-terminal pair: the test holds the master, the transport opens the slave.
struct Pty {
  Pty() {
    int slave_fd = -1;
    char name[128];
    EXPECT_EQ(openpty(&master, &slave_fd, name, nullptr, nullptr), 0);
    slave_path = name;
    // Keep the slave closed here: the transport opens it by path.
    close(slave_fd);
  }
  ~Pty() {
    if (master >= 0) close(master);
  }
  void write(const std::string& s) const { ASSERT_EQ(::write(master, s.data(), s.size()), (ssize_t)s.size()); }
  std::string read_some() const {
    char buf[256];
    const ssize_t n = ::read(master, buf, sizeof buf);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }
  int master = -1;
  std::string slave_path;
};

/// Collects what the transport hands on, with a wait for a condition.
struct Received {
  void add(std::span<const std::uint8_t> b) {
    std::lock_guard lock(mutex);
    bytes.append(reinterpret_cast<const char*>(b.data()), b.size());
    changed.notify_all();
  }
  void link(bool first) {
    std::lock_guard lock(mutex);
    (first ? opens : reopens)++;
    changed.notify_all();
  }
  template <class P>
  bool wait(P predicate, std::chrono::milliseconds timeout = 3000ms) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, timeout, [&] { return predicate(*this); });
  }
  std::mutex mutex;
  std::condition_variable changed;
  std::string bytes;
  int opens = 0, reopens = 0;
};

class SerialTransportTest : public ::testing::Test {
 protected:
  void start(const std::string& device) {
    transport_ = std::make_unique<SerialTransport>(io_, device, 115200, 100ms);
    transport_->start([this](std::span<const std::uint8_t> b, TimeNs) { received_.add(b); },
                      [this](bool first) { received_.link(first); });
    thread_ = std::thread([this] { io_.run(); });
  }
  void TearDown() override {
    if (transport_) transport_->stop();
    work_.reset();
    if (thread_.joinable()) thread_.join();
  }

  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_ = boost::asio::make_work_guard(io_);
  std::unique_ptr<SerialTransport> transport_;
  std::thread thread_;
  Received received_;
};

TEST_F(SerialTransportTest, BytesFlowBothWays) {
  Pty pty;
  start(pty.slave_path);
  ASSERT_TRUE(received_.wait([](auto& r) { return r.opens == 1; }));
  pty.write("$GPHDT,274.07,T*03\r\n");
  ASSERT_TRUE(received_.wait([](auto& r) { return r.bytes == "$GPHDT,274.07,T*03\r\n"; }));
  // A command written back (as an IMU plugin would) reaches the device.
  const std::uint8_t command[] = {0xC4, 0xC1, 0x29, 0xC2};
  boost::asio::post(io_, [&] { transport_->write(command); });
  std::string got;
  for (int i = 0; i < 50 && got.size() < 4; ++i) got += pty.read_some();
  EXPECT_EQ(got, std::string("\xC4\xC1\x29\xC2", 4));
}

TEST_F(SerialTransportTest, ADeviceThatVanishesAndReturnsIsReopened) {
  // Given a device reached through a stable name (as udev's /dev/serial/by-id links),
  test::TempDir dir;
  const auto link = dir / "gps";
  auto pty = std::make_unique<Pty>();
  std::filesystem::create_symlink(pty->slave_path, link);
  start(link.string());
  ASSERT_TRUE(received_.wait([](auto& r) { return r.opens == 1; }));
  pty->write("first\n");
  ASSERT_TRUE(received_.wait([](auto& r) { return r.bytes == "first\n"; }));
  // when the device goes away and a new one appears under the same name,
  pty.reset();
  auto replacement = std::make_unique<Pty>();
  std::filesystem::remove(link);
  std::filesystem::create_symlink(replacement->slave_path, link);
  // then the transport reopens it and the new bytes arrive; nothing received is lost.
  ASSERT_TRUE(received_.wait([](auto& r) { return r.reopens == 1; }));
  replacement->write("second\n");
  ASSERT_TRUE(received_.wait([](auto& r) { return r.bytes == "first\nsecond\n"; }));
}

TEST_F(SerialTransportTest, AnAbsentDeviceIsRetriedUntilItAppears) {
  test::TempDir dir;
  const auto link = dir / "imu";
  start(link.string());
  std::this_thread::sleep_for(250ms);
  EXPECT_EQ(received_.opens, 0);
  Pty pty;
  std::filesystem::create_symlink(pty.slave_path, link);
  ASSERT_TRUE(received_.wait([](auto& r) { return r.opens == 1; }));
}

}  // namespace
}  // namespace sf
