#!/usr/bin/python3
"""Plots of a `crowd bench` results folder (results.json), written next to it as PNG files:

  frame_time.png     frame wall time, GPU compute (and its passes) and GPU render time against
                     the number of characters, log-log, with the 30 and 60 fps lines
  cpu_vs_gpu.png     the compute pass against the CPU reference (1 thread, all threads)
  joints.png         per-character cost against the driven chain's joints (if swept)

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
    xs = [p["characters"] for p in points if p["status"] == "ok" and p["values"].get(key, 0) > 0]
    ys = [p["values"][key] for p in points if p["status"] == "ok" and p["values"].get(key, 0) > 0]
    return xs, ys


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
    for key, label, color, style in lines:
        xs, ys = series(points, key)
        if xs:
            ax.plot(xs, ys, style, color=color, marker="o", markersize=3, label=label)
    for fps, style in ((30, ":"), (60, "-.")):
        ax.axhline(1000.0 / fps, color="gray", linestyle=style, linewidth=1)
        ax.text(1.0, 1000.0 / fps, f"{fps} fps ", color="gray", va="bottom", ha="right", fontsize=8,
                transform=ax.get_yaxis_transform())
    skipped = [p["characters"] for p in points if p["status"] != "ok"]
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("characters")
    ax.set_ylabel("milliseconds per frame (median)")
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
    for key, label, color in (("gpu_compute_ms_median", "GPU compute pass", "tab:red"),
                              ("cpu_reference_ms_1_thread", "CPU reference, 1 thread", "tab:gray"),
                              ("cpu_reference_ms_all_threads", "CPU reference, all threads", "k")):
        xs, ys = series(points, key)
        if xs:
            ax.plot(xs, ys, color=color, marker="o", markersize=3, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("characters")
    ax.set_ylabel("milliseconds per frame")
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
    for path in (plot_counts(doc, folder), plot_cpu(doc, folder), plot_joints(doc, folder)):
        if path:
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
