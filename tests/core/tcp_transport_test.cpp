#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include "transport/tcp_transport.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;
namespace asio = boost::asio;
using asio::ip::tcp;

TEST(TcpTransport, ReconnectsWhenTheServerRestarts) {
  asio::io_context server_io;
  auto acceptor = std::make_unique<tcp::acceptor>(server_io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  const unsigned short port = acceptor->local_endpoint().port();

  asio::io_context io;
  auto work = asio::make_work_guard(io);
  TcpTransport transport(io, "127.0.0.1", port, 50ms, 200ms);
  std::mutex mutex;
  std::condition_variable cv;
  std::string bytes;
  int opens = 0, reopens = 0;
  transport.start(
      [&](std::span<const std::uint8_t> b, TimeNs) {
        std::lock_guard lock(mutex);
        bytes.append(reinterpret_cast<const char*>(b.data()), b.size());
        cv.notify_all();
      },
      [&](bool first) {
        std::lock_guard lock(mutex);
        (first ? opens : reopens)++;
        cv.notify_all();
      });
  std::thread thread([&] { io.run(); });
  auto wait = [&](auto predicate) {
    std::unique_lock lock(mutex);
    return cv.wait_for(lock, 5s, predicate);
  };

  {
    tcp::socket peer(server_io);
    acceptor->accept(peer);
    asio::write(peer, asio::buffer(std::string("one\n")));
    ASSERT_TRUE(wait([&] { return bytes == "one\n"; }));
    // The transport can command the device.
    asio::post(io, [&] { transport.write(std::vector<std::uint8_t>{'p', 'i', 'n', 'g'}); });
    char reply[4];
    asio::read(peer, asio::buffer(reply));
    EXPECT_EQ(std::string(reply, 4), "ping");
  }                  // the server drops the connection …
  acceptor.reset();  // … and goes away for a while
  std::this_thread::sleep_for(300ms);
  acceptor = std::make_unique<tcp::acceptor>(server_io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  tcp::socket peer(server_io);
  acceptor->accept(peer);
  asio::write(peer, asio::buffer(std::string("two\n")));
  ASSERT_TRUE(wait([&] { return bytes == "one\ntwo\n"; }));
  EXPECT_EQ(opens, 1);
  EXPECT_EQ(reopens, 1);
  transport.stop();
  work.reset();
  thread.join();
}

}  // namespace
}  // namespace sf
