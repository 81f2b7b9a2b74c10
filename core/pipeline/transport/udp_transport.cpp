#include "transport/udp_transport.hpp"

#include <spdlog/spdlog.h>

namespace sf {

namespace asio = boost::asio;
using asio::ip::udp;

UdpTransport::UdpTransport(asio::io_context& io, std::string bind_address, int port)
    : io_(io), socket_(io), bind_address_(std::move(bind_address)), port_(port) {
  // Bind now, so that a port already in use is an error at start-up, not later.
  const udp::endpoint endpoint(asio::ip::make_address(bind_address_), static_cast<unsigned short>(port_));
  socket_.open(endpoint.protocol());
  socket_.set_option(asio::socket_base::reuse_address(true));
  socket_.set_option(asio::socket_base::receive_buffer_size(1 << 20));
  socket_.bind(endpoint);
  bound_port_ = socket_.local_endpoint().port();
}

std::string UdpTransport::describe() const { return "udp " + bind_address_ + ":" + std::to_string(bound_port_); }

void UdpTransport::start(BytesHandler on_bytes, LinkHandler on_link) {
  on_bytes_ = std::move(on_bytes);
  asio::post(io_, [this, on_link = std::move(on_link)] {
    if (on_link) on_link(true);
    receive();
  });
}

void UdpTransport::receive() {
  socket_.async_receive_from(asio::buffer(buffer_), sender_,
                             [this](const boost::system::error_code& ec, std::size_t n) {
                               if (ec == asio::error::operation_aborted) return;
                               if (ec) {
                                 spdlog::warn("{}: receive failed: {}", describe(), ec.message());
                               } else {
                                 on_bytes_(std::span<const std::uint8_t>(buffer_.data(), n), host_now_ns());
                               }
                               receive();
                             });
}

void UdpTransport::write(std::span<const std::uint8_t> bytes) {
  spdlog::warn("{}: {} bytes not written: UDP input is receive-only", describe(), bytes.size());
}

void UdpTransport::stop() {
  asio::post(io_, [this] {
    boost::system::error_code ignored;
    socket_.close(ignored);
  });
}

}  // namespace sf
