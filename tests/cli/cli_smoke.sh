#!/usr/bin/env bash
# cli_smoke.sh CROWD CASE SCRATCH SOURCE: one user-level check of the `crowd` command.
# Bad input must exit 2 with a message that names the file or option, and write nothing.
set -uo pipefail
crowd="$1"; case_name="$2"; scratch="$3"; source="$4"
chromosome="$source/../shared/data/curves/tehchin_chromosome_60.csv"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1

fail() { echo "FAIL ($case_name): $*"; echo "--- stdout"; cat stdout 2>/dev/null; echo "--- stderr"; cat stderr 2>/dev/null; exit 1; }
run() { "$crowd" "$@" >stdout 2>stderr; echo $?; }
# `run` on a virtual X display, for the viewer. need_xvfb skips the case (exit 77) without xvfb-run;
# call it outside $(...), where its exit ends the script.
# A case that cannot run here says why and exits 77, which ctest reports as Skipped.
skip() { echo "SKIP ($case_name): $1"; exit 77; }
need_xvfb() { command -v xvfb-run >/dev/null || { skip "xvfb-run is not installed (Debian: xvfb)"; }; }
run_x() { xvfb-run -a -s "-screen 0 1280x720x24" "$crowd" "$@" >stdout 2>stderr; echo $?; }
expect_status() { [[ "$1" == "$2" ]] || fail "exit status $1, expected $2"; }
expect_in() { grep -qF -- "$2" "$1" || fail "$1 does not contain: $2"; }
expect_nothing_written() { [[ ! -e "$1" ]] || fail "$1 was created although the command failed"; }
# An extended regular expression, for messages that must say file:line:column.
expect_match() { grep -qE -- "$2" "$1" || fail "$1 does not match: $2"; }
# Nothing but the named inputs in the scratch folder: no output folder, dump, video or temporary.
expect_only() {
  local extra
  extra="$(ls -A | grep -vxF -e stdout -e stderr $(printf -- '-e %s ' "$@"))"
  [[ -z "$extra" ]] || fail "written although the command failed: $extra"
}
# The shipped stored curve, by absolute path, for the scenes the cases write into the scratch folder.
wave="$source/scenes/curves/hand_wave.json"

case "$case_name" in
  version)
    expect_status "$(run --version)" 0; expect_in stdout "crowd " ;;
  help)
    expect_status "$(run --help)" 0; expect_in stdout "render"; expect_in stdout "info"; expect_in stdout "view"; expect_in stdout "merge"
    expect_status "$(run merge --help)" 0; expect_in stdout "--pending"; expect_status "$(run render --help)" 0; expect_in stdout "--shard-by"
    expect_status "$(run render --help)" 0; expect_in stdout "--frames"; expect_in stdout "--size"
    expect_status "$(run info --help)" 0
    expect_status "$(run)" 2
    expect_status "$(run frobnicate)" 2 ;;
  info)
    expect_status "$(run info --validate)" 0; expect_in stdout "llvmpipe"; expect_in stdout "max storage buffer range"
    # CROWD_VALIDATE reads as a switch: false and off mean off, a typo is refused.
    for off in 0 false off; do
      expect_status "$(CROWD_VALIDATE=$off run info)" 0; expect_match stdout "^validation: +off"
    done
    for on in 1 true on; do
      expect_status "$(CROWD_VALIDATE=$on run info)" 0; expect_match stdout "^validation: +on"
    done
    expect_status "$(CROWD_VALIDATE=maybe run info)" 2
    expect_in stderr "CROWD_VALIDATE=maybe: expected 0, 1, false, true, off or on" ;;
  render_default)
    expect_status "$(run render --validate -o out --frames 0-4 --size 320x180)" 0
    for f in 0 1 2 3 4; do [[ -s out/frame_0000$f.png ]] || fail "out/frame_0000$f.png missing"; done
    [[ -s out/stats.json ]] || fail "out/stats.json missing"
    python3 - out/stats.json <<'PY' || fail "stats.json content"
import json, math, sys
s = json.load(open(sys.argv[1]))
assert s["scene"] == "default" and s["characters"] == 300 and (s["width"], s["height"]) == (320, 180), s
assert s["kinds"] == [{"name": "humanoid", "joints": 21, "chain": "left_arm", "mirror_chain": "right_arm"}], s["kinds"]
assert s["curve"].endswith("curves/hand_wave.json"), s["curve"]
assert s["capsules_max"] == 300 * 20, s["capsules_max"]  # 21 joints: 20 bones a character
frames = s["frames"]
assert [f["frame"] for f in frames] == [0, 1, 2, 3, 4], frames
keys = {"frame", "wall_ms", "gpu_compute_ms", "gpu_render_ms", "characters_drawn", "characters_coarse",
        "characters_distant", "characters_skinned", "capsules_drawn", "triangles_drawn", "chains_solved", "mean_effector_error_m", "max_effector_error_m", "clamped_fraction",
        "dropped_fraction", "missed_targets"}
for f in frames:
    assert set(f) == keys, sorted(set(f) ^ keys)
    assert all(isinstance(f[k], (int, float)) and math.isfinite(f[k]) and f[k] >= 0 for k in keys), f
    assert 0 < f["characters_drawn"] <= 300, f
    assert f["characters_coarse"] + f["characters_distant"] <= f["characters_drawn"], f
    assert 0 < f["capsules_drawn"] <= s["capsules_max"], f
    assert f["characters_skinned"] == 0 and f["triangles_drawn"] == 2 * f["capsules_drawn"], f  # capsule quads only
    assert f["chains_solved"] == 600, f  # left arm and its mirror, every character
    assert f["mean_effector_error_m"] <= f["max_effector_error_m"] < 0.05, f
    assert f["clamped_fraction"] <= 1 and f["dropped_fraction"] == 0 and f["missed_targets"] == 0, f
