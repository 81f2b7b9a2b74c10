vessel: example-boat
log:
  level: info
  stats_interval_s: 10
plugin_path: [plugins]
queue:
  reorder_window_ms: 100
  capacity: 65536
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport:
      type: serial
      device: /dev/ttyUSB0
      baud: 9600
    mounting:
      lever_arm_m: [0.0, 0.0, -1.2]
      rpy_deg: [0, 0, 0]
    params:
      uere_m: {gps: 3.5, dgps: 0.7, pps: 3.5, rtk_fixed: 0.03, rtk_float: 0.35,
               dead_reckoning: 15.0, manual: 1.0, simulation: 1.0}
      vdop_over_hdop: 1.5
      default_hdop: 2.0
      sigma_velocity_mps: 0.1
      geoid_separation_m: 0.0
      require_checksum: true
      velocity_from: auto
  - name: imu
    plugin: microstrain_gx2
    transport: {type: serial, device: /dev/ttyUSB1, baud: 115200}
    mounting: {lever_arm_m: [0.2, 0.0, -0.3], rpy_deg: [0, 0, 90]}
    params:
      command: 0xCC
      send_commands: true
      gravity_mps2: 9.80665
      declination_deg: 0.0
      sigma_roll_pitch_deg: 0.5
      sigma_heading_deg: 2.0
  - name: compass
    plugin: nmea_compass
    transport: {type: serial, device: /dev/ttyUSB2, baud: 19200}
    params:
      heading_from: auto
      declination_deg: 2.5
      deviation_table: [[0, 0.8], [90, 1.2], [180, 0.8], [270, -2.8]]
      sigma_heading_deg: 1.0
      sigma_roll_pitch_deg: 1.0
      latency_ms: 20
      require_checksum: true
  - name: sonde
    plugin: ysi_sonde
    transport: {type: serial, device: /dev/ttyUSB3, baud: 9600}
    mounting: {lever_arm_m: [0.5, 0.0, 0.6]}
    params:
      format: six_series
      date_order: auto
      time_source: receive
      latency_ms: 100
      lag_s: {do_concentration: 8, do_saturation: 8}
filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps_main, compass]
    params:
      imu_noise:
        gyro_noise_rps_rthz: 1.0e-3
        gyro_bias_walk_rps2_rthz: 1.0e-5
        accel_noise_mps2_rthz: 4.0e-3
        accel_bias_walk_mps3_rthz: 1.0e-4
      alignment_s: 5.0
      initial:
        sigma_roll_pitch_deg: 2.0
        sigma_velocity_mps: 1.0
        sigma_gyro_bias_dps: 0.3
        sigma_accel_bias_mps2: 0.1
        sigma_gyro_scale: 0.01
        sigma_accel_scale: 0.005
      heading_source: auto
      gps_course_min_speed_mps: 1.0
      sigma_gps_course_deg: 5.0
      gates: {gps_position: 0.9999, gps_velocity: 0.9999, heading: 0.9999, magnetometer: 0.9999}
      gps_reset_after_s: 10.0
      dead_reckoning_after_s: 2.0
      innovation_window: 20
  - name: kf
    plugin: linear_kf
    inputs: [gps_main, imu, compass]
    params:
      accel_noise_mps2: 0.1
      vertical_accel_noise_mps2: 0.02
      initial_velocity_sigma_mps: 2.0
      gates: {gps_position: 0.9999, gps_velocity: 0.9999, heading: 0.9999}
      gps_reset_after_s: 10.0
      use_velocity: true
      dead_reckoning_after_s: 5.0
      heading:
        enabled: true
        gyro_noise_rps_rthz: 1.0e-3
        gyro_bias_walk_rps2_rthz: 1.0e-5
        initial_gyro_bias_sigma_dps: 0.57
        yaw_rate_noise_rps_rthz: 0.1
outputs:
  dds:
    - name: boat
      profile: boat
      domain: 0
      interfaces: [127.0.0.1]
      peers: [127.0.0.1]
      peer_participants: 16
      shared_memory: true
      max_bytes_per_s: 0
      topics:
        - type: state
          name: seafuse/example_boat/state
          filter: ekf
          rate_hz: 50
          reliability: best_effort
          history_depth: 1
          deadline_ms: 100
        - type: water_quality
          name: seafuse/example_boat/water_quality
        - {type: gnss_fix, sensor: gps_main}
        - {type: gnss_velocity}
        - {type: imu, sensor: imu, rate_hz: 10}
        - {type: attitude, sensor: compass}
        - type: ros2_odom
          filter: ekf
          frame_id: map
          child_frame_id: base_link
          origin: {lat_deg: 46.49, lon_deg: 6.62, height_m: 372}
        - {type: ros2_fix, sensor: gps_main, frame_id: gps}
        - {type: ros2_imu, sensor: imu, filter: ekf, frame_id: imu}
        - type: diagnostics
          period_s: 1
          stale_after_s: 2
    - name: shore
      profile: shore
      domain: 1
      interfaces: [127.0.0.1]
      peers: [127.0.0.1]
      topics:
        - {type: state, name: seafuse/example_boat/shore/state, filter: ekf}
        - {type: water_quality, name: seafuse/example_boat/shore/water_quality}
  files:
    - {type: csv, path: out/state.csv}
    - {type: jsonl, content: states, path: out/state.jsonl}
    - {type: jsonl, content: measurements, path: out/measurements.jsonl}
  survey:
    filter: ekf
    max_wait_s: 5
    history_s: 30
    geopackage: out/survey.gpkg
    overwrite: false
    geojson: out/survey.geojson
    csv: out/samples.csv
    track_rate_hz: 1
