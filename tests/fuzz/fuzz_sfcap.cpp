// libFuzzer target: the .sfcap capture reader (what every replay of a capture
// reads), in memory: the capture magic, then the input. Whatever the bytes, the
// reader must give records that are exactly the file's bytes at their offsets,
// never allocate more than the file holds, and end with an error naming the
// byte exactly when bytes are left over.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_harness.hpp"
#include "transport/capture_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string file(sf::kCaptureMagic, sizeof sf::kCaptureMagic);
  file.append(reinterpret_cast<const char*>(data), size);
  sf::CaptureReader reader(file, "fuzz.sfcap");
  sf::CaptureReader::Record record;
  std::size_t offset = sizeof sf::kCaptureMagic;
  while (reader.next(record)) {
    using sf::fuzz::require;
    require(offset + 12 + record.bytes.size() <= file.size(), "a record past the end of the file");
    std::int64_t t = 0;
    std::memcpy(&t, file.data() + offset, sizeof t);  // little-endian host, as the format
    require(t == record.t_receive_ns, "a record's time is not its header's");
    require(
        record.bytes.empty() || std::memcmp(record.bytes.data(), file.data() + offset + 12, record.bytes.size()) == 0,
        "a record's bytes are not the file's");
    offset += 12 + record.bytes.size();
  }
  const bool left_over = offset < file.size();
  sf::fuzz::require(left_over == !reader.error().empty(), "an error without bytes left, or bytes left without one");
  if (left_over)
    sf::fuzz::require(reader.error().rfind("fuzz.sfcap: byte " + std::to_string(offset) + ":", 0) == 0,
                      "the error does not name the bad record's byte: " + reader.error());
  return 0;
}
