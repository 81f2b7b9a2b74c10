#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>

#include "transport/transport.hpp"

namespace sf {

/// A serial device (8N1, raw). When the device vanishes (unplugged USB adapter,
/// closed pseudo-terminal) it is closed and reopened every `retry` until it returns.
class SerialTransport : public Transport {
 public:
  SerialTransport(boost::asio::io_context& io, std::string device, int baud,
                  std::chrono::milliseconds retry = std::chrono::milliseconds(500));
  void start(BytesHandler on_bytes, LinkHandler on_link) override;
  void write(std::span<const std::uint8_t> bytes) override;
  void stop() override;
  std::string describe() const override { return "serial " + device_; }
  bool connected() const override { return port_.is_open(); }

 private:
  void try_open();
  void read();
  void lost(const std::string& why);

  boost::asio::io_context& io_;
  boost::asio::serial_port port_;
  boost::asio::steady_timer retry_timer_;
  std::string device_;
  int baud_;
  std::chrono::milliseconds retry_;
  BytesHandler on_bytes_;
  LinkHandler on_link_;
  bool opened_once_ = false;
  bool stopping_ = false;
  bool logged_absent_ = false;
  std::array<std::uint8_t, 4096> buffer_{};
};

}  // namespace sf
