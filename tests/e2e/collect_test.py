#!/usr/bin/env python3
"""`seafuse collect` end to end (issue 16): a throwaway PostgreSQL + PostGIS
server, two simulated vessels replaying their surveys and publishing on a
shore link (loopback only), and the collector writing the fleet database. In
the middle of the survey the collector is killed (SIGKILL) and restarted, the
database is stopped as in a crash and restarted, and — when the test may own a
network namespace (root) — the radio goes down (loopback down) for longer
than a DDS lease, so that the vessels' readers are lost and matched again.

Checks that the final tables hold exactly the union of the vessels'
GeoPackages: every sample and sounding once, with the same values, bit for
bit; that the history the vessels kept filled the gaps (the collector counted
duplicates, and reconnected to the database); that the track and the health
tables were filled, the geometry agrees with the coordinates and has its
spatial index; that loading the GeoPackages afterwards (--backfill) adds
nothing, and into an empty schema makes the same tables; and that `seafuse
report --database` draws the same survey as the GeoPackage.

usage: collect_test.py SEAFUSE
"""
import csv
import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from pg_cluster import PgCluster  # noqa: E402

SEAFUSE = os.path.abspath(sys.argv[1])
VESSELS = ['boat-a', 'boat-b']
SPEED = 10           # replay speed: the 600 s surveys take 60 s
SURVEY_S = 600
DOMAIN = 57
failures = []


def own_network_namespace():
    """As root, run the whole test in a network namespace holding only its own
    loopback, so that the radio can be cut without touching the machine's."""
    if os.geteuid() != 0 or os.environ.get('SF_COLLECT_NETNS'):
        return
    env = dict(os.environ, SF_COLLECT_NETNS='1')
    cmd = ['unshare', '-n', '--', 'sh', '-c', 'ip link set lo up && exec "$@"', 'sh', sys.executable, *sys.argv]
    try:
        os.execvpe('unshare', cmd, env)
    except OSError as e:
        print(f'  (no network namespace of its own: {e}; the radio is not cut)')


def check(what, ok, detail):
    print(f'  {what}: {detail}' + ('' if ok else '   <-- FAILED'))
    if not ok:
        failures.append(what)


VESSEL = '''vessel: {vessel}
log: {{level: warn}}
sensors:
  - {{name: gps, plugin: topcon_gps, transport: {{type: replay, file: sim/gps_main.nmea, speed: {speed}}},
     mounting: {{lever_arm_m: [0, 0, -1.2]}}}}
  - {{name: imu, plugin: microstrain_gx2, transport: {{type: replay, file: sim/imu.sfcap, speed: {speed}}},
     params: {{command: 0xCB}}}}
  - {{name: compass, plugin: nmea_compass, transport: {{type: replay, file: sim/compass.sfcap, speed: {speed}}},
     params: {{declination_deg: 2.5, latency_ms: 20}}}}
  - {{name: sonde, plugin: ysi_sonde, transport: {{type: replay, file: sim/sonde.sfcap, speed: {speed}}},
     mounting: {{lever_arm_m: [0.5, 0.0, 0.6]}}, params: {{latency_ms: 100}}}}
  - {{name: sounder, plugin: nmea_depth, transport: {{type: replay, file: sim/sounder.sfcap, speed: {speed}}},
     mounting: {{lever_arm_m: [-1.0, 0.0, 0.5]}}, params: {{latency_ms: 50, sigma_m: 0.03, sigma_fraction: 0.002}}}}
filters:
  - {{name: ekf, plugin: gps_ins_ekf, inputs: [imu, gps, compass], params: {{heading_source: compass}}}}
outputs:
  dds:
    - name: shore
      profile: shore
      domain: {domain}
      interfaces: [127.0.0.1]
      peers: [127.0.0.1]
      max_bytes_per_s: {cap}     # the shore profile's 16 000 B/s radio, sped up as the replay is
      topics:
        - {{type: water_quality}}
        - {{type: soundings}}
        - {{type: state, filter: ekf}}
        - {{type: diagnostics, period_s: 0.5}}
  files:
    - {{type: csv, path: out/state.csv}}
  survey: {{filter: ekf, geopackage: out/survey.gpkg, overwrite: true}}
'''

