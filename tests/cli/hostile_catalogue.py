#!/usr/bin/env python3
"""hostile_catalogue.py CROWD SOURCE SCRATCH CASE: one case of hostile_inputs.json, run as a user would.

The case's files are made in SCRATCH/work (the folder crowd runs in) and SCRATCH/outside (files a
link may point to); both are snapshotted before the run and compared after it. The run must end
within the case's timeout with the expected exit status and exactly one line on stderr (after any
progress lines of long work), starting `crowd: `, free of raw control characters, matching the
case's message; nothing may be written,
replaced or removed, and no process the run started may outlive it.

Standard library only (Debian's python3). Exit status: 0 pass, 1 fail, 77 skip (ctest's skip).
"""
import base64
import hashlib
import json
import os
import re
import resource
import shutil
import signal
import stat
import subprocess
import sys
import time

CATALOGUE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hostile_inputs.json")
DEFAULT_TIMEOUT_S = 20
# A file larger than this is identified by its inode, size, blocks and mtime plus the hash of
# its first and last MiB, not hashed whole: the sparse 600 MiB inputs would cost seconds of CPU
# on every run, and any write to them changes the mtime anyway.
FULL_HASH_LIMIT = 64 << 20
# How long a child the run started (a fake ffmpeg, its sleep) gets to go away after crowd exits.
LEFTOVER_GRACE_S = 3.0


class CaseError(Exception):
    """The case itself is malformed: a bug in the catalogue, not in crowd."""


def fail(case, problems, stdout, stderr):
    print(f"FAIL (hostile.{case['name']}): {case.get('why', '')}")
    for problem in problems:
        print(f"  - {problem}")
    print("--- stderr (repr):")
    print(repr(stderr))
    print("--- stdout (last 2000 bytes, repr):")
    print(repr(stdout[-2000:]))
    return 1


def substitute(text, places):
    # Literal replacement, not str.format: scene text is full of braces.
    for key, value in places.items():
        text = text.replace("{" + key + "}", value)
    return text


def generate(spec, places):
    """The bytes of a generated file: text, lines, base64, repeat, concat."""
    if isinstance(spec, str):
        return substitute(spec, places).encode("utf-8", "surrogateescape")
    if "text" in spec:
        return substitute(spec["text"], places).encode("utf-8", "surrogateescape")
    if "lines" in spec:
        return ("".join(substitute(line, places) + "\n" for line in spec["lines"])).encode("utf-8", "surrogateescape")
    if "base64" in spec:
        return base64.b64decode(spec["base64"])
    if "repeat" in spec:
        if spec.get("numbered"):
            # Each copy's {i} becomes its index: 100000 joints with names of their own.
            body = "".join(spec["repeat"].replace("{i}", str(i)) for i in range(int(spec["count"]))).encode("utf-8")
        else:
            body = spec["repeat"].encode("utf-8") * int(spec["count"])
        return (generate(spec.get("prefix", ""), places) + body + generate(spec.get("suffix", ""), places))
    if "concat" in spec:
        return b"".join(generate(part, places) for part in spec["concat"])
    raise CaseError(f"unknown content spec {spec!r}")


def json_pointer(document, pointer):
    """The parent container and the last key of an RFC 6901 pointer."""
    if not pointer.startswith("/"):
        raise CaseError(f"json_patch path {pointer!r} must start with /")
    keys = [k.replace("~1", "/").replace("~0", "~") for k in pointer[1:].split("/")]
    parent = document
    for key in keys[:-1]:
        parent = parent[int(key)] if isinstance(parent, list) else parent[key]
    last = keys[-1]
    return parent, (last if isinstance(parent, dict) else (len(parent) if last == "-" else int(last)))


def apply_patch(document, patch, places):
    """A small RFC 6902: add, replace, remove."""
    for operation in patch:
        op, path = operation["op"], operation["path"]
        parent, key = json_pointer(document, path)
        value = operation.get("value")
        if isinstance(value, str):
            value = substitute(value, places)
        if op == "remove":
            del parent[key]
        elif op == "replace":
            if isinstance(parent, dict) and key not in parent:
                raise CaseError(f"json_patch replace of missing {path}")
            parent[key] = value
        elif op == "add":
            if isinstance(parent, list):
                parent.insert(key, value)
            else:
                parent[key] = value
        else:
            raise CaseError(f"unknown json_patch op {op!r}")
    return document


