#include "transport/capture_file.hpp"

#include <cstring>
#include <stdexcept>

namespace sf {

namespace {

template <class T>
void put_le(std::ofstream& out, T value) {
  unsigned char b[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i)
    b[i] = static_cast<unsigned char>(static_cast<std::uint64_t>(value) >> (8 * i));
  out.write(reinterpret_cast<const char*>(b), sizeof b);
}

template <class T>
bool get_le(std::ifstream& in, T& value) {
  unsigned char b[sizeof(T)];
  if (!in.read(reinterpret_cast<char*>(b), sizeof b)) return false;
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
  value = static_cast<T>(v);
  return true;
}

}  // namespace

bool is_capture_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[sizeof kCaptureMagic];
  return in.read(magic, sizeof magic) && std::memcmp(magic, kCaptureMagic, sizeof magic) == 0;
}

CaptureWriter::CaptureWriter(const std::filesystem::path& file) : out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(file.string() + ": cannot create capture file");
  out_.write(kCaptureMagic, sizeof kCaptureMagic);
}

void CaptureWriter::write(TimeNs t_receive_ns, std::span<const std::uint8_t> bytes) {
  put_le<std::int64_t>(out_, t_receive_ns);
  put_le<std::uint32_t>(out_, static_cast<std::uint32_t>(bytes.size()));
  out_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

CaptureReader::CaptureReader(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
  char magic[sizeof kCaptureMagic];
  if (!in_.read(magic, sizeof magic) || std::memcmp(magic, kCaptureMagic, sizeof magic) != 0)
    throw std::runtime_error(file.string() + ": not a seafuse capture file");
}

std::optional<CaptureReader::Record> CaptureReader::next() {
  Record r;
  std::uint32_t length = 0;
  if (!get_le(in_, r.t_receive_ns) || !get_le(in_, length)) return std::nullopt;
  r.bytes.resize(length);
  if (!in_.read(reinterpret_cast<char*>(r.bytes.data()), length)) return std::nullopt;
  bytes_read_ += length;
  return r;
}

}  // namespace sf
