#!/usr/bin/env python3
"""Scaling benchmark: how liestab's compile time, code size and run time grow with the system,
beside CasADi on the same systems.

For each family and size it writes, under target/scaling/ (outside git):
- crates/NAME/: a Rust crate depending on liestab by path, with one `#[liestab::system]` and C
  entry points (`liestab_new`, `liestab_a`: `Controller::coefficients`, the frame solve
  a(x) = F(x)^{-1} (x* - x) with its checks; `liestab_frame`: F(x));
- casadi/NAME/: the same system in CasADi (SX; brackets by `jacobian`; a(x) by `ca.solve` of
  the symbolic frame; `cse`), generated as C and compiled with gcc -O3 -march=native together
  with bench/scaling/harness.c, which times both sides in one C loop over varying states after
  comparing them on every state;
- attr/NAME.txt: the attribute, for bench/scaling/timer (the symbolic core's expansion timed
  phase by phase, optimised and at opt-level 0, as cargo builds proc macros).

Measured per size: expansion time, `cargo build --release` and debug `cargo check` of the crate
(dependencies already built; least of --builds runs), the expanded token stream's size, the
crate's own machine code (text symbols of its objects in the static library), ns per
evaluation of a(x) and F(x) on both sides. Results go to target/scaling/results.json; --plot
draws docs/img/scaling.png and prints the Markdown table and the fitted log-log exponents.

Usage: python3 bench/scaling/run.py [--families unicycles,cars,dense,trailers] [--max-n 32]
                                    [--builds 2] [--rounds 3] [--plot-only]
(installs CasADi, SymPy, SciPy, matplotlib into target/peers-venv, as bench/peers/run.py.)
"""

import argparse
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
OUT = os.path.join(ROOT, "target", "scaling")
RESULTS = os.path.join(OUT, "results.json")
PLOT = os.path.join(ROOT, "docs", "img", "scaling.png")
CARGO_TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
GEN_TARGET = os.path.join(CARGO_TARGET, "scaling-gen")
# Builds and runs at nice 10, to leave a shared machine to the others; LIESTAB_SCALING_NICE=0
# runs at the normal priority (under other load a nice-10 harness gets a small share of the CPU:
# its ratios hold, its absolute times do not).
NICE = [] if os.environ.get("LIESTAB_SCALING_NICE") == "0" else ["nice"]

sys.path.insert(0, os.path.join(ROOT, "bench", "peers"))
from run import VENV, ensure_venv  # noqa: E402  (bench/peers/run.py: the shared venv)

# The weak coupling between neighbouring robots (leader i drags follower i + 1).
COUPLING = 0.1
SIZES = {
    "unicycles": [1, 2, 4, 8, 10],
    "cars": [1, 2, 4, 8],
    "dense": [1, 2, 4, 8, 10],
    "trailers": [1, 2, 4, 6],
}


class System:
    """A control-affine system as formulas that are both liestab DSL and Python expressions."""

    def __init__(self, family, k, states, fields, frame, scale):
        self.family, self.k, self.states, self.fields, self.frame = family, k, states, fields, frame
        self.scale = scale
        self.name = f"{family}_k{k}"

    @property
    def n(self):
        return len(self.states)

    def attr(self):
        fields = ",\n        ".join(
            f"{name}: [{', '.join(entries)}]" for name, entries in self.fields
        )
        return (
            f"state = [{', '.join(self.states)}],\n    fields = {{\n        {fields},\n    }},\n"
            f"    frame = [{', '.join(self.frame)}]"
        )


def dense_entries(states, sparse):
    return [sparse.get(s, "0") for s in states]


def unicycles(k, scale=1.0):
    """`k` unicycles; robot i's rolling also drags robot i + 1 (position and heading), so the
    frame is block lower-bidiagonal with unicycle frames on the diagonal."""
    states = [f"{v}{i}" for i in range(1, k + 1) for v in ("px", "py", "th")]
    fields, frame = [], []
    for i in range(1, k + 1):
        roll = {f"px{i}": f"cos(th{i})", f"py{i}": f"sin(th{i})"}
        if i < k:
            j = i + 1
            roll.update({
                f"px{j}": f"{COUPLING} * cos(th{i})",
                f"py{j}": f"{COUPLING} * sin(th{i})",
                f"th{j}": f"{COUPLING} * sin(th{j} - th{i})",
            })
        fields += [(f"roll{i}", dense_entries(states, roll)),
                   (f"turn{i}", dense_entries(states, {f"th{i}": "1"}))]
        frame += [f"roll{i}", f"turn{i}", f"[roll{i}, turn{i}]"]
    return System("unicycles", k, states, fields, frame, scale)


