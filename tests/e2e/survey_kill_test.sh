#!/usr/bin/env bash
# SIGKILL mid-survey: the GeoPackage stays readable by GDAL and holds every
# sample up to the last committed batch (a transaction about every second), and
# a `seafuse record` of the samples killed with it holds every one it received,
# each line complete.
set -euo pipefail
seafuse="$1"
tmp=$(mktemp -d)
trap 'kill -KILL $record 2>/dev/null || true; rm -rf "$tmp"' EXIT
record=0
domain=$((50 + $$ % 50))
fail() { echo "FAIL: $*" >&2; exit 1; }

"$seafuse" sim -o "$tmp/sim" --duration 120 --seed 4 >/dev/null 2>&1
cat >"$tmp/boat.yaml" <<YAML
vessel: kill-boat
log: {level: info, stats_interval_s: 1}
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: sim/gps_main.nmea, speed: 10}}
  - {name: sonde, plugin: ysi_sonde, transport: {type: replay, file: sim/sonde.sfcap, speed: 10},
     params: {latency_ms: 100}}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps]}
outputs:
  survey: {filter: kf, geopackage: out/survey.gpkg}
  dds:
    - {domain: $domain, interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: water_quality}]}
YAML
mkdir -p "$tmp/out"
"$seafuse" record seafuse/kill_boat/water_quality -o "$tmp/out/recorded.jsonl" --domain "$domain" \
  --interface 127.0.0.1 --peer 127.0.0.1 --timeout 60 2>/dev/null &
record=$!
"$seafuse" run "$tmp/boat.yaml" 2>"$tmp/run.log" &
pid=$!
sleep 6  # about 60 s of the 120 s survey at 10× real time
kill -KILL $pid $record
wait $pid 2>/dev/null || true
wait $record 2>/dev/null || true

# GDAL's own reader, and SQLite's own consistency check.
ogrinfo -so "$tmp/out/survey.gpkg" samples >"$tmp/info.txt" 2>&1 || { cat "$tmp/info.txt"; fail "unreadable after SIGKILL"; }
count=$(sed -n 's/^Feature Count: //p' "$tmp/info.txt")
check=$(ogrinfo -q "$tmp/out/survey.gpkg" -sql "PRAGMA integrity_check" 2>&1 | sed -n 's/.*integrity_check (String) = //p')
[[ $check == ok ]] || fail "integrity check: $check"
# 6 s at 10× is ~60 samples; the last uncommitted batch (~1 s, 10 samples) may be lost,
# and start-up takes part of the first second.
[[ -n $count && $count -ge 30 && $count -le 121 ]] || fail "expected 30..121 samples, found '$count'"
# The recorder writes and flushes each sample whole: every line parses, and it
# saw the samples the database committed (the writer published each as it came,
# before its batch was committed; the last one or two may still have been in
# flight at the kill). It may hold more: those of the batch not yet committed.
recorded=$(python3 -c '
import json, sys
lines = open(sys.argv[1]).read().splitlines()
print(sum(1 for l in lines if json.loads(l)))' "$tmp/out/recorded.jsonl") || fail "recorded.jsonl has a broken line"
[[ $recorded -ge $((count - 2)) ]] || fail "recorded $recorded samples, the database committed $count"
echo "SIGKILL mid-survey: $count samples readable, integrity $check; $recorded recorded, all complete"
