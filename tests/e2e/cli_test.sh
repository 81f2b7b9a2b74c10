#!/usr/bin/env bash
# The seafuse program's behaviour at its edges: bad vessel files exit 2 with
# file:line:col, decode prints JSON lines, --version and --help work.
set -euo pipefail
seafuse="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$seafuse" --version | grep -q '^seafuse [0-9]' || fail "--version"
"$seafuse" --help | grep -q 'decode' || fail "--help lists the subcommands"

# A typo in a key: exit status 2, the message names file, line and column.
cat >"$tmp/boat.yaml" <<'YAML'
vessel: boat
sensors:
  - name: gps
    plugin: topcon_gps
    transprot: {type: udp, port: 10110}
YAML
set +e
out=$("$seafuse" run "$tmp/boat.yaml" 2>&1)
status=$?
set -e
[[ $status -eq 2 ]] || fail "bad key: exit status $status, expected 2"
[[ $out == "$tmp/boat.yaml:5:5: sensors[0]: unknown key 'transprot' (did you mean 'transport'?)" ]] ||
  fail "bad key message: $out"

# decode: one JSON line per measurement, errors as JSON too.
printf '%s\r\n' \
  '$GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A*7B' \
  '$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*47' \
  '$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*48' >"$tmp/capture.nmea"
"$seafuse" decode topcon_gps "$tmp/capture.nmea" >"$tmp/decoded.jsonl" 2>"$tmp/decode.log"
# The RMC's epoch (00:10:31) is a 2-D fix of its own, the GGA's (00:10:43) a
# 3-D one: one fix per epoch, each saying which sentences it came from.
[[ $(wc -l <"$tmp/decoded.jsonl") -eq 4 ]] || fail "decode: expected 4 lines, got $(cat "$tmp/decoded.jsonl")"
grep -q '"has_height":false.*"sources":"GNRMC"' "$tmp/decoded.jsonl" || fail "decode: no 2-D fix from the RMC"
grep -q '"has_height":true.*"sources":"GNGGA"' "$tmp/decoded.jsonl" || fail "decode: no fix from the GGA"
grep -q '"lat_deg":44.069006' "$tmp/decoded.jsonl" || fail "decode: latitude"
grep -q '"t_valid":"2017-01-10T00:10:43.000000000Z"' "$tmp/decoded.jsonl" || fail "decode: time"
grep -q '"error":"bad checksum"' "$tmp/decoded.jsonl" || fail "decode: error line"
grep -q '1 parse errors' "$tmp/decode.log" || fail "decode: summary"

# decode with params the plugin rejects: exit 2 with the position in --params.
set +e
out=$("$seafuse" decode topcon_gps "$tmp/capture.nmea" --params '{requre_checksum: false}' 2>&1)
status=$?
set -e
[[ $status -eq 2 && $out == "--params:1:2: unknown key 'requre_checksum' (did you mean 'require_checksum'?)" ]] ||
  fail "decode params: $status $out"
# SIGTERM mid-run: the queue is drained and every output flushed, exit status 0.
cat >"$tmp/live.yaml" <<'YAML'
vessel: live-boat
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: udp, bind: 127.0.0.1, port: 47312}}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps]}
outputs:
  files: [{type: csv, path: out/state.csv}]
