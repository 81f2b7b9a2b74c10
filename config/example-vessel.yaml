# A fully commented vessel file: every key seafuse reads, with its default.
# Copy it, delete what you do not need, and run `seafuse run boat.yaml`.
#
# Conventions used everywhere:
#   - navigation frame NED: x north, y east, z down;
#   - body frame FRD: x towards the bow, y to starboard, z down, origin at the
#     vessel's reference point (pick one and measure every lever arm from it);
#   - heights are above the WGS-84 ellipsoid unless a key says msl;
#   - times are UTC; units are in the key names (_m, _deg, _s, _ms, _mps2 …).
# Relative paths are relative to this file's folder.
# Any mistake (unknown key, wrong type, missing field) stops start-up with
# file:line:col and exit status 2, before any device is opened.

vessel: example-boat          # required; the key of every DDS sample (letters, digits, _ and -)

log:
  level: info                 # debug | info | warn | error
  stats_interval_s: 10        # per-sensor rate and error report every this many seconds

plugin_path: [plugins]        # extra folders searched for <plugin>.so before the built-in ones
                              # (also $SEAFUSE_PLUGIN_PATH, colon-separated)

queue:
  # How long a live measurement may wait for slower sensors so that all are
  # fused in time order. Must exceed the largest sensor latency (GPS fixes
  # typically arrive 50–150 ms after their time of validity); data older than
  # what was already fused is counted and dropped.
  reorder_window_ms: 100
  capacity: 65536             # most measurements held; beyond it live data is dropped and counted
  # Timestamps are checked as measurements arrive: one dated more than this after
  # it was received (a glitch, or a host clock not synchronised to UTC), or not
  # after the sensor's previous one of the same kind (a repeat, a step back), is
  # rejected and counted with its reason among the sensor's parse errors.
  max_time_ahead_s: 1.0

