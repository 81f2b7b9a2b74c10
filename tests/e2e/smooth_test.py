#!/usr/bin/env python3
"""`seafuse smooth` end to end (issue 14, part 4): a simulated survey with a
60 s GPS outage is run as a vessel would run it (GPS, GX2, compass, sonde; the
survey GeoPackage written), then smoothed. Checks that every water-quality
sample gets a second placement beside its real-time one, that the smoothed
placements are closer to where the probe truly was (the simulator's
sonde_truth.csv) overall and in the middle of the outage, that the smoothed
track replaces itself when smoothed again, that a record kept during the run
gives the same smoothed states as a replay, and that a live sensor without a
record is refused with its name.

usage: smooth_test.py SEAFUSE
"""
import csv
import math
import os
import sqlite3
import subprocess
import sys
import tempfile

SEAFUSE = sys.argv[1]
OUTAGE_START_S, OUTAGE_S = 150, 60
failures = []


def check(what, ok, detail):
    print(f'  {what}: {detail}' + ('' if ok else '   <-- FAILED'))
    if not ok:
        failures.append(what)


def run(*args, ok=True):
    r = subprocess.run([SEAFUSE, *args], capture_output=True, text=True)
    if ok and r.returncode != 0:
        sys.exit(f'seafuse {" ".join(args)} exited {r.returncode}:\n{r.stderr[-3000:]}')
    return r


VESSEL = '''vessel: smooth-boat
log: {{level: warn}}
sensors:
  - {{name: gps, plugin: topcon_gps, transport: {{type: replay, file: sim/gps_main.nmea}},
     mounting: {{lever_arm_m: [0, 0, -1.2]}}}}
  - {{name: imu, plugin: microstrain_gx2, transport: {{type: replay, file: sim/imu.sfcap}}, params: {{command: 0xCB}}}}
  - {{name: compass, plugin: nmea_compass, transport: {{type: replay, file: sim/compass.sfcap}},
     params: {{declination_deg: 2.5, latency_ms: 20}}}}
  - {{name: sonde, plugin: ysi_sonde, transport: {{type: {sonde_transport}}},
     mounting: {{lever_arm_m: [0.5, 0.0, 0.6]}}, params: {{latency_ms: 100}}}}
  - {{name: sounder, plugin: nmea_depth, transport: {{type: replay, file: sim/sounder.sfcap}},
     mounting: {{lever_arm_m: [-1.0, 0.0, 0.5]}}, params: {{latency_ms: 50, sigma_m: 0.03, sigma_fraction: 0.002}}}}
filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps, compass]
    params: {{heading_source: compass{record}}}
outputs:
  survey: {{filter: ekf, geopackage: out/survey.gpkg, overwrite: true}}
'''


def write_vessel(tmp, name, record='', sonde='replay, file: sim/sonde.sfcap'):
    path = os.path.join(tmp, name)
    with open(path, 'w') as f:
        f.write(VESSEL.format(sonde_transport=sonde,
                              record=f', smoothing: {{record: {record}}}' if record else ''))
    return path


def truth_positions(tmp):
    truth = {}
    with open(os.path.join(tmp, 'sim/sonde_truth.csv')) as f:
        for row in csv.DictReader(f):
            truth[round(float(row['t_s']))] = (float(row['probe_lat_deg']), float(row['probe_lon_deg']))
    return truth


def placement_errors(db, truth, start_s):
    """Horizontal error of each sample's real-time and smoothed placement, by time from the start."""
    out = []
    con = sqlite3.connect(db)
    for t_ns, lat, lon, slat, slon, sh95 in con.execute(
            'select t_ns, lat_deg, lon_deg, smoothed_lat_deg, smoothed_lon_deg, smoothed_h95_m from samples '
            'where lat_deg is not null and smoothed_lat_deg is not null'):
        t = t_ns / 1e9
        if round(t) not in truth or abs(t - round(t)) > 0.05:
            continue
        tlat, tlon = truth[round(t)]
        m_lat, m_lon = 111132.0, 111132.0 * math.cos(math.radians(tlat))
        dist = lambda a, b: math.hypot((a - tlat) * m_lat, (b - tlon) * m_lon)
        out.append((t - start_s, dist(lat, lon), dist(slat, slon), sh95))
    con.close()
    return out


def sounding_errors(db, tmp):
    """Horizontal and vertical error of each sounding's real-time and smoothed bottom point."""
    truth = {}
    with open(os.path.join(tmp, 'sim/sounder_truth.csv')) as f:
        for row in csv.DictReader(f):
            truth[round(float(row['t_s']) * 10)] = (float(row['bottom_lat_deg']), float(row['bottom_lon_deg']),
                                                   float(row['bottom_h_m']))
    out = []
    con = sqlite3.connect(db)
    for t_ns, *placements in con.execute(
            'select t_ns, lat_deg, lon_deg, height_m, smoothed_lat_deg, smoothed_lon_deg, smoothed_height_m '
            'from soundings where lat_deg is not null and smoothed_lat_deg is not null'):
        k = round(t_ns / 1e8)
        if k not in truth or abs(t_ns / 1e8 - k) > 0.3:
            continue
        tlat, tlon, th = truth[k]
        m_lat, m_lon = 111132.0, 111132.0 * math.cos(math.radians(tlat))
        row = []
        for lat, lon, h in (placements[:3], placements[3:]):
            row += [math.hypot((lat - tlat) * m_lat, (lon - tlon) * m_lon), h - th]
        out.append(row)
    con.close()
    return out


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values))


