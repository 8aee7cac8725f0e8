#!/usr/bin/env bash
# The full benchmark (docs/benchmarks.md): set up, build a release, run `crowd bench` over
# 100 … 1,000,000 characters and tentacles of 2 … 16 links against the bare reference kernels and
# renderers (--baselines), measure capture throughput on the default scene (60 and 600 frames),
# run the kernel micro-benchmarks, draw the plots and write the report (benchmarks.md: every
# figure, ratio and goal of the run), all into bench/ (or the folder given with -o or --output).
# --update-docs also writes the report's measured part into docs/benchmarks.md and its plots
# beside it. Other arguments go to `crowd bench` and override the sweep's, e.g. --frame-count 30 for
# steadier medians or --counts 1000,10000 for a quick look. Takes about fifteen minutes on two
# cores.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="bench"
args=()
update_docs=0
while (($#)); do
  case "$1" in
    --update-docs) update_docs=1; shift ;;
    -o|--output) out="$2"; shift 2 ;;
    --output=*) out="${1#--output=}"; shift ;;
    *) args+=("$1"); shift ;;
  esac
done
"$root/tools/build.sh" release
cd "$root"
mkdir -p -m 700 "${XDG_RUNTIME_DIR:=/tmp/crowd-runtime-$(id -u)}" && export XDG_RUNTIME_DIR
build/release/tools/crowd bench --counts 100,300,1000,3000,10000,30000,100000,300000,1000000 \
  --joints 2,4,8,16 --joints-count 10000 --frame-count 5 --warmup 2 --baselines --capture 60,600 \
  -o "$out" "${args[@]}"
build/release/benchmarks/crowd_microbench --benchmark_out_format=json --benchmark_out="$out/microbench.json" \
  | tee "$out/microbench.txt"
/usr/bin/python3 tools/plot_bench.py "$out"
cp docs/benchmarks.md "$out/benchmarks.md"
/usr/bin/python3 tools/bench_report.py "$out" "$out/benchmarks.md"
if ((update_docs)); then /usr/bin/python3 tools/bench_report.py "$out" docs/benchmarks.md; fi
echo "results: $out/results.csv, $out/results.json, $out/microbench.txt; plots: $out/*.png; report: $out/benchmarks.md"
