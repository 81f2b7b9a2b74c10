#include "transport/capture_file.hpp"

#include <cstring>
#include <sstream>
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
bool get_le(std::istream& in, T& value) {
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

CaptureReader::CaptureReader(const std::filesystem::path& file)
    : name_(file.string()), in_(std::make_unique<std::ifstream>(file, std::ios::binary)) {
  std::error_code ec;
  size_ = std::filesystem::file_size(file, ec);
  check_magic();
}

CaptureReader::CaptureReader(std::string bytes, std::string name)
    : name_(std::move(name)), size_(bytes.size()), in_(std::make_unique<std::istringstream>(std::move(bytes))) {
  check_magic();
}

void CaptureReader::check_magic() {
  char magic[sizeof kCaptureMagic];
  if (!in_->read(magic, sizeof magic) || std::memcmp(magic, kCaptureMagic, sizeof magic) != 0)
    throw std::runtime_error(name_ + ": not a seafuse capture file");
  offset_ = sizeof kCaptureMagic;
}

bool CaptureReader::next(Record& r) {
  constexpr std::uint64_t kHeaderBytes = 12;
  if (!error_.empty() || offset_ >= size_) return false;
  std::uint32_t length = 0;
  if (size_ - offset_ < kHeaderBytes || !get_le(*in_, r.t_receive_ns) || !get_le(*in_, length)) {
    error_ = name_ + ": byte " + std::to_string(offset_) + ": a record header cut short (" +
             std::to_string(size_ - offset_) + " bytes left): the recorder stopped mid-write?";
    return false;
  }
  // The length is checked against what the file holds before anything is
  // allocated: a corrupt header must not ask for 4 GiB.
  if (length > size_ - offset_ - kHeaderBytes) {
    error_ = name_ + ": byte " + std::to_string(offset_) + ": a record of " + std::to_string(length) +
             " bytes, but only " + std::to_string(size_ - offset_ - kHeaderBytes) +
             " follow: cut short, or a corrupt header";
    return false;
  }
  r.bytes.resize(length);
  if (length > 0 && !in_->read(reinterpret_cast<char*>(r.bytes.data()), length)) {
    error_ = name_ + ": byte " + std::to_string(offset_) + ": cannot read the record";
    return false;
  }
  offset_ += kHeaderBytes + length;
  bytes_read_ += length;
  return true;
}

}  // namespace sf
