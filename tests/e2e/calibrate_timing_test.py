#!/usr/bin/env python3
"""`seafuse calibrate timing` on a vessel's own recordings (issue 14, part 2):
an hour of simulated survey with an RTK-grade receiver and offsets injected
(IMU −250 ms, GPS velocity +130 ms, compass +80 ms) is read back through the
vessel's sensor plugins, from its NMEA and .sfcap replays, and every offset
must come back within ±10 ms with a 1σ under 10 ms. A vessel with a live
sensor is refused, the sensor named.

usage: calibrate_timing_test.py SEAFUSE
"""
import os
import re
import subprocess
import sys
import tempfile

SEAFUSE = sys.argv[1]
INJECTED = {'GPS velocity': 130.0, 'IMU': -250.0, 'compass': 80.0}
DEVIATION = ('[[0, 0.83], [30, 1.41], [60, 1.32], [90, 1.20], [120, 1.34], [150, 1.39], [180, 0.77], '
             '[210, -0.57], [240, -2.04], [270, -2.79], [300, -2.22], [330, -0.63]]')


def vessel(tmp, gps_transport):
    path = os.path.join(tmp, 'boat.yaml')
    with open(path, 'w') as f:
        f.write(f'''vessel: timing-boat
sensors:
  - {{name: gps_main, plugin: topcon_gps, transport: {gps_transport}, mounting: {{lever_arm_m: [0, 0, -1.2]}}}}
  - {{name: imu, plugin: microstrain_gx2, transport: {{type: replay, file: sim/imu.sfcap}}, params: {{command: 0xCB}}}}
  - {{name: compass, plugin: nmea_compass, transport: {{type: replay, file: sim/compass.sfcap}},
     params: {{declination_deg: 2.5, latency_ms: 20, deviation_table: {DEVIATION}}}}}
filters:
  - {{name: ekf, plugin: gps_ins_ekf, inputs: [imu, gps_main, compass], params: {{heading_source: compass}}}}
''')
    return path


failures = []
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([SEAFUSE, 'sim', '-o', os.path.join(tmp, 'sim'), '--seed', '11', '--duration', '3600',
                    '--gps-uere', '0.03', '--gps-velocity-sigma', '0.02', '--imu-time-offset-ms', '-250',
                    '--gps-velocity-lag-ms', '130', '--compass-lag-ms', '80'], check=True, capture_output=True)
    run = subprocess.run([SEAFUSE, 'calibrate', 'timing', vessel(tmp, '{type: replay, file: sim/gps_main.nmea}')],
                         capture_output=True, text=True)
    print(run.stdout, end='')
    if run.returncode != 0:
        sys.exit(f'calibrate timing exited {run.returncode}:\n{run.stderr[-2000:]}')
    for name, injected in INJECTED.items():
        m = re.search(rf'^\s+{name}\s+([+-][0-9.]+) ms ±\s+([0-9.]+) ms', run.stdout, re.M)
        if not m:
            failures.append(f'{name}: no estimate')
            continue
        found, sigma = float(m.group(1)), float(m.group(2))
        ok = abs(found - injected) <= 10 and sigma < 10
        print(f'  {name}: {found:+.1f} ± {sigma:.1f} ms, injected {injected:+.0f} ms' + ('' if ok else '  <-- FAILED'))
        if not ok:
            failures.append(name)
    live = subprocess.run([SEAFUSE, 'calibrate', 'timing',
                           vessel(tmp, '{type: serial, device: /dev/null, baud: 4800}')], capture_output=True, text=True)
    refused = live.returncode != 0 and 'gps_main is live' in live.stderr
    print('  a live sensor refused, named: ' + (live.stderr.strip().splitlines() or ['(nothing)'])[-1])
    if not refused:
        failures.append('live sensor')
if failures:
    sys.exit('calibrate timing on recordings: ' + ', '.join(failures))
