#!/usr/bin/env bash
# The CPU test suite once more under AddressSanitizer and UBSan (the asan preset): the method,
# the file formats, acquisition, the command line's helpers and the parsers' fuzz corpora. The
# GPU tests are left out: lavapipe under ASan takes many times longer and its own code is not
# ours to instrument. CI runs this after the README's test command; extra arguments go to ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
cd "$root"
if [[ ! -f build/asan/build.ninja ]]; then
  cmake --preset asan >/dev/null
fi
targets=(crowd_retarget_tests crowd_assets_tests crowd_acquire_tests crowd_tools_tests crowd_viewer_unit_tests crowd_no_dlclose)
# The fuzz corpora's replay drivers, when this tree has them.
if grep -q "crowd_fuzz_replay" build/asan/build.ninja 2>/dev/null; then
  mapfile -t replays < <(sed -n 's/^build \(crowd_fuzz_replay_[a-z_]*\): phony.*/\1/p' build/asan/build.ninja)
  targets+=("${replays[@]}")
fi
cmake --build build/asan -j2 --target "${targets[@]}"
ctest --preset asan -R '^(retarget|assets|acquire|tools|fuzz|viewer)\.' -E '^viewer\.ViewerWindow|CaptureScenes' "$@"
