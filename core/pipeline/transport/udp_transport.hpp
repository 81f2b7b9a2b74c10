#pragma once

#include <array>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "transport/transport.hpp"

namespace sf {

/// Listens for datagrams on a bound address and port; each datagram's bytes are
/// handed on as one chunk. Writing is not supported (the sender is unknown).
class UdpTransport : public Transport {
 public:
  UdpTransport(boost::asio::io_context& io, std::string bind_address, int port);
  void start(BytesHandler on_bytes, LinkHandler on_link) override;
  void write(std::span<const std::uint8_t> bytes) override;
  void stop() override;
  std::string describe() const override;
  /// The bound port (useful when configured as 0 in tests).
  int bound_port() const { return bound_port_; }

 private:
  void receive();

  boost::asio::io_context& io_;
  boost::asio::ip::udp::socket socket_;
  std::string bind_address_;
  int port_;
  int bound_port_ = 0;
  BytesHandler on_bytes_;
  boost::asio::ip::udp::endpoint sender_;
  std::array<std::uint8_t, 65536> buffer_{};
};

}  // namespace sf