sensors:                      # required, at least one
  - name: gps_main            # required, unique; filters name their inputs by it
    plugin: topcon_gps        # required; any NMEA 0183 GPS (GGA, RMC, ZDA; any talker id)
    transport:                # required; one of the four forms below
      type: serial            # serial | udp | tcp | replay
      device: /dev/ttyUSB0    # serial: the device (a /dev/serial/by-id/… link survives replugging);
      baud: 9600              #   8N1, raw; reopened every 0.5 s while it is absent
      # type: udp             # udp: listen for datagrams
      # bind: 127.0.0.1       #   address to bind (default 127.0.0.1; 0.0.0.0 for every interface)
      # port: 10110           #   required
      # type: tcp             # tcp: connect to a server (a serial-to-Ethernet converter)
      # host: 192.168.1.50    #   required; reconnects with back-off from 0.25 s to 8 s
      # port: 4001            #   required
      # type: replay          # replay: a recorded capture
      # file: recordings/gps_main.nmea   # required
      # speed: 0              #   0 = as fast as possible; 1 = real time; 20 = twenty times faster
      # chunk_bytes: 4096     #   bytes handed to the plugin per read
    mounting:
      lever_arm_m: [0.0, 0.0, -1.2]   # sensor origin (GPS: antenna phase centre) in body FRD, m
      rpy_deg: [0, 0, 0]              # sensor frame rotation relative to body: roll, pitch, yaw
    params:                   # the plugin's own keys (each plugin checks them strictly)
      # topcon_gps (docs/nmea-gps.md): one fix per epoch from GNS, GGA, RMC or GLL of any
      # talker; the fix covariance comes from the epoch's GST, else HDOP × UERE per fix type:
      # horizontal σ per axis = HDOP · UERE / √2, vertical σ = vdop_over_hdop · HDOP · UERE.
      uere_m: {gps: 3.5, dgps: 0.7, pps: 3.5, rtk_fixed: 0.03, rtk_float: 0.35,
               dead_reckoning: 15.0, manual: 1.0, simulation: 1.0}
      vdop_over_hdop: 1.5     # GGA carries no VDOP
      default_hdop: 2.0       # assumed when a fix has no HDOP
      sigma_velocity_mps: 0.1 # 1σ per axis of the RMC speed/course velocity
      # geoid_separation_m: 49.5  # when the receiver leaves the geoid separation empty: this value;
      #                          #   without the key, the geoid model's at the fix (say which: GnssFix.geoid)
      geoid_model: /usr/share/proj/egm96_15.gtx  # EGM96 (Debian's proj-data); "" for none (then 0 m)
      accept_simulation: false  # a fix of quality 8 / mode S (a simulator) on a real boat is ignored
      require_checksum: true  # false accepts sentences without *hh
      velocity_from: auto     # auto (the first of RMC/VTG seen) | RMC | VTG | none
      velocity_latency_ms: 0  # how late the velocity is on the positions (seafuse calibrate timing)
      # A dual-antenna receiver's HDT (or THS) heading is the heading of its antenna
      # baseline: set mounting.rpy_deg's yaw to the baseline's angle from the bow. The
      # GPS/INS EKF fuses it as a heading (set heading_source to compass or auto).
      sigma_heading_deg: 0.2  # 1σ of HDT/THS: about 0.2° divided by the baseline in metres

  - name: imu
    plugin: microstrain_gx2   # MicroStrain 3DM-GX2 binary protocol (docs/microstrain-gx2.md)
    transport: {type: serial, device: /dev/ttyUSB1, baud: 115200}
    # The IMU's axes relative to the body (here: mounted with its x axis to starboard).
    mounting: {lever_arm_m: [0.2, 0.0, -0.3], rpy_deg: [0, 0, 90]}
    params:
      command: 0xCC           # the reply streamed in continuous mode: 0xC2 0xC8 0xCB 0xCC 0xCE 0xCF 0xD2
      send_commands: true     # send "start continuous" at start and "stop" at exit
      gravity_mps2: 9.80665   # g → m/s²
      declination_deg: 0.0    # added to the device's magnetic headings (0xCE, 0xCF, orientation)
      # latency_ms: 3.7       # default: the reply's transmission time at 115200 baud
      sigma_roll_pitch_deg: 0.5   # for the device's own Euler angles (0xCE, 0xCF)
      sigma_heading_deg: 2.0

  - name: compass
    plugin: nmea_compass      # HDG/HDT/HDM/XDR, Honeywell $PTNTHPR, OceanServer OS5000 (docs/compass.md)
    transport: {type: serial, device: /dev/ttyUSB2, baud: 19200}
    params:
      heading_from: auto      # auto | HDG | HDT | HDM | PTNTHPR | OS5000: one sentence type per epoch
      declination_deg: 2.5    # magnetic → true, east positive (else HDG's variation field, else 0)
      # From a compass swing: [heading as the compass reports it, correction to magnetic], degrees.
      deviation_table: [[0, 0.8], [90, 1.2], [180, 0.8], [270, -2.8]]
      sigma_heading_deg: 1.0
      sigma_roll_pitch_deg: 1.0
      latency_ms: 20          # time of validity = receive time − latency
      require_checksum: true

  - name: sonde
    plugin: ysi_sonde         # YSI 6-series RS-232 run output, an EXO over SDI-12, or EcoWatch/KorEXO files (docs/ysi-sonde.md)
    transport: {type: serial, device: /dev/ttyUSB3, baud: 9600}
    mounting: {lever_arm_m: [0.5, 0.0, 0.6]}   # the probe, 0.6 m below the reference point
    params:
      format: six_series      # six_series | sdi12 (then also address: "0" and columns)
      # columns: [{name: Date, unit: y/m/d}, {name: Time, unit: "hh:mm:ss"}, {name: Temp, unit: C}]
      #                       # the column set when the sonde sends no header (required for sdi12)
      date_order: auto        # auto | y/m/d | m/d/y | d/m/y
      time_source: receive    # receive (host clock − latency) | sonde (its own clock, + utc_offset_h)
      latency_ms: 100         # a line takes ~0.1 s at 9600 baud
      lag_s: {do_concentration: 8, do_saturation: 8}   # response lag per parameter: its time moves back

  - name: sounder
    plugin: nmea_depth        # a single-beam echo sounder's NMEA output: DPT, DBT, DBS, MTW (docs/nmea-depth.md)
    transport: {type: serial, device: /dev/ttyUSB4, baud: 4800}
    mounting: {lever_arm_m: [-1.0, 0.0, 0.5]}  # the transducer; soundings are placed where its beam meets the bottom
    params:
      source: auto            # auto (DPT, else DBT, else DBS) | DPT | DBT | DBS: the one sentence that makes soundings
      draft_m: 0.5            # the transducer below the waterline; unset: from DPT's offset or DBS − DBT
      sigma_m: 0.05           # 1σ of a sounding: √(sigma_m² + (sigma_fraction · depth)²)
      sigma_fraction: 0.005   # the sound-speed part (0.5 %: 7.5 m/s in 1500)
      min_depth_m: 0.3        # shallower is no sounding (blanking distance, lost bottom sent as 0)
      latency_ms: 0
      require_checksum: true

  - name: log
    plugin: nmea_speed_log    # a speed log's speed through the water: VBW, VHW (docs/nmea-speed-log.md)
    transport: {type: serial, device: /dev/ttyUSB5, baud: 4800}
    params:
      source: auto            # auto (VBW, else VHW) | VBW | VHW: the one sentence that makes measurements
      calibration_factor: 1.0 # multiplies every speed (from runs over a measured distance)
      sigma_mps: 0.05         # 1σ of each component: √(sigma_mps² + (sigma_fraction · speed)²)
      sigma_fraction: 0.02
      latency_ms: 0
      require_checksum: true