YAML
"$seafuse" run "$tmp/live.yaml" 2>"$tmp/live.log" &
pid=$!
for _ in $(seq 50); do grep -q "gps: topcon_gps via udp" "$tmp/live.log" && break; sleep 0.1; done
sleep 0.2
send() {  # body → one datagram holding the sentence with its checksum
  local body=$1 sum=0 i
  for ((i = 0; i < ${#body}; i++)); do sum=$((sum ^ $(printf '%d' "'${body:i:1}"))); done
  printf '$%s*%02X\r\n' "$body" "$sum" >/dev/udp/127.0.0.1/47312
}
send "GPRMC,120000.00,A,4629.4,N,00637.2,E,0.0,,150626,,,A"
for s in 00 01 02 03 04; do send "GPGGA,1200$s.00,4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,"; sleep 0.05; done
sleep 0.3
kill -TERM $pid
wait $pid || fail "SIGTERM: exit status $?"
grep -q "signal 15: stopping" "$tmp/live.log" || fail "SIGTERM not logged"
[[ $(wc -l <"$tmp/out/state.csv") -eq 6 ]] || { cat "$tmp/live.log"; fail "SIGTERM: expected 5 states flushed"; }
# decode on a timestamped capture (.sfcap) gives the measurements run gives from
# the same file: the same plugin, the same receive times, the same checks.
"$seafuse" sim -o "$tmp/sim" --duration 30 >/dev/null 2>&1 || fail "sim"
"$seafuse" decode nmea_depth "$tmp/sim/sounder.sfcap" --params '{latency_ms: 50}' >"$tmp/decoded.jsonl" 2>/dev/null
cat >"$tmp/sounder.yaml" <<YAML
vessel: decode-check
sensors:
  - {name: sounder, plugin: nmea_depth, transport: {type: replay, file: sim/sounder.sfcap}, params: {latency_ms: 50}}
outputs:
  files: [{type: jsonl, content: measurements, path: out/sounder.jsonl}]
YAML
"$seafuse" run "$tmp/sounder.yaml" 2>"$tmp/sounder-run.log" || { cat "$tmp/sounder-run.log"; fail "sounder run"; }
without_sensor() { sed 's/"sensor":"[a-z]*",//' "$1"; }
[[ $(grep -c '"kind":"depth"' "$tmp/decoded.jsonl") -gt 50 ]] || fail "decode: too few soundings"
diff <(without_sensor "$tmp/decoded.jsonl") <(without_sensor "$tmp/out/sounder.jsonl") >"$tmp/decode.diff" ||
  { head "$tmp/decode.diff"; fail "decode and run differ on the same .sfcap"; }
# decode refuses what run refuses: a measurement that breaks the SDK contract (a
# NaN latitude from the misbehaving fixture plugin) is an error line, not a fix.
fixtures="$(dirname "$seafuse")/../tests/fixture_plugins"
printf '1000,46.5,6.6\nnan\n2000,46.5,6.6\n' >"$tmp/nan.txt"
"$seafuse" decode misbehaving_gnss "$tmp/nan.txt" --params '{mode: nan}' --plugin-path "$fixtures" \
  >"$tmp/nan.jsonl" 2>/dev/null || fail "decode of the NaN fixture"
[[ $(grep -c '"kind":"gnss_fix"' "$tmp/nan.jsonl") -eq 2 ]] || fail "decode: expected 2 fixes: $(cat "$tmp/nan.jsonl")"
grep -q '"error":"measurement breaks the SDK contract (not fused)"' "$tmp/nan.jsonl" ||
  fail "decode printed a NaN fix: $(cat "$tmp/nan.jsonl")"
# A plugin that throws does not end decode: the exception is counted (as run
# counts it) and the next chunk of the file is handed to the plugin as usual (the
# rest of the chunk it threw in is its own loss).
{ echo boom; for i in $(seq 1 400); do echo "${i}000,46.5,6.6"; done; } >"$tmp/boom.txt"
"$seafuse" decode misbehaving_gnss "$tmp/boom.txt" --params '{mode: throw}' --plugin-path "$fixtures" \
  >"$tmp/boom.jsonl" 2>"$tmp/boom.log" || fail "decode of the throwing fixture: $(cat "$tmp/boom.log")"
grep -q '"t_valid_ns":400000}' "$tmp/boom.jsonl" || fail "decode stopped at the throw: $(tail -3 "$tmp/boom.jsonl")"
grep -q '1 plugin exceptions' "$tmp/boom.log" || fail "decode: the exception is not counted: $(cat "$tmp/boom.log")"
echo "cli edge cases: ok"
