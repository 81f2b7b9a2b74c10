# Scores gps_ins_ekf and linear_kf on a real walk with a handheld MEMS IMU and a
# u-blox RTK receiver (rtklibexplorer/GNSS_IMU, converted): ../shared/data/
# walk_0827 (the receiver's RTK fixes, σ 1–2.6 cm) and walk_0827_degraded (the
# same walk, 1.5 / 3 m noise added to the positions):
#
#   seafuse evaluate config/datasets/rtklib_walk.yaml --dataset DIR --gps-velocity-sigma 0.07
#
# The IMU is not named, so its noise comes from an Allan deviation of imu.csv
# over its first 2.4 s, the only stretch at rest (the device lies still; from
# 2.5 s it is held, then walked). At cluster times 0.02–0.3 s (shorter ones are
# the 1 mg / 0.06 mrad/s quantisation) the white-noise level σ(τ)·√τ is
# 2–7e-5 rad/s/√Hz for the gyros and 1–3e-3 m/s²/√Hz for the accelerometers:
# the largest axis is taken. 2.4 s cannot show a bias instability, so the bias
# walks keep the filter's defaults (those of a consumer MEMS part). The
# initial bias and scale σ come from the dataset's README: gyro biases of
# 0.1–0.3 °/s, an accelerometer reading 1.3 % high. The receiver's velocity σ
# (sAcc) is 0.05–0.09 m/s: hence --gps-velocity-sigma 0.07.
#
# No magnetometer and no compass: the heading comes from the GPS course, which
# on a walk is not the device's heading (its x axis points 24° right of the
# walking direction on average, tens of degrees in the turns): hence the wide
# sigma_gps_course_deg. The truth is the antenna, so the reference point is the
# antenna (lever arm 0; the IMU sits 5 cm from it).
vessel: rtklib-walk
sensors:
  - name: imu                 # imu.csv
    plugin: microstrain_gx2
    mounting: {rpy_deg: [0, 0, 0]}
  - name: gps                 # gps.csv
    plugin: topcon_gps
    mounting: {lever_arm_m: [0, 0, 0]}
filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps]
    params:
      heading_source: gps_course
      sigma_gps_course_deg: 30
      imu_noise:
        gyro_noise_rps_rthz: 7.0e-5
        accel_noise_mps2_rthz: 3.0e-3
      initial:
        sigma_gyro_bias_dps: 0.3
        sigma_accel_scale: 0.02
  - name: kf
    plugin: linear_kf
    inputs: [gps]