m = s["summary"]
assert m["missed_targets"] == 0 and m["dropped_fraction"] == 0, m
reach = s["reach"]  # per kind, and the characters the reach touched
assert [k["name"] for k in reach["kinds"]] == ["humanoid"], reach
kind = reach["kinds"][0]
assert kind["targets"] == 5 * 600 and kind["missed"] == 0 and kind["target"] == "scaled" and kind["reach"] == "clamp", kind
assert abs(kind["clamped"] / kind["targets"] - m["clamped_fraction"]) < 1e-9, (kind, m)
assert reach["characters_affected"] == len(reach["characters"]), reach
assert sum(c["clamped"] for c in reach["characters"]) == kind["clamped"], reach
assert m["frames"] == 5 and m["frames_measured"] == 4, m
assert math.isclose(m["max_effector_error_m"], max(f["max_effector_error_m"] for f in frames)), m
assert abs(m["mean_effector_error_m"] - sum(f["mean_effector_error_m"] for f in frames) / 5) < 1e-9, m
assert abs(m["clamped_fraction"] - sum(f["clamped_fraction"] for f in frames) / 5) < 1e-9, m
PY
    ls -A out | grep -q tmp && fail "temporary files left in out/"
    expect_in stdout "llvmpipe"; expect_in stdout "characters"; expect_in stdout "mean error" ;;
  missing_scene)
    expect_status "$(run render no/such/scene.json -o out)" 2
    expect_in stderr "no/such/scene.json"; expect_nothing_written out ;;
  malformed_scene)
    printf '{\n  "characters": {\n    "count": 5,\n  }\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_in stderr "bad.json:4"; expect_nothing_written out
    # Nested 100,000 deep: refused with its position, not a stack overflow.
    python3 -c 'print("{\"characters\": " + "[" * 100000 + "]" * 100000 + "}")' > deep.json
    expect_status "$(run render deep.json -o out)" 2
    expect_in stderr "deep.json:1:143: expected arrays and objects nested at most 128 deep"; expect_nothing_written out
    # A FIFO as the scene or the curve: refused at once instead of waiting for a writer.
    mkfifo pipe.json pipe.csv
    expect_status "$(timeout 60 "$crowd" render pipe.json -o out >stdout 2>stderr; echo $?)" 2
    expect_in stderr "pipe.json: cannot read scene"; expect_in stderr "expected a regular file, got a FIFO"
    expect_status "$(timeout 60 "$crowd" curve vectorize pipe.csv -o curve.json >stdout 2>stderr; echo $?)" 2
    expect_in stderr "expected a regular file, got a FIFO"; expect_nothing_written out; expect_nothing_written curve.json ;;
  unknown_field)
    printf '{\n  "characters": {"count": 5, "colour": [1, 0, 0]}\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_in stderr "bad.json"; expect_in stderr "colour"; expect_nothing_written out ;;
  negative_count)
    printf '{"characters": {"count": -3}}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_in stderr "characters.count"; expect_nothing_written out ;;
  bad_frames)
    expect_status "$(run render --frames 9-2 -o out)" 2
    expect_in stderr "--frames"; expect_nothing_written out
    expect_status "$(run render --size 10x10 -o out)" 2
    expect_in stderr "--size"; expect_nothing_written out
    expect_status "$(run render --frames 2147483647 -o out)" 2
    expect_in stderr "--frames"; expect_nothing_written out ;;
  unwritable_output)
    echo "a file" > blocker
    expect_status "$(run render -o blocker/out)" 2
    expect_in stderr "blocker/out"; [[ "$(cat blocker)" == "a file" ]] || fail "blocker was modified"
    expect_status "$(run render -o /proc/crowd-cannot-write-here)" 2   # fails even as root
    expect_in stderr "/proc/crowd-cannot-write-here"
    # An output that is a symbolic link, a pipe or a device is refused, and left as it was: the
    # final rename would replace it (run as root, it replaced a device node).
    python3 -c 'print("x,y"); [print(f"{i/20},{(i/20)**2}") for i in range(12)]' > curve.csv
    echo "theirs" > theirs.json; ln -s theirs.json link.json; mkfifo pipe.json
    expect_status "$(run curve vectorize curve.csv -o link.json)" 2
    expect_in stderr "link.json: is a symbolic link; an output replaces only a regular file"
    [[ -L link.json && "$(cat theirs.json)" == "theirs" ]] || fail "the link or its target was replaced"
    expect_status "$(timeout 60 "$crowd" curve vectorize curve.csv -o pipe.json >stdout 2>stderr; echo $?)" 2
    expect_in stderr "pipe.json: is a FIFO"; [[ -p pipe.json ]] || fail "the FIFO was replaced"
    # A pose dump that could not be written is refused before the first frame, leaving nothing.
    expect_status "$(run render -o frames --frames 0-1 --size 64x64 --dump-poses ./link.json)" 2
    expect_in stderr "--dump-poses ./link.json: is a symbolic link"; expect_nothing_written frames
    [[ -L link.json ]] || fail "the link was replaced"
    # A dump naming an existing folder: refused before any frame renders (it used to fill the
    # output folder first).
    mkdir poses
    # An output that is one of the run's inputs, under its own name or another.
    cp curve.csv mine.csv; ln -s mine.csv other_name.csv
    expect_status "$(run curve vectorize mine.csv -o mine.csv)" 2; expect_in stderr "-o mine.csv: is the curve it reads itself"
    expect_status "$(run curve vectorize other_name.csv -o mine.csv)" 2; cmp -s mine.csv curve.csv || fail "the input curve was replaced"
    cp "$source/scenes/paper_arms.json" scene.json; cp -r "$source/scenes/curves" curves
    expect_status "$(run render scene.json -o frames --frames 0-1 --size 64x64 --dump-poses ./scene.json)" 2
    expect_in stderr "--dump-poses ./scene.json: is an input of this run"; expect_nothing_written frames
    cmp -s scene.json "$source/scenes/paper_arms.json" || fail "the scene was replaced"
    expect_status "$(run render -o frames --frames 0-1 --size 64x64 --dump-poses ./poses)" 2
    expect_in stderr "--dump-poses ./poses: is a folder"; expect_nothing_written frames ;;
  too_many_characters)
    # The scene's limit is 10 000 000; the device's is lower: refused with the numbers, before
    # the output folder (or its parents) exist.
    expect_status "$(run render --characters 10000000 --size 64x64 --frames 0 -o out/deep)" 2
    expect_in stderr "too many"; expect_in stderr "10000000"; expect_nothing_written out
    expect_status "$(run render --characters 10000001 -o out)" 2
    expect_in stderr "--characters"; expect_nothing_written out
    expect_status "$(run render --characters 0 -o out)" 2
    expect_in stderr "--characters"; expect_nothing_written out ;;
  no_vulkan_device)
    expect_status "$(VK_DRIVER_FILES=/nonexistent/icd.json run render -o out)" 2
    expect_in stderr "mesa-vulkan-drivers"; expect_nothing_written out
    expect_status "$(VK_DRIVER_FILES=/nonexistent/icd.json run info)" 2 ;;
  dump_poses_jsonl)
    expect_status "$(run render -o out --frames 3-5 --size 64x64 --characters 7 --dump-poses poses.jsonl)" 0
    [[ -s out/poses.jsonl ]] || fail "out/poses.jsonl missing: a bare dump name goes into the output folder"
    ls -A | grep -q 'tmp-' && fail "temporary files left"
    expect_in stdout "poses.jsonl"
    python3 - out/poses.jsonl out/stats.json <<'PY' || fail "pose dump content"
import json, math, sys
lines = open(sys.argv[1]).read().splitlines()
stats = json.load(open(sys.argv[2]))
assert len(lines) == 3 * 7, len(lines)  # frames x characters
poses = [json.loads(line) for line in lines]  # every line one JSON object
assert [(p["frame"], p["character"]) for p in poses] == [(f, c) for f in (3, 4, 5) for c in range(7)]
for p in poses:
    assert list(p) == ["frame", "character", "kind", "joints", "rotations", "targets"], p.keys()
    assert p["kind"] == "humanoid", p["kind"]
    assert len(p["joints"]) == 21 and all(len(j) == 3 and all(math.isfinite(x) for x in j) for j in p["joints"]), p
    assert len(p["rotations"]) == 21 and all(abs(math.hypot(*q) - 1) < 1e-5 for q in p["rotations"]), p["rotations"]
    assert 0.3 < p["joints"][0][1] < 2.0, p["joints"][0]  # the hips, scaled 0.5 to 1.5
    assert len(p["targets"]) == 2, p["targets"]  # left_arm, then its mirror right_arm
    for target, hand in zip(p["targets"], (8, 12)):  # joints 8 and 12: left_hand, right_hand
        assert set(target) == {"position", "error", "clamped", "reach", "case"} and isinstance(target["clamped"], bool), target
        assert target["reach"] == ("clamped" if target["clamped"] else "inside") and target["case"] in ("node", "line", "cell"), target
        # The error is the distance from the chain's effector, as dumped, to its target.
        assert abs(math.dist(target["position"], p["joints"][hand]) - target["error"]) < 1e-4, (p, target)
    # Mirror images in the character frame: both hands at the same height.
    assert abs(p["targets"][0]["position"][1] - p["targets"][1]["position"][1]) < 1e-4, p["targets"]
for frame in stats["frames"]:  # the dump agrees with stats.json, frame by frame
    targets = [t for p in poses if p["frame"] == frame["frame"] for t in p["targets"]]
    assert frame["chains_solved"] == len(targets) == 14, frame
    assert abs(max(t["error"] for t in targets) - frame["max_effector_error_m"]) < 1e-6, frame
    assert abs(sum(t["clamped"] for t in targets) / len(targets) - frame["clamped_fraction"]) < 1e-6, frame
PY
    ;;
  dump_poses_csv)
    # A mix of kinds: humanoids with a mirror chain, tentacles of 3 and 4 links with one chain.
    cat > mix.json <<JSON
{"seed": 5,
 "characters": {"count": 12, "layout": {"kind": "ring", "radius": 4},
   "kinds": [{"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm"},
             {"skeleton": "tentacle", "links": {"min": 3, "max": 4}, "weight": 2}]},
 "motion": {"curve": "$wave", "phase_s": {"min": 0, "max": 1}},
 "render": {"width": 64, "height": 64, "frames": [0, 1]}}
JSON
    expect_status "$(run render mix.json -o out --dump-poses poses.csv)" 0
    expect_status "$(run render mix.json -o out2 --dump-poses poses.jsonl)" 0
    ls -A | grep -q 'tmp-' && fail "temporary files left"
    python3 - out/poses.csv out2/poses.jsonl "$source/scenes/skeletons/humanoid.json" <<'PY' || fail "CSV pose dump content"
import csv, json, math, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
assert rows[0] == "frame,character,kind,item,index,x,y,z,error,clamped,reach,case,qx,qy,qz,qw".split(","), rows[0]
lines = [json.loads(line) for line in open(sys.argv[2])]
humanoid = [j["name"] for j in json.load(open(sys.argv[3]))["joints"]]
joints_of = {"humanoid": humanoid, "tentacle-3": ["base", "j1", "j2", "tip"], "tentacle-4": ["base", "j1", "j2", "j3", "tip"]}
assert len(lines) == 2 * 12, len(lines)
assert {p["kind"] for p in lines} <= set(joints_of) and len({p["kind"] for p in lines}) >= 2, lines
expected = []
for p in lines:  # the CSV holds exactly what the JSON lines hold, in the same order
    names = joints_of[p["kind"]]
    assert len(p["joints"]) == len(names) and len(p["targets"]) == (2 if p["kind"] == "humanoid" else 1), p
    head = [str(p["frame"]), str(p["character"]), p["kind"]]
    expected += [head + ["joint", n] + [repr(x) for x in j] + ["", "", "", ""] + [repr(x) for x in q]
                 for n, j, q in zip(names, p["joints"], p["rotations"])]
    expected += [head + ["target", str(d)] + [repr(x) for x in t["position"]] +
                 [repr(t["error"]), "1" if t["clamped"] else "0", t["reach"], t["case"], "", "", "", ""]
                 for d, t in enumerate(p["targets"])]
assert len(rows) == 1 + len(expected), (len(rows), len(expected))
for got, want in zip(rows[1:], expected):
    assert len(got) == 16 and got[:5] == want[:5], (got, want)
    assert [float(x) for x in got[5:8]] == [float(x) for x in want[5:8]], (got, want)
    if got[3] == "joint":
        assert got[8:12] == ["", "", "", ""], got
        assert [float(x) for x in got[12:]] == [float(x) for x in want[12:]], (got, want)
    else:
        assert float(got[8]) == float(want[8]) >= 0 and got[9:] == want[9:], (got, want)
