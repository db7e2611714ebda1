#!/usr/bin/env python3
"""A corpus of corrupted grid files against `rgfacl value --level ci` (issue #27).

Solves the `ci` grids once into a clean cache, then for every case copies that cache, damages
the upper-value grid file (values changed, bits flipped, header fields edited with and without
a recomputed digest, truncated, empty, replaced by a FIFO, a folder, a device or another
grid's file) and runs

    rgfacl value --pursuer=0,0,0 --evader=2,0,0 --level ci --cache CASE --json

with a timeout. Each case is counted as one of

    clean               refused with one `error:` line (exit 2), or re-solved with a `note:`
                        line and the true value
    accepted            read without a word and the true value (harmless, but not checked)
    accepted-but-wrong  exit 0 with another value: a corrupted grid was used
    panic               exit 101
    hang                killed by the timeout

Usage: python3 scripts/grid_corpus.py [--bin target/release/rgfacl] [--flips 20] [--work DIR]

Reads both file formats: format 1 (a JSON header line, then f32 values) and format 2 (a first
line `rgfacl-grid 2 fnv1a64=<hex>`, the header line, the values; the digest is FNV-1a 64 of
everything after the first line). Takes a few seconds per case that is re-solved (release).
"""

import argparse
import json
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile

POSES = ["--pursuer=0,0,0", "--evader=2,0,0", "--level", "ci", "--json"]


