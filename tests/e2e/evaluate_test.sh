#!/usr/bin/env bash
# `seafuse evaluate` as a tool: on a short simulated survey in the dataset
# layout, each behaviour a user relies on — no transports needed, truth with
# positions only, errors naming file, line and column, a filter that never
# aligns reported and the exit status 3, trajectories written, a scoring
# window, truth not interpolated across its gaps, the IMU's mounting applied.
set -euo pipefail
seafuse="$1"
repo="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
json() { python3 -c "import json,sys; rows={r['filter']: r for r in json.load(open('$1'))}; print($2)"; }

"$seafuse" sim -o "$tmp/sim" --duration 60 --seed 3 >/dev/null 2>&1
data="$tmp/sim/dataset"
# A vessel file with no transport at all: evaluate opens none.
cat >"$tmp/boat.yaml" <<'YAML'
vessel: boat
sensors:
  - {name: imu, plugin: microstrain_gx2}
  - {name: gps, plugin: topcon_gps, mounting: {lever_arm_m: [0, 0, -1.2]}}
  - {name: compass, plugin: nmea_compass}
filters:
  - {name: ekf, plugin: gps_ins_ekf, inputs: [imu, gps, compass], params: {heading_source: compass}}
  - {name: kf, plugin: linear_kf, inputs: [gps]}
  - {name: blind, plugin: gps_ins_ekf, inputs: [gps]}
YAML

# A filter that never aligns (an EKF without an IMU) is a row saying so, and the
# exit status is 3; the others are scored at every truth row (20 Hz).
set +e
"$seafuse" evaluate "$tmp/boat.yaml" --dataset "$data" --json >"$tmp/all.json" 2>"$tmp/all.log"
status=$?
set -e
[[ $status -eq 3 ]] || fail "never-aligned filter: exit status $status, expected 3"
[[ $(json "$tmp/all.json" "rows['blind']['aligned']") == False ]] || fail "never-aligned row: $(cat "$tmp/all.json")"
grep -q "filter blind never aligned" "$tmp/all.log" || fail "never-aligned log line"
"$seafuse" evaluate "$tmp/boat.yaml" --dataset "$data" --filter blind >"$tmp/blind.txt" 2>/dev/null && fail "exit 0"
grep -q "^blind  *never aligned" "$tmp/blind.txt" || fail "never-aligned table row: $(cat "$tmp/blind.txt")"
kf_scored=$(json "$tmp/all.json" "rows['kf']['states_scored']")
# The KF has no IMU: it is predicted to every truth row from its first fix on.
(( kf_scored >= 1195 && kf_scored <= 1201 )) || fail "kf scored $kf_scored states, expected ~1200 (20 Hz x 60 s)"

# --trajectory writes the states scored, one CSV per filter.
"$seafuse" evaluate "$tmp/boat.yaml" --dataset "$data" --filter ekf --json --trajectory "$tmp/traj" >"$tmp/ekf.json" 2>/dev/null
scored=$(json "$tmp/ekf.json" "rows['ekf']['states_scored']")
[[ $(($(wc -l <"$tmp/traj/ekf.csv") - 1)) -eq $scored ]] || fail "trajectory rows != $scored states scored"
head -1 "$tmp/traj/ekf.csv" | grep -q "sigma_yaw_deg" || fail "trajectory header"

# --window 10:30 scores 20 s of 20 Hz truth.
"$seafuse" evaluate "$tmp/boat.yaml" --dataset "$data" --filter kf --json --window 10:30 >"$tmp/window.json" 2>/dev/null
windowed=$(json "$tmp/window.json" "rows['kf']['states_scored']")
(( windowed >= 399 && windowed <= 401 )) || fail "--window 10:30 scored $windowed states, expected 400"

# Truth with positions only: velocity and attitude are scored where given, so
# not at all; the position NEES still is.
cp -r "$data" "$tmp/positions_only"
python3 - "$data/truth.csv" "$tmp/positions_only/truth.csv" <<'PY'
import sys
rows = open(sys.argv[1]).read().splitlines()
with open(sys.argv[2], 'w') as out:
    for r in rows:
        out.write(','.join(r.split(',')[:4]) + ',,,,,,\n' if not r.startswith('t_s') else r + '\n')
