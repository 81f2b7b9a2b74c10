#!/usr/bin/env bash
# seafuse topics / echo <topic> / record: a vessel replays a survey on a
# loopback-only DDS domain while the bus tools list, print and record it.
set -euo pipefail
seafuse="$1"
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
domain=$((150 + $$ % 60))
net=(--domain "$domain" --interface 127.0.0.1 --peer 127.0.0.1)

"$seafuse" sim -o "$tmp/sim" --seed 5 --duration 60 >/dev/null 2>&1
cat >"$tmp/boat.yaml" <<YAML
vessel: bus-boat
sensors:
  - name: gps
    plugin: topcon_gps
    transport: {type: replay, file: sim/gps_main.nmea, speed: 3, chunk_bytes: 160}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps]}
outputs:
  dds:
    - domain: $domain
      interfaces: [127.0.0.1]
      peers: [127.0.0.1]
      topics:
        - {type: state}
        - {type: gnss_fix, sensor: gps}
        - {type: diagnostics, period_s: 0.5}
        - {type: ros2_fix, sensor: gps}
YAML
"$seafuse" run "$tmp/boat.yaml" >"$tmp/run.log" 2>&1 &
pids+=($!)

# topics: every topic of the vessel, with its type and QoS.
"$seafuse" topics "${net[@]}" --listen 3 >"$tmp/topics.txt" 2>/dev/null
for line in "seafuse/bus_boat/state  *sf::msg::FusedState  *1  best effort, volatile" \
            "seafuse/bus_boat/gnss_fix  *sf::msg::GnssFix" \
            "seafuse/bus_boat/diagnostics/sensors  *sf::msg::SensorDiagnostics  *1  reliable, transient local" \
            "rt/bus_boat/fix  *sensor_msgs::msg::dds_::NavSatFix_  *1  reliable, volatile"; do
  grep -Eq "^$line" "$tmp/topics.txt" || fail "topics: no line like '$line' in: $(cat "$tmp/topics.txt")"
done

# echo <topic>: JSON lines of a raw measurement topic and of a ROS 2 topic.
"$seafuse" echo seafuse/bus_boat/gnss_fix rt/bus_boat/fix "${net[@]}" --count 6 --timeout 20 \
  >"$tmp/echo.jsonl" 2>/dev/null
[[ $(wc -l <"$tmp/echo.jsonl") -eq 6 ]] || fail "echo: expected 6 lines, got $(cat "$tmp/echo.jsonl")"
grep -q '"topic":"seafuse/bus_boat/gnss_fix".*' "$tmp/echo.jsonl" || fail "echo: no gnss_fix sample"
grep '"topic":"seafuse/bus_boat/gnss_fix"' "$tmp/echo.jsonl" | head -1 | grep -q '"kind":"gnss_fix"' ||
  fail "echo: the gnss_fix sample is not a fix: $(head -1 "$tmp/echo.jsonl")"
grep -q '"lat_deg":46\.' "$tmp/echo.jsonl" || fail "echo: latitude of the Lake Geneva survey"

# record: diagnostics as CSV, with a header and the sensor's state.
"$seafuse" record seafuse/bus_boat/diagnostics/sensors -o "$tmp/diag.csv" --format csv "${net[@]}" \
  --count 3 --timeout 20 2>/dev/null
[[ $(wc -l <"$tmp/diag.csv") -eq 4 ]] || fail "record: expected a header and 3 rows, got $(cat "$tmp/diag.csv")"
head -1 "$tmp/diag.csv" | grep -q 'sensor' || fail "record: no sensor column: $(head -1 "$tmp/diag.csv")"
tail -1 "$tmp/diag.csv" | grep -q ',ok,\|,"ok",\|ok' || fail "record: the GPS is not ok: $(tail -1 "$tmp/diag.csv")"

# A topic nobody publishes: a clear error, not a hang.
set +e
out=$("$seafuse" echo seafuse/nobody/state "${net[@]}" --timeout 5 2>&1)
status=$?
set -e
[[ $status -ne 0 ]] || fail "echo of a missing topic succeeded"
echo "$out" | grep -q "no writer of 'seafuse/nobody/state'" || fail "echo of a missing topic: $out"
echo "bus tools OK"