PY
    ;;
  wall_writing_dump)
    # The shipped wall scene, validated, its pose dump read back: every writer's left hand on its
    # patch of the wall (0.24 m in front of its root, 1.2 m up, 0.32 × 0.28 m), the same place on
    # it for all at every frame, and no target clamped.
    expect_status "$(run render "$source/scenes/wall_writing.json" --validate --frames 0-89 --size 64x64 -o out \
      --dump-poses poses.jsonl)" 0
    python3 - out/poses.jsonl "$source/scenes/wall_writing.json" <<'PY' || fail "wall writing pose dump"
import json, sys
scene = json.load(open(sys.argv[2]))
roots = [c["position"] for c in scene["characters"]["list"]]
patch = scene["characters"]["kinds"][0]["target"]
cx, cy, cz = patch["center"]
w, h = patch["size"]
frames = {}
for line in open(sys.argv[1]):
    p = json.loads(line)
    hand = p["joints"][8]  # left_hand
    x, y, z = (hand[i] - roots[p["character"]][i] for i in range(3))
    assert abs(z - cz) <= 1e-4, ("off the wall", p["frame"], p["character"], z)
    assert abs(x - cx) <= w / 2 + 1e-4 and abs(y - cy) <= h / 2 + 1e-4, ("off the patch", p["frame"], p["character"], x, y)
    assert not p["targets"][0]["clamped"] and p["targets"][0]["reach"] == "inside", p["targets"]
    frames.setdefault(p["frame"], []).append((x, y))
assert len(frames) == 90
for frame, places in frames.items():
    assert len(places) == 7
    assert all(abs(a - places[0][0]) <= 1e-4 and abs(b - places[0][1]) <= 1e-4 for a, b in places), (frame, places)
