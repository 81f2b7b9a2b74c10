#!/usr/bin/env bash
# The README's first command, end to end: the demo must simulate, replay, publish
# on DDS, be heard by the subscriber, and show fusion beating raw GPS.
set -euo pipefail
source_dir="$1"
build="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT
SEAFUSE_BUILD_DIR="$build" "$source_dir/scripts/demo" >"$log" 2>&1 || { cat "$log"; fail "scripts/demo failed"; }
cat "$log" | tail -12

# The accuracy table's rows: "  ekf  0.26 m …", "  raw gps_main  3.70 m …".
raw=$(sed -n 's/.*\] *raw gps_main *\([0-9.]*\) m.*/\1/p' "$log")
ekf=$(sed -n 's/.*\] *ekf *\([0-9.]*\) m.*/\1/p' "$log")
fused=$(sed -n 's/.*\] *kf *\([0-9.]*\) m.*/\1/p' "$log")
received=$(sed -n 's/.*received \([0-9]*\) fused states.*/\1/p' "$log")
states=$(sed -n 's/.*summary: [0-9]* measurements in, \([0-9]*\) states out.*/\1/p' "$log")
[[ -n $raw && -n $ekf && -n $fused && -n $received && -n $states ]] || fail "summary lines missing"
awk -v r="$raw" -v f="$fused" 'BEGIN { exit !(f < r) }' || fail "linear KF RMS $fused not below raw $raw"
# The navigation issue's aim: the EKF's horizontal RMS at most half the raw GPS's.
awk -v r="$raw" -v f="$ekf" 'BEGIN { exit !(f <= 0.5 * r) }' || fail "EKF RMS $ekf above half of raw $raw"
# The demo's topic is reliable: once matched, the subscriber receives every state;
# the few written while discovery was still under way (volatile durability: not
# kept for late joiners) are the only ones it may miss.
awk -v n="$received" -v s="$states" 'BEGIN { exit !(n >= 0.99 * s && n <= s) }' || fail "subscriber got $received of $states"
[[ $(wc -l <"$build/demo-out/state.csv") -eq $((states + 1)) ]] || fail "CSV rows"
# The survey: every sonde measurement in the GeoPackage (read by GDAL), the picture drawn.
placed=$(sed -n 's/.*survey: \([0-9]*\) water-quality samples georeferenced.*/\1/p' "$log")
rows=$(ogrinfo -so "$build/demo-out/survey.gpkg" samples | sed -n 's/^Feature Count: //p')
[[ -n $placed && $placed -gt 1000 && $rows -eq $placed ]] || fail "survey: $placed placed, $rows in the GeoPackage"
# Every ping of the simulated sounder a sounding in the GeoPackage.
pings=$(sed -n 's/.* \([0-9]*\) sounder pings.*/\1/p' "$log")
soundings=$(sed -n 's/.*survey: \([0-9]*\) depth soundings georeferenced.*/\1/p' "$log")
sounding_rows=$(ogrinfo -so "$build/demo-out/survey.gpkg" soundings | sed -n 's/^Feature Count: //p')
[[ -n $pings && $pings -gt 1000 && $soundings -eq $pings && $sounding_rows -eq $pings ]] ||
  fail "sounder: $pings pings, $soundings placed, $sounding_rows in the GeoPackage"
# Every speed-log reading one measurement (its VBW; the VHW of the same reading is not one).
readings=$(sed -n 's/.* \([0-9]*\) speed-log readings.*/\1/p' "$log")
log_measurements=$(sed -n 's/.*sensor log: [0-9]* bytes, \([0-9]*\) measurements.*/\1/p' "$log")
[[ -n $readings && $readings -gt 500 && $log_measurements -eq $readings ]] ||
  fail "speed log: $readings readings, $log_measurements measurements"
# The survey smoothed after it: every sample placed a second time, 10 Hz of smoothed states.
replaced=$(sed -n 's/.*: \([0-9]*\) of \([0-9]*\) water-quality samples placed again.*/\1 \2/p' "$log")
[[ -n $replaced && ${replaced% *} -eq $rows && ${replaced#* } -eq $rows ]] || fail "smooth: '$replaced' of $rows samples"
smoothed_rows=$(($(wc -l <"$build/demo-out/ekf_smoothed.csv") - 1))
[[ $smoothed_rows -gt 5000 ]] || fail "smooth: $smoothed_rows smoothed states"
grep -q '<svg' "$build/demo-out/survey.svg" || fail "no picture"
grep -q "^- $pings soundings, of which" "$build/demo-out/survey-summary.md" || fail "the report has no soundings section"
echo "demo: raw GPS $raw m, linear KF $fused m, EKF $ekf m; $received of $states states received over DDS; $rows samples and $sounding_rows soundings in the survey"