PY
"$seafuse" evaluate "$tmp/boat.yaml" --dataset "$tmp/positions_only" --filter ekf --json >"$tmp/pos.json" 2>/dev/null
[[ $(json "$tmp/pos.json" "rows['ekf']['heading_rms_deg']") == None ]] || fail "heading scored without attitude truth"
[[ $(json "$tmp/pos.json" "rows['ekf']['velocity_rms_mps']") == None ]] || fail "velocity scored without velocity truth"
[[ $(json "$tmp/pos.json" "rows['ekf']['nees_in_band_fraction'] is not None") == True ]] || fail "no position NEES"
[[ $(json "$tmp/pos.json" "rows['ekf']['horizontal_rms_m']") == $(json "$tmp/ekf.json" "rows['ekf']['horizontal_rms_m']") ]] ||
  fail "positions-only truth changed the position score"

# A truth row without a latitude: file, line (the file's own) and column.
cp -r "$data" "$tmp/bad"
sed -i '6s/^\([^,]*\),[^,]*,/\1,,/' "$tmp/bad/truth.csv"
set +e
out=$("$seafuse" evaluate "$tmp/boat.yaml" --dataset "$tmp/bad" 2>&1)
set -e
[[ $out == *"$tmp/bad/truth.csv:6: column 'lat_deg' (2) is empty: a truth row needs t_s, lat_deg, lon_deg and h_m"* ]] ||
  fail "truth error message: $out"

# A GPS row off the globe breaks the SDK's contract: refused at its file and line, as
# run refuses such a measurement from a plugin.
cp -r "$data" "$tmp/offglobe"
sed -i '4s/^\([^,]*\),[^,]*,/\1,95.0,/' "$tmp/offglobe/gps.csv"
set +e
out=$("$seafuse" evaluate "$tmp/boat.yaml" --dataset "$tmp/offglobe" 2>&1)
set -e
[[ $out == *"$tmp/offglobe/gps.csv:4: GnssFix latitude not finite or outside [-90, 90]"* ]] ||
  fail "contract error message: $out"

# A 2 s hole in the truth is not interpolated across: 40 rows fewer, 40 states fewer.
cp -r "$data" "$tmp/gap"
sed -i '602,641d' "$tmp/gap/truth.csv"
"$seafuse" evaluate "$tmp/boat.yaml" --dataset "$tmp/gap" --filter kf --json >"$tmp/gap.json" 2>/dev/null
gap_scored=$(json "$tmp/gap.json" "rows['kf']['states_scored']")
[[ $gap_scored -eq $((kf_scored - 40)) ]] || fail "truth gap: $gap_scored states scored, expected $((kf_scored - 40))"

# The IMU's mounting: the same data expressed in an IMU turned 90° about z, with
# the vessel saying so, scores as the original (rotate_into_body, as run does).
cp -r "$data" "$tmp/turned"
python3 - "$data" "$tmp/turned" <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
for name, cols in (('imu.csv', (('ax', 'ay'), ('gx', 'gy'))), ('mag.csv', (('mx', 'my'),))):
    lines = open(f'{src}/{name}').read().splitlines()
    head = lines[0].split(',')
    with open(f'{dst}/{name}', 'w') as out:
        out.write(lines[0] + '\n')
        for l in lines[1:]:
            f = l.split(',')
            for x, y in cols:  # v_s = C_bsᵀ v_b with C_bs = Rz(90°): (v_y, −v_x, v_z)
                i, j = head.index(x), head.index(y)
                f[i], f[j] = f[j], repr(-float(f[i]))
            out.write(','.join(f) + '\n')
PY
sed 's/{name: imu, plugin: microstrain_gx2}/{name: imu, plugin: microstrain_gx2, mounting: {rpy_deg: [0, 0, 90]}}/' \
  "$tmp/boat.yaml" >"$tmp/turned.yaml"
"$seafuse" evaluate "$tmp/turned.yaml" --dataset "$tmp/turned" --filter ekf --json >"$tmp/turned.json" 2>/dev/null
python3 - "$tmp/ekf.json" "$tmp/turned.json" <<'PY' || fail "mounted IMU scores differently"
import json, sys
a, b = (json.load(open(f))[0] for f in sys.argv[1:3])
for k in ('horizontal_rms_m', 'heading_rms_deg', 'roll_rms_deg'):
    assert abs(a[k] - b[k]) <= 1e-6 * max(1, abs(a[k])), (k, a[k], b[k])
PY
echo "evaluate: all behaviours as documented"