filters:                      # optional
  - name: ekf
    plugin: gps_ins_ekf       # the 21-error-state GPS/INS EKF of the source document (docs/gps_ins_ekf.md)
    inputs: [imu, gps_main, compass, log]   # the first IMU listed drives the filter; a speed log aids outages
    params:
      imu_noise:              # spectral densities of the IMU's errors (from its data sheet or an Allan variance)
        gyro_noise_rps_rthz: 1.0e-3       # angle random walk
        gyro_bias_walk_rps2_rthz: 1.0e-5
        accel_noise_mps2_rthz: 4.0e-3     # velocity random walk
        accel_bias_walk_mps3_rthz: 1.0e-4
      alignment_s: 5.0        # roll and pitch from the specific force averaged this long
      covariance_interval_s: 0.04  # covariance propagated per 40 ms of IMU, the mean every sample (0: every sample)
      initial:                # uncertainty at alignment
        sigma_roll_pitch_deg: 2.0
        sigma_velocity_mps: 1.0
        sigma_gyro_bias_dps: 0.3
        sigma_accel_bias_mps2: 0.1
        sigma_gyro_scale: 0.01
        sigma_accel_scale: 0.005
      heading_source: auto    # auto (compass, else magnetometer, else GPS course) | compass | magnetometer | gps_course
      gps_course_min_speed_mps: 1.0
      sigma_gps_course_deg: 5.0
      gates: {gps_position: 0.9999, gps_velocity: 0.9999, heading: 0.9999, magnetometer: 0.9999,
              vessel_constraints: 0.9999}  # 0: no gate
      # Gating and recovery (docs/gps_ins_ekf.md): a filter must never lock itself out.
      noise_floor:            # a stated σ below these is raised to them: the model's own resolution
        gps_position_m: 0.03  #   (a taped lever arm, white noise for RTK errors correlated over seconds)
        gps_velocity_mps: 0.02
        heading_deg: 0.1
        magnetometer_gauss: 0.001
      noise_adaptation:       # each sensor's stated noise scaled by what its accepted innovations show
        window: 50            #   accepted tests averaged
        max_scale: 100        #   at most this factor on the variance (σ × 10); 1 turns it off
      gps_inflate_after_s: 1.0      # fixes rejected this long, within the glitch radius: the position
      gps_glitch_radius_m: 5.0      #   covariance grows by the innovation (beyond it: a jump, rejected)
      gps_velocity_glitch_mps: 1.0  #   the same for velocities
      gps_reset_after_s: 10.0       # every fix rejected this long: position and velocity restart from GPS
      gps_lost_nis_ratio: 4.0       # accepted fixes averaging more NIS per dof than this: restart too (0: never)
      dead_reckoning_after_s: 2.0   # states say "dead reckoning" after this long without a fix
      water_speed:                  # a speed log among the inputs (docs/gps_ins_ekf.md, "Speed through the water")
        after_gps_s: 2.0            # fused once no fix was accepted this long; before, it teaches the current
        current_time_constant_s: 120  # the current's mean remembers this long
        current_drift_mps_per_sqrt_s: 0.002   # how fast the current may change unseen (≈ 0.05 m/s in 10 min)
      vessel_constraints:           # what a boat is, for the dead reckoning (docs/gps_ins_ekf.md, "Vessel constraints")
        enabled: true               # false for anything but a surface vessel (a walk, a car, an ROV)
        apply: outage               # outage: only while dead reckoning | always
        rate_hz: 1                  # pseudo-measurements per second
        heave_m: 0.3                # 1σ of the height about the water's level (learnt while fixes come)
        heave_rate_mps: 0.2         # 1σ of the vertical velocity about zero
        leeway_mps: 0.1             # 1σ of the velocity across the bow through the water
        current_prior_mps: 0.3      # 1σ of the current before fixes have shown it (learnt across the bow)
        water_level_time_constant_s: 60  # the level's mean remembers this long (tide, squat)
      # magnetometer: {declination_deg: 2.5, inclination_deg: 63.0, strength_gauss: 0.47,
      #                sigma_gauss: 0.01, rate_hz: 5}  # the field of any input's samples (the GX2's,
      #                                                #   a magnetometer of its own) as a measurement
      innovation_window: 20   # measurements per sensor in the fault monitor's window
      # smoothing:                # keep the forward pass for `seafuse smooth --record` (docs/smoothing.md):
      #   record: ../survey/ekf-record   # base path: <record>.epochs and <record>.samples (~6 MB a minute at
      #                                  #   5 Hz fixes, 10 Hz headings, 100 Hz IMU)
      #   max_epoch_interval_s: 1        # an epoch without update at least this often (the smoother
      #                                  #   interpolates its corrections between epochs)
      #   sample_interval_s: 0           # the states smoothed: at most this often (0: every IMU sample)

  - name: kf                  # required, unique
    plugin: linear_kf         # required; constant-velocity Kalman filter on GPS
    inputs: [gps_main, imu, compass]  # required; the sensors it fuses
    params:
      accel_noise_mps2: 0.1   # white horizontal acceleration, m/s²/√Hz: how much the boat
                              #   manoeuvres (0.05 straight survey lines … 0.5 harbour work)
      vertical_accel_noise_mps2: 0.02
      initial_velocity_sigma_mps: 2.0
      # origin: {lat_deg: 46.49, lon_deg: 6.62, height_m: 421.5}  # tangent plane; default: first fix
      gates: {gps_position: 0.9999, gps_velocity: 0.9999, heading: 0.9999}  # innovation gates (chi-square); 0: none
      gps_reset_after_s: 10.0 # every fix rejected this long: restart from GPS (a bad gate cannot lock out)
      use_velocity: true      # fuse RMC/VTG velocity too
      dead_reckoning_after_s: 5.0      # states say "dead reckoning" after this long without a fix
      heading:                # optional: heading and gyro z bias from the compass and a gyro
        enabled: true
        gyro_noise_rps_rthz: 1.0e-3
        gyro_bias_walk_rps2_rthz: 1.0e-5
        initial_gyro_bias_sigma_dps: 0.57
        yaw_rate_noise_rps_rthz: 0.1   # without a gyro: how fast the heading may wander

