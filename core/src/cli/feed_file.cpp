#include "cli/feed_file.hpp"

#include <fstream>
#include <vector>

#include "transport/capture_file.hpp"
#include "transport/transport.hpp"

namespace sf {

std::uint64_t feed_file(const std::filesystem::path& file, SensorPlugin& plugin, SensorContext& context) {
  std::uint64_t bytes = 0;
  if (is_capture_file(file)) {
    CaptureReader reader(file);
    while (auto record = reader.next()) {
      bytes += record->bytes.size();
      plugin.on_bytes(record->bytes, record->t_receive_ns, context);
    }
    return bytes;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::vector<std::uint8_t> buffer(1 << 16);
  while (in) {
    in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    if (n == 0) break;
    bytes += n;
    plugin.on_bytes(std::span<const std::uint8_t>(buffer.data(), n), host_now_ns(), context);
  }
  return bytes;
}

}  // namespace sf
