vessel: fleet_1
sensors:
  - name: gps
    plugin: topcon_gps
    transport: {type: replay, file: gps_main.nmea}
    params: {uere_m: {gps: 3.0}, velocity_from: VTG, require_checksum: false}
filters:
  - {name: ekf, plugin: gps_ins_ekf, inputs: [gps]}
outputs:
  dds:
    - name: shore
      profile: shore
      discovery_servers: [{address: 127.0.0.1, port: 11811, id: 3}]
      profiles_file: profiles.xml
      participant_profile: vessel
      security:
        identity_ca: truth.csv
        certificate: truth.csv
        private_key: truth.csv
        permissions_ca: truth.csv
        governance: truth.csv
        permissions: truth.csv
      topics:
        - {type: diagnostics, period_s: 5, stale_after_s: 10}
        - {type: ros2_fix, sensor: gps, frame_id: gps}
  truth: {file: truth.csv}
