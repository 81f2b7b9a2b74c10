#include "cli/timing_recordings.hpp"

#include "cli/recordings.hpp"
#include "sf/mounting.hpp"

namespace sf {

namespace {

// On the fusion thread, in time order: the mapped streams to the estimate.
class TimingFeed : public FusionConsumer {
 public:
  TimingFeed(const VesselConfig& vessel, const DatasetMapping& mapping, calibrate::TimingCalibrator& calibrator)
      : mapping_(mapping), calibrator_(calibrator) {
    for (const auto& s : vessel.sensors)
      if (s.name == mapping.imu) C_bs_ = s.mounting.C_bs();
  }
  void on_measurement(const Measurement& m) override {
    const std::string_view sensor = m.header.sensor;
    if (sensor == mapping_.imu && m.get_if<ImuSample>() != nullptr) {
      Measurement body = m;
      rotate_into_body(std::get<ImuSample>(body.data), C_bs_);
      calibrator_.add(body);
    } else if ((sensor == mapping_.gps && (m.get_if<GnssFix>() || m.get_if<GnssVelocity>())) ||
               (sensor == mapping_.heading && m.get_if<Attitude>())) {
      calibrator_.add(m);
    }
  }

 private:
  const DatasetMapping& mapping_;
  calibrate::TimingCalibrator& calibrator_;
  Eigen::Matrix3d C_bs_ = Eigen::Matrix3d::Identity();
};

}  // namespace

calibrate::TimingCalibration calibrate_timing_from_recordings(const VesselConfig& vessel, const DatasetMapping& mapping,
                                                              const calibrate::TimingOptions& options) {
  calibrate::TimingCalibrator calibrator(options);
  TimingFeed feed(vessel, mapping, calibrator);
  replay_recordings(recordings_pass(vessel, "give a dataset folder instead (--dataset)"), feed);
  return calibrator.finish();
}

}  // namespace sf