def cars(k, scale=1.0):
    """`k` front-wheel cars (liestab::models::FrontWheelCar's fields), car i's driving also
    dragging car i + 1; frame (drive, steer, [drive, steer], [[drive, steer], drive]) each."""
    states = [f"{v}{i}" for i in range(1, k + 1) for v in ("x", "y", "th", "ph")]
    fields, frame = [], []
    for i in range(1, k + 1):
        drive = {f"x{i}": f"cos(th{i}) * cos(ph{i})", f"y{i}": f"sin(th{i}) * cos(ph{i})",
                 f"th{i}": f"sin(ph{i})"}
        if i < k:
            j = i + 1
            drive.update({
                f"x{j}": f"{COUPLING} * cos(th{i}) * cos(ph{i})",
                f"y{j}": f"{COUPLING} * sin(th{i}) * cos(ph{i})",
                f"th{j}": f"{COUPLING} * sin(th{j} - th{i})",
            })
        d, s = f"drive{i}", f"steer{i}"
        fields += [(d, dense_entries(states, drive)), (s, dense_entries(states, {f"ph{i}": "1"}))]
        frame += [d, s, f"[{d}, {s}]", f"[[{d}, {s}], {d}]"]
    return System("cars", k, states, fields, frame, scale)


def trailers(k, scale=0.3):
    """`k` robots with two trailers (liestab::models::TwoTrailers, the paper's d0 = d1 = 0.1,
    l1 = l2 = 1), robot i's driving also dragging robot i + 1; degree-4 frames."""
    names = ("a", "b", "h", "p", "q")  # x1 .. x5 of the model
    states = [f"{v}{i}" for i in range(1, k + 1) for v in names]
    fields, frame = [], []
    for i in range(1, k + 1):
        x1, x2, x3, x4, x5 = (f"{v}{i}" for v in names)
        f1 = {x1: f"cos({x3})", x2: f"sin({x3})", x4: f"sin({x3} - {x4})",
              x5: f"sin({x3} - {x5}) - 1.1 * sin({x3} - {x4}) * cos({x4} - {x5})"}
        f2 = {x3: "1", x4: f"-0.1 * cos({x3} - {x4})",
              x5: f"0.11 * cos({x3} - {x4}) * cos({x4} - {x5}) - 0.1 * cos({x3} - {x5})"}
        if i < k:
            j = i + 1
            f1.update({f"a{j}": f"{COUPLING} * cos({x3})", f"b{j}": f"{COUPLING} * sin({x3})",
                       f"h{j}": f"{COUPLING} * sin(h{j} - {x3})"})
        a, b = f"drive{i}", f"turn{i}"
        fields += [(a, dense_entries(states, f1)), (b, dense_entries(states, f2))]
        frame += [a, b, f"[{a}, {b}]", f"[[{a}, {b}], {a}]", f"[[[{a}, {b}], {a}], {a}]"]
    return System("trailers", k, states, fields, frame, scale)


def mixing(n, seed=0x5CA1E):
    """A fixed well-conditioned dense `W = M^{-1}` (I plus small 3-decimal entries, none zero)
    and its inverse `M`, so that `z = W x`."""
    import numpy as np

    rng = random.Random(seed + n)
    w = [[(1.0 if r == c else 0.0) + 0.5 * rng.uniform(-1, 1) / math.sqrt(n) for c in range(n)]
         for r in range(n)]
    w = [[round(v, 3) or 0.001 for v in row] for row in w]
    m = np.linalg.inv(np.array(w))
    return w, m.tolist(), float(np.linalg.cond(np.array(w)))


def linear(coeffs, names):
    terms = []
    for c, v in zip(coeffs, names):
        sign = "-" if c < 0 else "+"
        terms.append(f" {sign} {abs(c):.15g} * {v}")
    text = "".join(terms).strip()
    return "(" + (text[2:] if text.startswith("+ ") else "-" + text[2:]) + ")"


