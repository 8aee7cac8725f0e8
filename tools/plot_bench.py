#!/usr/bin/python3
"""Plots of a `crowd bench` results folder (results.json), written next to it as PNG files:

  frame_time.png     frame wall time, GPU compute (and its passes) and GPU render time against
                     the number of characters, log-log, with the 30 and 60 fps lines
  cpu_vs_gpu.png     the compute pass against the CPU reference (1 thread, all threads)
  joints.png         per-character cost against the driven chain's joints (if swept)
  ratios.png         each product figure as a ratio to its bare reference or goal (with
                     `crowd bench --baselines`), log x, with the goal lines
  capture.png        frames/s rendered alone and rendered + written as PNG (with --capture)

Usage: tools/plot_bench.py RESULTS_DIR     (matplotlib from Debian: python3-matplotlib)
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402


def load(folder):
    with open(os.path.join(folder, "results.json")) as f:
        return json.load(f)


def subtitle(doc):
    m = doc["machine"]
    return f'{m["device"]} · {m["cpu"]}, {m["threads"]} threads · {m["width"]}×{m["height"]} · {m["date"][:10]}'


def finish(fig, ax, folder, name):
    """Grid, legend, layout; saves the figure as folder/name and returns the path."""
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    path = os.path.join(folder, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def series(points, key):
    """The positive values of `key` (a log axis cannot draw 0), and how many were 0."""
    values = [(p["characters"], p["values"].get(key)) for p in points if p["status"] == "ok"]
    kept = [(x, y) for x, y in values if isinstance(y, (int, float)) and y > 0]
    zeros = sum(1 for _, y in values if y == 0)
    return [x for x, _ in kept], [y for _, y in kept], zeros


def with_zeros(label, zeros):
    return label + (f" (0 at {zeros} point{'s' if zeros > 1 else ''}, not drawn)" if zeros else "")


def draw_lines(ax, points, lines):
    """One line per (key, label, colour, style) against the character count."""
    for key, label, color, style in lines:
        xs, ys, zeros = series(points, key)
        if xs:
            ax.plot(xs, ys, style, color=color, marker="o", markersize=3, label=with_zeros(label, zeros))


def log_log(ax, ylabel):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("characters")
    ax.set_ylabel(ylabel)


def plot_counts(doc, folder):
    points = [p for p in doc["points"] if p["sweep"] == "count"]
    if not points:
        return None
    fig, ax = plt.subplots(figsize=(8, 5.5))
    lines = [("frame_wall_ms_median", "whole frame (wall)", "k", "-"),
             ("gpu_render_ms_median", "GPU render", "tab:blue", "-"),
             ("gpu_compute_ms_median", "GPU compute", "tab:red", "-"),
             ("gpu_rest_pose_ms", "  compute: load + rest pose", "tab:brown", "--"),
             ("gpu_mapping_ms", "  compute: curve mapping", "tab:orange", "--"),
             ("gpu_ik_ms", "  compute: IK", "tab:green", "--"),
             ("gpu_pose_instances_ms", "  compute: pose + instances", "tab:purple", "--")]
    draw_lines(ax, points, lines)
    for fps, style in ((30, ":"), (60, "-.")):
        ax.axhline(1000.0 / fps, color="gray", linestyle=style, linewidth=1)
        ax.text(1.0, 1000.0 / fps, f"{fps} fps ", color="gray", va="bottom", ha="right", fontsize=8,
                transform=ax.get_yaxis_transform())
    skipped = [p["characters"] for p in points if p["status"] != "ok"]
    log_log(ax, "milliseconds per frame (median)")
    title = "Frame cost against crowd size"
    if skipped:
        title += f" (did not fit: {', '.join(str(s) for s in skipped)})"
    ax.set_title(title + "\n" + subtitle(doc), fontsize=10)
    return finish(fig, ax, folder, "frame_time.png")


def plot_cpu(doc, folder):
    points = [p for p in doc["points"] if p["sweep"] == "count"]
    if not points:
        return None
    fig, ax = plt.subplots(figsize=(8, 5.5))
    draw_lines(ax, points, [("gpu_compute_ms_median", "GPU compute pass", "tab:red", "-"),
                            ("cpu_reference_ms_1_thread", "CPU reference, 1 thread", "tab:gray", "-"),
                            ("cpu_reference_ms_all_threads", "CPU reference, all threads", "k", "-")])
    log_log(ax, "milliseconds per frame")
    ax.set_title("Retarget + IK + pose: GPU against the CPU reference\n" + subtitle(doc), fontsize=10)
    return finish(fig, ax, folder, "cpu_vs_gpu.png")


def plot_joints(doc, folder):
    points = [p for p in doc["points"] if p["sweep"] == "joints" and p["status"] == "ok"]
    if not points:
        return None
    fig, ax = plt.subplots(figsize=(8, 5.5))
    n = points[0]["characters"]
    js = [p["joints"] for p in points]
    for key, label, color in (("gpu_compute_ms_median", "GPU compute", "tab:red"),
                              ("gpu_mapping_ms", "compute: curve mapping", "tab:orange"),
                              ("gpu_ik_ms", "compute: IK", "tab:green"),
                              ("gpu_pose_instances_ms", "compute: pose + instances", "tab:purple"),
                              ("gpu_render_ms_median", "GPU render", "tab:blue"),
                              ("cpu_reference_ms_1_thread", "CPU reference, 1 thread", "tab:gray")):
        ys = [1000.0 * p["values"].get(key, 0.0) / n for p in points]  # µs per character
        ax.plot(js, ys, color=color, marker="o", markersize=3, label=label)
    ax.set_xlabel("joints of the driven chain (tentacle links + 1)")
    ax.set_ylabel("µs per character")
    ax.set_yscale("log")
    ax.set_title(f"Per-character cost against chain length ({n} tentacles, FABRIK with cone limits)\n"
                 + subtitle(doc), fontsize=10)
    return finish(fig, ax, folder, "joints.png")


def plot_ratios(doc, folder):
    points = [p for p in doc["points"] if p["sweep"] == "count"]
    if not any("ratio_compute_to_cpu_all_threads" in p["values"] for p in points):
        return None
    fig, ax = plt.subplots(figsize=(8, 5.5))
    lines = [("ratio_frame_to_bare_impostors", "product frame / bare 12-capsule impostor draw (goal ≤ 1)", "tab:blue", "-"),
             ("ratio_naive_mesh_to_frame", "naive instanced mesh / product frame (goal ≥ 3)", "tab:cyan", "-"),
             ("ratio_compute_to_cpu_all_threads", "GPU compute / CPU reference, all threads (goal ≤ 1)", "tab:red", "-"),
             ("ratio_rest_pose_to_bare", "rest pose / bare FK kernel (goal ≤ 1.5)", "tab:brown", "--"),
             ("ratio_ik_to_bare_two_bone", "IK / bare two-bone kernel (goal ≤ 1.5)", "tab:green", "--"),
             ("ratio_pose_instances_to_bare_capsule_write", "pose + instances / bare capsule write (goal ≤ 1.5)",
              "tab:purple", "--")]
    draw_lines(ax, points, lines)
    for goal, style in ((1.0, "-"), (1.5, "--"), (3.0, ":")):
        ax.axhline(goal, color="gray", linestyle=style, linewidth=1)
    log_log(ax, "ratio (same run, same device and camera)")
    ax.set_title("The product against its bare references\n" + subtitle(doc), fontsize=10)
    return finish(fig, ax, folder, "ratios.png")


def plot_capture(doc, folder):
    runs = doc.get("capture") or []
    if not runs:
        return None
    fig, ax = plt.subplots(figsize=(7, 4.5))
    labels = [f'{r["frames"]} frames' for r in runs]
    xs = range(len(runs))
    ax.bar([x - 0.2 for x in xs], [r["render_alone_frames_per_second"] for r in runs], 0.4, label="render alone",
           color="tab:gray")
    ax.bar([x + 0.2 for x in xs], [r["capture_frames_per_second"] for r in runs], 0.4,
           label="render + PNG files", color="tab:blue")
    for x, r in zip(xs, runs):
        ax.text(x + 0.2, r["capture_frames_per_second"], f'{r["capture_to_render_ratio"]:.2f}×', ha="center",
                va="bottom", fontsize=9)
    ax.set_xticks(list(xs), labels)
    ax.set_ylabel("frames per second")
    r = runs[0]
    ax.set_title(f'Offscreen capture, {r["characters"]} characters at {r["width"]}×{r["height"]} (goal ≥ 0.8×)\n'
                 + subtitle(doc), fontsize=10)
    return finish(fig, ax, folder, "capture.png")


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    folder = argv[1]
    try:
        doc = load(folder)
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_bench.py: {folder}/results.json: {e}", file=sys.stderr)
        return 2
    for path in (plot_counts(doc, folder), plot_cpu(doc, folder), plot_joints(doc, folder), plot_ratios(doc, folder),
                 plot_capture(doc, folder)):
        if path:
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