PY
    ;;
  unknown_skeleton)
    printf '{\n  "characters": {\n    "count": 4,\n    "kinds": [{"skeleton": "robot"}]\n  }\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_match stderr 'bad\.json:4:[0-9]+: characters\.kinds\[0\]\.skeleton: '
    expect_in stderr '"robot"'; expect_in stderr "humanoid"; expect_only bad.json
    printf '{"characters": {"count": 4, "skeleton": "no/such/skeleton.json"}}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_in stderr "characters.skeleton"; expect_in stderr "no/such/skeleton.json"; expect_only bad.json ;;
  bad_distribution)
    printf '{\n  "characters": {\n    "count": 4,\n    "scale": {"min": 1.5, "max": 0.5}\n  }\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_match stderr 'bad\.json:4:[0-9]+: characters\.scale: expected min <= max'; expect_only bad.json
    printf '{\n  "characters": {"count": 4},\n  "motion": {"curve": "%s",\n    "speed": {"distribution": "normal", "mean": 1, "stddev": 0.1, "min": 2, "max": 1}}\n}\n' "$wave" > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_match stderr 'bad\.json:4:[0-9]+: motion\.speed: expected min <= max'; expect_only bad.json
    printf '{"characters": {"count": 4, "scale": {"distribution": "normal", "mean": 1, "stddev": 0.5}}}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2   # mean - 3 sigma < 0: the lower clamp must be given
    expect_in stderr "characters.scale"; expect_in stderr "min"; expect_only bad.json ;;
  missing_curve)
    printf '{\n  "characters": {"count": 4},\n  "motion": {"curve": "curves/absent.json"}\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_match stderr 'bad\.json:3:[0-9]+: motion\.curve: '; expect_in stderr "curves/absent.json"
    expect_only bad.json
    printf '{\n  "characters": {"count": 4},\n  "motion": {"curve": "wave.csv"}\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2   # raw samples: refused with the command that stores them
    expect_match stderr 'bad\.json:3:[0-9]+: motion\.curve: '; expect_in stderr "crowd curve vectorize"
    expect_only bad.json ;;
  malformed_curve)
    printf '{"version": 1, "dimension": 3,\n "closed": true,\n "vertices": [\n' > curve.json
    printf '{\n  "characters": {"count": 4},\n  "motion": {"curve": "curve.json"}\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_match stderr 'curve\.json:[0-9]+:[0-9]+: malformed JSON'; expect_only bad.json curve.json
    # Valid JSON, but a vertex time that is not a number: the curve file's line and the field.
    python3 -c 'import json,sys; c=json.load(open(sys.argv[1])); c["vertices"][2]["time"]="soon"; json.dump(c, open("curve.json","w"), indent=1)' "$wave"
    expect_status "$(run render bad.json -o out)" 2
    expect_match stderr 'curve\.json:[0-9]+:[0-9]+: vertices\[2\]\.time'; expect_only bad.json curve.json
    # No standard model: nothing to scale the characters by.
    python3 -c 'import json,sys; c=json.load(open(sys.argv[1])); del c["model"]; json.dump(c, open("curve.json","w"), indent=1)' "$wave"
    expect_status "$(run render bad.json -o out)" 2
    expect_in stderr "motion.curve"; expect_in stderr "bone_lengths"; expect_only bad.json curve.json ;;
  zero_count)
    printf '{\n  "characters": {"count": 0}\n}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_match stderr 'bad\.json:2:[0-9]+: characters\.count: expected a positive integer, got 0'; expect_only bad.json
    printf '{"characters": {"list": []}}\n' > bad.json
    expect_status "$(run render bad.json -o out)" 2
    expect_in stderr "characters.list"; expect_only bad.json ;;
  video_without_ffmpeg)
    # PATH holds only an empty folder: ffmpeg cannot be found, and crowd runs by its absolute path.
    mkdir nobin
    [[ "$crowd" == /* ]] || crowd="$OLDPWD/$crowd"
    expect_status "$(PATH="$PWD/nobin" run render --video x.mp4 -o out --size 64x64 --frames 0-1)" 2
    expect_in stderr "--video x.mp4"; expect_in stderr "ffmpeg"; expect_only nobin
    expect_status "$(PATH="$PWD/nobin" run render --video "$PWD/elsewhere.mp4" -o out --size 64x64 --frames 0)" 2
    expect_in stderr "ffmpeg"; expect_only nobin ;;
  bench_smoke)
    # A small sweep: two counts and two chain lengths, a few frames, under validation. No timing
    # assertions: only that every point was measured and written.
    expect_status "$(run bench --counts 50,200 --joints 3,6 --joints-count 64 --frame-count 2 --warmup 1 --size 64x64 \
      --cpu-sample 100 --validate -o out)" 0
    expect_in stdout "solves/s"
    python3 - out/results.json out/results.csv <<'PY' || fail "bench results"
import csv, json, sys
doc = json.load(open(sys.argv[1]))
for key in ("device", "driver", "cpu", "threads", "width", "height", "date"): assert key in doc["machine"], key
points = doc["points"]
assert [(p["sweep"], p["characters"]) for p in points] == [("count", 50), ("count", 200), ("joints", 64), ("joints", 64)], points
assert [p["joints"] for p in points[2:]] == [4, 7], points
for p in points:
    assert p["status"] == "ok", p
    v = p["values"]
    for key in ("frame_wall_ms_median", "gpu_compute_ms_median", "gpu_mapping_ms", "gpu_ik_ms", "gpu_pose_instances_ms",
                "gpu_render_ms_median", "solves_per_second", "cpu_reference_ms_1_thread", "cpu_reference_ms_all_threads",
                "gpu_memory_mib"):
        assert key in v and v[key] >= 0, (key, v)
    assert v["chains"] == p["characters"] * (2 if p["sweep"] == "count" else 1), v
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == 4 and rows[0]["sweep"] == "count" and rows[3]["joints"] == "7", rows
PY
    if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
      /usr/bin/python3 "$source/tools/plot_bench.py" out > plot.log || fail "plot_bench.py failed: $(cat plot.log)"
      for png in frame_time cpu_vs_gpu joints; do [[ -s out/$png.png ]] || fail "out/$png.png missing"; done
    else
      echo "note ($case_name): python3-matplotlib is absent, plots not checked"
    fi
    expect_status "$(run bench --counts 10,x -o bad)" 2
    expect_in stderr "--counts"; [[ ! -e bad ]] || fail "a refused bench left bad/ behind" ;;
  video_with_ffmpeg)
    # ffmpeg is optional (not in tools/packages.txt): without it this case has nothing to check.
    if ! command -v ffmpeg > /dev/null || ! command -v ffprobe > /dev/null; then
      skip "ffmpeg is not installed"
    fi
    expect_status "$(run render --video crowd.mp4 -o out --size 160x90 --frames 0-5)" 0
    expect_in stdout "video:"
    [[ "$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height,nb_frames -of csv=p=0 out/crowd.mp4)" == "h264,160,90,6" ]] \
      || fail "out/crowd.mp4 should be 6 frames of 160x90 H.264"
    ls -a out | grep -q '^\.partial' && fail "a temporary video file was left behind"
    true ;;
  curve_vectorize)
    if [[ ! -f "$chromosome" ]]; then skip "$chromosome is absent (shared data)"; fi
    expect_status "$(run curve vectorize "$chromosome" --method teh-chin --json)" 0
    python3 - stdout <<'PY' || fail "teh-chin metrics of the chromosome"
import json, sys
m = json.load(open(sys.argv[1]))
for key in ("points", "dominant", "cr", "ise", "max_error", "fom", "cusps", "vertices"): assert key in m, key
assert m["points"] == 60 and m["cusps"] == 15 and m["closed"], m
c = m["cusp_metrics"]  # Teh and Chin's published k-cosine result on this curve
assert c["dominant"] == 15 and abs(c["cr"] - 4.0) < 1e-9 and abs(c["ise"] - 7.196) < 5e-3, c
PY
    expect_status "$(run curve vectorize "$chromosome" --method paper --k 1 --threshold 0.2 --D 0.5 -o stored.json)" 0
    expect_in stdout "vertices:"; expect_in stored.json '"version": 1' ;;
  curve_metrics)
    printf 'x,y\n0,0\n1,0\n2,0\n2,1\n2,2\n' > l.csv
    expect_status "$(run curve metrics l.csv --closed open --dominant 0,2,4 --json)" 0
    python3 -c 'import json,sys; m=json.load(open("stdout")); assert m["dominant"]==3 and m["ise"]==0 and m["fom"] is None, m' \
      || fail "metrics of an exact L"
    expect_status "$(run curve metrics l.csv --closed open --dominant 0,9)" 2
    expect_in stderr "9"
    expect_status "$(run curve metrics l.csv --closed open --dominant 0,2,)" 2
    expect_in stderr "--dominant"
    # A closed contour written with its first sample repeated at the end is the same curve.
    python3 -c 'import math; print("x,y"); [print(f"{math.cos(i/16*6.2832):.5f},{math.sin(i/16*6.2832):.5f}") for i in range(16)]' > ring.csv
    { cat ring.csv; sed -n 2p ring.csv; } > ring_repeated.csv
    expect_status "$(run curve vectorize ring.csv --closed closed --json)" 0; mv stdout ring.json
    expect_status "$(run curve vectorize ring_repeated.csv --closed closed --json)" 0
    cmp -s stdout ring.json || fail "a repeated closing sample changed the result" ;;
  curve_figures)
    expect_status "$(run curve plot "$source/scenes/curves/house_stroke_2d.csv" --closed open -o plot.svg)" 0
    expect_status "$(run curve map "$source/scenes/curves/hand_wave_3d.csv" --proportions 0.7 -o map.svg)" 0
    grep -q "<svg" plot.svg && grep -q "<svg" map.svg || fail "no SVG written"
    expect_status "$(run curve vectorize "$source/scenes/curves/hand_wave_3d.csv" -o wave.json)" 0
    expect_status "$(run curve map wave.json --proportions 0.7 -o map_from_stored.svg)" 0
    # Identical but for the file name in the title: the stored curve round-trips exactly.
    sed 's/wave\.json/hand_wave_3d.csv/' map_from_stored.svg | cmp -s map.svg - \
      || fail "mapping the stored curve differs from mapping its samples"
    expect_in stdout "ratio:"
    # A wall patch of its own cells, fitted to the reach, as JSON: every point with its case.
    expect_status "$(run curve map "$source/scenes/curves/house_stroke.json" --skeleton humanoid --chain left_arm \
      --proportions 1 --target '{"kind": "plane", "center": [0.25, 1.25, 0.3], "size": [0.5, 0.3]}' --cells 4x6 \
      --reach fit --json -o wall.svg)" 0
    python3 - stdout <<'PY' || fail "curve map --json content"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["target"] == "plane" and m["reach"] == "fit" and m["clamped"] == 0, m
assert len(m["points"]) == 401 and {p["case"] for p in m["points"]} <= {"node", "line", "cell"}, m["points"][:3]
assert m["marked"]["line"] > 0 and m["marked"]["cell"] > 0 and m["marked"]["node"] >= 1, m["marked"]
assert all(p["reach"] == "inside" for p in m["points"]), m
PY
    grep -q "<svg" wall.svg || fail "no SVG written" ;;
  curve_bad_input)
    printf 'x,y\n0,0\n1,nan\n2,0\n3,1\n' > nan.csv
    expect_status "$(run curve vectorize nan.csv -o out.json)" 2
    expect_in stderr "nan.csv:3"; expect_nothing_written out.json
    printf 'x,y\n0,0\n1\n2,0\n3,1\n' > short.csv
    expect_status "$(run curve vectorize short.csv -o out.json)" 2
    expect_in stderr "short.csv:3"; expect_nothing_written out.json
    printf 'x,y\n0,0\n1,1\n' > two.csv
    expect_status "$(run curve vectorize two.csv -o out.json)" 2
    expect_in stderr "two.csv"; expect_nothing_written out.json
    printf 'x,y\n0,0\n1,0\n2,1\n3,1\n4,0\n' > five.csv
    expect_status "$(run curve vectorize five.csv --closed open --k 9 -o out.json)" 2
    expect_in stderr "k"; expect_nothing_written out.json
    printf '{"name": "x", "joints": [}' > bad_skeleton.json
    expect_status "$(run curve map five.csv --closed open --skeleton bad_skeleton.json -o map.svg)" 2
    expect_in stderr "bad_skeleton.json:1"; expect_nothing_written map.svg
    expect_status "$(run curve map five.csv --closed open --target '{"kind": "plane", "size": [0.5]}' -o map.svg)" 2
    expect_in stderr "--target:1:"; expect_in stderr "size"; expect_nothing_written map.svg
    expect_status "$(run curve map five.csv --closed open --target fit-reach --reach clamp -o map.svg)" 2
    expect_in stderr "--reach clamp"; expect_nothing_written map.svg
    expect_status "$(run curve map five.csv --closed open --cells 4by6 -o map.svg)" 2
    expect_in stderr "--cells 4by6: expected ROWSxCOLUMNS"; expect_nothing_written map.svg
    expect_status "$(run curve vectorize missing.csv)" 2
    expect_in stderr "missing.csv" ;;
  acquire_capture)
    # The README's three commands, then the stored curve played on another scene.
    capture="$source/scenes/capture_arm.json"
    expect_status "$(run render "$capture" -o capture --size 640x360 --dump-poses poses.jsonl --validate)" 0
    expect_status "$(run acquire capture -o raw.csv --scene "$capture" --preview track)" 0
    expect_in stdout "48 matched, 0 bridged, 0 not tracked"
    [[ $(ls track | grep -c '^track_000[0-4][0-9].png$') -eq 48 ]] || fail "expected 48 annotated frames in track/"
    head -4 raw.csv | grep -qx '# model: arm2:arm' || fail "raw.csv names no model"
    grep -qx '# bone_lengths: 0.3,0.25' raw.csv || fail "raw.csv records no bone lengths"
    python3 - raw.csv capture/poses.jsonl <<'PY' || fail "the acquired curve is not the effector's path"
import json, math, sys
rows = [l.strip().split(",") for l in open(sys.argv[1]) if not l.startswith("#")]
assert rows[0] == ["x", "y", "t"], rows[0]
got = [(float(x), float(y), float(t)) for x, y, t in rows[1:]]
truth = []
for line in open(sys.argv[2]):
    j = json.loads(line)["joints"]
    truth.append((j[2][0] - j[0][0], j[2][1] - j[0][1]))
assert len(got) == len(truth) == 48, (len(got), len(truth))
rmse = math.sqrt(sum((g[0] - t[0]) ** 2 + (g[1] - t[1]) ** 2 for g, t in zip(got, truth)) / 48)
assert rmse <= 0.01 * 0.55, rmse  # 1% of the arm's reach, at half the scene's resolution
assert abs(got[1][2] - 1 / 30) < 1e-6, got[1]
PY
    # vectorize needs nothing but the CSV: the model comes with it.
    expect_status "$(run curve vectorize raw.csv -o eight.json)" 0
    expect_in stdout "(closed, 48 samples)"
    python3 -c 'import json; m=json.load(open("eight.json"))["model"]; assert m=={"skeleton":"arm2","chain":"arm","bone_lengths":[0.3,0.25]}, m' \
      || fail "the stored curve lost the capture model"
    expect_status "$(run curve plot raw.csv --reference "$source/scenes/curves/figure_eight.json" -o acquired.svg)" 0
    expect_in acquired.svg "reference: figure_eight.json"
    expect_status "$(run render "$source/scenes/paper_arms.json" --curve eight.json -o played --frames 0-2 --size 320x180 --validate)" 0
    python3 -c 'import json,sys; s=json.load(open("played/stats.json")); assert s["curve"]=="eight.json" and s["summary"]["missed_targets"]==0, s["curve"]' \
      || fail "crowd render --curve did not play the acquired curve" ;;
  acquire_drawing)
    # A house drawn in black on white, with a speck: a PNG written with nothing but the standard library.
    python3 - drawing.png blank.png <<'PY' || fail "could not write the drawings"
import struct, sys, zlib
def png(path, pixels, w, h):
    raw = b"".join(b"\0" + bytes(pixels[y * w:(y + 1) * w]) for y in range(h))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
w, h = 200, 150
ink = [245] * (w * h)
def dot(x, y):
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            ink[(y + dy) * w + x + dx] = 20
corners = [(30, 130), (30, 70), (100, 20), (170, 70), (170, 130), (60, 130)]
for (x0, y0), (x1, y1) in zip(corners, corners[1:]):
    n = max(abs(x1 - x0), abs(y1 - y0))
    for i in range(n + 1):
        dot(round(x0 + (x1 - x0) * i / n), round(y0 + (y1 - y0) * i / n))
ink[10 * w + 190] = 20
png(sys.argv[1], ink, w, h)
png(sys.argv[2], [245] * (w * h), w, h)
PY
    expect_status "$(run acquire --image drawing.png -o drawn.csv --pixel-size 0.002 --samples 40)" 0
    expect_in stdout "open stroke"; expect_in stdout "1 smaller mark(s) left out"
    python3 - drawn.csv <<'PY' || fail "the drawn house"
import sys
rows = [l.strip().split(",") for l in open(sys.argv[1]) if not l.startswith("#")][1:]
pts = [(float(r[0]), float(r[1])) for r in rows]
assert len(pts) == 40, len(pts)
# Pixel (u, v) -> ((u - 99.5) * 0.002, (74.5 - v) * 0.002): the stroke starts at (30, 130), ends at (60, 130).
assert abs(pts[0][0] + 0.139) < 0.008 and abs(pts[0][1] + 0.111) < 0.008, pts[0]
assert abs(pts[-1][0] + 0.079) < 0.008 and abs(pts[-1][1] + 0.111) < 0.008, pts[-1]
assert max(p[1] for p in pts) > 0.10, "the roof's apex (v = 20) is missing"
PY
    expect_status "$(run curve vectorize drawn.csv -o drawn.json)" 0
    expect_status "$(run acquire --image blank.png -o none.csv)" 2
    expect_in stderr "blank.png: no curve"; expect_nothing_written none.csv ;;
  acquire_bad_input)
    capture="$source/scenes/capture_arm.json"
    # One frame: too few to learn a background from.
    expect_status "$(run render "$capture" -o single --frames 0-0 --size 320x180)" 0
    expect_status "$(run acquire single -o raw.csv --scene "$capture" --preview track)" 2
    expect_in stderr "single: 1 frame is too few to learn the background from (at least 5)"
    expect_nothing_written raw.csv; expect_nothing_written track
    # Six copies of one frame: enough to learn from, but nothing moves.
    mkdir still
    for i in 0 1 2 3 4 5; do cp single/frame_00000.png "still/frame_0000$i.png"; done
    expect_status "$(run acquire still -o raw.csv --scene "$capture" --preview track)" 2
    expect_in stderr "still: nothing moves in its 6 frames"
    expect_nothing_written raw.csv; expect_nothing_written track
    # Frames of two sizes.
    # (A second render into one folder replaces its frame set, so the odd frame is copied in.)
    expect_status "$(run render "$capture" -o sizes --frames 0-1 --size 320x180)" 0
    expect_status "$(run render "$capture" -o larger --frames 2-2 --size 480x270)" 0
    cp larger/frame_00002.png sizes/
    expect_status "$(run acquire sizes -o raw.csv --scene "$capture")" 2
    expect_in stderr "frame_00002.png: the frame is 480x270, expected 320x180"; expect_nothing_written raw.csv
    # Not a video, and nothing at all.
    printf 'not a video' > clip.mp4
    expect_status "$(run acquire clip.mp4 -o raw.csv --scene "$capture")" 2
    expect_in stderr "clip.mp4: cannot read it as a video"; expect_nothing_written raw.csv
    expect_status "$(run acquire missing -o raw.csv --scene "$capture")" 2
    expect_in stderr "missing: no such folder or video"; expect_nothing_written raw.csv
    # Options: no camera without a scene, a malformed colour, both INPUT and --image.
    expect_status "$(run acquire sizes -o raw.csv)" 2
    expect_in stderr "without --scene, give --camera-position"
    expect_status "$(run acquire sizes -o raw.csv --scene "$capture" --marker-color 1,2)" 2
    expect_in stderr "--marker-color 1,2: expected R,G,B"
    expect_status "$(run acquire sizes --image x.png -o raw.csv)" 2
    expect_in stderr "INPUT and --image: give one of them"
    expect_status "$(run acquire sizes -o raw.csv --scene "$capture" --character 3)" 2
    expect_in stderr "--character 3"
    expect_nothing_written raw.csv
    # A marker colour nothing has: nothing written, and the message says what to check.
    expect_status "$(run render "$capture" -o few --frames 0-5 --size 320x180)" 0
    expect_status "$(run acquire few -o raw.csv --scene "$capture" --marker-color 200,30,200)" 2
    expect_in stderr "none has the marker's colour"; expect_nothing_written raw.csv
    # A lost track still leaves the annotated frames that show why (and no curve).
    expect_status "$(run acquire few -o raw.csv --scene "$capture" --gate 0.000001 --max-missed 1 --preview lost)" 2
    expect_in stderr "the track was lost"; expect_nothing_written raw.csv
    [[ -s lost/track_00000.png ]] || fail "the preview of a lost track was not kept"
    # Outputs checked before any work: a missing folder, the input itself, the preview in the input.
    expect_status "$(run acquire few -o absent/raw.csv --scene "$capture")" 2
    expect_in stderr "-o absent/raw.csv: no folder"
    expect_status "$(run acquire few -o few --scene "$capture")" 2; expect_in stderr "-o few: is a folder"
    expect_status "$(run acquire few -o raw.csv --scene "$capture" --preview few)" 2
    expect_in stderr "--preview few: is the input folder"; expect_nothing_written raw.csv
    expect_status "$(run acquire few -o raw.csv --scene "$capture" --camera-position 0,1,1 --camera-target 0,1,1)" 2
    expect_in stderr "--camera-target: expected a point away from the camera position"
    expect_status "$(run acquire few -o raw.csv --scene "$capture" --intrinsics 500,500,900,90)" 2
    expect_in stderr "expected the principal point CX,CY inside the 320x180 frames"
    expect_status "$(run acquire few -o raw.csv --scene "$capture" --fps 0)" 2; expect_in stderr "--fps: expected"
    # Tracking options with --image are refused, not ignored.
    expect_status "$(run acquire --image few/frame_00000.png -o raw.csv --scene "$capture")" 2
    expect_in stderr "--scene: applies to tracking frames, not to --image"; expect_nothing_written raw.csv
    # A preview folder of an earlier, longer run keeps none of its frames beyond this run's.
    : > lost/track_00099.png
    expect_status "$(run acquire few -o raw.csv --scene "$capture" --preview lost)" 0
    [[ ! -e lost/track_00099.png && -s lost/track_00005.png ]] || fail "stale annotated frames were left in the preview"
    # Bone lengths that do not fit the named builtin chain.
    printf '# model: arm2:arm\n# bone_lengths: 0.3\nx,y\n0,0\n0.1,0\n0.1,0.1\n' > short_model.csv
    expect_status "$(run curve vectorize short_model.csv -o short.json)" 2
    expect_in stderr "short_model.csv: bone_lengths: expected 2 lengths, one per bone of arm2:arm, got 1"
    expect_nothing_written short.json ;;
  curve_from_bvh)
    # The commands that made scenes/curves/cmu_wave.json (scenes/README.md): one wave period of
    # the right hand, relative to the right shoulder, then vectorized as a loop.
    clip="$source/../shared/data/mocap/cmu_13_26_direct_traffic_wave.bvh"
    if [[ ! -f "$clip" ]]; then skip "$clip is absent (shared data)"; fi
    cp "$clip" wave.bvh
    expect_status "$(run curve from-bvh wave.bvh --joint RightHand --relative-to RightArm --frames 184-255 -o raw.csv)" 0
    expect_in stdout "38 joints, 3029 frames"; expect_in stdout "0.056444444 m per unit (guessed from the skeleton)"
    expect_in raw.csv "# model: wave:RightArm-RightHand"
    python3 - raw.csv <<'PY' || fail "the raw curve CSV"
import math, sys
lines = open(sys.argv[1]).read().splitlines()
lengths = [float(x) for x in next(l for l in lines if l.startswith("# bone_lengths:")).split(":")[1].split(",")]
unit = 0.0254 / 0.45  # CMU's; RightForeArm's and RightHand's OFFSETs are 6.1067 and 3.63052 units
assert len(lengths) == 2 and abs(lengths[0] - 6.1067 * unit) < 1e-6 and abs(lengths[1] - 3.63052 * unit) < 1e-6, lengths
rows = [l.split(",") for l in lines if not l.startswith("#")]
assert rows[0] == ["x", "y", "z", "t"] and len(rows) == 1 + 72, rows[:2]
pts = [tuple(map(float, r)) for r in rows[1:]]
assert all(abs(p[3] - i * 0.0083333) < 1e-5 for i, p in enumerate(pts)), "times"
reach = sum(lengths)
assert all(math.dist(p[:3], (0, 0, 0)) <= reach + 1e-5 for p in pts), "a sample beyond the arm's reach"
assert all(p[1] > 0.15 and p[2] > 0.25 for p in pts), "the waving hand is up and in front of the shoulder"
xs = [p[0] for p in pts]
assert max(xs) - min(xs) > 0.2, "side to side"
PY
    expect_status "$(run curve vectorize raw.csv --closed closed -o wave.json)" 0
    expect_in stdout "vertices:"
    python3 - wave.json <<'PY' || fail "the stored wave"
import json, sys
c = json.load(open(sys.argv[1]))
assert c["closed"] and c["dimension"] == 3 and len(c["vertices"]) >= 8, c
assert c["model"]["skeleton"] == "wave" and c["model"]["chain"] == "RightArm-RightHand", c["model"]
PY
    # The shipped curve is what these commands make, bit for bit; the raw CSV's first comment
    # names the input path as given, which differs here.
    expect_status "$(run curve from-bvh "$clip" --joint RightHand --relative-to RightArm --frames 184-255 -o cmu_wave_raw.csv)" 0
    expect_status "$(run curve vectorize cmu_wave_raw.csv --closed closed -o cmu_wave.json)" 0
    cmp -s cmu_wave.json "$source/scenes/curves/cmu_wave.json" || fail "scenes/curves/cmu_wave.json is not what its commands make"
    sed 1d "$source/scenes/curves/cmu_wave_raw.csv" | cmp -s <(sed 1d cmu_wave_raw.csv) - \
      || fail "scenes/curves/cmu_wave_raw.csv is not what from-bvh makes" ;;
  curve_from_bvh_bad_input)
    # A small valid clip (CRLF, as CMU's are), then one fault at a time: exit 2, FILE:LINE: in
    # the message, nothing written.
    printf '%s\r\n' HIERARCHY 'ROOT Hips' '{' 'OFFSET 0 0 0' 'CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation' \
      'JOINT Arm' '{' 'OFFSET 0 10 0' 'CHANNELS 3 Zrotation Yrotation Xrotation' 'JOINT Hand' '{' 'OFFSET 0 10 0' \
      'CHANNELS 3 Zrotation Yrotation Xrotation' 'End Site' '{' 'OFFSET 0 5 0' '}' '}' '}' '}' MOTION 'Frames: 3' \
      'Frame Time: 0.1' '0 90 0 0 0 0 0 0 0 0 0 0' '0 90 0 10 0 0 0 0 0 0 0 0' '0 90 0 20 0 0 0 0 0 0 0 0' > good.bvh
    expect_status "$(run curve from-bvh good.bvh --joint Hand --relative-to Arm -o ok.csv)" 0
    expect_in ok.csv "# model: good:Arm-Hand"; rm ok.csv
    bad() {  # bad NAME SED-SCRIPT EXPECTED-MESSAGE: good.bvh edited, refused with the message
      sed "$2" good.bvh > "$1.bvh"
      expect_status "$(run curve from-bvh "$1.bvh" --joint Hand --relative-to Arm -o out.csv)" 2
      expect_in stderr "$3"; expect_nothing_written out.csv
    }
    head -n 15 good.bvh > truncated.bvh
    expect_status "$(run curve from-bvh truncated.bvh --joint Hand --relative-to Arm -o out.csv)" 2
    expect_in stderr "truncated.bvh:15: expected OFFSET in the End Site of \"Hand\", got the end of the file"
    expect_nothing_written out.csv
    bad count '9s/ Xrotation//' 'count.bvh:9: CHANNELS 3 of "Arm": expected 3 channel names on the line, got 2'
    bad unknown '9s/Xrotation/Wrotation/' 'unknown.bvh:9: CHANNELS of "Arm": unknown channel "Wrotation"'
    bad nan '25s/ 10 / nan /' 'nan.bvh:25: frame 1, value 4: expected a finite number of magnitude at most 1e6, got "nan"'
    bad few '25s/ 0\r$/\r/' 'few.bvh:25: frame 1: expected 12 values (one per channel), got 11'
    bad many '25s/\r$/ 0\r/' 'many.bvh:25: frame 1: expected 12 values (one per channel), got 13'
    bad more_frames 's/Frames: 3/Frames: 4/' 'more_frames.bvh:26: expected 4 rows of motion (Frames on line 22), got 3'
    bad fewer_frames 's/Frames: 3/Frames: 2/' 'fewer_frames.bvh:26: expected the end of the file after 2 rows of motion'
    # Options: checked before the file is read, or against it.
    expect_status "$(run curve from-bvh good.bvh --joint Wrist --relative-to Arm -o out.csv)" 2
    expect_in stderr 'good.bvh: joint "Wrist": no such joint; the file has 4 (Hips, Arm, Hand, Hand_end)'
    expect_status "$(run curve from-bvh good.bvh --joint Arm --relative-to Hand -o out.csv)" 2
    expect_in stderr 'relative-to "Hand": not an ancestor of joint "Arm"'
    expect_status "$(run curve from-bvh good.bvh --joint Hand --relative-to Arm --units yd -o out.csv)" 2
    expect_in stderr "--units yd: expected cm, m, in or metres per unit"
    expect_status "$(run curve from-bvh good.bvh --joint Hand --relative-to Arm --frames 1-2 -o out.csv)" 2
    expect_in stderr "good.bvh: frames 1-2: expected at least 3 frames, got 2"
    expect_status "$(run curve from-bvh missing.bvh --joint Hand --relative-to Arm -o out.csv)" 2
    expect_in stderr "missing.bvh"
    expect_nothing_written out.csv
    # -o naming the clip itself: refused, the clip untouched.
    cp good.bvh keep.bvh
    expect_status "$(run curve from-bvh good.bvh --joint Hand --relative-to Hips -o good.bvh)" 2
    expect_in stderr "-o good.bvh: is the BVH file itself"; cmp -s good.bvh keep.bvh || fail "the BVH was replaced"
    rm keep.bvh
    expect_only good.bvh truncated.bvh count.bvh unknown.bvh nan.bvh few.bvh many.bvh more_frames.bvh fewer_frames.bvh ;;
  render_mocap_wave)
    # The stored CMU wave on a few humanoids and on the BVH's own skeleton.
    if [[ ! -d "$source/../shared/data/mocap" ]]; then skip "the shared mocap data is absent"; fi
    expect_status "$(run render "$source/scenes/mocap_wave.json" -o out --frames 0-2 --validate)" 0
    for f in 0 1 2; do [[ -s out/frame_0000$f.png ]] || fail "out/frame_0000$f.png missing"; done
    python3 - out/stats.json <<'PY' || fail "stats.json content"
import json, sys
s = json.load(open(sys.argv[1]))
kinds = {k["name"]: k for k in s["kinds"]}
assert kinds["cmu-13"]["joints"] == 38 and kinds["cmu-13"]["chain"] == "right_arm", s["kinds"]
assert kinds["humanoid"]["chain"] == "right_arm", s["kinds"]
for f in s["frames"]:
    assert f["missed_targets"] == 0 and f["max_effector_error_m"] < 0.01, f
PY
    ;;
  render_interrupted)
    # SIGINT or SIGTERM halfway through: exit 130 or 143, one line, and nothing left behind: no
    # output folder (this run created it), no staging folder, no temporary dump.
    for signal in INT TERM; do
      "$crowd" render -o out --characters 2000 --frames 0-59 --dump-poses poses.jsonl >stdout 2>stderr &
      pid=$!
      for _ in $(seq 100); do [[ -n "$(ls -A out 2>/dev/null)" ]] && break; sleep 0.1; done  # rendering has begun
      sleep 1; kill -$signal $pid; status=0; wait $pid || status=$?
      expected=$([[ $signal == INT ]] && echo 130 || echo 143)
      expect_status "$status" "$expected"
      expect_in stderr "nothing this run began writing was left behind"
      expect_only
    done ;;
  readme_synopses)
    # The README's synopsis of each command names exactly the options its --help lists (a
    # synopsis that ends in "[... options]" abbreviates, and only its named options are checked).
    python3 - "$crowd" "$source/README.md" <<'PY' || fail "README synopses and --help disagree"
import re, subprocess, sys
crowd, readme = sys.argv[1:3]
text = open(readme).read()
block = text.split("## The `crowd` command", 1)[1].split("```", 2)[1]
synopses, current = [], None
for line in block.splitlines():
    if line.startswith("crowd "):
        current = [line]
        synopses.append(current)
    elif line.startswith(" ") and current is not None:
        current.append(line)
problems, seen = [], set()
grouped = {}
for lines in synopses:
    synopsis = " ".join(lines)
    words = synopsis.split()
    path = []
    for w in words[1:]:
        if not re.fullmatch(r"[a-z][a-z-]*", w): break
        path.append(w)
    grouped.setdefault(tuple(path), []).append(synopsis)
for key, parts in grouped.items():  # a command's synopses together
    synopsis, path = " ".join(parts), list(key)
    if not path or path[0] == "COMMAND": continue
    named = set(re.findall(r"(?<![\w-])(--[a-z][a-z-]*|-o)\b", synopsis))
    out = subprocess.run([crowd, *path, "--help"], capture_output=True, text=True)
    listed = set()
    for line in out.stdout.splitlines():
        m = re.match(r"\s+((?:-\w,)?--[a-z][a-z-]*|-\w)", line)
        if m:
            for name in m.group(1).split(","):
                listed.add(name)
    listed -= {"-h", "--help", "--version"}
    if "-o" in listed or "--output" in listed: listed.discard("--output"); listed.add("-o")
    named.discard("--help"); named.discard("--version")
    for n in sorted(named - listed): problems.append(f"{' '.join(path)}: README names {n}, --help does not")
    if "options]" not in synopsis:
        for n in sorted(listed - named): problems.append(f"{' '.join(path)}: --help lists {n}, the README synopsis does not")
    seen.add(key)
for p in problems: print(p)
assert not problems
assert ("render",) in seen and ("merge",) in seen and ("bench",) in seen, seen
PY
    ;;
  render_frames_identical)
    # The same scene and frames give the same PNG bytes, run after run, though each frame is
    # encoded on a worker thread while the next one renders.
    expect_status "$(run render -o first --frames 0-5 --size 200x120)" 0
    expect_status "$(run render -o second --frames 0-5 --size 200x120)" 0
    for f in first/frame_*.png; do cmp -s "$f" "second/${f#first/}" || fail "$f differs between two runs"; done
    [[ "$(ls first/frame_*.png | wc -l)" == 6 ]] || fail "first/ holds $(ls first)" ;;
  bench_baselines_capture)
    # The reference programs and the capture measurement, under validation: every ratio is there
    # and positive, the capture's scratch frames are gone, the plots are drawn.
    expect_status "$(run bench --counts 50 --frame-count 2 --warmup 1 --size 64x64 --cpu-sample 50 --baselines --capture 3 \
      --validate -o out)" 0
    expect_in stdout "render + PNG"
    python3 - out/results.json out/results.csv <<'PY' || fail "bench results"
import csv, json, sys
doc = json.load(open(sys.argv[1]))
v = doc["points"][0]["values"]
# Times of whole passes and draws are positive; a stage's ratio may be 0 (its time is a
# difference of medians, which reads 0 within the noise of a 50-character crowd).
for key in ("baseline_rest_pose_ms", "baseline_two_bone_ms", "baseline_capsule_write_ms", "baseline_impostor_draw_ms",
            "baseline_mesh_draw_ms", "ratio_compute_to_cpu_all_threads", "ratio_frame_to_bare_impostors",
            "ratio_naive_mesh_to_frame", "gpu_bytes_per_character"):
    assert isinstance(v.get(key), (int, float)) and v[key] > 0, (key, v.get(key))
for key in ("ratio_rest_pose_to_bare", "ratio_ik_to_bare_two_bone", "ratio_pose_instances_to_bare_capsule_write"):
    assert isinstance(v.get(key), (int, float)) and v[key] >= 0, (key, v.get(key))
capture = doc["capture"]
assert [c["frames"] for c in capture] == [3], capture
c = capture[0]
assert c["capture_frames_per_second"] > 0 and c["render_alone_frames_per_second"] > 0 and c["png_bytes_per_frame"] > 0, c
assert abs(c["capture_to_render_ratio"] - c["capture_frames_per_second"] / c["render_alone_frames_per_second"]) < 1e-9, c
row = next(csv.DictReader(open(sys.argv[2])))
assert float(row["ratio_frame_to_bare_impostors"]) > 0, row
PY
    [[ ! -e out/capture-scratch ]] || fail "the capture's scratch folder was left behind"
    if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
      /usr/bin/python3 "$source/tools/plot_bench.py" out > plot.log || fail "plot_bench.py failed: $(cat plot.log)"
      for png in ratios capture; do [[ -s out/$png.png ]] || fail "out/$png.png missing"; done
    else
      echo "note ($case_name): python3-matplotlib is absent, plots not checked"
    fi ;;
  render_rerun_replaces_frames)
    # A second render into a folder replaces the folder's frame set: frames 0-4 then 0-1 leave
    # two frames and a stats.json of two; a file of the user's there is left alone.
    expect_status "$(run render -o out --frames 0-4 --size 160x90)" 0
    echo "mine" > out/notes.txt
    expect_status "$(run render -o out --frames 0-1 --size 160x90)" 0
    [[ "$(ls -A out | tr '\n' ' ')" == "frame_00000.png frame_00001.png notes.txt stats.json " ]] || fail "out/ holds: $(ls -A out)"
    python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); assert s["summary"]["frames"] == 2, s["summary"]' out/stats.json \
      || fail "stats.json does not describe the two frames" ;;
  render_killed_then_rerun)
    # Killed outright (SIGKILL: no handler runs), a render leaves its staging folder and its
    # temporary dump; the next run into the same folder removes them, and a live run's are kept.
    "$crowd" render -o out --characters 2000 --frames 0-59 --dump-poses poses.jsonl >stdout 2>stderr &
    pid=$!
    for _ in $(seq 100); do [[ -n "$(ls -A out/.crowd-partial-$pid 2>/dev/null)" ]] && break; sleep 0.1; done
    kill -KILL $pid; wait $pid
    [[ -d out/.crowd-partial-$pid && -f out/poses.jsonl.tmp-$pid ]] || fail "the killed run left no debris to clean: $(ls -A . out)"
    sleep 30 & alive=$!  # a process that is still running: its staging must survive
    mkdir out/.crowd-partial-$alive
    expect_status "$(run render -o out --frames 0-1 --size 160x90 --dump-poses poses.jsonl)" 0
    kill $alive
    [[ ! -e out/.crowd-partial-$pid && ! -e out/poses.jsonl.tmp-$pid ]] || fail "the killed run's debris is still there: $(ls -A . out)"
    [[ -d out/.crowd-partial-$alive ]] || fail "the staging folder of a live process was removed" ;;
  bench_interrupted)
    # Ctrl-C during another long command (here between benchmark points): exit 130, one line,
    # and no results folder.
    "$crowd" bench --counts 100,200,300,400,500,600 --frame-count 20 --warmup 1 --size 160x90 -o results >stdout 2>stderr &
    pid=$!
    for _ in $(seq 300); do grep -q "benchmarking" stderr && break; sleep 0.1; done  # the first point is done
    kill -INT $pid; status=0; wait $pid || status=$?
    expect_status "$status" 130
    expect_in stderr "crowd: interrupted (SIGINT)"
    expect_only ;;
  render_gltf_crowd)
    # Skinned glTF characters waving the CMU wave: near ones drawn as meshes, under validation.
    [[ -d "$source/../shared/data/characters" ]] || skip "the shared glTF characters are absent"
    expect_status "$(run render "$source/scenes/gltf_crowd.json" -o out --frames 0-1 --size 640x360 --validate)" 0
    python3 - out/stats.json <<'PY' || fail "stats.json content"
import json, sys
s = json.load(open(sys.argv[1]))
assert [k["name"] for k in s["kinds"]] == ["cesium_man", "rigged_figure"], s["kinds"]
for f in s["frames"]:
    assert f["characters_skinned"] > 20 and f["triangles_drawn"] > 2 * f["capsules_drawn"], f  # 41 at 640x360
    assert f["missed_targets"] == 0, f
PY
    ;;
  export_animation)
    # paper_arms: two arm2 characters of two kinds. The BVH, posed by a small FK of its own, must
    # land on the GPU's dumped joints; the dump's rotations must rebuild its positions.
    arms="$source/scenes/paper_arms.json"
    expect_status "$(run render "$arms" -o f --frames 0-3 --size 320x180 --export-bvh bvh --export-gltf crowd.glb --dump-poses poses.jsonl)" 0
    [[ "$(ls -A bvh)" == "$(printf 'character_00000.bvh\ncharacter_00001.bvh')" ]] || fail "bvh/ holds: $(ls -A bvh)"
    [[ -s crowd.glb && -s f/frame_00003.png ]] || fail "crowd.glb or the frames missing"
    ls -A . f | grep -q 'tmp-\|crowd-partial' && fail "temporary files left"
    expect_in stdout "bvh:        2 files in bvh/"; expect_in stdout "gltf:       crowd.glb"
    python3 - bvh f/poses.jsonl crowd.glb <<'PY' || fail "exported motion"
import json, math, struct, sys
def matmul(a, b): return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
def apply(m, v): return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]
def axis_rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return {"X": [[1, 0, 0], [0, c, -s], [0, s, c]], "Y": [[c, 0, s], [0, 1, 0], [-s, 0, c]], "Z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
def quat_matrix(q):
    x, y, z, w = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
def read_bvh(path):  # joints (name, parent, offset, channels), frame time, rows
    tokens, joints, open_, i = open(path).read().split(), [], [], 0
    while tokens[i] != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT", "End"):
            joints.append([tokens[i + 1] if t != "End" else None, open_[-1] if open_ else -1, None, []]); i += 2
        elif t == "{": open_.append(len(joints) - 1); i += 1
        elif t == "}": open_.pop(); i += 1
        elif t == "OFFSET": joints[open_[-1]][2] = [float(v) for v in tokens[i + 1:i + 4]]; i += 4
        elif t == "CHANNELS": n = int(tokens[i + 1]); joints[open_[-1]][3] = tokens[i + 2:i + 2 + n]; i += 2 + n
        else: i += 1
    assert tokens[i + 1:i + 2] == ["Frames:"] and tokens[i + 3:i + 5] == ["Frame", "Time:"], tokens[i:i + 6]
    frames, width = int(tokens[i + 2]), sum(len(j[3]) for j in joints)
    values = [float(v) for v in tokens[i + 6:]]
    assert len(values) == frames * width, (len(values), frames, width)
    return joints, float(tokens[i + 5]), [values[f * width:(f + 1) * width] for f in range(frames)]
def pose(joints, row):  # world positions of the joints that are not End Sites, in file order
    positions, rotations, k = [], [], 0
    for name, parent, offset, channels in joints:
        t, r = list(offset), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        for c in channels:
            if c.endswith("position"): t["XYZ".index(c[0])] += row[k]
            else: r = matmul(r, axis_rotation(c[0], row[k]))
            k += 1
        if parent < 0: positions.append(t); rotations.append(r)
        else:
            p = apply(rotations[parent], t)
            positions.append([positions[parent][a] + p[a] for a in range(3)]); rotations.append(matmul(rotations[parent], r))
    return [p for p, j in zip(positions, joints) if j[0] is not None]
dump = [json.loads(line) for line in open(sys.argv[2])]
assert [(p["frame"], p["character"]) for p in dump] == [(f, c) for f in range(4) for c in range(2)], dump
worst = 0.0
for c in range(2):
    joints, frame_time, rows = read_bvh(f"{sys.argv[1]}/character_{c:05d}.bvh")
    assert [j[0] for j in joints] == ["shoulder", "elbow", "effector", None], joints  # arm2, its End Site
    assert joints[0][3] == "Xposition Yposition Zposition Zrotation Xrotation Yrotation".split(), joints[0]
    assert all(j[3] == ["Zrotation", "Xrotation", "Yrotation"] for j in joints[1:3]), joints
    assert abs(frame_time - 1 / 30) < 1e-7 and len(rows) == 4, (frame_time, len(rows))
    for f in range(4):
        p = dump[2 * f + c]
        got = pose(joints, rows[f])  # arm2 is a chain: file order is the skeleton's
        worst = max(worst, max(math.dist(a, b) for a, b in zip(got, p["joints"])))
        # The dump's rotations, composed down the chain over the BVH's offsets, rebuild its positions.
        assert len(p["rotations"]) == 3 and all(abs(math.hypot(*q) - 1) < 1e-5 for q in p["rotations"]), p
        r, position = quat_matrix(p["rotations"][0]), p["joints"][0]
        for j in (1, 2):
            step = apply(r, joints[j][2])
            position = [position[a] + step[a] for a in range(3)]
            assert math.dist(position, p["joints"][j]) <= 1e-4, (c, f, j, position, p["joints"][j])
            r = matmul(r, quat_matrix(p["rotations"][j]))
assert worst <= 1e-4, worst
print("BVH vs dumped GPU joints: worst", worst)
data = open(sys.argv[3], "rb").read()
magic, version, length = struct.unpack("<4sII", data[:12])
assert magic == b"glTF" and version == 2 and length == len(data), (magic, version, length, len(data))
size, kind = struct.unpack("<II", data[12:20])
assert kind == 0x4E4F534A, kind
gltf = json.loads(data[20:20 + size])
assert [a["name"] for a in gltf["animations"]] == ["character_00000", "character_00001"], gltf["animations"]
assert len(gltf["skins"]) == 2 and all(len(s["joints"]) == 3 for s in gltf["skins"]), gltf["skins"]
assert len(gltf["meshes"]) == 2, gltf["meshes"]  # one per kind: model-1 and model-2
PY
    # One character, into the render's own folder.
    expect_status "$(run render "$arms" -o g --frames 2 --size 64x64 --export-bvh g --export-characters 1)" 0
    [[ -s g/character_00001.bvh && ! -e g/character_00000.bvh && -s g/frame_00002.png ]] || fail "g/ holds: $(ls -A g)" ;;
  export_bad_paths)
    arms="$source/scenes/paper_arms.json"
    echo "a file" > blocker; mkdir folder.glb
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-bvh blocker)" 2
    expect_in stderr "crowd: --export-bvh blocker: expected a folder, got a file"
    [[ "$(cat blocker)" == "a file" ]] || fail "blocker was modified"
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-bvh blocker/bvh)" 2
    expect_in stderr "--export-bvh blocker/bvh"
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-bvh /proc/crowd-cannot-write-here)" 2
    expect_in stderr "--export-bvh /proc/crowd-cannot-write-here"
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-gltf folder.glb)" 2
    expect_in stderr "--export-gltf folder.glb: is a folder, expected a file to write"
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-gltf crowd.gltf)" 2
    expect_in stderr "--export-gltf crowd.gltf: expected a .glb file name"
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-gltf missing/crowd.glb)" 2
    expect_in stderr "--export-gltf missing/crowd.glb: no folder"
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-gltf /proc/crowd.glb)" 2   # fails even as root
    expect_in stderr "--export-gltf /proc/crowd.glb"
    # A good path beside a bad one: neither is written.
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-bvh bvh --export-gltf crowd.gltf)" 2
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-bvh bvh --export-characters 1-2)" 2
    expect_in stderr "--export-characters 1-2: expected INDEX or FIRST-LAST within 0-1 (the scene has 2 characters)"
    expect_status "$(run render "$arms" -o f --frames 0 --size 64x64 --export-characters 0)" 2
    expect_in stderr "--export-characters 0: expected --export-bvh or --export-gltf with it"
    expect_only blocker folder.glb ;;
  view_bad_input)
    expect_status "$(run view --help)" 0; expect_in stdout "--present-mode"; expect_in stdout "--script"
    expect_in stdout "--screenshot"; expect_in stdout "--record-to"
    expect_status "$(run view --present-mode vsync)" 2; expect_in stderr "--present-mode vsync: expected fifo"
    expect_status "$(run view --screenshot shot.png)" 2; expect_in stderr "--screenshot needs --frame-count"
    expect_status "$(run view --frame-count 2 --screenshot shot.jpg)" 2; expect_in stderr "expected a .png"
    expect_status "$(run view --frame-count 0)" 2; expect_in stderr "--frame-count 0"
    expect_status "$(run view --record-to take.csv)" 2; expect_in stderr "expected a .json"
    printf '0 move 10 10\n2 wiggle\n' > bad_script.txt
    expect_status "$(run view --script bad_script.txt)" 2; expect_in stderr "bad_script.txt:2: unknown event"
    expect_status "$(run view --script absent.txt)" 2; expect_in stderr "absent.txt"
    expect_status "$(run view absent_scene.json)" 2; expect_in stderr "absent_scene.json"
    expect_only bad_script.txt ;;
  view_no_display)
    # No X display: a clear refusal (exit 2), not a crash.
    status="$(env -u DISPLAY -u WAYLAND_DISPLAY "$crowd" view --frame-count 1 >stdout 2>stderr; echo $?)"
    expect_status "$status" 2; expect_in stderr "no display" ;;
  view_screenshot)
    need_xvfb
    expect_status "$(run_x view --validate --frame-count 5 --size 320x180 --screenshot shot.png)" 0
    expect_in stdout "viewer: 5 frames, 300 characters"
    python3 - shot.png <<'PY' || fail "screenshot is not a 320x180 PNG"
import struct, sys
data = open(sys.argv[1], "rb").read(24)
assert data[:8] == b"\x89PNG\r\n\x1a\n", data[:8]
assert struct.unpack(">II", data[16:24]) == (320, 180), struct.unpack(">II", data[16:24])
PY
    ;;
  view_record_script)
    # The shipped demo script records a figure eight through the viewer's UI and saves it.
    need_xvfb
    expect_status "$(run_x view --validate --frame-count 110 --size 640x360 --characters 30 \
                     --script "$source/scenes/scripts/record_figure_eight.txt" --record-to eight.json)" 0
    expect_in stdout "1 recording(s) saved"; expect_in stderr "saved to eight.json"
    python3 - eight.json <<'PY' || fail "eight.json is not the recorded figure eight"
import json, math, sys
c = json.load(open(sys.argv[1]))
assert c["version"] == 1 and c["model"]["skeleton"] == "arm2" and c["surface"]["kind"] == "plane", c["surface"]
v = [x["position"] for x in c["vertices"]]
assert len(v) >= 8, len(v)
# On the scripted eight: x = 0.05 + 0.3 cos a, y = 0.18 sin 2a, z = 0 (within a few mm).
for p in v:
    a = math.acos(max(-1, min(1, (p[0] - 0.05) / 0.3)))
    assert abs(p[2]) < 1e-6 and min(abs(p[1] - 0.18 * math.sin(2 * s * a)) for s in (1, -1)) < 0.006, p
times = [x["time"] for x in c["vertices"]]
assert all(b > a for a, b in zip(times, times[1:])), times
PY
    # The saved curve drives a crowd offscreen too.
    printf '{"characters": {"count": 4}, "motion": {"curve": "eight.json"}}' > eight_scene.json
    expect_status "$(run render eight_scene.json --frames 0-1 --size 160x90 -o out)" 0 ;;
  *) fail "unknown case" ;;
esac
echo "PASS ($case_name)"