def dense(k, scale=1.0):
    """The unicycle formation in dense coordinates `x = M z`: `f(x) = M g(M^{-1} x)`, every
    entry of every field a function of every state; the frame is `M G(z)`."""
    base = unicycles(k)
    n = base.n
    xs = [f"x{i}" for i in range(1, n + 1)]
    w, m, cond = mixing(n)
    combos = {z: linear(w[r], xs) for r, z in enumerate(base.states)}
    pattern = re.compile(r"\b(" + "|".join(re.escape(z) for z in base.states) + r")\b")

    def in_x(formula):
        return pattern.sub(lambda mt: combos[mt.group(1)], formula)

    fields = []
    for name, entries in base.fields:
        parts = [(c, in_x(e)) for c, e in enumerate(entries) if e != "0"]
        fields.append((name, [
            " + ".join(f"{m[r][c]:.15f} * {e}" if e != "1" else f"{m[r][c]:.15f}" for c, e in parts)
            .replace("+ -", "- ")
            for r in range(n)
        ]))
    s = System("dense", k, xs, fields, base.frame, scale)
    s.cond = cond
    return s


FAMILIES = {"unicycles": unicycles, "cars": cars, "dense": dense, "trailers": trailers}

CARGO_TOML = """[package]
name = "{crate}"
version = "0.0.0"
edition = "2021"
publish = false

[lib]
crate-type = ["staticlib"]

[dependencies]
liestab = {{ path = "{root}" }}

# Its own workspace (generated by bench/scaling/run.py, outside the project's).
[workspace]
"""

LIB_RS = """//! Generated by bench/scaling/run.py: {name}, {n} states, {m} inputs.

use core::ffi::c_void;

use liestab::nalgebra::SVector;
use liestab::{{ControlAffine, Controller}};

const N: usize = {n};
const M: usize = {m};

#[liestab::system(
    {attr}
)]
#[derive(Clone, Copy, Debug, Default)]
pub struct Sys;

/// The controller (gain 1, target 0), or null if it does not build.
#[no_mangle]
pub extern "C" fn liestab_new() -> *mut c_void {{
    match Controller::builder(Sys).build() {{
        Ok(c) => Box::into_raw(Box::new(c)).cast(),
        Err(e) => {{
            eprintln!("{{e}}");
            core::ptr::null_mut()
        }}
    }}
}}

/// `a(x) = F(x)^{{-1}} (x* - x)` into `out[0..N]`; 0, or 1 when the controller refuses.
///
/// # Safety
/// `c` from `liestab_new`, `x` N readable and `out` N writable `f64`s.
#[no_mangle]
pub unsafe extern "C" fn liestab_a(c: *const c_void, x: *const f64, out: *mut f64) -> i32 {{
    let c = unsafe {{ &*c.cast::<Controller<Sys, N, M>>() }};
    let x = SVector::<f64, N>::from_column_slice(unsafe {{ core::slice::from_raw_parts(x, N) }});
    match c.coefficients(0.0, &x) {{
        Ok(a) => {{
            unsafe {{ core::slice::from_raw_parts_mut(out, N) }}.copy_from_slice(a.as_slice());
            0
        }}
        Err(_) => 1,
    }}
}}

/// `liestab_a` through the runtime's block LU of the evaluated frame
/// (`Controller::coefficients_general`) instead of the emitted solve.
///
/// # Safety
/// As `liestab_a`.
#[no_mangle]
pub unsafe extern "C" fn liestab_a_general(c: *const c_void, x: *const f64, out: *mut f64) -> i32 {{
    let c = unsafe {{ &*c.cast::<Controller<Sys, N, M>>() }};
    let x = SVector::<f64, N>::from_column_slice(unsafe {{ core::slice::from_raw_parts(x, N) }});
    match c.coefficients_general(0.0, &x) {{
        Ok(a) => {{
            unsafe {{ core::slice::from_raw_parts_mut(out, N) }}.copy_from_slice(a.as_slice());
            0
        }}
        Err(_) => 1,
    }}
}}

/// `F(x)`, column-major, into `out[0..N * N]`.
///
/// # Safety
/// `x` N readable and `out` N * N writable `f64`s.
#[no_mangle]
pub unsafe extern "C" fn liestab_frame(x: *const f64, out: *mut f64) {{
    let x = SVector::<f64, N>::from_column_slice(unsafe {{ core::slice::from_raw_parts(x, N) }});
    let f = Sys.frame(&x);
    unsafe {{ core::slice::from_raw_parts_mut(out, N * N) }}.copy_from_slice(f.as_slice());
}}
"""


