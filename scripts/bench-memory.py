#!/usr/bin/env python3
"""Peak resident memory of the streaming commands against the number of throws.

    scripts/bench-memory.py [--throws 1000,10000,100000,1000000] [--exe build/release/app/throwcam]

For each count, runs `simulate` and `observe --sensor analytic` on the paper scene with that
many throws (--max-work lifted), each in a child process of its own, and prints a Markdown
table of the peak RSS (getrusage of the child) and the wall time. The outputs go to a scratch
folder that is removed after each run.
"""
import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def peak_of(command):
    """Runs `command` in a fresh child (a forked Python that runs it and reports its own
    children's peak), so that every figure is that command's alone."""
    probe = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]); "
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, r.returncode)")
    start = time.monotonic()
    out = subprocess.run([sys.executable, "-c", probe] + command, capture_output=True, text=True)
    wall = time.monotonic() - start
    kb, code = out.stdout.split()[-2:]
    if code != "0":
        sys.exit("bench-memory: %s failed:\n%s" % (" ".join(command), out.stderr))
    return int(kb) / 1024.0, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--throws", default="1000,10000,100000,1000000")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/app/throwcam"))
    args = ap.parse_args()
    counts = [int(float(x)) for x in args.throws.split(",")]
    with open(os.path.join(ROOT, "studies/paper/scene.yaml")) as f:
        text = f.read()
    text = re.sub(r"plant_file: (\S+)", lambda m: "plant_file: " +
                  os.path.join(ROOT, "studies/paper", m.group(1)), text)
    scratch = tempfile.mkdtemp(prefix="throwcam-bench-memory-")
    rows = []
    try:
        for n in counts:
            study = os.path.join(scratch, "scene-%d.yaml" % n)
            with open(study, "w") as f:
                f.write(re.sub(r"(?m)^  throws: \d+$", "  throws: %d" % n, text, count=1))
            row = [n]
            for command in (["simulate"], ["observe", "--sensor", "analytic"]):
                out = os.path.join(scratch, "out")
                mb, wall = peak_of([args.exe] + command + [study, "--quiet", "--max-work", "1e12",
                                                           "--out", out])
                size = sum(os.path.getsize(os.path.join(out, f)) for f in os.listdir(out))
                shutil.rmtree(out)
                row += [mb, wall, size / 1e6]
            rows.append(row)
            print("%d throws: simulate %.0f MB (%.1f s), observe %.0f MB (%.1f s)" % (
                n, row[1], row[2], row[4], row[5]), file=sys.stderr, flush=True)
    finally:
        shutil.rmtree(scratch)
    print("| throws | `simulate`: peak RSS | time | output | `observe --sensor analytic`: peak RSS "
          "| time | output |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for n, sm, sw, ss, om, ow, os_ in rows:
        print("| %s | %.0f MB | %.1f s | %.0f MB | %.0f MB | %.1f s | %.0f MB |" % (
            "{:,}".format(n), sm, sw, ss, om, ow, os_))
    first, last = rows[0], rows[-1]
    print("\n%d -> %d throws: simulate x%.2f, observe x%.2f peak RSS" % (
        first[0], last[0], last[1] / first[1], last[4] / first[4]))


if __name__ == "__main__":
    main()
