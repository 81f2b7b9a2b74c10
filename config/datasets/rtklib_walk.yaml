# Scores gps_ins_ekf and linear_kf on a real walk with a handheld MEMS IMU and a
# u-blox RTK receiver (rtklibexplorer/GNSS_IMU, converted): ../shared/data/
# walk_0827 (the receiver's RTK fixes, σ 1–2.6 cm) and walk_0827_degraded (the
# same walk, 1.5 / 3 m noise added to the positions):
#
#   seafuse evaluate config/datasets/rtklib_walk.yaml --dataset DIR --gps-velocity-sigma 0.07
#
# The IMU is not named, so its noise is measured, from imu.csv itself and the
# dataset's README, never fitted to the truth:
# - at rest: an Allan deviation over the first 2.4 s (the device lies still;
#   from 2.5 s it is held, then walked): at cluster times 0.02–0.3 s (shorter
#   ones show the 1 mg / 0.06 mrad/s quantisation) the white-noise level
#   σ(τ)·√τ is 2–7e-5 rad/s/√Hz (gyros) and 1–3e-3 m/s²/√Hz (accelerometers);
# - in motion, two errors the walk adds that no reading at rest can show, each
#   computed from the walking part of imu.csv (t > 10 s) with figures the
#   README states: the time tags are up to one 7 ms poll late (uniform: σ 2.0
#   ms), which turns the data's RMS angular acceleration (7.1, 5.0, 2.3 rad/s²)
#   and jerk (22, 25, 40 m/s³) into white noise of up to 1.44e-3 rad/s/√Hz and
#   8.1e-3 m/s²/√Hz at 100 Hz; and the IMU sits 5 cm from the antenna, the
#   reference point here, whose ω×(ω×r) + ω̇×r the filter does not model:
#   RMS (0.11, 0.05, 0.36) m/s², 0.036 m/s²/√Hz at 100 Hz on the worst axis.
# Summed in quadrature, worst axis: 1.5e-3 rad/s/√Hz and 0.037 m/s²/√Hz.
# 2.4 s cannot show a bias instability, so the bias walks keep the filter's
# defaults (those of a consumer MEMS part). The initial bias and scale σ come
# from the README: gyro biases of 0.1–0.3 °/s, an accelerometer reading 1.3 %
# high. The receiver's velocity σ (sAcc) is 0.05–0.09 m/s: hence
# --gps-velocity-sigma 0.07.
#
# The linear KF's white acceleration is the walker's: turns at up to 114 °/s
# (README) at about 1.2 m/s are 2.4 m/s² of centripetal acceleration; between
# two fixes 0.25 s apart that needs q = a²·Δt = 1.44 m²/s³ (1.2 m/s²/√Hz);
# vertically the steps' ±2 m/s² at 2 Hz give q = 1.0 (1.0 m/s²/√Hz).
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
      vessel_constraints: {enabled: false}   # a person walking: neither on the water nor moving along a bow
      sigma_gps_course_deg: 30
      imu_noise:
        gyro_noise_rps_rthz: 1.5e-3
        accel_noise_mps2_rthz: 0.037
      initial:
        sigma_gyro_bias_dps: 0.3
        sigma_accel_scale: 0.02
  - name: kf
    plugin: linear_kf
    inputs: [gps]
    params: {accel_noise_mps2: 1.2, vertical_accel_noise_mps2: 1.0}
