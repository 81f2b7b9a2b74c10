#include "transport/replay_transport.hpp"

#include <stdexcept>

#include <spdlog/spdlog.h>

namespace sf {

ReplayTransport::ReplayTransport(std::filesystem::path file, double speed, std::size_t chunk_bytes)
    : file_(std::move(file)), speed_(speed), buffer_(chunk_bytes) {
  if (is_capture_file(file_)) {
    capture_.emplace(file_);
    return;
  }
  in_.open(file_, std::ios::binary);
  if (!in_) throw std::runtime_error(file_.string() + ": cannot open replay file");
}

void ReplayTransport::start(BytesHandler on_bytes, LinkHandler on_link) {
  on_bytes_ = std::move(on_bytes);
  if (on_link) on_link(true);
}

bool ReplayTransport::deliver_next_chunk() {
  if (stopped_) return false;
  if (capture_) {
    if (!capture_->next(record_)) {
      if (!capture_->error().empty()) spdlog::warn("{}; the replay ends there", capture_->error());
      return false;
    }
    bytes_read_ += record_.bytes.size();
    on_bytes_(record_.bytes, record_.t_receive_ns);
    return true;
  }
  if (!in_) return false;
  in_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size()));
  const auto n = static_cast<std::size_t>(in_.gcount());
  if (n == 0) return false;
  bytes_read_ += n;
  on_bytes_(std::span<const std::uint8_t>(buffer_.data(), n), host_now_ns());
  return true;
}

}  // namespace sf
