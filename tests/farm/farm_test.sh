#!/usr/bin/env bash
# tests/farm/farm_test.sh CROWD CASE SCRATCH SOURCE: a farmed render (crowd render --shard,
# crowd merge, tools/slurm_render.sh) checked against one single-machine run, byte for byte.
# The Slurm cases bring up a one-node cluster in SCRATCH (slurm_cluster.sh) and always stop it.
set -uo pipefail
crowd="$1"; case_name="$2"; scratch="$3"; source="$4"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1

fail() { echo "FAIL ($case_name): $*"; for f in stdout stderr; do [[ -s $f ]] && { echo "--- $f"; tail -n 30 $f; }; done; exit 1; }
run() { "$crowd" "$@" >stdout 2>stderr; echo $?; }
expect_status() { [[ "$1" == "$2" ]] || fail "exit status $1, expected $2"; }
expect_in() { grep -qF -- "$2" "$1" || fail "$1 does not contain: $2"; }
scene="$source/scenes/default.json"
# Small enough for two cores: 60 characters, 8 frames at 160x90, with a pose dump.
job=(--characters 60 --size 160x90 --frames 0-7)

# The reference: one process renders the whole job.
single() {  # FOLDER DUMP
  expect_status "$(run render "$scene" "${job[@]}" -o "$1" --dump-poses "$2")" 0
}
# Every frame and the dump of FOLDER are byte-identical to REFERENCE's; stats.json agrees on what
# is not a time.
same_as() {  # FOLDER REFERENCE DUMP FRAMES
  local f n=0
  for f in "$2"/frame_*.png; do
    [[ -e "$f" ]] || break
    cmp -s "$f" "$1/${f#"$2"/}" || fail "$1/${f#"$2"/} differs from the single run's"
    n=$((n + 1))
  done
  [[ "$n" == "$4" ]] || fail "$n frames compared, expected $4"
  [[ "$(ls "$1" | grep -c '^frame_')" == "$4" ]] || fail "$1 holds $(ls "$1" | grep -c '^frame_') frames, expected $4"
  cmp -s "$2/$3" "$1/$3" || fail "$1/$3 differs from the single run's"
  python3 - "$1/stats.json" "$2/stats.json" <<'PY' || fail "$1/stats.json disagrees with the single run's"
import json, sys
merged, single = (json.load(open(p)) for p in sys.argv[1:3])
for key in ("scene", "seed", "width", "height", "characters", "kinds", "curve", "capsules_max", "reach"):
    assert merged[key] == single[key], (key, merged[key], single[key])
assert [f["frame"] for f in merged["frames"]] == [f["frame"] for f in single["frames"]]
for m, s in zip(merged["frames"], single["frames"]):
    for key in ("characters_drawn", "capsules_drawn", "triangles_drawn", "chains_solved", "missed_targets"):
        assert m[key] == s[key], (m["frame"], key, m[key], s[key])
    assert abs(m["mean_effector_error_m"] - s["mean_effector_error_m"]) <= 1e-9 + 1e-6 * s["mean_effector_error_m"]
    assert m["max_effector_error_m"] == s["max_effector_error_m"]
for key in ("frames", "missed_targets", "max_effector_error_m"):
    assert merged["summary"][key] == single["summary"][key], key
assert len(merged["shards"]) >= 2
PY
}