def inside(path, roots):
    path = os.path.normpath(path)
    return any(path == root or path.startswith(root + os.sep) for root in roots)


def make_files(case, places, work, outside, source):
    for name, spec in case.get("files", {}).items():
        name = substitute(name, places)
        path = os.path.normpath(name if os.path.isabs(name) else os.path.join(work, name))
        if not inside(path, [work, outside]):
            raise CaseError(f"file {name!r} lies outside the case's folders")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if isinstance(spec, dict) and "symlink" in spec:
            os.symlink(substitute(spec["symlink"], places), path)
            continue
        if isinstance(spec, dict) and "hardlink" in spec:
            os.link(os.path.join(work, substitute(spec["hardlink"], places)), path)
            continue
        if isinstance(spec, dict) and spec.get("fifo"):
            os.mkfifo(path)
            continue
        if isinstance(spec, dict) and spec.get("dir"):
            os.makedirs(path, exist_ok=True)
        elif isinstance(spec, dict) and "copy" in spec:
            origin = os.path.join(source, spec["copy"])
            if "json_patch" in spec:
                with open(origin, encoding="utf-8") as f:
                    document = apply_patch(json.load(f), spec["json_patch"], places)
                # One value per line where short: the messages' line numbers point somewhere readable.
                with open(path, "w", encoding="utf-8") as f:
                    json.dump(document, f, indent=1)
                    f.write("\n")
            elif "replace" in spec:
                with open(origin, "rb") as f:
                    data = f.read()
                for old, new in spec["replace"]:
                    if old.encode() not in data:
                        raise CaseError(f"copy of {spec['copy']}: {old!r} does not occur")
                    data = data.replace(old.encode(), substitute(new, places).encode(), 1)
                with open(path, "wb") as f:
                    f.write(data)
            elif os.path.isdir(origin):
                shutil.copytree(origin, path)
            else:
                shutil.copyfile(origin, path)
            if "truncate" in spec:
                # A download cut short: the first N bytes of a real file.
                os.truncate(path, int(spec["truncate"]))
        elif isinstance(spec, dict) and "sparse_size" in spec:
            # A huge input that costs no disk: a hole after the optional text.
            with open(path, "wb") as f:
                f.write(generate(spec.get("prefix", ""), places))
            os.truncate(path, int(spec["sparse_size"]))
        else:
            with open(path, "wb") as f:
                f.write(generate(spec, places))
        if isinstance(spec, dict) and "mode" in spec:
            os.chmod(path, int(spec["mode"], 8))


def file_digest(path, size):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        if size <= FULL_HASH_LIMIT:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        else:
            h.update(f.read(1 << 20))
            f.seek(-(1 << 20), os.SEEK_END)
            h.update(f.read(1 << 20))
    return h.hexdigest()


def describe_node(path, st):
    kind = stat.S_IFMT(st.st_mode)
    entry = {"type": kind, "mode": oct(stat.S_IMODE(st.st_mode)), "ino": (st.st_dev, st.st_ino), "uid": st.st_uid}
    if stat.S_ISREG(kind):
        entry.update(size=st.st_size, nlink=st.st_nlink, mtime_ns=st.st_mtime_ns, sha256=file_digest(path, st.st_size))
        if st.st_size > FULL_HASH_LIMIT:
            entry["blocks"] = st.st_blocks
    elif stat.S_ISCHR(kind) or stat.S_ISBLK(kind):
        entry["rdev"] = st.st_rdev
    elif stat.S_ISFIFO(kind) or stat.S_ISSOCK(kind):
        entry["mtime_ns"] = st.st_mtime_ns
    return entry


