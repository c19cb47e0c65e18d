#!/usr/bin/env python3
"""liestab's RK4 loops (bench/peers/src/bin/closed_loop_rk4.rs) built from different trees,
run alternately, each row's least median kept (on a shared machine interference only adds
time); final states are compared with the first build's.

Build a tree's binary without touching the work tree, e.g. for commit c932c28:
    mkdir -p /tmp/old && git archive c932c28 | tar -x -C /tmp/old
    (cd /tmp/old && CARGO_TARGET_DIR=/tmp/old-target cargo build --release -p liestab-peers)
(a separate target directory per tree: the archive's files are older than any build's, so a
shared one would keep stale artifacts). Then:
    python3 bench/peers/compare_builds.py --runs 9 \\
        c932c28=/tmp/old-target/release/closed_loop_rk4 now=target/release/closed_loop_rk4
"""

import argparse
import json
import os
import subprocess


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("builds", nargs="+", help="NAME=PATH of a closed_loop_rk4 binary")
    parser.add_argument("--runs", type=int, default=9, help="alternations (default 9)")
    parser.add_argument("--repeats", type=int, default=51, help="runs per median (default 51)")
    args = parser.parse_args()
    builds = [b.split("=", 1) for b in args.builds]
    best, finals = {}, {}
    print(f"load average at the start: {os.getloadavg()}")
    for _ in range(args.runs):
        for name, exe in builds:
            out = json.loads(subprocess.check_output([exe, str(args.repeats)]).decode())
            for system, ways in out.items():
                for way, r in ways.items():
                    key = (name, system, way)
                    best[key] = min(best.get(key, float("inf")), r["median_s"])
                    finals[key] = r["final"]
    print(f"load average at the end: {os.getloadavg()}")
    first = builds[0][0]
    rows = sorted({(s, w) for (_, s, w) in best})
    for system, way in rows:
        cells = [f"{system} {way}:"]
        for name, _ in builds:
            key = (name, system, way)
            if key not in best:
                continue
            cells.append(f"{name} {best[key] * 1e3:.3f} ms")
            base = (first, system, way)
            if name != first and base in best:
                diff = max(abs(a - b) for a, b in zip(finals[base], finals[key]))
                cells.append(f"({best[key] / best[base]:.3f} of {first}, final states "
                             f"differ by {diff:.1e})")
        print("  ".join(cells))


if __name__ == "__main__":
    main()