# A one-node Slurm cluster for this case, stopped however the case ends.
# Its state, spool and sockets live in a short folder of /tmp (a socket path holds 107 bytes, and
# the build tree may be deep), linked from the scratch folder for a look after a failure.
cluster() {
  local conf status
  cluster_dir="$(mktemp -d /tmp/crowd-slurm.XXXXXX)" || fail "mktemp"
  ln -sfn "$cluster_dir" "$scratch/cluster"
  conf="$(bash "$source/tests/farm/slurm_cluster.sh" start "$cluster_dir" 2>cluster.err)"; status=$?
  [[ "$status" == 77 ]] && { cat cluster.err; rm -rf "$cluster_dir"; exit 77; }
  [[ "$status" == 0 ]] || { cat cluster.err; rm -rf "$cluster_dir"; fail "the one-node Slurm cluster did not start"; }
  # Stopped however the case ends; its logs are kept only when the case failed.
  trap 'status=$?; bash "$source/tests/farm/slurm_cluster.sh" stop "$cluster_dir"; ((status == 0)) && rm -rf "$cluster_dir"; exit $status' EXIT
  export SLURM_CONF="$conf"
}
# Waits (up to 240 s) until job ID has no task pending, running or completing.
wait_job() {
  for _ in $(seq 1200); do
    [[ -z "$(squeue -h -j "$1" -t PD,R,CG,CF -o %i 2>/dev/null)" ]] && return 0
    # A launch the node refused is requeued and held for ever: say so now, with slurmd's words.
    if squeue -h -j "$1" -o %r 2>/dev/null | grep -q "launch failed"; then
      squeue; grep -h error "$cluster_dir/log/slurmd.log" | tail -n 5; fail "job $1: the node could not launch it"
    fi
    sleep 0.2
  done
  squeue; fail "job $1 did not finish within 240 s"
}
job_state() { scontrol show job "$1" -o | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2; }
farm() {  # slurm_render.sh options...: submits, and sets render_job and merge_job from what it prints
  bash "$source/tools/slurm_render.sh" "$scene" --crowd "$crowd" "$@" >farm.out 2>farm.err || {
    cat farm.out farm.err; fail "slurm_render.sh failed"; }
  render_job="$(sed -n 's/^render: job \([0-9]*\).*/\1/p' farm.out)"
  merge_job="$(sed -n 's/^merge:  job \([0-9]*\).*/\1/p' farm.out)"
  [[ -n "$merge_job" ]] || { cat farm.out; fail "slurm_render.sh printed no merge job"; }
}

case "$case_name" in
  shards_match_single_run)
    # Frame shards (3, uneven: 2+3+3 frames) and character shards (4 of 60), merged, against one run.
    single single poses.csv
    for i in 0 1 2; do expect_status "$(run render "$scene" "${job[@]}" -o frames --shard $i/3 --dump-poses poses.csv)" 0; done
    expect_in stdout "shard:      2 of 3 by frames: frames 5-7"
    [[ -s frames/shard-1-of-3/manifest.json && ! -e frames/stats.json ]] || fail "shards did not write their own folders only"
    expect_status "$(run merge frames)" 0
    expect_in stdout "merged:     3 shards by frames"
    same_as frames single poses.csv 8
    # Merging again gives the same files.
    cp frames/poses.csv first-merge.csv
    expect_status "$(run merge frames)" 0
    cmp -s first-merge.csv frames/poses.csv || fail "a second merge wrote another dump"
    # A merge of the same shards rendered again without a dump removes the earlier merge's dump:
    # the folder never mixes two merges' files.
    for i in 0 1 2; do expect_status "$(run render "$scene" "${job[@]}" -o frames --shard $i/3)" 0; done
    expect_status "$(run merge frames)" 0
    [[ ! -e frames/poses.csv ]] || fail "the earlier merge's dump is still there"
    # A scene whose reach changes targets (tentacles fitted to their reach): the merged reach tally
    # counts every character's frames over the whole job, as one run does.
    tentacles=(--size 96x64 --frames 0-5)
    expect_status "$(run render "$source/scenes/tentacles.json" "${tentacles[@]}" -o single-tentacles)" 0
    for i in 0 1 2; do
      expect_status "$(run render "$source/scenes/tentacles.json" "${tentacles[@]}" -o tentacles --shard $i/3)" 0
    done
    expect_status "$(run merge tentacles)" 0
    python3 - tentacles/stats.json single-tentacles/stats.json <<'PY' || fail "tentacles: merged reach differs from the single run's"