def snapshot(roots):
    """Every entry under the roots, links not followed; for a link, also what it points to."""
    entries = {}

    def walk(folder, label):
        for item in sorted(os.scandir(folder), key=lambda e: e.name):
            path = os.path.join(folder, item.name)
            key = f"{label}/{item.name}"
            st = os.lstat(path)
            if stat.S_ISLNK(st.st_mode):
                entry = {"type": "symlink", "target": os.readlink(path), "ino": (st.st_dev, st.st_ino)}
                try:
                    entry["points_to"] = describe_node(path, os.stat(path))
                except OSError as error:
                    entry["points_to"] = f"unresolvable: {error.strerror}"
                entries[key] = entry
            else:
                entries[key] = describe_node(path, st)
                if stat.S_ISDIR(st.st_mode):
                    walk(path, key)

    for label, root in roots.items():
        entries[label] = describe_node(root, os.lstat(root))
        walk(root, label)
    return entries


def compare(before, after):
    problems = []
    for key in sorted(set(before) | set(after)):
        if key not in after:
            problems.append(f"removed or renamed: {key} (was {before[key]})")
        elif key not in before:
            problems.append(f"written: {key} ({after[key]})")
        elif before[key] != after[key]:
            changed = {k for k in set(before[key]) | set(after[key]) if before[key].get(k) != after[key].get(k)} \
                if isinstance(before[key], dict) and isinstance(after[key], dict) else {"entry"}
            problems.append(f"changed: {key}: {sorted(changed)}: {before[key]} -> {after[key]}")
    return problems