SHORE = '''station: test_shore
log: {{level: info}}
status_period_s: 5
database: {{connection: "{conninfo}", schema: {schema}, retry_s: 0.5, batch_rows: 200}}
dds: {{profile: shore, domain: {domain}, interfaces: [127.0.0.1], peers: [127.0.0.1]}}
vessels:
  - {{id: boat-a}}
  - {{id: boat-b}}
'''


def prepare_vessel(tmp, i, vessel):
    folder = os.path.join(tmp, vessel)
    os.makedirs(folder)
    subprocess.run([SEAFUSE, 'sim', '-o', os.path.join(folder, 'sim'), '--seed', str(31 + i), '--duration',
                    str(SURVEY_S)], check=True, capture_output=True)
    path = os.path.join(folder, 'vessel.yaml')
    with open(path, 'w') as f:
        f.write(VESSEL.format(vessel=vessel, speed=SPEED, domain=DOMAIN, cap=16000 * SPEED))
    return folder, path


def start_collector(tmp, shore, n):
    log = open(os.path.join(tmp, f'collect-{n}.log'), 'w')
    stats = os.path.join(tmp, f'stats-{n}.json')
    p = subprocess.Popen([SEAFUSE, 'collect', shore, '--stats', stats], stdout=log, stderr=subprocess.STDOUT)
    return p, stats


# The columns compared row for row (the parameters are added per table below).
PLACED = ['sensor', 't_ns', 'seq', 'filter', 'lat_deg', 'lon_deg', 'height_m', 'sigma_north_m', 'sigma_east_m',
          'sigma_down_m', 'h95_m', 'v95_m', 'iho_s44_order', 'flags']


def as_value(text):
    if text in (None, ''):
        return None
    try:
        return float(text)
    except ValueError:
        return text


def geopackage_rows(gpkg, layer):
    db = sqlite3.connect(gpkg)
    columns = [r[1] for r in db.execute(f'PRAGMA table_info({layer})')]
    real = [r[1] for r in db.execute(f'PRAGMA table_info({layer})') if r[2] == 'REAL']
    params = [c for c in real if c not in PLACED]
    rows = {}
    for r in db.execute(f'SELECT {", ".join(PLACED + params)} FROM {layer}'):
        values = [as_value(v) if not isinstance(v, (int, float)) else float(v) for v in r]
        rows[(r[0], int(r[1]))] = dict(zip(PLACED + params, values))
    db.close()
    return rows, params, columns


def database_rows(pg, schema, table, vessel, params):
    cols = PLACED + params
    quoted = ', '.join(f'"{c}"' for c in cols)
    rows = {}
    for r in pg.psql(f"SELECT {quoted} FROM {schema}.{table} WHERE vessel = '{vessel}'"):
        rows[(r[0], int(r[1]))] = dict(zip(cols, [as_value(v) for v in r]))
    return rows