def crate_name(sys_):
    return f"scaling_{sys_.name}"


def write_crate(sys_):
    path = os.path.join(OUT, "crates", sys_.name)
    os.makedirs(os.path.join(path, "src"), exist_ok=True)
    with open(os.path.join(path, "Cargo.toml"), "w") as f:
        f.write(CARGO_TOML.format(crate=crate_name(sys_), root=ROOT))
    shutil.copy(os.path.join(ROOT, "Cargo.lock"), os.path.join(path, "Cargo.lock"))
    attr = sys_.attr().replace("\n", "\n    ")
    with open(os.path.join(path, "src", "lib.rs"), "w") as f:
        f.write(LIB_RS.format(name=sys_.name, n=sys_.n, m=len(sys_.fields), attr=attr))
    os.makedirs(os.path.join(OUT, "attr"), exist_ok=True)
    with open(os.path.join(OUT, "attr", sys_.name + ".txt"), "w") as f:
        f.write(sys_.attr())
    return path


def timed(cmd, cwd=None, env=None):
    start = time.perf_counter()
    subprocess.check_call(NICE + cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def cargo_env():
    env = dict(os.environ)
    env["CARGO_TARGET_DIR"] = GEN_TARGET
    return env


def build_crate(path, builds):
    """Least release build and least debug check over `builds` runs, after a first build
    (the dependencies, shared by every generated crate, are built once)."""
    env = cargo_env()
    manifest = ["--manifest-path", os.path.join(path, "Cargo.toml"), "--offline", "-q"]
    subprocess.check_call(NICE + ["cargo", "build", "--release"] + manifest, env=env)
    subprocess.check_call(NICE + ["cargo", "check"] + manifest, env=env)
    lib = os.path.join(path, "src", "lib.rs")
    release, check = [], []
    for _ in range(builds):
        os.utime(lib)
        release.append(timed(["cargo", "build", "--release"] + manifest, env=env))
        os.utime(lib)
        check.append(timed(["cargo", "check"] + manifest, env=env))
    return min(release), min(check)


def machine_code_bytes(staticlib, crate):
    """Bytes of text symbols in the crate's own objects of the static library (the emitted
    functions and what was monomorphised for them: the controller, nalgebra)."""
    out = subprocess.check_output(["nm", "-S", "-A", "--defined-only", staticlib],
                                  stderr=subprocess.DEVNULL).decode()
    total = 0
    for line in out.splitlines():
        member_and_rest = line.split(":", 2)
        if len(member_and_rest) < 3 or not member_and_rest[1].startswith(crate):
            continue
        parts = member_and_rest[2].split()
        if len(parts) >= 4 and parts[2] in "tTwW":
            total += int(parts[1], 16)
    return total


def casadi_system(ca, sys_):
    """a(x) = solve(F, -x) and F(x) of the system as SX functions (with cse)."""
    x = ca.SX.sym("x", sys_.n)
    env = {name: x[i] for i, name in enumerate(sys_.states)}
    env.update({"cos": ca.cos, "sin": ca.sin, "tan": ca.tan, "sec": lambda a: 1 / ca.cos(a)})
    fields = {name: ca.vertcat(*[eval(e, {"__builtins__": {}}, env) for e in entries])
              for name, entries in sys_.fields}

    def column(word):
        if isinstance(word, str):
            return fields[word]
        a, b = (column(w) for w in word)
        return ca.mtimes(ca.jacobian(b, x), a) - ca.mtimes(ca.jacobian(a, x), b)

    def parse(word):  # "[[a, b], c]" -> nested lists of names
        return json.loads(re.sub(r"([A-Za-z_][A-Za-z0-9_]*)", r'"\1"', word))

    frame = ca.horzcat(*[column(parse(w)) for w in sys_.frame])
    a = ca.solve(frame, -x)
    return (ca.Function("casadi_a", [x], [a], {"cse": True}),
            ca.Function("casadi_F", [x], [ca.densify(frame)], {"cse": True}))


def casadi_build(sys_, rounds):
    """Generates CasADi's C, compiles it with the harness; returns the executable and the
    generation and gcc times."""
    import casadi as ca

    d = os.path.join(OUT, "casadi", sys_.name)
    os.makedirs(d, exist_ok=True)
    start = time.perf_counter()
    fa, ff = casadi_system(ca, sys_)
    cg = ca.CodeGenerator("casadi_sys.c", {"with_header": True})
    cg.add(fa)
    cg.add(ff)
    cg.generate(d + os.sep)
    gen_s = time.perf_counter() - start
    start = time.perf_counter()
    exe = compile_harness(sys_.name, sys_.n, sys_.scale, rounds)
    gcc_s = time.perf_counter() - start
    c_bytes = os.path.getsize(os.path.join(d, "casadi_sys.c"))
    return exe, gen_s, gcc_s, c_bytes, fa.n_instructions(), ca.__version__


def compile_harness(name, n, scale, rounds=3):
    """gcc -O3 -march=native of CasADi's C (once) and of harness.c, linked to the crate's
    library."""
    d = os.path.join(OUT, "casadi", name)
    exe = os.path.join(d, "harness")
    src, obj = os.path.join(d, "casadi_sys.c"), os.path.join(d, "casadi_sys.o")
    if not os.path.exists(obj) or os.path.getmtime(obj) < os.path.getmtime(src):
        subprocess.check_call(NICE + ["gcc", "-O3", "-march=native", "-c", "-o", obj, src])
    lib = os.path.join(GEN_TARGET, "release", f"libscaling_{name}.a")
    subprocess.check_call(NICE + [
        "gcc", "-O3", "-march=native", f"-DNSTATES={n}", f"-DSCALE={scale}", f"-DROUNDS={rounds}",
        "-o", exe, os.path.join(HERE, "harness.c"), obj, "-I", d, lib, "-lm", "-lpthread", "-ldl"])
    return exe


def instructions(exe, which, iters=400):
    """Instructions per call of one function (callgrind's Ir of 2 * iters calls less that of
    iters calls, over iters): independent of the machine's load."""
    def ir(k):
        with tempfile.NamedTemporaryFile() as out:
            r = subprocess.run(NICE + ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out.name}",
                                       exe, "count", which, str(k)], capture_output=True, text=True)
            m = re.search(r"Collected : (\d+)", r.stderr)
            if r.returncode != 0 or not m:
                raise SystemExit(f"callgrind failed on {exe}:\n{r.stderr}")
            return int(m.group(1))
    return (ir(2 * iters) - ir(iters)) / iters