def main():
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, 'out'))
        subprocess.run([SEAFUSE, 'sim', '-o', os.path.join(tmp, 'sim'), '--duration', '300', '--seed', '9',
                        '--gps-outage', str(OUTAGE_START_S), str(OUTAGE_S)], check=True, capture_output=True)
        record = os.path.join(tmp, 'out/live-record')
        vessel = write_vessel(tmp, 'boat.yaml', record=record)
        run('run', vessel)
        db = os.path.join(tmp, 'out/survey.gpkg')
        con = sqlite3.connect(db)
        before = con.execute('select count(*), sum(lat_deg), sum(lon_deg) from samples').fetchone()
        con.close()

        smoothed = run('smooth', write_vessel(tmp, 'replay.yaml'), '-o', os.path.join(tmp, 'out/replay'))
        print(smoothed.stdout, end='')
        con = sqlite3.connect(db)
        rows, placed, realtime_kept = con.execute(
            'select count(*), count(smoothed_filter), sum(lat_deg) = ? and sum(lon_deg) = ? from samples',
            before[1:]).fetchone()
        check('every sample placed again', placed == rows and rows == before[0], f'{placed} of {rows}')
        check('real-time placements kept', realtime_kept == 1, 'unchanged sums of lat_deg and lon_deg')
        filters = con.execute('select distinct smoothed_filter from samples').fetchall()
        check('placed by the smoothed filter', filters == [('ekf_smoothed',)], str(filters))
        tracks = con.execute('select count(*), min(filter) from track_smoothed').fetchone()
        con.close()
        check('smoothed track written', tracks[0] >= 1 and tracks[1] == 'ekf_smoothed', str(tracks))

        with open(os.path.join(tmp, 'sim/sonde_truth.csv')) as f:
            start_s = float(next(csv.DictReader(f))['t_s'])
        errors = placement_errors(db, truth_positions(tmp), start_s)
        rt, sm = rms([e[1] for e in errors]), rms([e[2] for e in errors])
        check('samples compared with the truth', len(errors) >= 250, f'{len(errors)}')
        check('smoothed placements closer to the truth overall', sm < rt, f'RMS {rt:.2f} m real time, {sm:.2f} m smoothed')
        inside = sum(1 for e in errors if e[2] <= e[3]) / len(errors)
        check('smoothed placements inside their stated 95 % circle', inside >= 0.9, f'{100 * inside:.1f} %')
        # One survey's outage is one draw of the dead reckoning's error: the
        # smoother's aims over many are the scenario tests' (smoother_scenarios_test).
        outage = [e for e in errors if OUTAGE_START_S <= e[0] < OUTAGE_START_S + OUTAGE_S]
        rt_out, sm_out = rms([e[1] for e in outage]), rms([e[2] for e in outage])
        check('smoothed placements closer to the truth in the outage', sm_out < rt_out,
              f'RMS {rt_out:.2f} m real time, {sm_out:.2f} m smoothed over {len(outage)} samples')

        con = sqlite3.connect(db)
        soundings, resounded = con.execute('select count(*), count(smoothed_filter) from soundings').fetchone()
        con.close()
        check('every sounding placed again', soundings > 500 and resounded == soundings, f'{resounded} of {soundings}')
        s = sounding_errors(db, tmp)
        h_rt, h_sm = rms([e[0] for e in s]), rms([e[2] for e in s])
        v_rt, v_sm = rms([e[1] for e in s]), rms([e[3] for e in s])
        check('smoothed bottom points closer to the truth', h_sm < h_rt and v_sm < v_rt,
              f'horizontal RMS {h_rt:.2f} → {h_sm:.2f} m, bottom height {v_rt:.2f} → {v_sm:.2f} m over {len(s)}')

        # Smoothed again: the track is replaced, not added to.
        run('smooth', write_vessel(tmp, 'replay.yaml'), '-o', os.path.join(tmp, 'out/replay'))
        con = sqlite3.connect(db)
        again = con.execute('select count(*) from track_smoothed').fetchone()[0]
        con.close()
        check('smoothing again replaces the smoothed track', again == tracks[0], f'{again} segments, were {tracks[0]}')

        # The record the filter kept during the run gives the replay's smoothed states.
        run('smooth', vessel, '--record', record, '-o', os.path.join(tmp, 'out/kept'))
        with open(os.path.join(tmp, 'out/replay/ekf_smoothed.csv')) as a, \
                open(os.path.join(tmp, 'out/kept/ekf_smoothed.csv')) as b:
            replay_rows, kept_rows = a.read().splitlines(), b.read().splitlines()
        check('a record kept during the run smooths as a replay does', replay_rows == kept_rows,
              f'{len(kept_rows) - 1} states, {len(replay_rows) - 1} from the replay')
        status = int(replay_rows[1].split(',')[17], 16)
        check('smoothed states carry the smoothed status bit', status & (1 << 9) != 0, hex(status))

        # A vessel whose sonde is live has no recording to replay.
        live = write_vessel(tmp, 'live.yaml', sonde='serial, device: /dev/null, baud: 9600')
        r = run('smooth', live, '-o', os.path.join(tmp, 'out/live'), ok=False)
        check('a live sensor without a record is refused, named', r.returncode != 0 and 'sonde' in r.stderr,
              r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f'exit {r.returncode}')
    if failures:
        sys.exit(f'smooth: failed: {", ".join(failures)}')


main()