def ancestors():
    pids, pid = set(), os.getpid()
    while pid > 1:
        pids.add(pid)
        try:
            with open(f"/proc/{pid}/stat") as f:
                pid = int(f.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            break
    return pids


def leftovers(scratch, session):
    """Processes still running that the run started: in its session, or using the scratch folder."""
    found, mine = [], ancestors()
    for name in os.listdir("/proc"):
        if not name.isdigit() or int(name) in mine:
            continue
        pid = int(name)
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if fields[0] == "Z":
                continue  # a zombie holds nothing; its parent has gone or will reap it
            sid = int(fields[3])
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                argv = [a.decode("utf-8", "replace") for a in f.read().split(b"\0") if a]
            try:
                cwd = os.readlink(f"/proc/{pid}/cwd")
            except OSError:
                cwd = ""
            try:
                exe = os.readlink(f"/proc/{pid}/exe")
            except OSError:
                exe = ""
        except (OSError, ValueError, IndexError):
            continue  # gone meanwhile, or not ours to read
        refers = inside(cwd, [scratch]) or inside(exe, [scratch]) or any(
            re.search(re.escape(scratch) + r"(/|$)", a) for a in argv)
        if sid == session or refers:
            found.append((pid, argv, cwd))
    return found


PROGRESS = re.compile(rb"^([a-z][a-z ]* \d+/\d+ \([0-9.]+/s\) *|encoding \S.* with ffmpeg)$")


def check_stderr(data):
    problems = []
    if not data:
        return ["stderr is empty: a refusal must say why, in one line"]
    if not data.endswith(b"\n"):
        problems.append("stderr does not end with a newline")
    # Long work reports progress on stderr ("rendering 2/5 (3.1/s)", "encoding x.mp4 with
    # ffmpeg") before it fails; those lines may come first. The error itself is the last line,
    # and the only one.
    lines = data.split(b"\n")
    leading = 0
    while leading < len(lines) - 2 and PROGRESS.match(lines[leading]):
        leading += 1
    data = b"\n".join(lines[leading:])
    lines = data.count(b"\n")
    if lines != 1:
        problems.append(f"stderr has {lines} lines after any progress lines, expected exactly one")
    if not data.startswith(b"crowd: "):
        problems.append("stderr does not start with 'crowd: '")
    body = data[:-1] if data.endswith(b"\n") else data
    raw = sorted({b for b in body if b < 0x20 or b == 0x7F} - {0x0A})
    if raw:
        problems.append("stderr holds raw control characters " + ", ".join(f"0x{b:02x}" for b in raw))
    if b"\n" in body:
        problems.append("stderr holds a raw newline inside the message")
    return problems


FIELDS = {"name", "why", "files", "args", "env", "status", "message", "timeout_s", "ulimit_fsize_kb", "needs"}
REQUIRED = {"name", "why", "args", "status", "message"}


def run_case(crowd, source, scratch, case):
    # A misspelt field ("mesage") would otherwise turn a check off without a word.
    if set(case) - FIELDS or REQUIRED - set(case):
        raise CaseError(f"unknown fields {sorted(set(case) - FIELDS)}, missing {sorted(REQUIRED - set(case))}")
    if case.get("needs") == "shared_data" and not os.path.isdir(os.path.join(source, "..", "shared", "data")):
        print(f"SKIP (hostile.{case['name']}): the shared data folder ../shared/data is absent")
        return 77
    if case.get("needs") not in (None, "shared_data"):
        raise CaseError(f"unknown needs {case['needs']!r}")
    if os.path.lexists(scratch):
        shutil.rmtree(scratch)
    work, outside = os.path.join(scratch, "work"), os.path.join(scratch, "outside")
    os.makedirs(work)
    os.makedirs(outside)
    places = {"source": source, "scratch": work, "outside": outside}
    make_files(case, places, work, outside, source)

    env = dict(os.environ)
    for key, value in case.get("env", {}).items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = substitute(value, places)
    args = [substitute(a, places) for a in case["args"]]
    timeout = float(case.get("timeout_s", DEFAULT_TIMEOUT_S))
    fsize_kb = case.get("ulimit_fsize_kb")

    def limits():
        if fsize_kb is not None:
            # Disk full as a write sees it: EFBIG instead of a fatal SIGXFSZ.
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            limit = int(fsize_kb) * 1024
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    roots = {"work": work, "outside": outside}
    before = snapshot(roots)
    stdout_path, stderr_path = os.path.join(scratch, "stdout"), os.path.join(scratch, "stderr")
    problems = []
    started = time.monotonic()
    with open(stdout_path, "wb") as out, open(stderr_path, "wb") as err:
        process = subprocess.Popen([crowd] + args, cwd=work, env=env, stdin=subprocess.DEVNULL, stdout=out,
                                   stderr=err, start_new_session=True, preexec_fn=limits)
        try:
            status = process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            problems.append(f"did not end within {timeout:g} s: killed")
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            status = process.wait()
    elapsed = time.monotonic() - started
    # The stdout and stderr files may have been written to by a child that is still running.
    deadline = time.monotonic() + LEFTOVER_GRACE_S
    left = leftovers(scratch, process.pid)
    while left and time.monotonic() < deadline:
        time.sleep(0.1)
        left = leftovers(scratch, process.pid)
    for pid, argv, cwd in left:
        problems.append(f"process left behind: pid {pid} {argv!r} in {cwd}")
        try:
            os.kill(pid, signal.SIGKILL)  # started by this run; nothing else will end it
        except ProcessLookupError:
            pass
    with open(stdout_path, "rb") as f:
        stdout = f.read()
    with open(stderr_path, "rb") as f:
        stderr = f.read()

    expected = case["status"]
    if status != expected:
        how = f"killed by signal {-status}" if status < 0 else f"exit status {status}"
        problems.append(f"{how}, expected {expected}")
    problems += check_stderr(stderr)
    # The message is the last line (progress lines of long work may come before it).
    text = stderr.decode("utf-8", "replace").rstrip("\n").split("\n")[-1]
    if not re.search(case["message"], text):
        problems.append(f"stderr does not match {case['message']!r}")
    problems += compare(before, snapshot(roots))
    if problems:
        return fail(case, problems, stdout, stderr)
    print(f"PASS (hostile.{case['name']}) in {elapsed:.1f} s: {text}")
    return 0


def main(argv):
    if len(argv) != 5:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    crowd, source, scratch, name = os.path.abspath(argv[1]), os.path.abspath(argv[2]), os.path.abspath(argv[3]), argv[4]
    with open(CATALOGUE, encoding="utf-8") as f:
        cases = [c for c in json.load(f) if c["name"] == name]
    if len(cases) != 1:
        print(f"{CATALOGUE}: {len(cases)} cases named {name!r}, expected one", file=sys.stderr)
        return 2
    try:
        re.compile(cases[0]["message"])
        return run_case(crowd, source, scratch, cases[0])
    except (CaseError, KeyError, re.error) as error:
        print(f"{CATALOGUE}: case {name}: {type(error).__name__}: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
