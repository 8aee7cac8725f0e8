#!/usr/bin/env bash
# The method's and the parsers' tests once more under AddressSanitizer and UBSan (the asan
# preset): retarget/ (the method, scenes, curves), assets/ (BVH, glTF) and the fuzz corpora's
# replays. The GPU tests are left out (lavapipe under ASan takes many times longer and its code is
# not ours to instrument), and so, for now, are acquire/ (OpenCV) and the command line's unit
# tests. CI runs this after the README's test command; extra arguments go to ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
cd "$root"
if [[ ! -f build/asan/build.ninja ]]; then
  cmake --preset asan >/dev/null
fi
mapfile -t replays < <(sed -n 's/^build \(crowd_fuzz_replay_[a-z_]*\): phony.*/\1/p' build/asan/build.ninja)
cmake --build build/asan -j2 --target crowd_no_dlclose crowd_retarget_tests crowd_assets_tests "${replays[@]}"
ctest --preset asan -R '^(retarget|assets|fuzz)\.' "$@"
