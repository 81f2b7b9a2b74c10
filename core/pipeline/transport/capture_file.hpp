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
#include <istream>
#include <memory>
#include <optional>
#include <span>
#include <string>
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
    TimeNs t_receive_ns = 0;
    std::vector<std::uint8_t> bytes;
  };
  /// Throws std::runtime_error naming the file when it is not a capture.
  explicit CaptureReader(const std::filesystem::path& file);
  /// A capture already in memory, named `name` in errors (the fuzz target's).
  CaptureReader(std::string bytes, std::string name);

  /// The next record into `out` (its buffer reused); false at the end. A record
  /// cut short (the recorder was killed mid-write) or whose length runs past
  /// the end (a corrupt header) ends the file: what came before it is all kept,
  /// and error() says where.
  bool next(Record& out);
  std::optional<Record> next() {
    Record r;
    if (!next(r)) return std::nullopt;
    return r;
  }
  std::uint64_t bytes_read() const { return bytes_read_; }
  /// Why the file ended before its last byte ("" when it ended cleanly):
  /// "<file>: byte <offset>: …".
  const std::string& error() const { return error_; }

 private:
  void check_magic();
  std::string name_;
  std::uint64_t size_ = 0;  ///< of the whole file (before in_: the in-memory constructor reads it first)
  std::unique_ptr<std::istream> in_;
  std::uint64_t offset_ = 0;  ///< of the next record
  std::uint64_t bytes_read_ = 0;
  std::string error_;
};

}  // namespace sf
