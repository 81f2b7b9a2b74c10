#pragma once

#include <array>
#include <chrono>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "transport/transport.hpp"

namespace sf {

/// A TCP client (a GPS or serial-to-Ethernet server). When the connection fails
/// or drops, it reconnects with exponential back-off from `min_backoff` to
/// `max_backoff`, reset after each successful connection.
class TcpTransport : public Transport {
 public:
  TcpTransport(boost::asio::io_context& io, std::string host, int port,
               std::chrono::milliseconds min_backoff = std::chrono::milliseconds(250),
               std::chrono::milliseconds max_backoff = std::chrono::milliseconds(8000));
  void start(BytesHandler on_bytes, LinkHandler on_link) override;
  void write(std::span<const std::uint8_t> bytes) override;
  void stop() override;
  std::string describe() const override;
  bool connected() const override { return connected_; }

 private:
  void connect();
  void read();
  void retry_later(const std::string& why);

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::socket socket_;
  boost::asio::ip::tcp::resolver resolver_;
  boost::asio::steady_timer timer_;
  std::string host_;
  int port_;
  std::chrono::milliseconds min_backoff_, max_backoff_, backoff_;
  BytesHandler on_bytes_;
  LinkHandler on_link_;
  bool connected_once_ = false;
  bool connected_ = false;
  bool stopping_ = false;
  std::array<std::uint8_t, 4096> buffer_{};
};

}  // namespace sf
