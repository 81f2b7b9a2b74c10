vessel: demo-boat
log: {level: info, stats_interval_s: 5}
queue: {reorder_window_ms: 100, capacity: 65536}
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport: {type: replay, file: gps_main.nmea, speed: 20, chunk_bytes: 160}
    mounting: {lever_arm_m: [0.0, 0.0, -1.2]}
  - name: imu
    plugin: microstrain_gx2
    transport: {type: replay, file: imu.sfcap, speed: 20}
    mounting: {lever_arm_m: [0.0, 0.0, 0.0], rpy_deg: [0, 0, 0]}
    params: {command: 0xCB}
  - name: compass
    plugin: nmea_compass
    transport: {type: replay, file: compass.sfcap, speed: 20}
    params:
      declination_deg: 2.5
      sigma_heading_deg: 0.55
      latency_ms: 20
      deviation_table: [[0, 0.83], [30, 1.41], [60, 1.32], [90, 1.20], [120, 1.34], [150, 1.39],
                        [180, 0.77], [210, -0.57], [240, -2.04], [270, -2.79], [300, -2.22],
                        [330, -0.63]]
  - name: sonde
    plugin: ysi_sonde
    transport: {type: replay, file: sonde.sfcap, speed: 20}
    mounting: {lever_arm_m: [0.5, 0.0, 0.6]}
    params:
      latency_ms: 100
      lag_s: {do_saturation: 8, do_concentration: 8}
filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps_main, compass]
    params:
      imu_noise: {gyro_noise_rps_rthz: 1.0e-3, accel_noise_mps2_rthz: 4.0e-3}
      heading_source: compass
  - name: kf
    plugin: linear_kf
    inputs: [gps_main, imu, compass]
    params: {accel_noise_mps2: 0.1, heading: {enabled: true}}
outputs:
  dds:
    - name: boat
      domain: 42
      interfaces: [127.0.0.1]
      peers: [127.0.0.1]
      topics:
        - {type: state, reliability: reliable, history_depth: 100}
        - {type: water_quality}
        - {type: gnss_fix, sensor: gps_main}
        - {type: ros2_odom, filter: ekf, rate_hz: 50}
        - {type: ros2_fix, sensor: gps_main}
        - {type: ros2_imu, sensor: imu, filter: ekf}
        - {type: diagnostics}
  files:
    - {type: csv, path: out/state.csv}
  survey:
    filter: ekf
    geopackage: out/survey.gpkg
    overwrite: true
    geojson: out/survey.geojson
    csv: out/samples.csv
  truth: {file: truth.csv}