def compare_tables(pg, schema, tmp, label):
    """Every sample and sounding of every GeoPackage, once, with its values."""
    for table in ('samples', 'soundings'):
        total = 0
        for vessel in VESSELS:
            gpkg = os.path.join(tmp, vessel, 'out', 'survey.gpkg')
            expected, params, _ = geopackage_rows(gpkg, table)
            got = database_rows(pg, schema, table, vessel, params)
            total += len(expected)
            missing = set(expected) - set(got)
            extra = set(got) - set(expected)
            differing = [k for k in set(expected) & set(got) if expected[k] != got[k]]
            if missing:
                last = max(t for _, t in expected)
                print(f'    {vessel} {table} missing: ' + ', '.join(
                    f'{sensor} at {(t - last) / 1e9:+.1f} s from the last' for sensor, t in sorted(missing)[:10]))
            check(f'{label}: {vessel} {table}', not missing and not extra and not differing and expected,
                  f'{len(expected)} in the GeoPackage, {len(got)} in the database; {len(missing)} missing, '
                  f'{len(extra)} extra, {len(differing)} with other values'
                  + (f' (first: {expected[differing[0]]} vs {got[differing[0]]})' if differing else ''))
        count = int(pg.psql(f'SELECT count(*) FROM {schema}.{table}')[0][0])
        keys = int(pg.psql(f'SELECT count(DISTINCT (vessel, sensor, t_ns)) FROM {schema}.{table}')[0][0])
        check(f'{label}: {table} no duplicates', count == keys == total,
              f'{count} rows, {keys} distinct keys, {total} in the GeoPackages together')


def wait_for_rows(pg, tmp, timeout_s):
    """Until the database holds as many samples and soundings as the GeoPackages."""
    want = 0
    for vessel in VESSELS:
        db = sqlite3.connect(os.path.join(tmp, vessel, 'out', 'survey.gpkg'))
        want += db.execute('SELECT count(*) FROM samples').fetchone()[0]
        want += db.execute('SELECT count(*) FROM soundings').fetchone()[0]
        db.close()
    end = time.time() + timeout_s
    have = -1
    while time.time() < end:
        have = sum(int(pg.psql(f'SELECT count(*) FROM seafuse.{t}')[0][0]) for t in ('samples', 'soundings'))
        if have >= want:
            break
        time.sleep(0.5)
    return have, want


def check_track(pg, tmp):
    for vessel in VESSELS:
        states = {}
        with open(os.path.join(tmp, vessel, 'out', 'state.csv')) as f:
            for row in csv.DictReader(f):
                if row['filter'] == 'ekf':
                    states[int(row['t_ns'])] = (float(row['lat_deg']), float(row['lon_deg']))
        track = pg.psql(f"SELECT t_ns, lat_deg, lon_deg FROM seafuse.track WHERE vessel = '{vessel}' "
                        "AND lat_deg IS NOT NULL ORDER BY t_ns")
        t0 = min(states)
        runs = []
        for t, _, _ in track:
            s = (int(t) - t0) / 1e9
            if runs and s - runs[-1][1] < 1.5:
                runs[-1][1] = s
            else:
                runs.append([s, s])
        print(f'    {vessel} track runs (survey s): ' + ', '.join(f'{a:.0f}-{b:.0f}' for a, b in runs))
        # state.csv writes 9 decimals of a degree: within half of the last one.
        off = [t for t, lat, lon in track if int(t) not in states
               or abs(states[int(t)][0] - float(lat)) > 0.51e-9 or abs(states[int(t)][1] - float(lon)) > 0.51e-9]
        # The shore link carries states at 1 Hz, best effort: lost while the link or
        # the collector is down. Between faults every second must be there: before
        # the first (the collector killed 8 s after the vessels started: 80 s of
        # survey, less on a busy machine) a run of at least 30 s without a gap.
        # (Keep-last 1 behind the link's cap lost 2 states in 3: runs of 1 to 3 s.)
        longest = max((b - a for a, b in runs), default=0)
        check(f'{vessel} track', longest >= 30 and len(track) <= SURVEY_S + 1 and not off,
              f'{len(track)} states (1 Hz over {SURVEY_S} s, best effort), the longest run without a gap '
              f'{longest:.0f} s, {len(off)} unlike the vessel\'s own')
        lines = pg.psql(f"SELECT count(*), coalesce(sum(ST_NPoints(geom)), 0) FROM seafuse.track_lines "
                        f"WHERE vessel = '{vessel}'")[0]
        check(f'{vessel} track_lines', int(lines[0]) >= 1 and int(lines[1]) == len(track),
              f'{lines[0]} lines of {lines[1]} points')
        sensors = {r[0] for r in pg.psql(f"SELECT DISTINCT sensor FROM seafuse.sensor_health WHERE vessel = '{vessel}'")}
        check(f'{vessel} sensor health', sensors == {'gps', 'imu', 'compass', 'sonde', 'sounder'},
              f'sensors {sorted(sensors)}')
        filters = pg.psql(f"SELECT count(*) FROM seafuse.filter_health WHERE vessel = '{vessel}' AND filter = 'ekf'")
        check(f'{vessel} filter health', int(filters[0][0]) > 0, f'{filters[0][0]} ekf reports')


