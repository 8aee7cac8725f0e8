#!/usr/bin/python3
"""Writes the measured part of docs/benchmarks.md from a `tools/benchmark.sh` results folder.

The part between the markers `<!-- generated: begin -->` and `<!-- generated: end -->` is
replaced: the machine, the crowd-size sweep with every ratio to the bare references, the
chain-length sweep, the capture throughput, the kernel micro-benchmarks, and the goals with
their figures, met or not, all computed from results.json (and microbench.json). The plots are
copied beside the document as bench_*.png. Prose outside the markers is left alone.

Usage: tools/bench_report.py RESULTS_DIR DOC.md
"""
import json
import os
import shutil
import sys

BEGIN = "<!-- generated: begin -->"
END = "<!-- generated: end -->"
PLOTS = ("frame_time", "cpu_vs_gpu", "joints", "ratios", "capture")


def number(x, digits=3):
    """A figure as a reader wants it: a few significant digits, thousands separated."""
    if x is None:
        return "–"
    if abs(x) >= 1000:
        return f"{x:,.0f}"
    return f"{x:.{digits}g}"


def ratio(x):
    return "–" if x is None else f"{x:.2f}×"


def point(points, sweep, characters):
    for p in points:
        if p["sweep"] == sweep and p["characters"] == characters and p["status"] == "ok":
            return p["values"]
    return None