import json, sys
merged, single = (json.load(open(p)) for p in sys.argv[1:3])
assert single["reach"]["characters_affected"] > 0, "the scene no longer exercises the reach"
assert merged["reach"] == single["reach"], (merged["reach"]["characters"][:2], single["reach"]["characters"][:2])
assert merged["summary"]["frames_measured"] == 3, merged["summary"]  # each 2-frame shard's first left out
PY
    for f in single-tentacles/frame_*.png; do cmp -s "$f" "tentacles/${f#single-tentacles/}" || fail "tentacles: $f differs"; done
    # A video the shards ask for is made by the merge, from the merged frames.
    if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
      for i in 0 1; do expect_status "$(run render "$scene" "${job[@]}" -o video --shard $i/2 --video crowd.mp4)" 0; done
      [[ ! -e video/shard-0-of-2/crowd.mp4 ]] || fail "a shard encoded the video"
      expect_status "$(run merge video)" 0
      expect_in stdout "video:      video/crowd.mp4"
      frames="$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 video/crowd.mp4)"
      [[ "$frames" == 8 ]] || fail "the merged video has $frames frames, expected 8"
    fi
    # Character shards: JSON lines this time; no frames.
    expect_status "$(run render "$scene" "${job[@]}" -o single-json --dump-poses poses.jsonl)" 0
    for i in 0 1 2 3; do
      expect_status "$(run render "$scene" "${job[@]}" -o characters --shard $i/4 --shard-by characters --dump-poses poses.jsonl)" 0
    done
    expect_in stdout "characters 45-59"
    [[ -z "$(ls characters/shard-0-of-4 | grep '^frame_')" ]] || fail "a character shard wrote frames"
    expect_status "$(run merge characters)" 0
    cmp -s single-json/poses.jsonl characters/poses.jsonl || fail "merged character shards' dump differs from the single run's"
    python3 - characters/stats.json single-json/stats.json <<'PY' || fail "character shards' stats.json"
import json, sys
merged, single = (json.load(open(p)) for p in sys.argv[1:3])
assert merged["characters"] == single["characters"] == 60
assert merged["reach"] == single["reach"], "reach"
for m, s in zip(merged["frames"], single["frames"]):
    for key in ("characters_drawn", "chains_solved", "missed_targets"):
        assert m[key] == s[key], (key, m[key], s[key])
