#!/usr/bin/env python3
"""Where the time of Fig. 1a's continuous RK4 loop goes: the loop built from copies of a
commit with one piece of the law removed or replaced (ABLATIONS below), each timed and
counted, against the hand-derived closed forms in C (bench/peers/hand_auv.h).

For each build: instructions per right-hand-side evaluation from `valgrind --tool=callgrind`
(exact and immune to a shared machine: the difference of runs with 3 and 1 repetitions, so
start-up is not counted) and wall time per evaluation, the least of `--runs` medians of 51
runs, the builds alternating. The removed pieces make wrong controllers: the numbers say what
a piece costs, nothing else. The hand-derived C is the baseline x86-64 build that
`run.py --only rk4` leaves in target/peers/rk4_driver_baseline (skipped if absent).

    python3 bench/peers/ablate.py --runs 9 [--rev HEAD] [--loop continuous|sampled]
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CHECKS = "crates/liestab-runtime/src/control/checks.rs"
RHS = "crates/liestab-runtime/src/control/rhs.rs"
MATH = "crates/liestab-runtime/src/math/mod.rs"

# name -> [(file, text, replacement)]; each text must occur exactly once.
SOLVE = "crates/liestab-runtime/src/control/solve.rs"

# name -> [(file, text, replacement)]; each text must occur exactly once. The texts are those of
# the commit that added them (issue 32's deferred checks); an older --rev needs the texts of its
# own time (git log -p of this file).
ABLATIONS = {
    "liestab": [],
    "without the condition estimate (pivots)": [
        (RHS, "    ) -> Result<SVector<T, N>, ControlError<N>> {\n        let c = self.controller;",
         "    ) -> Result<SVector<T, N>, ControlError<N>> {\n        let c = self.controller;\n"
         "        let (pivot_max, pivot_min) = { let _ = (pivot_max, pivot_min); (T::one(), T::one()) };"),
    ],
    "without the law's checks (condition estimate and finiteness)": [
        (SOLVE, "        hi <= bound\n", "        { let _ = (hi, bound); true }\n"),
        (CHECKS, "    sum.is_finite()\n}", "    { let _ = sum; true }\n}"),
    ],
    "without the finiteness and overflow test (one sum per step)": [
        (CHECKS, "    sum.is_finite()\n}", "    { let _ = sum; true }\n}"),
    ],
    "with the platform's sin, cos and cbrt (glibc's on Linux)": [
        (MATH, "    match in_type::<T, f64, B, S>(v, in_f64) {\n        Some(r) => r,\n        None => own(v),\n    }",
         "    let _ = in_f64;\n    own(v)"),
    ],
}

HAND_ARGS = ["auv_hand", "3200", "10", "51", "16", "5.0", "10.0", "10.0",
             repr(1.5 * 3.141592653589793), repr(3.141592653589793 / 4), repr(-3.141592653589793)]


def edited_copy(rev, name, edits, src):
    """A copy of `rev` in `src` with each `(path, text, replacement)` of `edits` applied (the
    text must occur exactly once)."""
    os.makedirs(src)
    archive = subprocess.run(["git", "-C", ROOT, "archive", rev], check=True, capture_output=True)
    subprocess.run(["tar", "-x", "-C", src], input=archive.stdout, check=True)
    for path, text, replacement in edits:
        full = os.path.join(src, path)
        with open(full) as fh:
            code = fh.read()
        if code.count(text) != 1:
            raise SystemExit(f"{name}: the text to replace occurs {code.count(text)} times in {path}")
        with open(full, "w") as fh:
            fh.write(code.replace(text, replacement))


def build_fig1a_loop(src, target):
    """`cargo build --release` of fig1a_loop in `src` into `target`; the binary's path."""
    subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "liestab-peers", "--bin",
                    "fig1a_loop"], cwd=src, check=True, env={**os.environ, "CARGO_TARGET_DIR": target})
    return os.path.join(target, "release", "fig1a_loop")


def build(rev, name, edits, work):
    src = os.path.join(work, re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-"))
    edited_copy(rev, name, edits, src)
    return build_fig1a_loop(src, src + "-target")


def instructions(cmd):
    """Instructions (callgrind's Ir) of one run of `cmd`."""
    with tempfile.NamedTemporaryFile() as out:
        r = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out.name}"] + cmd,
                           capture_output=True, text=True, check=True)
    m = re.search(r"refs:\s+([\d,]+)", r.stderr)
    if m is None:
        raise SystemExit(f"no instruction count in callgrind's output:\n{r.stderr}")
    return int(m.group(1).replace(",", ""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rev", default="HEAD", help="the commit to ablate (default HEAD)")
    parser.add_argument("--runs", type=int, default=9, help="alternations (default 9)")
    parser.add_argument("--loop", default="continuous", choices=["continuous", "sampled"])
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="liestab-ablate-")
    try:
        exes = {name: [build(args.rev, name, edits, work), args.loop] for name, edits in ABLATIONS.items()}
        hand = os.path.join(ROOT, "target", "peers", "rk4_driver_baseline")
        if args.loop == "continuous" and os.path.exists(hand):
            exes["hand-derived closed forms in C (hand_auv.h)"] = None
        evals, ir, best, finals = {}, {}, {}, {}
        for name, cmd in exes.items():
            if cmd is None:
                one = [hand] + HAND_ARGS[:3] + ["1"] + HAND_ARGS[4:]
                three = [hand] + HAND_ARGS[:3] + ["3"] + HAND_ARGS[4:]
            else:
                one, three = cmd + ["1"], cmd + ["3"]
            evals[name] = json.loads(subprocess.check_output(one).decode())["rhs_evals"]
            if shutil.which("valgrind"):
                ir[name] = (instructions(three) - instructions(one)) / (2 * evals[name])
        print(f"load average at the start: {os.getloadavg()}")
        for _ in range(args.runs):
            for name, cmd in exes.items():
                full = [hand] + HAND_ARGS if cmd is None else cmd + ["51"]
                r = json.loads(subprocess.check_output(full).decode())
                best[name] = min(best.get(name, float("inf")), r["median_s"])
                finals[name] = r["final"]
        print(f"load average at the end: {os.getloadavg()}")
        ref = best.get("hand-derived closed forms in C (hand_auv.h)")
        if ref:
            # The same problem on both sides: the final states agree to rounding.
            diff = max(abs(a - b) for a, b in zip(finals["liestab"],
                                                   finals["hand-derived closed forms in C (hand_auv.h)"]))
            print(f"final states of liestab and the hand-derived C differ by {diff:.1e}")
            if not diff <= 1e-9:
                raise SystemExit("the hand-derived C solves another problem")
        print(f"Fig. 1a, {args.loop}, RK4, {args.rev}: least of {args.runs} medians of 51 runs")
        print("| build | instructions per evaluation | ns per evaluation | ms per run |"
              + (" / hand-derived |" if ref else ""))
        print("|---|---|---|---|" + ("---|" if ref else ""))
        for name in exes:
            ns = best[name] / evals[name] * 1e9
            row = f"| {name} | {ir.get(name, float('nan')):.0f} | {ns:.1f} | {best[name] * 1e3:.3f} |"
            if ref:
                row += f" {best[name] / ref:.2f} |"
            print(row)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