def check_geometry(pg):
    bad = pg.psql('SELECT count(*) FROM seafuse.samples WHERE geom IS NOT NULL AND '
                  '(ST_SRID(geom) <> 4326 OR ST_X(geom) <> lon_deg OR ST_Y(geom) <> lat_deg OR ST_Z(geom) <> height_m)')
    nulls = pg.psql('SELECT count(*) FROM seafuse.samples WHERE (geom IS NULL) <> (lat_deg IS NULL)')
    check('geometry', bad[0][0] == '0' and nulls[0][0] == '0',
          f'{bad[0][0]} points unlike their coordinates, {nulls[0][0]} with a geometry but no position or the reverse')
    indexes = {r[0] for r in pg.psql("SELECT indexname FROM pg_indexes WHERE schemaname = 'seafuse'")}
    check('spatial indexes', {'samples_geom_idx', 'soundings_geom_idx', 'track_geom_idx'} <= indexes,
          ', '.join(sorted(indexes)))


def backfill(shore, gpkg, vessel):
    r = subprocess.run([SEAFUSE, 'collect', shore, '--backfill', gpkg, '--vessel', vessel], capture_output=True,
                       text=True)
    if r.returncode != 0:
        sys.exit(f'backfill {gpkg} exited {r.returncode}:\n{r.stderr[-2000:]}')
    return r.stdout.strip()


def parameter_table(summary):
    with open(summary) as f:
        return [line for line in f if line.startswith('| ') and not line.startswith('| parameter')][:12]


