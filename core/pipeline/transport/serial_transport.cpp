#include "transport/serial_transport.hpp"

#include <spdlog/spdlog.h>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

namespace sf {

namespace asio = boost::asio;

SerialTransport::SerialTransport(asio::io_context& io, std::string device, int baud, std::chrono::milliseconds retry)
    : io_(io), port_(io), retry_timer_(io), device_(std::move(device)), baud_(baud), retry_(retry) {}

void SerialTransport::start(BytesHandler on_bytes, LinkHandler on_link) {
  on_bytes_ = std::move(on_bytes);
  on_link_ = std::move(on_link);
  asio::post(io_, [this] { try_open(); });
}

void SerialTransport::try_open() {
  if (stopping_) return;
  boost::system::error_code ec;
  port_.open(device_, ec);
  if (!ec) port_.set_option(asio::serial_port_base::baud_rate(static_cast<unsigned>(baud_)), ec);
  if (!ec) port_.set_option(asio::serial_port_base::character_size(8), ec);
  if (!ec) port_.set_option(asio::serial_port_base::parity(asio::serial_port_base::parity::none), ec);
  if (!ec) port_.set_option(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one), ec);
  if (!ec) port_.set_option(asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none), ec);
  if (ec) {
    boost::system::error_code ignored;
    port_.close(ignored);
    if (!logged_absent_) {
      spdlog::warn("{}: cannot open ({}); retrying every {} ms", device_, ec.message(), retry_.count());
      logged_absent_ = true;
    }
    retry_timer_.expires_after(retry_);
    retry_timer_.async_wait([this](const boost::system::error_code& e) {
      if (!e) try_open();
    });
    return;
  }
  logged_absent_ = false;
  spdlog::info("{}: open at {} baud{}", device_, baud_, opened_once_ ? " (reconnected)" : "");
  const bool first = !opened_once_;
  opened_once_ = true;
  if (on_link_) on_link_(first);
  read();
}

void SerialTransport::read() {
  port_.async_read_some(asio::buffer(buffer_), [this](const boost::system::error_code& ec, std::size_t n) {
    if (ec) {
      if (ec != asio::error::operation_aborted) lost(ec.message());
      return;
    }
    on_bytes_(std::span<const std::uint8_t>(buffer_.data(), n), host_now_ns());
    read();
  });
}

void SerialTransport::lost(const std::string& why) {
  if (stopping_) return;
  spdlog::warn("{}: device lost ({}); reopening", device_, why);
  boost::system::error_code ignored;
  port_.close(ignored);
  retry_timer_.expires_after(retry_);
  retry_timer_.async_wait([this](const boost::system::error_code& e) {
    if (!e) try_open();
  });
}

void SerialTransport::write(std::span<const std::uint8_t> bytes) {
  if (!port_.is_open()) {
    spdlog::warn("{}: {} bytes not written: device not open", device_, bytes.size());
    return;
  }
  boost::system::error_code ec;
  asio::write(port_, asio::buffer(bytes.data(), bytes.size()), ec);
  if (ec) spdlog::warn("{}: write failed: {}", device_, ec.message());
}

void SerialTransport::stop() {
  asio::post(io_, [this] {
    stopping_ = true;
    retry_timer_.cancel();
    boost::system::error_code ignored;
    port_.close(ignored);
  });
}

}  // namespace sf
