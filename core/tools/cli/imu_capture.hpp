#pragma once
// `seafuse calibrate imu` on a capture: the IMU samples a sensor plugin makes of
// it, exactly as `seafuse decode` (and `seafuse run`) would, as a static
// recording for the Allan deviation.

#include "calibrate/imu_calibration.hpp"
#include "cli/decode.hpp"

namespace sf {

/// Every ImuSample with both rates and specific force, by time of validity.
/// Throws std::runtime_error when the capture gives none (the wrong plugin, or
/// a GX2 command without accelerations).
calibrate::ImuRecording read_imu_capture(const DecodeOptions& options);

}  // namespace sf
