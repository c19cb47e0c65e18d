#!/usr/bin/env python3
"""Issue 32's two loop ratios, piece by piece: Fig. 1a's loops (bench/peers/src/bin/fig1a_loop.rs)
built from copies of a commit with one piece removed, changed or replayed (the sets below),
each counted and timed beside its reference in the same run.

--set dopri5: every build runs Dormand-Prince (rtol 1e-8, 46843 evaluations) and the RK4
  simulation (12800); the row is their ratio per right-hand-side evaluation.
--set sampled: every build runs the sampled simulation (eps = 0.02, 64000 evaluations) beside
  CasADi's generated C of the same loop (target/peers/rk4_driver, which `run.py --only rk4`
  leaves); the row is liestab's time over CasADi's per evaluation.

Instructions per evaluation are callgrind's (exact, immune to a shared machine: the difference
of runs with 3 and 1 repetitions over twice the evaluations, so start-up is not counted); times
the least of --runs medians of 51 runs, the builds alternating. A replayed value is recorded in
a process's first run and read back in its later ones (the ones counted and timed): the run
takes the same steps, and what computes the value leaves its path. Removed pieces make wrong
controllers: their rows say what a piece costs, nothing else. The builds share one target
directory (each copy has its own path, so its own artifacts); with --keep DIR they stay there,
and a later run with the same DIR times them again without building (on a shared machine, at
a quieter moment).

    python3 bench/peers/ablate_loops.py --set dopri5|sampled [--rev HEAD] [--runs 9] \
        [--with NAME=PATH]... [--keep DIR]

--with adds a fig1a_loop built elsewhere as a row, such as main's tree with this commit's
bench/peers/src/bin/fig1a_loop.rs (whose modes `simulation` and `dopri5` main's lacks):
    mkdir -p /tmp/main && git archive main | tar -x -C /tmp/main
    cp bench/peers/src/bin/fig1a_loop.rs /tmp/main/bench/peers/src/bin/
    (cd /tmp/main && CARGO_TARGET_DIR=/tmp/main-target cargo build --release -p liestab-peers --bin fig1a_loop)
    ... --with main=/tmp/main-target/release/fig1a_loop
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import tempfile

from ablate import MATH, ROOT, build_fig1a_loop, edited_copy, instructions

DP = "crates/liestab-runtime/src/integrate/dormand_prince.rs"
SIM = "crates/liestab-runtime/src/sim/integration.rs"
LOOPS = "crates/liestab-runtime/src/sim/step_loops.rs"
CHECKS = "crates/liestab-runtime/src/control/checks.rs"
FIG1A = "bench/peers/src/bin/fig1a_loop.rs"

# A queue of recorded values per thread: recorded in the first run, read back in the later ones.
REPLAY = """
thread_local! {
    static REPLAYED: std::cell::RefCell<(Vec<f64>, usize, bool)> =
        const { std::cell::RefCell::new((Vec::new(), 0, false)) };
}
fn replay_restart() {
    REPLAYED.with(|r| { let mut r = r.borrow_mut(); r.1 = 0; r.2 = !r.0.is_empty(); });
}
#[inline(always)]
fn replay(value: impl FnOnce() -> f64) -> f64 {
    REPLAYED.with(|r| {
        let mut r = r.borrow_mut();
        if r.2 { let i = r.1; r.1 += 1; r.0[i] } else { let v = value(); r.0.push(v); v }
    })
}
"""
REPLAY_TESTS = REPLAY + "\n#[cfg(test)]\nmod tests {"
NEW_DP = "        DormandPrince { tol, h: h0.min(tol.max_step), k1: None, accepted: 0, rejected: 0 }"
POW = "                    (0.9 * err.max(1e-10).powf(-0.2)).clamp(0.2, 5.0)\n"
ERR = ("            let err_vec = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;\n"
       "            let err = self.error_norm(&err_vec, x, &x1);\n")
REPLAY_POW = [
    (DP, "\n#[cfg(test)]\nmod tests {", REPLAY_TESTS),
    (DP, NEW_DP, "        replay_restart();\n" + NEW_DP),
    (DP, POW, "                    replay(|| " + POW.strip() + ")\n"),
]
SUM_FIRST = (CHECKS, "    sum_is_finite(v) || all_finite(v)\n", "    all_finite(v)\n")

# name -> [(file, text, replacement)]; each text must occur exactly once (the texts of the
# commit that added this script; an older --rev needs the texts of its own time).
SETS = {
    "dopri5": {
        "liestab": [],
        "the step factor's powf replayed": REPLAY_POW,
        "the error estimate and the step factor replayed (no step-size control)": REPLAY_POW + [
            (DP, ERR, "            let err = replay(|| {\n"
                      "                let err_vec = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;\n"
                      "                self.error_norm(&err_vec, x, &x1)\n"
                      "            });\n"),
        ],
        "the error norm's f64::max": [
            (DP, "if b > a { b } else { a };", "a.max(b);"),
        ],
        "the state's finiteness entry by entry (no sum first)": [SUM_FIRST],
    },
    "sampled": {
        "liestab": [],
        "the inputs at every stage (none shared by the middle stages)": [
            (SIM, "        if self.held_memo.0 != t {", "        if true {"),
        ],
        "the stage of every mode, out of line (no held-mode loop)": [
            (LOOPS, "Integrator::Rk4 { steps_per_period } if self.held_stage() =>",
             "Integrator::Rk4 { steps_per_period } if self.held_stage() && false =>"),
        ],
        "the state's finiteness entry by entry (no sum first)": [SUM_FIRST],
        # The first stage of a run is the only one at t = 0.
        "the drift's sine replayed (the user's 5 sin t, which CasADi's side computes too)": [
            (FIG1A, "5.0 * t.sin()",
             "5.0 * { if t == 0.0 { replay_restart() } replay(|| t.sin()) }"),
            (FIG1A, "\nfn main() {", REPLAY + "\nfn main() {"),
        ],
        "with the platform's sin and cos (glibc's)": [
            (MATH, "    match in_type::<T, f64, B, S>(v, in_f64) {\n        Some(r) => r,\n        None => own(v),\n    }",
             "    let _ = in_f64;\n    own(v)"),
        ],
    },
}
MODES = {"dopri5": ["dopri5", "simulation"], "sampled": ["sampled"]}
X0 = [5.0, 10.0, 10.0, 1.5 * 3.141592653589793, 3.141592653589793 / 4, -3.141592653589793]
CASADI = ["auv_sampled", "16000", "10", "REPEATS", "32"] + [repr(v) for v in X0]


def build(rev, name, edits, work, target):
    """fig1a_loop from a copy of `rev` with `edits`; the binary's path (copied out of the shared
    target directory)."""
    src = os.path.join(work, re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")[:60])
    exe = src + "-fig1a_loop"
    if os.path.exists(exe):
        return exe
    shutil.rmtree(src, ignore_errors=True)
    edited_copy(rev, name, edits, src)
    built = build_fig1a_loop(src, target)
    shutil.copy(built, exe)
    return exe


def command(exe, mode, repeats):
    if exe is None:
        casadi = os.path.join(ROOT, "target", "peers", "rk4_driver")
        return [casadi] + [str(repeats) if a == "REPEATS" else a for a in CASADI]
    return [exe, mode, str(repeats)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--set", required=True, choices=sorted(SETS))
    parser.add_argument("--rev", default="HEAD", help="the commit to ablate (default HEAD)")
    parser.add_argument("--runs", type=int, default=9, help="alternations (default 9)")
    parser.add_argument("--keep", metavar="DIR",
                        help="build in DIR and keep the builds; a build already there is reused")
    parser.add_argument("--with", dest="extra", action="append", default=[], metavar="NAME=PATH",
                        help="a fig1a_loop built elsewhere, as a row")
    args = parser.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="liestab-ablate-loops-")
    os.makedirs(work, exist_ok=True)
    try:
        target = os.path.join(work, "target")
        exes = dict(extra.split("=", 1) for extra in args.extra)
        exes.update((name, build(args.rev, name, edits, work, target))
                    for name, edits in SETS[args.set].items())
        runs = [(name, exe, mode) for name, exe in exes.items() for mode in MODES[args.set]]
        if args.set == "sampled":
            runs.append(("CasADi's generated C (rk4_driver, -march=native)", None, "sampled"))
        evals, ir, best, finals = {}, {}, {}, {}
        for name, exe, mode in runs:
            key = (name, mode)
            evals[key] = json.loads(subprocess.check_output(command(exe, mode, 1)).decode())["rhs_evals"]
            ir[key] = (instructions(command(exe, mode, 3)) - instructions(command(exe, mode, 1))) / (2 * evals[key])
        print(f"load average at the start: {os.getloadavg()}")
        for _ in range(args.runs):
            for name, exe, mode in runs:
                r = json.loads(subprocess.check_output(command(exe, mode, 51)).decode())
                best[(name, mode)] = min(best.get((name, mode), float("inf")), r["median_s"])
                finals[(name, mode)] = r["final"]
        print(f"load average at the end: {os.getloadavg()}")
        report(args, runs, evals, ir, best, finals)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


def report(args, runs, evals, ir, best, finals):
    ns = {k: best[k] / evals[k] * 1e9 for k in best}
    print(f"Fig. 1a, --set {args.set}, {args.rev}: least of {args.runs} medians of 51 runs")
    for key in sorted(finals):
        print(f"  final state of {key[0]} ({key[1]}): x1 = {finals[key][0]!r}")
    if args.set == "dopri5":
        print("| build | DP instructions | RK4 instructions | DP ns | RK4 ns | DP / RK4 (instructions, time) |")
        print("|---|---|---|---|---|---|")
        for name in dict.fromkeys(name for name, _, _ in runs):
            d, r = (name, "dopri5"), (name, "simulation")
            print(f"| {name} | {ir[d]:.0f} | {ir[r]:.0f} | {ns[d]:.1f} | {ns[r]:.1f} | "
                  f"{ir[d] / ir[r]:.3f}, **{ns[d] / ns[r]:.3f}** |")
    else:
        ref = (runs[-1][0], "sampled")
        print("| build | instructions | ns | / CasADi's C (instructions, time) |")
        print("|---|---|---|---|")
        for name, _, mode in runs:
            k = (name, mode)
            print(f"| {name} | {ir[k]:.0f} | {ns[k]:.1f} | {ir[k] / ir[ref]:.3f}, **{ns[k] / ns[ref]:.3f}** |")


if __name__ == "__main__":
    main()