def main():
    own_network_namespace()
    in_netns = bool(os.environ.get('SF_COLLECT_NETNS'))
    with tempfile.TemporaryDirectory() as tmp, PgCluster() as pg:
        shore = os.path.join(tmp, 'shore.yaml')
        with open(shore, 'w') as f:
            f.write(SHORE.format(conninfo=pg.conninfo(), schema='seafuse', domain=DOMAIN))
        vessels = [prepare_vessel(tmp, i, v) for i, v in enumerate(VESSELS)]

        collector, stats1 = start_collector(tmp, shore, 1)
        time.sleep(1.5)
        start = time.time()
        runs = [subprocess.Popen([SEAFUSE, 'run', path], cwd=folder, stdout=subprocess.DEVNULL,
                                 stderr=open(os.path.join(folder, 'run.log'), 'w')) for folder, path in vessels]

        def at(t):
            time.sleep(max(0.0, start + t - time.time()))

        at(8)
        collector.kill()  # SIGKILL: whatever it held is lost; the vessels' history must bring it back
        collector.wait()
        print('  8 s: collector killed')
        at(11)
        collector, stats2 = start_collector(tmp, shore, 2)
        print('  11 s: collector restarted')
        at(16)
        pg.stop('immediate')
        print('  16 s: database stopped as in a crash')
        at(22)
        pg.start()
        print('  22 s: database restarted')
        if in_netns:
            at(30)
            subprocess.run(['ip', 'link', 'set', 'lo', 'down'], check=True)
            print('  30 s: radio down (loopback down)')
            at(55)
            subprocess.run(['ip', 'link', 'set', 'lo', 'up'], check=True)
            print('  55 s: radio up again')
        for r in runs:
            r.wait()
        print(f'  {time.time() - start:.0f} s: the vessels finished their surveys')
        have, want = wait_for_rows(pg, tmp, 90)
        print(f'  {time.time() - start:.0f} s: {have} of {want} samples and soundings in the database')
        collector.send_signal(signal.SIGINT)
        collector.wait(timeout=60)
        with open(stats2) as f:
            stats = json.load(f)
        print('  collector (second run): ' + ', '.join(f'{k} {v}' for k, v in stats.items()))
        check('collector counts', stats['rejected'] == 0 and stats['given_up'] == 0 and stats['unwritten'] == 0,
              f"{stats['rejected']} refused, {stats['given_up']} given up, {stats['unwritten']} unwritten")
        # The restarted collector received again what the killed one had written:
        # the vessels' history, skipped by key.
        check('history received again, skipped', stats['duplicates'] > 0, f"{stats['duplicates']} already there")
        check('reconnected to the database', stats['reconnects'] >= 1, f"{stats['reconnects']} reconnections")

        compare_tables(pg, 'seafuse', tmp, 'collected')
        check_track(pg, tmp)
        check_geometry(pg)

        for (folder, _), vessel in zip(vessels, VESSELS):
            out = backfill(shore, os.path.join(folder, 'out', 'survey.gpkg'), vessel)
            check(f'backfill {vessel} again', ' 0 new' in out, out)
        compare_tables(pg, 'seafuse', tmp, 'after backfill')

        fresh = os.path.join(tmp, 'fresh.yaml')
        with open(fresh, 'w') as f:
            f.write(SHORE.format(conninfo=pg.conninfo(), schema='from_files', domain=DOMAIN))
        for (folder, _), vessel in zip(vessels, VESSELS):
            backfill(fresh, os.path.join(folder, 'out', 'survey.gpkg'), vessel)
        compare_tables(pg, 'from_files', tmp, 'backfilled only')

        folder = vessels[0][0]
        subprocess.run([SEAFUSE, 'report', os.path.join(folder, 'out', 'survey.gpkg'), '-o',
                        os.path.join(tmp, 'report-file')], check=True, capture_output=True)
        subprocess.run([SEAFUSE, 'report', '--database', pg.conninfo(), '--vessel', 'boat-a', '-o',
                        os.path.join(tmp, 'report-db')], check=True, capture_output=True)
        # A time range: 100-200 s into the survey (the simulator starts at 09:00:00Z).
        subprocess.run([SEAFUSE, 'report', '--database', pg.conninfo(), '--vessel', 'boat-a', '--from',
                        '2026-06-15T09:01:40Z', '--to', '2026-06-15T09:03:20Z', '-o', os.path.join(tmp, 'report-range')],
                       check=True, capture_output=True)
        db = sqlite3.connect(os.path.join(folder, 'out', 'survey.gpkg'))
        start_ns = 1781514000 * 10**9  # 2026-06-15T09:00:00Z
        in_range = db.execute('SELECT count(*) FROM samples WHERE t_ns >= ? AND t_ns < ?',
                              (start_ns + 100 * 10**9, start_ns + 200 * 10**9)).fetchone()[0]
        db.close()
        with open(os.path.join(tmp, 'report-range', 'boat-a-summary.md')) as f:
            line = next((x for x in f if x.startswith('- Samples: ')), '')
        check('report of a time range', line.startswith(f'- Samples: {in_range},') and in_range > 0,
              f'{line.strip()!r}; the GeoPackage holds {in_range} in 100-200 s')
        from_file = parameter_table(os.path.join(tmp, 'report-file', 'survey-summary.md'))
        from_db = parameter_table(os.path.join(tmp, 'report-db', 'boat-a-summary.md'))
        check('report from the database', from_file == from_db and from_file,
              f'{len(from_db)} table lines, the same as from the GeoPackage' if from_file == from_db
              else f'differs:\n{"".join(from_file)}\nvs\n{"".join(from_db)}')
    if failures:
        sys.exit('FAILED: ' + ', '.join(failures))
    print('collect: all checks passed')


main()
