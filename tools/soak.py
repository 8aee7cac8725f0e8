#!/usr/bin/env python3
"""tools/soak.py [--crowd PATH] [--minutes M] [--frame-count N] [-o DIR]: long runs, resident memory.

Two soaks, each sampling the process's resident memory (VmRSS) once a second:
  view    `crowd view` under Xvfb for M minutes (default 10) replaying a script that, every
          cycle, orbits the camera, picks a character, records a figure eight on Model-1's
          plane (which vectorizes it and rebuilds the crowd) and leaves record mode;
  render  `crowd render` of N frames (default 10,000) of a small scene.
For each it reports the resident memory after warm-up (the first 20% of the run) and its growth
from there to the end, and writes DIR/soak_view.csv and DIR/soak_render.csv (seconds, KiB) and
the viewer's stderr, DIR/soak_view.log.
Not a test (it takes minutes and its numbers depend on the machine): a measurement for notes.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

SOURCE = pathlib.Path(__file__).resolve().parent.parent
RECORD_SCRIPT = SOURCE / "scenes" / "scripts" / "record_figure_eight.txt"


def cycle_events(start):
    """One cycle of the viewer script from frame `start`: (frame, event) pairs, and its length."""
    events = []
    recorded = []
    for line in RECORD_SCRIPT.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            frame, event = line.split(" ", 1)
            recorded.append((int(frame), event))
    first = recorded[0][0]
    for frame, event in recorded:  # key r, the eight, release: a recording and a crowd rebuild
        events.append((start + frame - first, event))
    end = start + recorded[-1][0] - first
    events.append((end + 2, "key r"))  # leave record mode
    for i in range(12):  # orbit
        events.append((end + 4 + i, "key left" if i < 8 else "key up"))
    events.append((end + 18, "move 320 200"))  # pick whoever is under the middle of the window
    events.append((end + 19, "press left"))
    events.append((end + 20, "release left"))
    events.append((end + 22, "key f"))  # frame the crowd again
    return events, end + 30 - start


def resident_kib(pid):
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def sample(process, pid_of, seconds, csv_path):
    """Resident memory of pid_of() once a second until `process` ends or `seconds` pass."""
    samples = []
    start = time.monotonic()
    while process.poll() is None and time.monotonic() - start < seconds:
        pid = pid_of()
        kib = resident_kib(pid) if pid else None
        if kib:
            samples.append((time.monotonic() - start, kib))
        time.sleep(1.0)
    with open(csv_path, "w") as out:
        out.write("seconds,rss_kib\n")
        for t, kib in samples:
            out.write(f"{t:.1f},{kib}\n")
    return samples


def report(name, samples):
    if len(samples) < 10:
        print(f"{name}: too few samples ({len(samples)})")
        return
    warm = samples[len(samples) // 5]
    peak_after = max(kib for _, kib in samples[len(samples) // 5:])
    last = samples[-1]
    # The last seconds of a render assemble stats.json (every frame's record): a final peak,
    # reported apart from the growth while frames are produced.
    steady = samples[-3]
    print(f"{name}: {last[0]:.0f} s, resident {warm[1] / 1024:.1f} MiB after warm-up ({warm[0]:.0f} s), "
          f"{steady[1] / 1024:.1f} MiB at {steady[0]:.0f} s (growth {(steady[1] - warm[1]) / 1024:+.2f} MiB), "
          f"{last[1] / 1024:.1f} MiB at the end, peak after warm-up {peak_after / 1024:.1f} MiB")


def crowd_child(parent_pid):
    """The crowd process under xvfb-run (a shell script that starts Xvfb, then the command)."""
    def find():
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open(f"/proc/{entry}/stat") as stat:
                    fields = stat.read().rsplit(")", 1)[1].split()
                with open(f"/proc/{entry}/cmdline", "rb") as cmdline:
                    argv0 = cmdline.read().split(b"\0")[0]
            except OSError:
                continue
            if argv0.endswith(b"/crowd") and int(fields[1]) in descendants(parent_pid):
                return int(entry)
        return None
    return find


def descendants(pid):
    found = {pid}
    changed = True
    while changed:
        changed = False
        for entry in os.listdir("/proc"):
            if not entry.isdigit() or int(entry) in found:
                continue
            try:
                with open(f"/proc/{entry}/stat") as stat:
                    parent = int(stat.read().rsplit(")", 1)[1].split()[1])
            except OSError:
                continue
            if parent in found:
                found.add(int(entry))
                changed = True
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--crowd", default=str(SOURCE / "build" / "release" / "tools" / "crowd"))
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--frame-count", dest="frames", type=int, default=10000)
    parser.add_argument("-o", "--output", default="soak")
    parser.add_argument("--only", choices=["view", "render"])
    args = parser.parse_args()
    out = pathlib.Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    scratch = pathlib.Path(tempfile.mkdtemp(prefix="crowd-soak-"))
    try:
        if args.only in (None, "view"):
            if not shutil.which("xvfb-run"):
                sys.exit("soak: xvfb-run is not installed (Debian: xvfb)")
            frames_per_second_guess = 30
            total = int(args.minutes * 60 * frames_per_second_guess * 2)  # more than it can present
            lines, frame = [], 0
            while frame < total:
                events, length = cycle_events(frame + 5)
                lines += [f"{f} {e}" for f, e in events]
                frame += length + 5
            script = scratch / "soak_script.txt"
            script.write_text("# generated by tools/soak.py\n" + "\n".join(lines) + "\n")
            view = subprocess.Popen(["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", args.crowd, "view",
                                     "--size", "640x360", "--characters", "300", "--script", str(script),
                                     "--record-to", str(scratch / "recorded.json")],
                                    stdout=subprocess.DEVNULL, stderr=open(out / "soak_view.log", "w"), cwd=scratch)
            samples = sample(view, crowd_child(view.pid), args.minutes * 60, out / "soak_view.csv")
            for pid in descendants(view.pid) - {view.pid}:
                try:
                    os.kill(pid, 15)
                except OSError:
                    pass
            view.wait()
            report("view", samples)
            recordings = (out / "soak_view.log").read_text(errors="replace").count("saved to")
            print(f"view: {recordings} recordings saved (each vectorized and the crowd rebuilt) in the run")
        if args.only in (None, "render"):
            render = subprocess.Popen([args.crowd, "render", str(SOURCE / "scenes" / "paper_arms.json"),
                                       "-o", str(scratch / "frames"), "--frames", f"0-{args.frames - 1}",
                                       "--size", "160x90"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=scratch)
            samples = sample(render, lambda: render.pid, 24 * 3600, out / "soak_render.csv")
            status = render.wait()
            report(f"render ({args.frames} frames, exit {status})", samples)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