PY
    ;;
  merge_refuses)
    for i in 0 1 2; do expect_status "$(run render "$scene" "${job[@]}" -o farm --shard $i/3 --dump-poses poses.csv)" 0; done
    snapshot() { (cd farm && find . -type f -printf '%p %s\n' | sort); }
    refuse() {  # WHAT MESSAGE: merge must exit 2 saying MESSAGE and write nothing into farm/
      local before; before="$(snapshot)"
      expect_status "$(run merge farm)" 2
      expect_in stderr "$2"
      expect_in stderr "nothing was merged"
      [[ "$(snapshot)" == "$before" ]] || fail "$1: merge changed farm/ although it refused"
    }
    # A missing shard.
    mv farm/shard-1-of-3 away
    refuse missing "farm/shard-1-of-3: missing (the shard has not run)"
    expect_status "$(run merge farm --pending 3)" 0; [[ "$(cat stdout)" == 1 ]] || fail "--pending said $(cat stdout)"
    mv away farm/shard-1-of-3
    # A shard killed before it finished (no manifest).
    mv farm/shard-2-of-3/manifest.json manifest.away
    refuse unfinished "farm/shard-2-of-3: incomplete (no manifest.json: the shard did not finish)"
    mv manifest.away farm/shard-2-of-3/manifest.json
    # A frame cut short, and one changed in place (same size).
    cp farm/shard-0-of-3/frame_00001.png frame.bak
    truncate -s 100 farm/shard-0-of-3/frame_00001.png
    refuse truncated "farm/shard-0-of-3/frame_00001.png: 100 bytes, the manifest says"
    cp frame.bak farm/shard-0-of-3/frame_00001.png
    printf 'X' | dd of=farm/shard-0-of-3/frame_00001.png bs=1 seek=200 conv=notrunc status=none
    refuse changed "farm/shard-0-of-3/frame_00001.png: checksum"
    expect_status "$(run merge farm --pending 3)" 0; [[ "$(cat stdout)" == 0 ]] || fail "--pending said $(cat stdout)"
    cp frame.bak farm/shard-0-of-3/frame_00001.png
    # A shard of another job (another image size).
    cp -r farm/shard-2-of-3 shard2.bak
    expect_status "$(run render "$scene" --characters 60 --size 160x96 --frames 0-7 -o farm --shard 2/3 --dump-poses poses.csv)" 0
    refuse mismatched "farm/shard-2-of-3: part of another job than farm/shard-0-of-3 (size [160,96] against [160,90])"
    rm -rf farm/shard-2-of-3; mv shard2.bak farm/shard-2-of-3
    # Hand-edited manifests: a name that leaves the folder, a frame left out of the list.
    cp farm/shard-0-of-3/manifest.json manifest.bak
    edit_manifest() { python3 - farm/shard-0-of-3/manifest.json "$1" <<'PY'
import json, sys
path, what = sys.argv[1:3]
m = json.load(open(path))
if what == "escape":
    m["job"]["dump_poses"] = "../escape.csv"
else:
    m["files"] = [f for f in m["files"] if f["name"] != "frame_00001.png"]
json.dump(m, open(path, "w"))
PY
    }
    edit_manifest escape
    refuse escape "job: dump_poses is not a bare file name or null"
    cp manifest.bak farm/shard-0-of-3/manifest.json
    edit_manifest unlisted
    refuse unlisted "farm/shard-0-of-3: its manifest does not list frame_00001.png"
    cp manifest.bak farm/shard-0-of-3/manifest.json
    # Shards of two splits.
    mkdir farm/shard-0-of-2
    refuse splits "holds shards of 2 different splits (of-2, of-3)"
    rmdir farm/shard-0-of-2
    # Folders and manifests that are not what they seem.
    mkdir farm/shard-0-of-0 farm/shard-0-of-99999999999
    expect_status "$(run merge farm --pending 3)" 0; [[ -z "$(cat stdout)" ]] || fail "--pending said $(cat stdout)"
    rmdir farm/shard-0-of-0 farm/shard-0-of-99999999999
    expect_status "$(run merge farm --pending 0)" 2; expect_in stderr "--pending 0: expected a shard count from 1 to"
    mv farm/shard-1-of-3 shard1.real; ln -s "$PWD/shard1.real" farm/shard-1-of-3
    refuse linked-folder "farm/shard-1-of-3: is a symbolic link"
    expect_status "$(run render "$scene" "${job[@]}" -o farm --shard 1/3)" 2; expect_in stderr "is a symbolic link; a shard writes only"
    rm farm/shard-1-of-3; mv shard1.real farm/shard-1-of-3
    mv farm/shard-2-of-3/manifest.json manifest.away; mkfifo farm/shard-2-of-3/manifest.json
    expect_status "$(timeout 20 "$crowd" merge farm >stdout 2>stderr; echo $?)" 2
    expect_in stderr "manifest.json: not a shard manifest (expected a regular file)"
    rm farm/shard-2-of-3/manifest.json; echo '{"format": 1}' > farm/shard-2-of-3/manifest.json
    refuse format-number "manifest.json: not a shard manifest (format is not"
    mv manifest.away farm/shard-2-of-3/manifest.json
    # Shards of two complete jobs: --pending cannot resolve that by rendering again.
    cp -r farm/shard-2-of-3 shard2.bak
    expect_status "$(run render "$scene" --characters 60 --size 160x96 --frames 0-7 -o farm --shard 2/3 --dump-poses poses.csv)" 0
    expect_status "$(run merge farm --pending 3)" 2; expect_in stderr "farm/shard-2-of-3: part of another job than farm/shard-0-of-3"
    rm -rf farm/shard-2-of-3; mv shard2.bak farm/shard-2-of-3
    # Now everything is there: the merge succeeds, and --pending lists nothing.
    expect_status "$(run merge farm)" 0
    expect_status "$(run merge farm --pending 3)" 0; [[ -z "$(cat stdout)" ]] || fail "--pending said $(cat stdout)"
    # What a shard refuses before any work.
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard 3/3)" 2; expect_in stderr "I must be between 0 and N - 1"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard 1/9)" 2; expect_in stderr "the job has 8 frames, fewer than its shards"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard x)" 2; expect_in stderr "--shard x: not a shard"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard 0/2 --shard-by rows)" 2; expect_in stderr "expected frames or characters"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard-by characters)" 2; expect_in stderr "needs --shard I/N"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard 0/2 --dump-poses sub/poses.csv)" 2; expect_in stderr "give a bare file name"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard 0/2 --shard-by characters --video a.mp4)" 2; expect_in stderr "character shards render no frames"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard 0/2 --export-bvh bvh)" 2; expect_in stderr "not merged across shards"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --shard 0/2 --dump-poses a.mp4 --video a.mp4)" 2; expect_in stderr "is also the --dump-poses output"
    expect_status "$(run render "$scene" "${job[@]}" -o bad --dump-poses a.mp4 --video a.mp4)" 2; expect_in stderr "is also the --dump-poses output"
    [[ ! -e bad ]] || fail "a refused shard wrote bad/"
    expect_status "$(run merge nothing-here)" 2; expect_in stderr "nothing-here: not a folder"
    mkdir empty; expect_status "$(run merge empty)" 2; expect_in stderr "no shards to merge" ;;
  slurm_array_matches_single_run)
    cluster
    start=$EPOCHREALTIME; single single poses.csv; single_s=$(awk "BEGIN { print $EPOCHREALTIME - $start }")
    start=$EPOCHREALTIME
    farm -o farm --shards 4 --job-name=crowd-test -- "${job[@]}" --dump-poses poses.csv
    [[ -n "$render_job" ]] || fail "no render job submitted"
    wait_job "$render_job"; wait_job "$merge_job"
    farm_s=$(awk "BEGIN { print $EPOCHREALTIME - $start }")
    [[ "$(job_state "$merge_job")" == COMPLETED ]] || { cat farm/slurm/*.out; fail "merge job $merge_job: $(job_state "$merge_job")"; }
    for i in 0 1 2 3; do [[ -s farm/slurm/shard-$i.out ]] || fail "no log of shard $i"; done
    same_as farm single poses.csv 8
    echo "wall time: one process $single_s s, 4-shard Slurm array + merge $farm_s s (one node, $(nproc) cores)"
    # Resubmitting a finished job renders nothing and merges again.
    farm -o farm --shards 4 -- "${job[@]}" --dump-poses poses.csv
    expect_in farm.out "every shard of 4 is complete"
    wait_job "$merge_job"
    [[ "$(job_state "$merge_job")" == COMPLETED ]] || fail "the second merge job: $(job_state "$merge_job")"
    # Asking for another job into the same folder is refused, not merged from the old shards.
    bash "$source/tools/slurm_render.sh" "$scene" --crowd "$crowd" -o farm --shards 4 -- --characters 60 --size 160x90 \
      --frames 0-9 >farm.out 2>farm.err && fail "slurm_render.sh took another job into a folder of shards"
    expect_in farm.err "holds shards of another request"
    # So is a submission while the farm's jobs are still queued.
    farm -o held --shards 2 --hold -- "${job[@]}"
    bash "$source/tools/slurm_render.sh" "$scene" --crowd "$crowd" -o held --shards 2 -- "${job[@]}" >farm.out 2>farm.err \
      && fail "slurm_render.sh submitted the same shards twice"
    expect_in farm.err "are still queued or running"
    scancel "$render_job" "$merge_job" ;;
  slurm_cancel_and_resume)
    cluster
    single single poses.csv
    # Held, so that shard 2 can be cancelled before it runs; then released.
    farm -o farm --shards 4 --hold -- "${job[@]}" --dump-poses poses.csv
    scancel "${render_job}_2" || fail "scancel ${render_job}_2"
    scontrol release "$render_job" "$merge_job" || fail "scontrol release"
    wait_job "$render_job"
    # The merge waits on every task's success, so it never runs: cancel it and merge by hand.
    sleep 1
    [[ "$(job_state "$merge_job")" == PENDING ]] || fail "merge job $merge_job is $(job_state "$merge_job"), expected still PENDING"
    scancel "$merge_job"
    expect_status "$(run merge farm)" 2
    expect_in stderr "farm/shard-2-of-4: missing (the shard has not run)"
    [[ -z "$(ls farm | grep '^frame_')" && ! -e farm/stats.json ]] || fail "the refused merge wrote into farm/"
    # Resume: only shard 2 goes again.
    farm -o farm --shards 4 -- "${job[@]}" --dump-poses poses.csv
    expect_in farm.out "shards 2 of 4"
    wait_job "$render_job"; wait_job "$merge_job"
    [[ "$(job_state "$merge_job")" == COMPLETED ]] || { cat farm/slurm/*.out; fail "merge job after the resume: $(job_state "$merge_job")"; }
    same_as farm single poses.csv 8 ;;
  *) fail "unknown case" ;;
esac
echo "PASS ($case_name)"
