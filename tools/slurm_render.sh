#!/usr/bin/env bash
# tools/slurm_render.sh SCENE -o DIR --shards N [--shard-by frames|characters] [--crowd PATH]
#                       [sbatch options...] [-- crowd render options...]
#
# Renders SCENE on a Slurm cluster as N shards: one job array (a task per shard, each running
# `crowd render SCENE -o DIR --shard I/N`) and a merge job that runs `crowd merge DIR` once every
# task has succeeded (--dependency=afterok). Prints both job ids. DIR must be on storage every node
# sees (docs/farm.md).
#
# Run it again to resume: it asks `crowd merge DIR --pending N` which shards are missing or
# incomplete and submits only those (and the merge). Options it does not know go to sbatch
# (partition, time, account, --gres for GPU nodes, --hold, ...); options after `--` go to
# crowd render (--characters, --dump-poses NAME, --video NAME, --validate, ...). GPU requests
# (--gres, --gpus*) are passed to the render tasks only: the merge needs none.
set -euo pipefail

usage() { sed -n '2,3p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
fail() { echo "slurm_render: $*" >&2; exit 2; }

scene=""; out=""; shards=""; shard_by="frames"; crowd="${CROWD:-}"
sbatch_options=(); render_options=()
# SCENE first: after it, a word that is not an option is the value of the sbatch option before it
# (--partition gpu).
case "${1:-}" in
  -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  ""|-*) fail "the scene comes first: tools/slurm_render.sh SCENE -o DIR --shards N [sbatch options] [-- render options]" ;;
esac
scene="$1"; shift
while (($#)); do
  case "$1" in
    -o|--output) out="${2:?}"; shift 2 ;;
    --shards) shards="${2:?}"; shift 2 ;;
    --shard-by) shard_by="${2:?}"; shift 2 ;;
    --crowd) crowd="${2:?}"; shift 2 ;;
    --) shift; render_options=("$@"); break ;;
    -*) sbatch_options+=("$1"); shift ;;
    *) sbatch_options+=("$1"); shift ;;
  esac
done
[[ -n "$scene" && -n "$out" && -n "$shards" ]] || usage
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards $shards: expected a positive count"
[[ "$shard_by" == frames || "$shard_by" == characters ]] || fail "--shard-by $shard_by: expected frames or characters"
command -v sbatch >/dev/null || fail "sbatch is not on PATH (Slurm's client commands; Debian: slurm-client)"

# The crowd program: --crowd, $CROWD, crowd on PATH, or this checkout's build.
if [[ -z "$crowd" ]]; then
  crowd="$(command -v crowd || true)"
  [[ -n "$crowd" ]] || crowd="$(cd "$(dirname "$0")/.." && pwd)/build/release/tools/crowd"
fi
[[ -x "$crowd" ]] || fail "crowd program $crowd is not there; build it (tools/build.sh) or pass --crowd PATH"
# Absolute paths: the tasks start in the submission folder, but say where they read and write.
crowd="$(cd "$(dirname "$crowd")" && pwd)/$(basename "$crowd")"
[[ -f "$scene" ]] || fail "$scene: no such scene file"
scene="$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
logs="$out/slurm"
mkdir -p "$logs"

# Options naming a GPU go to the render tasks only (sbatch refuses per-GPU options on a job that
# asks for no GPU).
merge_options=()
skip_next=0
for option in "${sbatch_options[@]}"; do
  if ((skip_next)); then skip_next=0; continue; fi
  case "$option" in
    --gres=*|--gpus=*|--gpus-per-*=*|--*-per-gpu=*|--gpu-*=*|-G?*) ;;
    --gres|--gpus|--gpus-per-*|--*-per-gpu|--gpu-*|-G) skip_next=1 ;;
    *) merge_options+=("$option") ;;
  esac
done

# Jobs of this farm still queued or running would render the same shards twice (and a second
# task would take the first one's staging folder for abandoned): wait for them or cancel them.
tag="crowd-farm:$out"
active=()
while IFS='|' read -r id comment; do
  [[ "$comment" == "$tag" ]] && active+=("$id")
done < <(squeue -h -t PD,R,CG,CF,S -o '%i|%k' 2>/dev/null || true)
if ((${#active[@]})); then
  fail "jobs of $out are still queued or running (${active[*]}); wait for them to end or scancel them, then run this again"
fi
# Slurm expands % in --output names.
log_dir="${logs//%/%%}"

# A batch script per submission, its arguments quoted once, so that names with spaces survive.
render_script="$logs/render.sbatch"
{
  echo "#!/usr/bin/env bash"
  echo "# crowd render shard \$SLURM_ARRAY_TASK_ID of $shards (written by tools/slurm_render.sh)"
  printf 'exec %q render %q -o %q --shard "$SLURM_ARRAY_TASK_ID/%d" --shard-by %q' \
    "$crowd" "$scene" "$out" "$shards" "$shard_by"
  for option in "${render_options[@]}"; do printf ' %q' "$option"; done
  echo
} > "$render_script.tmp"
mv "$render_script.tmp" "$render_script"
merge_script="$logs/merge.sbatch"
{
  echo "#!/usr/bin/env bash"
  printf 'exec %q merge %q\n' "$crowd" "$out"
} > "$merge_script.tmp"
mv "$merge_script.tmp" "$merge_script"

# What was asked for, recorded in DIR: a resume must ask for the same job, or the shards already
# there (complete, but of the earlier job) would be merged as if they were the new one's.
request="$logs/request"
{
  printf 'scene %q crc %s\n' "$scene" "$(cksum < "$scene" | cut -d' ' -f1)"
  printf 'shards %s by %s\n' "$shards" "$shard_by"
  printf 'render'; for option in "${render_options[@]}"; do printf ' %q' "$option"; done; echo
} > "$request.new"
if [[ -f "$request" ]] && ! cmp -s "$request" "$request.new" && compgen -G "$out/shard-*-of-*" >/dev/null; then
  echo "slurm_render: $out holds shards of another request:" >&2
  diff "$request" "$request.new" | sed -n 's/^[<>] /  /p' >&2
  rm -f "$request.new"
  fail "render into a new folder, or remove $out/shard-*-of-* to start over"
fi
mv "$request.new" "$request"

pending="$("$crowd" merge "$out" --pending "$shards")" || fail "crowd merge --pending failed (above); nothing was submitted"
dependency=()
if [[ -n "$pending" ]]; then
  render_job="$(sbatch --parsable --job-name=crowd-render --comment="$tag" --array="$pending" \
    --output="$log_dir/shard-%a.out" "${sbatch_options[@]}" "$render_script")"
  render_job="${render_job%%;*}"
  dependency=(--dependency="afterok:$render_job")
  echo "render: job $render_job, shards $pending of $shards"
else
  echo "render: every shard of $shards is complete; nothing to render"
fi
merge_job="$(sbatch --parsable --job-name=crowd-merge --comment="$tag" --output="$log_dir/merge.out" "${dependency[@]}" \
  "${merge_options[@]}" "$merge_script")"
merge_job="${merge_job%%;*}"
echo "merge:  job $merge_job -> $out"
