#include "transport/tcp_transport.hpp"

#include <spdlog/spdlog.h>
#include <boost/asio/connect.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

namespace sf {

namespace asio = boost::asio;
using asio::ip::tcp;

TcpTransport::TcpTransport(asio::io_context& io, std::string host, int port, std::chrono::milliseconds min_backoff,
                           std::chrono::milliseconds max_backoff)
    : io_(io),
      socket_(io),
      resolver_(io),
      timer_(io),
      host_(std::move(host)),
      port_(port),
      min_backoff_(min_backoff),
      max_backoff_(max_backoff),
      backoff_(min_backoff) {}

std::string TcpTransport::describe() const { return "tcp " + host_ + ":" + std::to_string(port_); }

void TcpTransport::start(BytesHandler on_bytes, LinkHandler on_link) {
  on_bytes_ = std::move(on_bytes);
  on_link_ = std::move(on_link);
  asio::post(io_, [this] { connect(); });
}

void TcpTransport::connect() {
  if (stopping_) return;
  resolver_.async_resolve(host_, std::to_string(port_),
                          [this](const boost::system::error_code& ec, const tcp::resolver::results_type& results) {
                            if (stopping_) return;
                            if (ec) return retry_later("cannot resolve: " + ec.message());
                            asio::async_connect(
                                socket_, results, [this](const boost::system::error_code& e, const tcp::endpoint&) {
                                  if (stopping_) return;
                                  if (e) return retry_later("cannot connect: " + e.message());
                                  spdlog::info("{}: connected{}", describe(), connected_once_ ? " (reconnected)" : "");
                                  const bool first = !connected_once_;
                                  connected_once_ = connected_ = true;
                                  backoff_ = min_backoff_;
                                  if (on_link_) on_link_(first);
                                  read();
                                });
                          });
}

void TcpTransport::read() {
  socket_.async_read_some(asio::buffer(buffer_), [this](const boost::system::error_code& ec, std::size_t n) {
    if (stopping_ || ec == asio::error::operation_aborted) return;
    if (ec) {
      connected_ = false;
      return retry_later(ec == asio::error::eof ? "server closed the connection" : ec.message());
    }
    on_bytes_(std::span<const std::uint8_t>(buffer_.data(), n), host_now_ns());
    read();
  });
}

void TcpTransport::retry_later(const std::string& why) {
  boost::system::error_code ignored;
  socket_.close(ignored);
  spdlog::warn("{}: {}; retrying in {} ms", describe(), why, backoff_.count());
  timer_.expires_after(backoff_);
  backoff_ = std::min(backoff_ * 2, max_backoff_);
  timer_.async_wait([this](const boost::system::error_code& e) {
    if (!e) connect();
  });
}

void TcpTransport::write(std::span<const std::uint8_t> bytes) {
  if (!connected_) {
    spdlog::warn("{}: {} bytes not written: not connected", describe(), bytes.size());
    return;
  }
  boost::system::error_code ec;
  asio::write(socket_, asio::buffer(bytes.data(), bytes.size()), ec);
  if (ec) spdlog::warn("{}: write failed: {}", describe(), ec.message());
}

void TcpTransport::stop() {
  asio::post(io_, [this] {
    stopping_ = true;
    timer_.cancel();
    resolver_.cancel();
    boost::system::error_code ignored;
    socket_.close(ignored);
  });
}

}  // namespace sf
