# Shared by scripts/demo and scripts/test: install what is missing, then
# configure (once) and build (incrementally) into $SEAFUSE_BUILD_DIR (build/).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SEAFUSE_BUILD_DIR:-$repo/build}"

"$repo/scripts/setup-deps"
if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${SEAFUSE_BUILD_TYPE:-RelWithDebInfo}" \
    -DSEAFUSE_SANITIZE="${SEAFUSE_SANITIZE:-OFF}" >/dev/null
fi
cmake --build "$build" -j "$(nproc)"
