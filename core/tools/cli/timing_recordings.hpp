#pragma once
// `seafuse calibrate timing` on a vessel's recordings (its .sfcap and NMEA
// replays) rather than a dataset folder: each measurement of the streams the
// mapping names goes to the estimate as the plugins decode it, the IMU's
// rotated into body axes by its mounting.

#include "calibrate/timing_calibration.hpp"
#include "config/vessel_config.hpp"

namespace sf {

calibrate::TimingCalibration calibrate_timing_from_recordings(const VesselConfig& vessel, const DatasetMapping& mapping,
                                                              const calibrate::TimingOptions& options);

}  // namespace sf