def count_instructions(exe):
    return {f"{w}_instructions": instructions(exe, w) for w in ("c_a", "l_a", "l_g", "c_f", "l_f")}


def build_timer():
    manifest = ["--manifest-path", os.path.join(HERE, "timer", "Cargo.toml"), "--offline", "-q",
                "--target-dir", CARGO_TARGET]
    subprocess.check_call(NICE + ["cargo", "build", "--release"] + manifest)
    subprocess.check_call(NICE + ["cargo", "build"] + manifest)
    return {p: os.path.join(CARGO_TARGET, p, "liestab-scaling-timer") for p in ("release", "debug")}


def expansion(timers, sys_):
    attr = os.path.join(OUT, "attr", sys_.name + ".txt")
    opt = json.loads(subprocess.check_output(NICE + [timers["release"], attr, "7"]))
    dbg = json.loads(subprocess.check_output(NICE + [timers["debug"], attr, "3"]))
    opt["total_opt0_ms"] = dbg["total_ms"]
    opt["build_opt0_ms"] = dbg["build_ms"]
    opt["emit_opt0_ms"] = dbg["emit_ms"]
    return opt


def load():
    """The 1, 5 and 15 minute load averages (as `uptime` prints them)."""
    return [round(v, 2) for v in os.getloadavg()]


def keep_run(row, new):
    """Adds one harness run's times to the row: each `_ns` key's every value in
    `eval_all[key]`, its least in `eval[key]`."""
    runs = row.setdefault("eval_all", {})
    for key, value in new.items():
        if key.endswith("_ns"):
            runs.setdefault(key, []).append(value)
            row["eval"][key] = min(row["eval"].get(key, value), value)
        elif key not in row["eval"]:
            row["eval"][key] = value
    row.setdefault("eval_load", []).append(load())


