# Shared by scripts/demo and scripts/test: install what is missing, then
# configure (once) and build (incrementally) into $SEAFUSE_BUILD_DIR (build/):
# the targets in $SEAFUSE_TARGETS (default: all), with ccache when it is installed.
# Each phase says how long it took.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SEAFUSE_BUILD_DIR:-$repo/build}"

phase_start=$SECONDS
phase_done() { echo "== $1 in $((SECONDS - phase_start)) s"; phase_start=$SECONDS; }

"$repo/scripts/setup-deps"
phase_done "dependencies checked"
if [[ ! -f "$build/build.ninja" ]]; then
  launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${SEAFUSE_BUILD_TYPE:-RelWithDebInfo}" \
    -DSEAFUSE_SANITIZE="${SEAFUSE_SANITIZE:-OFF}" "${launcher[@]}" >/dev/null
  phase_done "configured ($build)"
fi
# shellcheck disable=SC2086 # a list of targets
cmake --build "$build" -j "$(nproc)" --target ${SEAFUSE_TARGETS:-all}
phase_done "built ${SEAFUSE_TARGETS:-all}"
