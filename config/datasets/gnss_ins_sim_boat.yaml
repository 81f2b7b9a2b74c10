# Scores gps_ins_ekf and linear_kf on the survey boat simulated by an independent
# INS simulator (Aceinna gnss-ins-sim) in ../shared/data/: dev_survey_mems (1.5 m
# fixes), dev_survey_rtk (2 cm fixes) and dev_outage_90s (no GPS for 90 s):
#
#   seafuse evaluate config/datasets/gnss_ins_sim_boat.yaml --dataset DIR --gps-velocity-sigma 0.05 --imu-stamp start
#
# Every noise figure below is the simulator's error model as its README states
# it (gnss-ins-sim units converted), never fitted to the truth:
#   gyro ARW 0.4 °/√h                     → 0.4·(π/180)/60  = 1.164e-4 rad/s/√Hz
#   gyro bias Gauss–Markov 10 °/h, τ 300 s → σ·√(2/τ)        = 3.96e-6 rad/s²/√Hz
#   accel VRW 0.05 m/s/√h                 → 0.05/60         = 8.33e-4 m/s²/√Hz
#   accel bias Gauss–Markov 1e-3 m/s², τ 300 s → σ·√(2/τ)    = 8.16e-5 m/s³/√Hz
#   turn-on biases U(0.6, 1.2) × (0.1 °/s, 0.196 m/s²), random sign
#   no scale-factor errors; magnetometer white 0.15 µT per axis, no iron
#   GPS velocity 0.05 m/s per axis (gps.csv has no velocity σ column: hence
#   --gps-velocity-sigma 0.05); positions carry their own σ in gps.csv.
# gnss-ins-sim integrates forward: an imu.csv row at t holds over [t, t + 0.01 s)
# (README), where seafuse holds a sample over the interval ending at its time:
# hence --imu-stamp start. Read the other way, the IMU is 10 ms late and the
# filter turns overconfident (NEES in band 85 % instead of 96 %).
# The magnetometer (mag.csv, attributed to the IMU sensor) is the only heading
# source: there is no compass.
#
# The linear KF's white acceleration is the boat's (sim_motion_def.csv): its
# turns at 1.6 m/s and 12.3 °/s are 0.34 m/s² of centripetal acceleration;
# between two fixes 0.2 s apart that needs q = a²·Δt = 0.023 m²/s³ (0.15
# m/s²/√Hz); vertically the 0.12 m / 4.7 s and 0.05 m / 2.9 s heave peaks at
# 0.45 m/s²: q = 0.04 (0.2 m/s²/√Hz).
vessel: gnss-ins-sim-boat
sensors:
  - name: imu                 # imu.csv and mag.csv
    plugin: microstrain_gx2
    mounting: {rpy_deg: [0, 0, 0]}
  - name: gps                 # gps.csv: the antenna sits at the body origin
    plugin: topcon_gps
    mounting: {lever_arm_m: [0, 0, 0]}
filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps]
    params:
      heading_source: magnetometer
      imu_noise:
        gyro_noise_rps_rthz: 1.164e-4
        gyro_bias_walk_rps2_rthz: 3.96e-6
        accel_noise_mps2_rthz: 8.33e-4
        accel_bias_walk_mps3_rthz: 8.16e-5
      initial:
        sigma_gyro_bias_dps: 0.1      # turn-on bias up to 0.12 °/s
        sigma_accel_bias_mps2: 0.2    # turn-on bias up to 0.235 m/s²
        sigma_gyro_scale: 1.0e-4      # none simulated
        sigma_accel_scale: 1.0e-4
      magnetometer:                   # the field of these files (README: WMM-2015 at the start point)
        declination_deg: 21.548
        inclination_deg: -64.120
        strength_gauss: 0.54196
        sigma_gauss: 0.0015           # 0.15 µT
  - name: kf
    plugin: linear_kf
    inputs: [gps]
    params: {accel_noise_mps2: 0.15, vertical_accel_noise_mps2: 0.2}