outputs:                      # optional
  dds:                        # DDS publishing: a list of links, one DDS participant each
    - name: boat              # unique; a dds sensor transport names its link
      profile: boat           # boat | shore: the defaults below (shore: no shared memory,
                              #   16000 bytes/s cap, states at 1 Hz; peers or discovery_servers required)
      domain: 0               # 0..232
      interfaces: [127.0.0.1] # addresses of the interfaces to use; [] = every interface
      peers: [127.0.0.1]      # unicast discovery peers; [] = multicast discovery
      peer_participants: 16   # participants per peer host that unicast discovery reaches (shore: 4)
      shared_memory: true     # also use shared memory between processes on this computer
      max_bytes_per_s: 0      # cap on what all of this link's writers send; 0 = none
      # discovery_servers:    # fleet mode: discover through Fast DDS discovery servers instead
      #   - {address: 192.168.1.10, port: 11811, id: 0}   # `fastdds discovery -i 0 -l 192.168.1.10 -p 11811`
      # security:             # DDS-Security: authentication, access control, encryption
      #   identity_ca: pki/ca.pem            # CA that signed every participant's certificate
      #   certificate: pki/boat.pem          # this participant's identity
      #   private_key: pki/boat.key          # its key (PEM, unencrypted)
      #   permissions_ca: pki/ca.pem         # CA that signed the two documents below
      #   governance: pki/governance.p7s     # S/MIME signed (openssl smime -sign -text)
      #   permissions: pki/permissions.p7s   # grants this certificate's subject its topics
      # profiles_file: dds/profiles.xml          # a Fast DDS XML file for anything else,
      # participant_profile: vessel              #   and the participant profile to take from it
      topics:                 # required. Each: type (below), name (default seafuse/<vessel>/<type>,
                              #   ROS 2: rt/<vessel>/odom|fix|imu), rate_hz (0 = every sample),
                              #   reliability best_effort|reliable, durability volatile|transient_local,
                              #   history_depth, deadline_ms, lifespan_ms (0 = none)
        - type: state         # sf::msg::FusedState (idl/FusedState.idl), keyed by vessel and filter
          name: seafuse/example_boat/state
          filter: ekf         # optional: one filter only (default: every filter)
          rate_hz: 50         # decimated by data time
          reliability: best_effort   # default for states: best effort, volatile, keep last 1
          history_depth: 1
          deadline_ms: 100    # promise a state at least every 100 ms
        - type: water_quality # sf::msg::WaterQualitySample, georeferenced (needs outputs.survey);
                              #   default reliable, transient local, keep last 100000: a late subscriber gets the survey so far
          name: seafuse/example_boat/water_quality
        - {type: gnss_fix, sensor: gps_main}    # raw measurements (idl/Measurements.idl): gnss_fix,
        - {type: gnss_velocity}                 #   gnss_velocity, imu, attitude, depth, water_speed,
        - {type: depth, sensor: sounder}        #   water_current, quantity (keyed by sensor and name; the
        - {type: water_speed}                   #   others keyless: one instance per topic),
        - {type: imu, sensor: imu, rate_hz: 10} #   from one sensor or every sensor of the kind
        - {type: attitude, sensor: compass}
        - type: ros2_odom     # ROS 2 nav_msgs/Odometry on rt/<vessel>/odom, ENU world / FLU body
          filter: ekf
          frame_id: map       # the world frame (default map); child_frame_id default base_link
          child_frame_id: base_link
          origin: {lat_deg: 46.49, lon_deg: 6.62, height_m: 372}   # ENU origin; default: the first position
        - {type: ros2_fix, sensor: gps_main, frame_id: gps}   # sensor_msgs/NavSatFix (or filter: ekf for fused)
        - {type: ros2_imu, sensor: imu, filter: ekf, frame_id: imu}  # sensor_msgs/Imu; orientation from the filter
        - type: diagnostics   # sf::msg::SensorDiagnostics on <name>/sensors, FilterDiagnostics on <name>/filters
          period_s: 1         #   (idl/Diagnostics.idl); reliable, transient local, keep last 1 per sensor/filter
          stale_after_s: 2    # a sensor silent this long is "stale"
    - name: shore             # a second participant for the radio link to the shore station
      profile: shore          # no shared memory, 16000 bytes/s, states at 1 Hz, diagnostics every 5 s
      domain: 1
      interfaces: [127.0.0.1] # on a boat: the radio modem's address
      peers: [127.0.0.1]      # on a boat: the shore station's address
      topics:
        - {type: state, name: seafuse/example_boat/shore/state, filter: ekf}   # 1 Hz (the shore default)
        - {type: water_quality, name: seafuse/example_boat/shore/water_quality}
        # What the shore's `seafuse collect` (config/example-shore.yaml) writes into the fleet database
        # with the two above: georeferenced soundings (as water_quality: reliable, transient local) and
        # the health of every sensor, filter and output (every 5 s on a shore link).
        - {type: soundings, name: seafuse/example_boat/shore/soundings}
        - {type: diagnostics, name: seafuse/example_boat/shore/diagnostics}
  files:
    - {type: csv, path: out/state.csv}                                 # fused states, one row each
    - {type: jsonl, content: states, path: out/state.jsonl}            # the same as JSON lines
    # One filter's states, at most 10 a second of data time: the track `seafuse
    # import-sonde` places a sonde's own log on (docs/ysi-sonde.md), about 90 MB an hour.
    - {type: jsonl, content: states, filter: ekf, rate_hz: 10, path: out/ekf_states.jsonl}
    - {type: jsonl, content: measurements, path: out/measurements.jsonl}  # every raw measurement, in fusion order
  survey:                     # water-quality samples, soundings and quantities placed where and when they were taken
    filter: ekf               # whose states place them (interpolated between states) and draw the track
    max_wait_s: 5             # a sample waits this long (data time) for a state after it, else is extrapolated
    history_s: 30             # states kept for lagged samples (≥ the longest lag_s)
    geopackage: out/survey.gpkg    # opens in QGIS: layers "samples", "soundings", "quantities" and "track"
    overwrite: false          # false: append to an existing survey (a restart mid-survey loses nothing)
    geojson: out/survey.geojson    # exports written at exit
    csv: out/samples.csv
    track_rate_hz: 1
    # While the file cannot be written (a full disk), records wait in memory and
    # are written once it can; beyond this many the oldest are given up and
    # counted (diagnostics' outputs topic, the log). ~28 h of a 1 Hz sonde.
    hold_records: 100000
  # truth: {file: sim/truth.csv}  # a simulator's true trajectory: prints RMS errors at exit
