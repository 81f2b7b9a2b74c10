// `seafuse calibrate imu` on a capture: the GX2 plugin's samples of a static
// recording give the noise terms the same recording's imu.csv gives.

#include <gtest/gtest.h>

#include <cmath>

#include "calibrate/imu_calibration.hpp"
#include "cli/imu_capture.hpp"
#include "sim/survey_simulator.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

TEST(ImuCapture, AGx2CaptureGivesTheNoiseTermsOfItsDatasetCsv) {
  // Given half an hour at rest in still water (seafuse sim --static),
  sim::SurveyConfig survey;
  survey.scenario.path.duration_s = 1800;
  survey.scenario.path.still_s = survey.scenario.path.duration_s + 1;
  survey.scenario.waves.roll_amplitude_deg = survey.scenario.waves.pitch_amplitude_deg = 0;
  survey.scenario.waves.heave_amplitude_m = 0;
  test::TempDir dir;
  const sim::SurveyFiles files = sim::write_survey(survey, dir.path());

  // when the capture is read by the plugin and the CSV directly,
  DecodeOptions options;
  options.plugin = "microstrain_gx2";
  options.capture = files.imu;
  const calibrate::ImuRecording recording = read_imu_capture(options);
  const calibrate::ImuCalibration from_capture = calibrate::calibrate_imu(recording);
  const calibrate::ImuCalibration from_csv = calibrate::calibrate_imu_csv(files.dataset / "imu.csv");

  // then every frame is a sample, and each axis's white noise agrees to 0.5 %:
  // the same samples, the capture's in the GX2's float32 (7 digits), the CSV's
  // rounded to 6 or 7 decimals.
  EXPECT_EQ(recording.t_s.size(), files.imu_frames);
  EXPECT_EQ(from_capture.samples, from_csv.samples);
  EXPECT_NEAR(from_capture.rate_hz, 100.0, 0.01);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(from_capture.gyro[i].terms.white / from_csv.gyro[i].terms.white, 1.0, 0.005) << "gyro " << i;
    EXPECT_NEAR(from_capture.accel[i].terms.white / from_csv.accel[i].terms.white, 1.0, 0.005) << "accel " << i;
  }
}

TEST(ImuCapture, APluginThatMakesNoImuSampleIsAClearError) {
  sim::SurveyConfig survey;
  survey.scenario.path.duration_s = 20;
  test::TempDir dir;
  const sim::SurveyFiles files = sim::write_survey(survey, dir.path());
  DecodeOptions options;
  options.plugin = "nmea_compass";
  options.capture = files.imu;
  try {
    read_imu_capture(options);
    FAIL() << "no IMU sample, no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nmea_compass made no IMU sample"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sf
