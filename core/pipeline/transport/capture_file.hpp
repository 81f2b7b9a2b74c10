#pragma once
// The timestamped capture format (.sfcap): the bytes a transport received, each
// chunk with the host time it arrived, so a replay hands a plugin exactly what
// it saw live, receive times included. That matters for sensors without their
// own UTC clock (an IMU's free-running timer, a compass), whose measurements
// are dated from receive times.
//
// Layout: the 8-byte magic "SFCAP1\n\0", then records of
//   int64 little-endian t_receive_ns | uint32 little-endian length | length bytes.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <vector>

#include "sf/time.hpp"

namespace sf {

inline constexpr char kCaptureMagic[8] = {'S', 'F', 'C', 'A', 'P', '1', '\n', '\0'};

/// True when the file starts with the capture magic.
bool is_capture_file(const std::filesystem::path& file);

class CaptureWriter {
 public:
  explicit CaptureWriter(const std::filesystem::path& file);
  void write(TimeNs t_receive_ns, std::span<const std::uint8_t> bytes);
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
};

class CaptureReader {
 public:
  struct Record {
    TimeNs t_receive_ns;
    std::vector<std::uint8_t> bytes;
  };
  /// Throws std::runtime_error when the file is not a capture.
  explicit CaptureReader(const std::filesystem::path& file);
  /// The next record; nullopt at the end. A record cut short (the recorder was
  /// killed mid-write) ends the file: what came before it is all kept.
  std::optional<Record> next();
  std::uint64_t bytes_read() const { return bytes_read_; }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::uint64_t bytes_read_ = 0;
};

}  // namespace sf