def measure(sys_, timers, args):
    print(f"== {sys_.name} (n = {sys_.n})", flush=True)
    path = write_crate(sys_)
    row = {"family": sys_.family, "k": sys_.k, "n": sys_.n, "m": len(sys_.fields),
           "load_before": load()}
    if hasattr(sys_, "cond"):
        row["mixing_cond"] = sys_.cond
    row["expand"] = expansion(timers, sys_)
    row["release_s"], row["check_s"] = build_crate(path, args.builds)
    staticlib = os.path.join(GEN_TARGET, "release", f"lib{crate_name(sys_)}.a")
    row["machine_code_bytes"] = machine_code_bytes(staticlib, crate_name(sys_))
    exe, gen_s, gcc_s, c_bytes, instr, version = casadi_build(sys_, args.rounds)
    row.update({"casadi_gen_s": gen_s, "casadi_gcc_s": gcc_s, "casadi_c_bytes": c_bytes,
                "casadi_a_instructions": instr, "casadi_version": version})
    row["build_load"] = load()
    out = subprocess.check_output(NICE + [exe]).decode()
    row["eval"] = {}
    keep_run(row, json.loads(out))
    if sys_.n <= args.count_max_n:
        row["eval"].update(count_instructions(exe))
    row["load_after"] = load()
    print(json.dumps(row), flush=True)
    return row


def load_results():
    if os.path.exists(RESULTS):
        with open(RESULTS) as f:
            return json.load(f)
    return []


def save(rows):
    os.makedirs(OUT, exist_ok=True)
    with open(RESULTS, "w") as f:
        json.dump(rows, f, indent=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--families", default="unicycles,cars,dense,trailers")
    parser.add_argument("--max-n", type=int, default=32)
    parser.add_argument("--builds", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--only-k", type=str, default="", help="comma-separated k to run")
    parser.add_argument("--plot-only", action="store_true")
    parser.add_argument("--count-max-n", type=int, default=24,
                        help="count instructions under callgrind only up to this size (the "
                             "controller's build, run twice per count, takes seconds above)")
    parser.add_argument("--eval-again", type=int, default=0, metavar="K",
                        help="rerun the built harnesses K times, keeping each time's least")
    args = parser.parse_args()
    ensure_venv()
    ensure_plotting()
    if args.eval_again:
        eval_again(args.eval_again, args.families.split(","))
    elif not args.plot_only:
        timers = build_timer()
        rows = load_results()
        only = {int(k) for k in args.only_k.split(",") if k}
        # Smallest systems first across the families, so that a run cut short has every
        # family up to some size.
        todo = sorted((FAMILIES[f](k) for f in args.families.split(",") for k in SIZES[f]
                       if not only or k in only), key=lambda s: s.n)
        for sys_ in todo:
            if sys_.n > args.max_n:
                continue
            row = measure(sys_, timers, args)
            rows = [r for r in rows if (r["family"], r["k"]) != (sys_.family, sys_.k)] + [row]
            save(rows)
    import report

    report.main(load_results(), PLOT)


def eval_again(times, families):
    """Reruns each built harness `times` times (families in turn, so that interference from
    other load falls on different rows) and keeps each row's least time per function (on a
    shared machine interference only adds time) beside every run's (`eval_all`, for the
    spread) and the load average after each run (`eval_load`)."""
    rows = load_results()
    for _ in range(times):
        for r in rows:
            if r["family"] not in families:
                continue
            name = f"{r['family']}_k{r['k']}"
            exe = os.path.join(OUT, "casadi", name, "harness")
            sys_ = FAMILIES[r["family"]](r["k"])
            lib_rs = os.path.join(OUT, "crates", name, "src", "lib.rs")
            if "liestab_a_general" not in open(lib_rs).read():
                path = write_crate(sys_)  # the entry points added since it was measured
                subprocess.check_call(NICE + ["cargo", "build", "--release", "--offline", "-q",
                                              "--manifest-path", os.path.join(path, "Cargo.toml")],
                                      env=cargo_env())
            if os.path.getmtime(os.path.join(HERE, "harness.c")) > os.path.getmtime(exe):
                compile_harness(name, r["n"], sys_.scale)
            if "l_g_instructions" not in r["eval"] and r["n"] <= 24:
                r["eval"].update(count_instructions(exe))
            new = json.loads(subprocess.check_output(NICE + [exe]).decode())
            keep_run(r, new)
            r["eval_runs"] = r.get("eval_runs", 1) + 1
            print(r["family"], r["n"], load(), json.dumps(new), flush=True)
        save(rows)


def ensure_plotting():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        subprocess.check_call([os.path.join(VENV, "bin", "python"), "-m", "pip", "install", "-q",
                               "matplotlib"])


if __name__ == "__main__":
    main()
