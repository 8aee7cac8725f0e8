#!/usr/bin/env bash
# Fuzzes the parsers with libFuzzer, AddressSanitizer and UBSan (tests/fuzz/README.md):
#
#   tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#
# Configures build/fuzz with clang and -DCROWD_FUZZ=ON, builds only the fuzz targets, gathers each
# target's seeds (tests/fuzz/seeds.txt) into build/fuzz/corpus/TARGET, which keeps what earlier
# runs found, and runs the targets one after another, SECONDS_PER_TARGET each (default 60), also
# replaying tests/fuzz/regressions/TARGET. Prints the executions and crashes of each target and
# exits 1 when any crashed, leaving the crashing inputs in build/fuzz/crashes/TARGET and each run's
# output in build/fuzz/logs/TARGET.log.
# Environment: FUZZ_RUNS=N stops each target after N executions instead (the time still bounds
# it); FUZZ_JOBS sets the build's parallel jobs (default 1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/fuzz"
seeds="$root/tests/fuzz/seeds.txt"

seconds="${1:-60}"
if [[ ! "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET...] (seconds: a whole number > 0, got \"$seconds\")" >&2
  exit 2
fi
(($# > 0)) && shift
mapfile -t known < <(awk '/^[a-z_]+[ \t]/ && !seen[$1]++ { print $1 }' "$seeds")
targets=("$@")
((${#targets[@]} > 0)) || targets=("${known[@]}")
for target in "${targets[@]}"; do
  if [[ " ${known[*]} " != *" $target "* ]]; then
    echo "tools/fuzz.sh: unknown target \"$target\"; targets: ${known[*]}" >&2
    exit 2
  fi
done
runs="${FUZZ_RUNS:--1}"
if [[ ! "$runs" =~ ^(-1|[1-9][0-9]*)$ ]]; then
  echo "tools/fuzz.sh: FUZZ_RUNS: expected a whole number > 0, got \"$runs\"" >&2
  exit 2
fi

# Text formats need no more than this to reach every branch. A .glb carries its buffers: 128 KiB
# holds the shared RiggedFigure (48 KiB) and room to grow, while the textured CesiumMan and Fox
# (480 and 160 KiB) cost a quarter of a second an execution under the sanitizers; they are
# replayed by ctest instead.
max_len_of() {
  case "$1" in
    gltf) echo $((128 * 1024)) ;;
    *) echo $((64 * 1024)) ;;
  esac
}

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCROWD_FUZZ=ON >/dev/null
cmake --build "$build" -j "${FUZZ_JOBS:-1}" --target "${targets[@]/#/crowd_fuzz_}"

# A seed longer than -max_len would be cut, and what is left of it refused. A BVH goes in with its
# first three rows instead (cut inside the motion, every mutation would be refused for a missing
# row); another file is left out.
shorten_bvh() {
  awk 'tolower($0) ~ /^[ \t]*frames[ \t]*:/ { print "Frames: 3"; next }
       { print }
       counting && ++rows == 3 { exit }
       tolower($0) ~ /^[ \t]*frame[ \t]+time[ \t]*:/ { counting = 1 }' "$1"
}

gather_seeds() {
  local target="$1" corpus="$2" max_len="$3" name extensions folder path file extension
  while read -r name extensions folder; do
    [[ "$name" == "$target" ]] || continue
    path="$root/$folder"
    if [[ ! -d "$path" ]]; then
      echo "$target: seed folder $folder is absent, left out"
      continue
    fi
    for file in "$path"/*; do
      [[ -f "$file" ]] || continue
      for extension in ${extensions//,/ }; do
        [[ "$file" == *"$extension" ]] || continue
        if (($(stat -c %s "$file") <= max_len)); then
          cp "$file" "$corpus/"
        elif [[ "$target" == bvh ]]; then
          shorten_bvh "$file" >"$corpus/short-$(basename "$file")"
        else
          echo "$target: seed ${file#"$root"/} is longer than -max_len, left out"
        fi
      done
    done
  done < <(grep -E '^[a-z_]+[[:space:]]' "$seeds")
}

# What libFuzzer writes for a crash, a leak, a timeout or running out of memory.
count_crashes() {
  find "$1" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l
}

status=0
summary=()
mkdir -p "$build/logs"
for target in "${targets[@]}"; do
  corpus="$build/corpus/$target"
  crashes="$build/crashes/$target"
  log="$build/logs/$target.log"
  max_len="$(max_len_of "$target")"
  mkdir -p "$corpus" "$crashes"
  gather_seeds "$target" "$corpus" "$max_len"
  before="$(count_crashes "$crashes")"
  echo "== $target: ${seconds} s, -max_len=$max_len (log: ${log#"$root"/})"
  start="$(date +%s)"
  result=0
  "$build/tests/fuzz/crowd_fuzz_$target" -max_len="$max_len" -rss_limit_mb=2048 -timeout=10 \
    -max_total_time="$seconds" -runs="$runs" -print_final_stats=1 -artifact_prefix="$crashes/" \
    "$corpus" "$root/tests/fuzz/regressions/$target" >"$log" 2>&1 || result=$?
  elapsed=$(($(date +%s) - start))
  found=$(($(count_crashes "$crashes") - before))
  # libFuzzer's final statistics, or on a crash the last status line ("#12345 ...").
  executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  [[ -n "$executions" ]] || executions="$(grep -aoE '^#[0-9]+' "$log" | tail -n 1 | tr -d '#')"
  if ((result != 0)) && ((found == 0)); then
    found=1  # a failure libFuzzer wrote no input for (a crash while starting): the log says which
  fi
  ((found == 0)) || status=1
  summary+=("$(printf '%-14s %12s %8s %8s' "$target" "${executions:-?}" "$elapsed" "$found")")
  if ((found > 0)); then
    grep -aE '^(==[0-9]+==ERROR|SUMMARY|fuzz: |.*runtime error)' "$log" | cut -c 1-200 | head -n 5 || true
    echo "   crashing input(s) in ${crashes#"$root"/}/"
  fi
done

echo
printf '%-14s %12s %8s %8s\n' target executions seconds crashes
printf '%s\n' "${summary[@]}"
exit "$status"