def count_table(points):
    rows = ["| characters | frame (wall) | GPU frame | bare impostors | naive mesh | frame / bare | mesh / frame "
            "| compute | CPU all threads | compute / CPU | rest pose / bare | IK / bare | pose + instances / bare "
            "| GPU bytes a character |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in points:
        if p["sweep"] != "count":
            continue
        if p["status"] != "ok":
            rows.append(f'| {p["characters"]:,} | {p["status"]} |' + " |" * 12)
            continue
        v = p["values"]
        rows.append("| " + " | ".join([
            f'{p["characters"]:,}',
            f'{number(v["frame_wall_ms_median"])} ms',
            number(v.get("gpu_frame_ms_median")),
            number(v.get("baseline_impostor_draw_ms")),
            number(v.get("baseline_mesh_draw_ms")),
            ratio(v.get("ratio_frame_to_bare_impostors")),
            ratio(v.get("ratio_naive_mesh_to_frame")),
            number(v["gpu_compute_ms_median"]),
            number(v["cpu_reference_ms_all_threads"]),
            ratio(v.get("ratio_compute_to_cpu_all_threads")),
            ratio(v.get("ratio_rest_pose_to_bare")),
            ratio(v.get("ratio_ik_to_bare_two_bone")),
            ratio(v.get("ratio_pose_instances_to_bare_capsule_write")),
            number(v.get("gpu_bytes_per_character"), 4),
        ]) + " |")
    return "\n".join(rows)


def stage_table(points):
    rows = ["| characters | rest pose | bare FK | curve mapping | IK | bare two-bone | pose + instances "
            "| bare capsule write | capsules drawn | GPU memory |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for p in points:
        if p["sweep"] != "count" or p["status"] != "ok":
            continue
        v = p["values"]
        rows.append("| " + " | ".join([
            f'{p["characters"]:,}', number(v["gpu_rest_pose_ms"]), number(v.get("baseline_rest_pose_ms")),
            number(v["gpu_mapping_ms"]), number(v["gpu_ik_ms"]), number(v.get("baseline_two_bone_ms")),
            number(v["gpu_pose_instances_ms"]), number(v.get("baseline_capsule_write_ms")),
            f'{v["capsules_drawn"]:,}', f'{number(v["gpu_memory_mib"])} MiB']) + " |")
    return "\n".join(rows)


def joints_table(points):
    chosen = [p for p in points if p["sweep"] == "joints" and p["status"] == "ok"]
    if not chosen:
        return None
    n = chosen[0]["characters"]
    rows = [f"Chain length, {n:,} tentacles, µs per character:", "",
            "| joints | GPU compute | curve mapping | IK | pose + instances | GPU render | CPU 1 thread "
            "| FABRIK iterations (all chains) |",
            "|---|---|---|---|---|---|---|---|"]
    for p in chosen:
        v = p["values"]
        per = [number(1000.0 * v[k] / n) for k in ("gpu_compute_ms_median", "gpu_mapping_ms", "gpu_ik_ms",
                                                   "gpu_pose_instances_ms", "gpu_render_ms_median",
                                                   "cpu_reference_ms_1_thread")]
        rows.append(f'| {p["joints"]} | ' + " | ".join(per) + f' | {v["ik_iterations"]:,} |')
    return "\n".join(rows)


def capture_table(capture):
    if not capture:
        return None
    c0 = capture[0]
    rows = [f'The default scene as shipped ({c0["characters"]} characters, {c0["width"]}×{c0["height"]}), '
            "rendered alone and rendered with every frame written as a PNG file (`crowd bench --capture`):", "",
            "| frames | render alone | render + PNG files | ratio | PNG size a frame |",
            "|---|---|---|---|---|"]
    for c in capture:
        rows.append(f'| {c["frames"]} | {c["render_alone_frames_per_second"]:.1f} frames/s '
                    f'| {c["capture_frames_per_second"]:.1f} frames/s | {ratio(c["capture_to_render_ratio"])} '
                    f'| {c["png_bytes_per_frame"] / 1024:.0f} KiB |')
    return "\n".join(rows)


def micro_table(folder):
    path = os.path.join(folder, "microbench.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        doc = json.load(f)
    rows = ["Kernel micro-benchmarks (`crowd_microbench`, one thread, same machine):", "",
            "| kernel | items per second | time per iteration |", "|---|---|---|"]
    for b in doc.get("benchmarks", []):
        if b.get("run_type") == "aggregate":
            continue
        items = b.get("items_per_second")
        rows.append(f'| `{b["name"]}` | {number(items) if items else "–"} | {number(b["real_time"])} {b["time_unit"]} |')
    return "\n".join(rows)


def verdict(ok):
    return "**met**" if ok else "**not met**"


def goals_table(doc):
    points = doc["points"]
    rows = ["| goal | figure (this run) | |", "|---|---|---|"]

    def add(goal, figure, ok):
        rows.append(f"| {goal} | {figure} | {'not measured' if ok is None else verdict(ok)} |")

    for n in (10000, 100000):
        v = point(points, "count", n)
        r = v["gpu_compute_ms_median"] / v["cpu_reference_ms_all_threads"] if v and v["cpu_reference_ms_all_threads"] > 0 else None
        add(f"compute no slower than the CPU reference on all threads, {n:,} characters",
            f'{number(v["gpu_compute_ms_median"])} ms against {number(v["cpu_reference_ms_all_threads"])} ms: {ratio(r)}'
            if r is not None else "not measured", None if r is None else r <= 1.0)
    v = point(points, "count", 10000)
    for key, stage, bare, name in (
            ("ratio_rest_pose_to_bare", "gpu_rest_pose_ms", "baseline_rest_pose_ms", "rest pose against the bare FK kernel"),
            ("ratio_ik_to_bare_two_bone", "gpu_ik_ms", "baseline_two_bone_ms", "IK against the bare two-bone kernel"),
            ("ratio_pose_instances_to_bare_capsule_write", "gpu_pose_instances_ms", "baseline_capsule_write_ms",
             "pose + instances against the bare capsule write")):
        r = v.get(key) if v else None
        if v and (v[stage] <= 0.0 or (r is not None and r < 0.5)):
            # The bare kernel does only part of the stage's work, so a stage that reads less than half
            # of it is a difference of medians lost in the noise: too small to time by stopping the pass.
            add(f"{name} within 1.5×, 10,000 characters",
                f"the stage reads {number(v[stage])} ms against the bare kernel's {number(v.get(bare))} ms: "
                "below what stopping the pass can resolve", None)
            continue
        add(f"{name} within 1.5×, 10,000 characters", ratio(r), None if r is None else r <= 1.5)
    for n in (300, 1000, 10000, 100000):
        v = point(points, "count", n)
        r = v.get("ratio_frame_to_bare_impostors") if v else None
        add(f"whole frame no slower than the bare 12-capsule impostor draw, {n:,} characters",
            f'{number(v["gpu_frame_ms_median"])} ms against {number(v["baseline_impostor_draw_ms"])} ms: {ratio(r)}'
            if r is not None else "not measured", r is not None and r <= 1.0 if r is not None else None)
    v = point(points, "count", 10000)
    r = v.get("ratio_naive_mesh_to_frame") if v else None
    add("at least 3× faster than the naive instanced mesh, 10,000 characters",
        f"the mesh takes {ratio(r)} the frame's time" if r is not None else "not measured",
        r is not None and r >= 3.0 if r is not None else None)
    capture = doc.get("capture") or []
    if capture:
        c = capture[0]
        fps = c["render_alone_frames_per_second"]
        add(f'the scene as shipped (`{doc["scene"]}`) at 60 frames/s or more, {c["width"]}×{c["height"]}',
            f"{fps:.1f} frames/s", fps >= 60.0)
    size = f'{doc["machine"]["width"]}×{doc["machine"]["height"]}'
    if v and v["frame_wall_ms_median"] > 0:  # 0: a --no-render run
        fps = 1000.0 / v["frame_wall_ms_median"]
        add(f"10,000 characters at 30 frames/s or more, {size}", f"{fps:.1f} frames/s", fps >= 30.0)
    v = point(points, "count", 1000000)
    if v:
        b = v["gpu_bytes_per_character"]
        add("at most 1 KB of GPU memory a character, 1,000,000 characters", f"{b:,.0f} bytes", b <= 1024.0)
    for c in capture:
        r = c["capture_to_render_ratio"]
        add(f'capture at least 0.8× the render-alone frame rate, {c["frames"]} frames', ratio(r), r >= 0.8)
    return "\n".join(rows)


def generated(doc, folder):
    m = doc["machine"]
    parts = [f'Measured {m["date"][:10]} on {m["device"]} ({m["driver"]}), {m["cpu"]}, {m["threads"]} threads, '
             f'{m["width"]}×{m["height"]}, {doc["warmup"]} warm-up and {doc["frames"]} measured frames a point. '
             "Times are medians in ms a frame; every ratio is of two figures from this one run, on the same device, "
             "crowd and camera (below 1: the product is faster).",
             "### Goals", goals_table(doc),
             "### The crowd-size sweep", count_table(doc["points"]),
             "Where the compute pass's time goes (stages timed by stopping the pass after each, so a stage includes "
             "the pass's fixed cost where it is the first), against the bare kernels doing that stage's memory "
             "traffic:", stage_table(doc["points"])]
    for extra in (joints_table(doc["points"]), capture_table(doc.get("capture")), micro_table(folder)):
        if extra:
            parts.append(extra)
    plots = [(name, f"bench_{name}.png") for name in PLOTS if os.path.exists(os.path.join(folder, f"{name}.png"))]
    titles = {"frame_time": "Frame, render and compute time against characters",
              "cpu_vs_gpu": "The compute pass against the CPU reference on 1 and all threads",
              "joints": "Per-character cost against the driven chain's joints",
              "ratios": "Every product figure as a ratio to its bare reference, with the goal lines",
              "capture": "Capture throughput: rendered alone against rendered and written as PNG"}
    parts.append("\n\n".join(f"![{titles[name]}]({file})" for name, file in plots))
    return "\n\n".join(parts), plots


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    folder, target = argv[1], argv[2]
    try:
        with open(os.path.join(folder, "results.json")) as f:
            doc = json.load(f)
        with open(target) as f:
            text = f.read()
    except (OSError, ValueError) as e:
        print(f"bench_report.py: {e}", file=sys.stderr)
        return 2
    if BEGIN not in text or END not in text:
        print(f"bench_report.py: {target}: no {BEGIN} … {END} section to fill", file=sys.stderr)
        return 2
    body, plots = generated(doc, folder)
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    out = f"{head}{BEGIN}\n{body}\n{END}{tail}"
    docs = os.path.dirname(os.path.abspath(target))
    for name, file in plots:
        shutil.copyfile(os.path.join(folder, f"{name}.png"), os.path.join(docs, file))
    with open(target + ".tmp", "w") as f:
        f.write(out)
    os.replace(target + ".tmp", target)
    print(f"wrote {target} and {len(plots)} plots beside it")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
