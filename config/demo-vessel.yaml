# The demo vessel: replays the synthetic survey that `scripts/demo` writes with
# `seafuse sim` (into build/demo-survey/) — a Topcon GPS (NMEA), a MicroStrain
# 3DM-GX2 IMU (binary frames), a digital compass (NMEA HDG), a YSI 6-series
# water-quality sonde (its RS-232 run output), an echo sounder (NMEA DPT, DBT,
# MTW) and a speed log (NMEA VBW, VHW) — through the GPS/INS extended Kalman filter and, side by side, the linear
# Kalman filter; places every water-quality sample and every sounding where and
# when it was taken, in a GeoPackage survey database; publishes states and samples on DDS (loopback only), and prints the
# filters' accuracy against the simulated truth. Every key is documented in
# config/example-vessel.yaml.
vessel: demo-boat

log: {level: info, stats_interval_s: 5}

queue: {reorder_window_ms: 100, capacity: 65536}

sensors:
  - name: gps_main
    plugin: topcon_gps
    # speed 20: the 10-minute survey plays in 30 s; 0 would play it as fast as possible.
    transport: {type: replay, file: ../build/demo-survey/gps_main.nmea, speed: 20, chunk_bytes: 160}
    mounting: {lever_arm_m: [0.0, 0.0, -1.2]}   # the antenna, 1.2 m above the reference point

  - name: imu
    plugin: microstrain_gx2
    # A timestamped capture: each chunk with the time it arrived, which dates the GX2 timer.
    transport: {type: replay, file: ../build/demo-survey/imu.sfcap, speed: 20}
    mounting: {lever_arm_m: [0.0, 0.0, 0.0], rpy_deg: [0, 0, 0]}
    params: {command: 0xCB}     # stream acceleration, angular rate and magnetic field

  - name: compass
    plugin: nmea_compass
    transport: {type: replay, file: ../build/demo-survey/compass.sfcap, speed: 20}
    params:
      declination_deg: 2.5      # Lake Geneva, 2026
      sigma_heading_deg: 0.55
      latency_ms: 20
      # From a compass swing: [heading as the compass reports it, correction to magnetic].
      deviation_table: [[0, 0.83], [30, 1.41], [60, 1.32], [90, 1.20], [120, 1.34], [150, 1.39],
                        [180, 0.77], [210, -0.57], [240, -2.04], [270, -2.79], [300, -2.22],
                        [330, -0.63]]

  - name: sonde
    plugin: ysi_sonde
    transport: {type: replay, file: ../build/demo-survey/sonde.sfcap, speed: 20}
    # The probe hangs 0.5 m forward of and 0.6 m below the reference point.
    mounting: {lever_arm_m: [0.5, 0.0, 0.6]}
    params:
      latency_ms: 100           # a line takes ~0.1 s at 9600 baud
      # The optical DO probe answers slowly: its readings describe the water ~8 s earlier.
      lag_s: {do_saturation: 8, do_concentration: 8}

  - name: sounder
    plugin: nmea_depth
    transport: {type: replay, file: ../build/demo-survey/sounder.sfcap, speed: 20}
    # The transducer, 1 m aft of and 0.5 m below the reference point (the waterline).
    mounting: {lever_arm_m: [-1.0, 0.0, 0.5]}
    params:
      latency_ms: 50
      sigma_m: 0.03             # one ping's noise, and 0.2 % of the depth for the sound speed
      sigma_fraction: 0.002

  - name: log
    plugin: nmea_speed_log
    transport: {type: replay, file: ../build/demo-survey/speed_log.sfcap, speed: 20}
    params: {latency_ms: 100, sigma_mps: 0.03, sigma_fraction: 0.0}

filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps_main, compass, log]   # the log: the current learnt, used in an outage
    params:
      imu_noise: {gyro_noise_rps_rthz: 1.0e-3, accel_noise_mps2_rthz: 4.0e-3}
      heading_source: compass

  - name: kf
    plugin: linear_kf
    inputs: [gps_main, imu, compass]   # position from GPS; heading from compass + gyro z
    params: {accel_noise_mps2: 0.1, heading: {enabled: true}}

outputs:
  dds:
    - name: boat              # one DDS participant per link
      domain: 42
      interfaces: [127.0.0.1] # loopback only: nothing leaves this machine
      peers: [127.0.0.1]
      topics:
        # Reliable and 30 000 deep, so that the demo's subscriber sees every state even
        # when the machine is busy: the replay at speed 20 writes ~2 000 states a
        # second, so this is 15 s of wall time (1 000 lost 4 % of them to a subscriber
        # starved by a parallel build; 10 000 lost 6 % once in a sanitizer build's CI,
        # 1 run in 6). The default for states is best effort, keep last 1.
        - {type: state, reliability: reliable, history_depth: 30000}
        - {type: water_quality}           # reliable, transient local: late joiners get the survey so far
        - {type: gnss_fix, sensor: gps_main}   # the receiver's raw fixes
        - {type: ros2_odom, filter: ekf, rate_hz: 50}   # ROS 2: rt/demo_boat/odom (ENU/FLU)
        - {type: ros2_fix, sensor: gps_main}            # ROS 2: rt/demo_boat/fix
        - {type: ros2_imu, sensor: imu, filter: ekf}    # ROS 2: rt/demo_boat/imu
        - {type: diagnostics}             # health of every sensor and filter, each second
  files:
    - {type: csv, path: ../build/demo-out/state.csv}
  survey:
    filter: ekf               # whose states place the samples and draw the track
    geopackage: ../build/demo-out/survey.gpkg
    overwrite: true           # the demo starts afresh each time (a real survey appends)
    geojson: ../build/demo-out/survey.geojson
    csv: ../build/demo-out/samples.csv
  truth: {file: ../build/demo-survey/truth.csv}