def fnv(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


class GridFile:
    """A grid file split into its parts (either format)."""

    def __init__(self, data: bytes):
        self.v2 = data.startswith(b"rgfacl-grid ")
        if self.v2:
            nl = data.index(b"\n")
            self.first = data[: nl + 1]
            data = data[nl + 1 :]
        nl = data.index(b"\n")
        self.header = json.loads(data[:nl])
        self.values = list(struct.unpack(f"<{(len(data) - nl - 1) // 4}f", data[nl + 1 :]))

    def to_bytes(self, redigest: bool = True) -> bytes:
        body = json.dumps(self.header, separators=(",", ":")).encode() + b"\n"
        body += struct.pack(f"<{len(self.values)}f", *self.values)
        if not self.v2:
            return body
        first = self.first
        if redigest:
            first = b"rgfacl-grid 2 fnv1a64=%016x\n" % fnv(body)
        return first + body


def run(binary, cache, timeout):
    try:
        p = subprocess.run(
            [binary, "value", *POSES, "--cache", cache],
            capture_output=True,
            timeout=timeout,
        )
    except subprocess.TimeoutExpired:
        return None, b"", b""
    return p.returncode, p.stdout, p.stderr


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default="target/release/rgfacl")
    ap.add_argument("--flips", type=int, default=20, help="random single-bit flips")
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--work", default=None)
    ap.add_argument("--seed", type=int, default=27)
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="grid-corpus-")
    clean = os.path.join(work, "clean")
    shutil.rmtree(clean, ignore_errors=True)
    rc, out, err = run(a.bin, clean, 600)
    if rc != 0:
        sys.exit(f"error: the clean solve failed: {err.decode()}")
    truth = json.loads(out)["value"]
    files = sorted(os.listdir(clean))
    parsed = {f: GridFile(open(os.path.join(clean, f), "rb").read()) for f in files}
    upper = next(f for f in files if not parsed[f].header["spec"].get("evader_first", False))
    lower = next(f for f in files if f != upper)
    raw = open(os.path.join(clean, upper), "rb").read()

    def edit(fn, redigest=True):
        def apply(path):
            g = GridFile(raw)
            fn(g)
            open(path, "wb").write(g.to_bytes(redigest))

        return apply

    def write(data):
        return lambda path: open(path, "wb").write(data)

    def header_set(keys, value):
        def fn(g):
            d = g.header
            for k in keys[:-1]:
                d = d[k]
            d[keys[-1]] = value

        return fn

    def values(f):
        def fn(g):
            g.values = [f(v) for v in g.values]

        return fn

    cases = []
    for redigest in (False, True):
        tag = " (digest recomputed)" if redigest else ""
        cases += [
            ("every value 0.5" + tag, edit(values(lambda v: 0.5), redigest)),
            ("sign bits flipped" + tag, edit(values(lambda v: -v), redigest)),
            ("values 1e30" + tag, edit(values(lambda v: 1e30), redigest)),
            ("values NaN" + tag, edit(values(lambda v: float("nan")), redigest)),
            ("values scaled by 0.9" + tag, edit(values(lambda v: 0.9 * v), redigest)),
            ("header r_min = -5" + tag, edit(header_set(["grid", "r_min"], -5.0), redigest)),
            ("header n_r = 0" + tag, edit(header_set(["grid", "n_r"], 0), redigest)),
            ("header n_r = 1" + tag, edit(header_set(["grid", "n_r"], 1), redigest)),
            ("header r_max = 30" + tag, edit(header_set(["grid", "res", "r_max"], 30.0), redigest)),
            ("header n_psi = 12" + tag, edit(header_set(["grid", "res", "n_psi"], 12), redigest)),
            ("header v_cap = 0.1" + tag, edit(header_set(["spec", "v_cap"], 0.1), redigest)),
            ("header dt = 0.2" + tag, edit(header_set(["config", "dt"], 0.2), redigest)),
        ]
    other = open(os.path.join(clean, lower), "rb").read()
    cases += [
        ("empty file", write(b"")),
        ("truncated by 3 bytes", write(raw[:-3])),
        ("truncated to half", write(raw[: len(raw) // 2])),
        ("header line only", write(raw[: raw.index(b"\n", raw.index(b"\n") + 1) + 1])),
        ("garbage", write(b"not a grid\n" + bytes(range(256)) * 4)),
        ("4 bytes appended", write(raw + b"\0\0\0\0")),
        ("another grid's file (the lower value)", write(other)),
    ]
    if parsed[upper].v2:
        body = raw[raw.index(b"\n") + 1 :]
        cases.append(("the old format (no first line)", write(body)))
    rnd = random.Random(a.seed)
    for i in range(a.flips):
        bit = rnd.randrange(len(raw) * 8)

        def flip(path, bit=bit):
            b = bytearray(raw)
            b[bit // 8] ^= 1 << (bit % 8)
            open(path, "wb").write(bytes(b))

        cases.append((f"bit {bit} flipped", flip))
    cases += [
        ("a FIFO", lambda path: os.mkfifo(path)),
        ("a folder", lambda path: os.mkdir(path)),
        ("a device (symlink to /dev/zero)", lambda path: os.symlink("/dev/zero", path)),
    ]

    counts = {k: 0 for k in ["clean", "accepted", "accepted-but-wrong", "panic", "hang"]}
    for i, (name, damage) in enumerate(cases):
        case = os.path.join(work, f"case{i:03d}")
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(clean, case)
        target = os.path.join(case, upper)
        os.remove(target)
        damage(target)
        rc, out, err = run(a.bin, case, a.timeout)
        text = err.decode(errors="replace").strip()
        if rc is None:
            kind = "hang"
        elif rc == 101:
            kind = "panic"
        elif rc == 0:
            v = json.loads(out)["value"]
            if v != truth:
                kind = "accepted-but-wrong"
            elif "note:" in text:
                kind = "clean"
            else:
                kind = "accepted"
        elif rc == 2 and text.startswith("error:") and "\n" not in text:
            kind = "clean"
        else:
            kind = f"exit {rc}"
            counts.setdefault(kind, 0)
        counts[kind] += 1
        detail = "" if rc != 0 else f" value {json.loads(out)['value']}"
        print(f"{kind:20} {name}{detail}  [{text.splitlines()[-1][:140] if text else ''}]")
        shutil.rmtree(case, ignore_errors=True)
    print(f"true value {truth}; tried {len(cases)}: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    if a.work is None:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
