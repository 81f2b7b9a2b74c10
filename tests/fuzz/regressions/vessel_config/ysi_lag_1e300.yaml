vessel: sdi12-boat
log: {level: debug}
queue: {reorder_window_ms: 250, capacity: 1024}
sensors:
  - name: imu
    plugin: microstrain_gx2
    transport: {type: tcp, host: 127.0.0.1, port: 4001}
    mounting: {lever_arm_m: [0.2, 0.0, -0.3], rpy_deg: [0, 0, 90]}
    params: {command: "0xCE", send_commands: false, latency_ms: 3.7, declination_deg: -4}
  - name: sonde
    plugin: ysi_sonde
    transport: {type: replay, file: sonde.sfcap, speed: 0, chunk_bytes: 64}
    params:
      format: sdi12
      address: "1"
      columns: [{name: Temp, unit: C}, {name: SpCond, unit: mS/cm}, {name: DO, unit: mg/L}]
      lag_s: {do_concentration: 1e300}
  - name: sonde2
    plugin: ysi_sonde
    transport: {type: serial, device: /dev/ttyUSB3, baud: 9600}
    params:
      columns: [{name: Date, unit: d/m/y}, {name: Time, unit: "hh:mm:ss"}, {name: Temp, unit: F}]
      time_source: sonde
      utc_offset_h: -5
  - name: remote_gps
    transport: {type: dds, link: boat, topic: seafuse/other/gnss_fix, kind: gnss_fix, sensor: gps}
filters:
  - {name: kf, plugin: linear_kf, inputs: [remote_gps, imu]}
outputs:
  dds:
    - name: boat
      domain: 7
      topics: [{type: state}, {type: ros2_odom, origin: {lat_deg: 46.5, lon_deg: 6.6}}]
