#!/usr/bin/env bash
# SIGTERM mid-survey (issue 6): given a vessel fusing all four sensors into every
# kind of file output and DDS, with `seafuse record` keeping the water-quality
# topic, when both are sent SIGTERM halfway through, then both exit 0 and every
# output is complete and well-formed: each holds exactly what the run's summary
# says it produced, and no line is cut short.
set -euo pipefail
seafuse="$1"
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
domain=$((100 + $$ % 50))

mkdir -p "$tmp/out"
"$seafuse" sim -o "$tmp/sim" --duration 120 --seed 6 >/dev/null 2>&1
cat >"$tmp/boat.yaml" <<YAML
vessel: term-boat
log: {level: info, stats_interval_s: 1}
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: sim/gps_main.nmea, speed: 10},
     mounting: {lever_arm_m: [0, 0, -1.2]}}
  - {name: imu, plugin: microstrain_gx2, transport: {type: replay, file: sim/imu.sfcap, speed: 10},
     params: {command: 0xCB}}
  - {name: compass, plugin: nmea_compass, transport: {type: replay, file: sim/compass.sfcap, speed: 10},
     params: {declination_deg: 2.5, latency_ms: 20}}
  - {name: sonde, plugin: ysi_sonde, transport: {type: replay, file: sim/sonde.sfcap, speed: 10},
     params: {latency_ms: 100}}
filters:
  - {name: ekf, plugin: gps_ins_ekf, inputs: [imu, gps, compass], params: {heading_source: compass}}
outputs:
  files:
    - {type: csv, path: out/state.csv}
    - {type: jsonl, content: states, path: out/state.jsonl}
    - {type: jsonl, content: measurements, path: out/measurements.jsonl}
  survey: {filter: ekf, geopackage: out/survey.gpkg, geojson: out/survey.geojson, csv: out/samples.csv}
  dds:
    - domain: $domain
      interfaces: [127.0.0.1]
      peers: [127.0.0.1]
      topics: [{type: state}, {type: water_quality}]
YAML
"$seafuse" record seafuse/term_boat/water_quality -o "$tmp/out/recorded.jsonl" --domain "$domain" \
  --interface 127.0.0.1 --peer 127.0.0.1 --timeout 60 2>"$tmp/record.log" &
record=$!
pids+=($record)
"$seafuse" run "$tmp/boat.yaml" 2>"$tmp/run.log" &
run=$!
pids+=($run)
sleep 6  # the 120 s survey at 10× real time: about half way
kill -TERM $run $record
status_run=0 status_record=0
wait $run || status_run=$?
wait $record || status_record=$?
[[ $status_run -eq 0 ]] || { tail -20 "$tmp/run.log"; fail "seafuse run exited $status_run after SIGTERM"; }
[[ $status_record -eq 0 ]] || { tail -5 "$tmp/record.log"; fail "seafuse record exited $status_record after SIGTERM"; }

# What the run says it produced, from its summary.
summary=$(grep -o 'summary: [0-9]* measurements in, [0-9]* states out' "$tmp/run.log") ||
  fail "no summary in the log: $(tail -5 "$tmp/run.log")"
measurements=$(echo "$summary" | awk '{print $2}')
states=$(echo "$summary" | awk '{print $5}')
samples=$(sed -n 's/.*survey: \([0-9]*\) water-quality samples georeferenced.*/\1/p' "$tmp/run.log")
[[ -n $samples ]] || fail "no survey line in the summary"
((states > 1000 && states < 12000)) || fail "expected about half the survey's states, got $states"

python3 - "$tmp/out" "$states" "$measurements" "$samples" <<'EOF' || fail "outputs are not well-formed"
import csv, json, sys
from pathlib import Path
out, states, measurements, samples = Path(sys.argv[1]), *map(int, sys.argv[2:])
def lines(name):
    text = (out / name).read_text()
    assert text.endswith("\n"), f"{name}: the last line is cut short"
    return text.splitlines()
rows = list(csv.reader(lines("state.csv")))
assert all(len(r) == len(rows[0]) for r in rows), "state.csv: a row with missing columns"
assert len(rows) - 1 == states, f"state.csv: {len(rows) - 1} rows, the run made {states} states"
for name, expected in (("state.jsonl", states), ("measurements.jsonl", measurements)):
    parsed = [json.loads(l) for l in lines(name)]
    assert len(parsed) == expected, f"{name}: {len(parsed)} lines, expected {expected}"
geojson = json.loads((out / "survey.geojson").read_text())
assert len(geojson["features"]) == samples, f"geojson: {len(geojson['features'])} samples, expected {samples}"
rows = list(csv.reader(lines("samples.csv")))
assert len(rows) - 1 == samples, f"samples.csv: {len(rows) - 1} rows, expected {samples}"
recorded = [json.loads(l) for l in lines("recorded.jsonl")]
assert 0 < len(recorded) <= samples, f"recorded.jsonl: {len(recorded)} of {samples} samples"
print(f"SIGTERM: {states} states, {measurements} measurements, {samples} samples, "
      f"{len(recorded)} recorded, all complete")
EOF
count=$(ogrinfo -so "$tmp/out/survey.gpkg" samples | sed -n 's/^Feature Count: //p')
[[ $count -eq $samples ]] || fail "GeoPackage holds $count samples, the run placed $samples"
check=$(ogrinfo -q "$tmp/out/survey.gpkg" -sql "PRAGMA integrity_check" | sed -n 's/.*integrity_check (String) = //p')
[[ $check == ok ]] || fail "GeoPackage integrity: $check"
echo "SIGTERM mid-survey: every output complete and consistent"
