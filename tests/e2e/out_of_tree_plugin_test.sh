#!/usr/bin/env bash
# A plugin author's path: install seafuse, build the example plugin and the
# echo-sounder plugin out of tree with find_package(seafuse), name them in a
# vessel file, run the installed runtime.
set -euo pipefail
build="$1"
source_dir="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$source_dir/plugins/examples/csv_gnss" -B "$tmp/plugin-build" \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/plugin-build" >/dev/null
[[ -f "$tmp/plugin-build/csv_gnss.so" ]] || fail "plugin not built"
[[ ! -e "$tmp/prefix/lib/seafuse/plugins/csv_gnss.so" ]] || fail "example plugin should not be installed by seafuse"

cat >"$tmp/fixes.csv" <<'CSV'
# time, lat, lon, height, sigma
2026-06-15T09:00:00.0Z,46.4900000,6.6200000,421.5,2.0
2026-06-15T09:00:01.0Z,46.4900180,6.6200000,421.5,2.0
not,a,line
2026-06-15T09:00:02.0Z,46.4900360,6.6200000,421.5
CSV
cat >"$tmp/boat.yaml" <<YAML
vessel: oot-boat
plugin_path: [plugin-build]
sensors:
  - name: logger
    plugin: csv_gnss
    transport: {type: replay, file: fixes.csv}
    params: {default_sigma_m: 3.0}
filters:
  - {name: kf, plugin: linear_kf, inputs: [logger]}
outputs:
  files: [{type: csv, path: out/state.csv}]
YAML
"$tmp/prefix/bin/seafuse" run "$tmp/boat.yaml" 2>"$tmp/run.log" || { cat "$tmp/run.log"; fail "run"; }
grep -q "logger: csv_gnss via replay" "$tmp/run.log" || fail "the plugin was not loaded"
grep -q "sensor logger: .* 3 measurements, 1 parse errors" "$tmp/run.log" || { cat "$tmp/run.log"; fail "counts"; }
[[ $(wc -l <"$tmp/out/state.csv") -eq 4 ]] || fail "expected 3 fused states"
# The echo-sounder plugin, built from its own folder against the installed SDK
# only, replaces the installed one (removed, so that only this build can load).
cmake -S "$source_dir/plugins/sensors/nmea_depth" -B "$tmp/depth-build" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DBUILD_TESTING=OFF >/dev/null
cmake --build "$tmp/depth-build" >/dev/null
[[ -f "$tmp/depth-build/nmea_depth.so" ]] || fail "nmea_depth not built out of tree"
rm "$tmp/prefix/lib/seafuse/plugins/nmea_depth.so"
printf '$SDDPT,12.60,0.50*67\r\n$SDDBT,7.8,f,2.4,M,1.3,F*0D\r\n$SDDPT,12.60,0.50*66\r\n$SDMTW,15.5,C*05\r\n' >"$tmp/sounder.nmea"
cat >"$tmp/sounder.yaml" <<YAML
vessel: oot-boat
plugin_path: [depth-build]
sensors:
  - {name: sounder, plugin: nmea_depth, transport: {type: replay, file: sounder.nmea}}
outputs:
  files: [{type: jsonl, content: measurements, path: out/measurements.jsonl}]
YAML
"$tmp/prefix/bin/seafuse" run "$tmp/sounder.yaml" 2>"$tmp/sounder.log" || { cat "$tmp/sounder.log"; fail "sounder run"; }
# One DPT sounding (the DBT of a DPT stream is not one), one bad checksum, one MTW quantity.
grep -q "sensor sounder: .* 2 measurements, 1 parse errors" "$tmp/sounder.log" || { cat "$tmp/sounder.log"; fail "sounder counts"; }
grep '"kind":"depth"' "$tmp/out/measurements.jsonl" | grep -q '"depth_m":12.6' || fail "no sounding in the measurements"
grep '"kind":"quantity"' "$tmp/out/measurements.jsonl" | grep -q '"name":"water_temperature"' || fail "no MTW quantity"
echo "out-of-tree plugins: ok"
