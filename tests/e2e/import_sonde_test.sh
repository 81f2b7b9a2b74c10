#!/usr/bin/env bash
# `seafuse import-sonde`: a sonde's own log, exported as KorEXO (UTF-16) and EcoWatch
# CSV, placed on the track a live run recorded — against the samples the same sonde
# streamed live and the simulator's truth; the clock offset estimated; nothing twice.
set -euo pipefail
seafuse=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
field() { sed -n "s/^$1: \([-+0-9.]*\).*/\1/p" "$2"; }

cd "$tmp"
"$seafuse" sim -o sim --duration 300 --seed 7 >/dev/null 2>&1
cat >boat.yaml <<'YAML'
vessel: import-boat
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: sim/gps_main.nmea, speed: 0},
     mounting: {lever_arm_m: [0.0, 0.0, -1.2]}}
  - {name: imu, plugin: microstrain_gx2, transport: {type: replay, file: sim/imu.sfcap, speed: 0},
     params: {command: 0xCB}}
  - {name: compass, plugin: nmea_compass, transport: {type: replay, file: sim/compass.sfcap, speed: 0},
     params: {declination_deg: 2.5, sigma_heading_deg: 0.55, latency_ms: 20,
              deviation_table: [[0, 0.83], [30, 1.41], [60, 1.32], [90, 1.20], [120, 1.34], [150, 1.39],
                                [180, 0.77], [210, -0.57], [240, -2.04], [270, -2.79], [300, -2.22],
                                [330, -0.63]]}}
  - {name: sonde, plugin: ysi_sonde, transport: {type: replay, file: sim/sonde.sfcap, speed: 0},
     mounting: {lever_arm_m: [0.5, 0.0, 0.6]},
     params: {latency_ms: 100, lag_s: {do_saturation: 8, do_concentration: 8}}}
filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps, compass]
    params: {imu_noise: {gyro_noise_rps_rthz: 1.0e-3, accel_noise_mps2_rthz: 4.0e-3},
             heading_source: compass}
outputs:
  files:
    - {type: jsonl, content: states, filter: ekf, rate_hz: 10, path: out/states.jsonl}
  survey: {filter: ekf, geopackage: out/live.gpkg, overwrite: true}
YAML
"$seafuse" run boat.yaml 2>run.log || { cat run.log; fail "the live run failed"; }

# The sonde's log as KorEXO exports it, its clock on local time (UTC+2, the simulator's).
python3 "$here/sonde_log_files.py" sim/sonde.sfcap korexo.csv korexo
import() { "$seafuse" import-sonde "$@" --vessel boat.yaml --states out/states.jsonl --utc-offset 2; }

# 1. Into a survey of its own: every reading placed as the live samples were.
import korexo.csv --survey out/imported.gpkg >first.txt 2>first.log || { cat first.txt first.log; fail "import"; }
cat first.txt
grep -q "text read as UTF-16LE" first.log || fail "the KorEXO file was not read as UTF-16LE"
python3 "$here/import_sonde_check.py" out/live.gpkg out/imported.gpkg sim/sonde_truth.csv

# 1b. The capture of its RS-232 output reads the same: as many samples.
import sim/sonde.sfcap --survey out/from_capture.gpkg >capture.txt 2>/dev/null
grep -q "^read: $(sed -n 's/^read: \([0-9]*\) samples.*/\1/p' first.txt) samples (0 lines rejected)" capture.txt ||
  { cat capture.txt; fail "the .sfcap capture gave other samples than its KorEXO export"; }

# 2. Again: nothing twice.
import korexo.csv --survey out/imported.gpkg >again.txt 2>/dev/null
grep -q "^written: 0 samples" again.txt || { cat again.txt; fail "a second import wrote samples again"; }

# 3. An EcoWatch export from a sonde whose clock ran 37 s fast, into the live survey
#    after a 60 s dropout of its live samples: the offset is found from the readings
#    both hold, the dropout filled, nothing else written.
cp out/live.gpkg out/gappy.gpkg
python3 - out/gappy.gpkg >dropped.txt <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
t0 = db.execute("SELECT min(t_ns) FROM samples").fetchone()[0]
window = (t0 + 100_000_000_000, t0 + 160_000_000_000)
print(db.execute("DELETE FROM samples WHERE t_ns >= ? AND t_ns < ?", window).rowcount)
db.commit()
PY
python3 "$here/sonde_log_files.py" sim/sonde.sfcap ecowatch.csv ecowatch --clock-error 37
import ecowatch.csv --survey out/gappy.gpkg --clock-offset auto >gap.txt 2>gap.log || { cat gap.txt gap.log; fail "import"; }
cat gap.txt
offset=$(sed -n 's/^clock offset: \([-+0-9.]*\) s, estimated.*/\1/p' gap.txt)
written=$(sed -n 's/^written: \([0-9]*\) samples.*/\1/p' gap.txt)
dropped=$(cat dropped.txt)
# The live samples are dated receive time − latency_ms, which the simulator's line
# delay matches to its jitter (0–10 ms): the offset is the 37 s to that.
python3 -c "import sys; sys.exit(abs($offset - 37.0) > 0.010 + 0.001)" ||
  fail "clock offset $offset s, expected 37 s within the live path's 10 ms jitter"
[[ $written == "$dropped" ]] || fail "wrote $written samples into a $dropped-sample dropout"
echo "import-sonde: KorEXO UTF-16 log placed like the live samples; EcoWatch log with a 37 s clock error: offset $offset s, $written of $dropped dropped samples restored"
