#!/usr/bin/env python3
"""Times two builds' harnesses side by side: for each system, the harness of build A and of
build B run alternately, RUNS times each; prints each side's least liestab and CasADi time per
a(x), the ratio of the least times and the range of the runs' own ratios, and the load average.

A build is a `target/scaling/casadi` directory that `run.py` filled (one per checkout, e.g. a
`git archive` copy of the commit before a change, run with its own CARGO_TARGET_DIR):

    python3 bench/scaling/alternate.py --a before=/tmp/before/target/scaling/casadi \
        --b after=target/scaling/casadi --systems dense_k1,dense_k2,dense_k4 --runs 5
"""

import argparse
import json
import os
import subprocess


def run_harness(path):
    out = subprocess.run([path], capture_output=True, text=True, check=True).stdout
    d = json.loads(out.strip().splitlines()[-1])
    return d["liestab_a_ns"], d["casadi_a_ns"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", required=True, help="NAME=DIR of the first build")
    ap.add_argument("--b", required=True, help="NAME=DIR of the second build")
    ap.add_argument("--systems", required=True, help="comma-separated, e.g. dense_k2")
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    builds = [tuple(spec.split("=", 1)) for spec in (args.a, args.b)]
    for system in args.systems.split(","):
        times = {name: [] for name, _ in builds}
        for _ in range(args.runs):
            for name, root in builds:
                times[name].append(run_harness(os.path.join(root, system, "harness")))
        load = os.getloadavg()[0]
        for name, _ in builds:
            runs = times[name]
            liestab = min(l for l, _ in runs)
            casadi = min(c for _, c in runs)
            ratios = [l / c for l, c in runs]
            print(f"{system} {name}: liestab {liestab:.1f} ns, CasADi {casadi:.1f} ns, "
                  f"ratio {liestab / casadi:.3f} (runs {min(ratios):.3f} to {max(ratios):.3f}), "
                  f"load {load:.2f}")


if __name__ == "__main__":
    main()
