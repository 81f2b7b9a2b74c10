#include "cli/imu_capture.hpp"

#include <spdlog/spdlog.h>

#include <mutex>
#include <stdexcept>

#include "fusion/capture_replay.hpp"

namespace sf {

namespace {

// The queue hands measurements over in time order on the fusion thread.
class ImuCollector : public FusionConsumer {
 public:
  explicit ImuCollector(std::string file) { recording_.source = std::move(file); }
  void on_measurement(const Measurement& m) override {
    const auto* imu = m.get_if<ImuSample>();
    if (imu == nullptr || !imu->has_angular_rate || !imu->has_specific_force) return;
    const Eigen::Vector3d& w = imu->omega_b_rps;
    const Eigen::Vector3d& f = imu->f_b_mps2;
    std::lock_guard lock(mutex_);
    recording_.add(ns_to_seconds(m.header.t_valid_ns), {w.x(), w.y(), w.z(), f.x(), f.y(), f.z()});
  }
  calibrate::ImuRecording take() {
    std::lock_guard lock(mutex_);
    return std::move(recording_);
  }

 private:
  std::mutex mutex_;
  calibrate::ImuRecording recording_;
};

}  // namespace

calibrate::ImuRecording read_imu_capture(const DecodeOptions& options) {
  CapturePlugin p = make_capture_plugin(options, "imu");
  ImuCollector collector(options.capture.string());
  const CaptureReplayResult replay = replay_capture("imu", p.library, std::move(p.plugin), options.capture, collector);
  spdlog::info("{}: {} bytes, {} measurements, {} parse errors", options.capture.string(), replay.counters.bytes,
               replay.counters.messages, replay.counters.parse_errors);
  calibrate::ImuRecording r = collector.take();
  if (r.t_s.empty())
    throw std::runtime_error(options.capture.string() + ": " + options.plugin +
                             " made no IMU sample with rates and accelerations of it");
  return r;
}

}  // namespace sf
