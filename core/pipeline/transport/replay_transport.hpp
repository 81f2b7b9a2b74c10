#pragma once

#include <filesystem>
#include <fstream>
#include <vector>

#include "transport/capture_file.hpp"
#include "transport/transport.hpp"

namespace sf {

/// A recorded capture file, read in chunks by the ReplayDriver (not by Asio), so
/// that all replays advance together in time order. A timestamped capture
/// (.sfcap, see capture_file.hpp) is replayed record by record with its recorded
/// receive times; any other file is raw bytes, stamped with the host clock.
class ReplayTransport : public Transport {
 public:
  ReplayTransport(std::filesystem::path file, double speed, std::size_t chunk_bytes);
  void start(BytesHandler on_bytes, LinkHandler on_link) override;
  void write(std::span<const std::uint8_t>) override {}  // a recording cannot be commanded
  void stop() override { stopped_ = true; }
  std::string describe() const override { return "replay " + file_.string(); }
  bool live() const override { return false; }

  double speed() const { return speed_; }
  /// Hands the next chunk on; false at the end of the file (or after stop()).
  bool deliver_next_chunk();
  std::uint64_t bytes_read() const { return bytes_read_; }

 private:
  std::filesystem::path file_;
  double speed_;
  std::ifstream in_;
  std::optional<CaptureReader> capture_;
  CaptureReader::Record record_;  ///< reused: no allocation per record
  std::vector<std::uint8_t> buffer_;
  BytesHandler on_bytes_;
  std::uint64_t bytes_read_ = 0;
  bool stopped_ = false;
};

}  // namespace sf
