#!/usr/bin/env python3
"""Peer benchmarks for liestab, measured in one run beside liestab itself.

1. F(x) of the underwater vehicle: CasADi SX (with CSE) generated as C, compiled with gcc -O3,
   timed in a C loop over varying states, beside liestab's generated code called from the same
   loop through its C entry point (bench/peers/src/lib.rs).
2. The closed loop of Fig. 1a (continuous feedback, 10 s): SciPy solve_ivp (RK45) with
   SymPy-lambdified fields and frame, against liestab's Dormand-Prince at the same tolerances;
   the final states are compared to show matching accuracy.
3. The closed loops of Fig. 1a and of the car (Fig. 2, valid frequencies, continuous feedback,
   10 s) with fixed-step RK4 at equal steps: CasADi's SX graph of the whole right-hand side
   (fields, frame, ca.solve, oscillators, drift) with `cse`, generated as C and driven by a C
   RK4 loop (bench/peers/rk4_driver.c, gcc -O3 -march=native), against liestab's public
   simulation API in f64 and f32 (bench/peers/src/bin/closed_loop_rk4.rs); plus CasADi's own
   `cvodes` integrator at rtol 1e-6 and 1e-8 for Fig. 1a. Final states are compared.
4. The sampled closed loops (the theorem's pi_eps feedback) of both systems at periods where
   sampling converges (eps 0.02 and 0.05): CasADi's generated C of a(x), called at every
   t_j = j eps, and of the held-coefficient right-hand side, under the same C RK4 loop, against
   liestab's simulation with `Feedback::Sampled`.
5. Fig. 1a's closed forms written by hand in C (bench/peers/hand_auv.h: the fields, F(x)^{-1}
   by its blocks without a division, the oscillators, no checks) under the same C RK4 loop.
6. Per right-hand-side evaluation: liestab's sampled against its continuous loop, and its
   Dormand-Prince (rtol 1e-8) against its RK4 on Fig. 1a.

Usage: python3 bench/peers/run.py [--only frame|scipy|rk4] [--runs K]
       (installs CasADi, SymPy, SciPy into target/peers-venv; --runs K repeats the RK4 parts
       K times, alternating the sides, and keeps each row's least median: on a shared machine
       interference only adds time)
"""

import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
OUT = os.path.join(ROOT, "target", "peers")
VENV = os.path.join(ROOT, "target", "peers-venv")


def ensure_venv():
    """Re-runs this script inside a virtual environment that has the peers installed."""
    py = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV):
        return
    if not os.path.exists(py):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
        subprocess.check_call([py, "-m", "pip", "install", "-q", "casadi", "sympy", "scipy", "numpy"])
    os.execv(py, [py] + sys.argv)


def auv_fields_casadi(ca, x):
    s, c, t = ca.sin, ca.cos, ca.tan
    f1 = ca.vertcat(c(x[4]) * c(x[5]), c(x[4]) * s(x[5]), -s(x[4]), 0, 0, 0)
    f2 = ca.vertcat(0, 0, 0, 1, 0, 0)
    f3 = ca.vertcat(0, 0, 0, s(x[3]) * t(x[4]), c(x[3]), s(x[3]) / c(x[4]))
    f4 = ca.vertcat(0, 0, 0, c(x[3]) * t(x[4]), -s(x[3]), c(x[3]) / c(x[4]))
    return [f1, f2, f3, f4]


def casadi_frame_bench():
    import casadi as ca

    x = ca.SX.sym("x", 6)
    f = auv_fields_casadi(ca, x)

    def bracket(a, b):  # [a, b] = Db a - Da b
        return ca.mtimes(ca.jacobian(b, x), a) - ca.mtimes(ca.jacobian(a, x), b)

    frame = ca.densify(ca.horzcat(f[0], f[1], f[2], f[3], bracket(f[0], f[2]), bracket(f[0], f[3])))
    fun = ca.Function("casadi_auv_frame", [x], [frame], {"cse": True})
    os.makedirs(OUT, exist_ok=True)
    cwd = os.getcwd()
    os.chdir(OUT)
    try:
        fun.generate("casadi_auv_frame.c", {"with_header": True})
    finally:
        os.chdir(cwd)
    subprocess.check_call(
        ["cargo", "build", "--release", "-q", "-p", "liestab-peers"], cwd=ROOT
    )
    harness = os.path.join(os.path.dirname(__file__), "frame_harness.c")
    exe = os.path.join(OUT, "frame_harness")
    lib = os.path.join(ROOT, "target", "release")
    subprocess.check_call(
        ["gcc", "-O3", "-march=native", "-o", exe, harness, os.path.join(OUT, "casadi_auv_frame.c"),
         "-I", OUT, "-L", lib, "-l:libliestab_peers.a", "-lm", "-lpthread", "-ldl"]
    )
    result = json.loads(subprocess.check_output([exe]).decode())
    result["casadi_version"] = ca.__version__
    return result


AUV_X0 = [5.0, 10.0, 10.0, 1.5 * 3.141592653589793, 3.141592653589793 / 4, -3.141592653589793]
CAR_X0 = [5.0, 3.0, -3.141592653589793 / 2, 3.141592653589793 / 4]
# RK4 steps over 10 s: 16 per fastest oscillation (liestab's default), 32 per period for the
# vehicle (kappa up to 2, eps 0.1) and 112 per period for the car (kappa up to 7, eps 0.5).
AUV_STEPS = 3200
CAR_STEPS = 2240
# Sampled feedback within the theorem's eps < 1 / gamma (at Fig. 1a's gamma eps = 1 and the
# car's eps = 0.5 it diverges): the vehicle at eps 0.02, the car at 0.05 (max gamma_j eps
# 0.75), with the same 16 steps per fastest oscillation and a(x) sampled every period.
AUV_SAMPLED_EPS = 0.02
CAR_SAMPLED_EPS = 0.05
AUV_SAMPLED_STEPS = 16000
CAR_SAMPLED_STEPS = 22400
AUV_STEPS_PER_PERIOD = AUV_SAMPLED_STEPS // 500
CAR_STEPS_PER_PERIOD = CAR_SAMPLED_STEPS // 200
RK4_REPEATS = 51


def casadi_rhs_functions(ca):
    """The closed loops xdot = g(t, x) + f(x) u as SX functions, for both systems:
    `NAME_rhs(t, x)` with continuous feedback (u = h(t, a(x))), and for sampled feedback the
    coefficients `NAME_coef(x) = a(x)` and the held-coefficient right-hand side
    `NAME_held(t, x, a)` (u = h(t, a) with a = a(x(t_j)) held over the period), at the
    sampled runs' shorter periods (AUV_SAMPLED_EPS, CAR_SAMPLED_EPS). Both modes build u and
    xdot from the same expressions."""
    pi = ca.pi

    def bracket(a, b, x):  # [a, b] = Db a - Da b
        return ca.mtimes(ca.jacobian(b, x), a) - ca.mtimes(ca.jacobian(a, x), b)

    def functions(name, t, x, a_of_x, xdot_of, eps, sampled_eps):
        held = ca.SX.sym("a", x.shape[0])
        return [
            ca.Function(f"{name}_rhs", [t, x], [xdot_of(a_of_x, eps)], {"cse": True}),
            ca.Function(f"{name}_coef", [x], [a_of_x], {"cse": True}),
            ca.Function(f"{name}_held", [t, x, held], [xdot_of(held, sampled_eps)], {"cse": True}),
        ]

    # Underwater vehicle, Fig. 1a: gamma 10, eps 0.1, kappa (1, 2), drift (0, 2, 5 sin t, 0, 0, 0).
    t = ca.SX.sym("t")
    x = ca.SX.sym("x", 6)
    f = auv_fields_casadi(ca, x)
    frame = ca.horzcat(f[0], f[1], f[2], f[3], bracket(f[0], f[2], x), bracket(f[0], f[3], x))
    gamma = 10.0

    def auv_xdot(a, eps):
        u = [a[0], a[1], a[2], a[3]]
        for (j1, j2), k, aj in zip(((0, 2), (0, 3)), (1.0, 2.0), (a[4], a[5])):
            amp = 2.0 * ca.sqrt(pi * k * ca.fabs(aj) / eps)
            wt = 2.0 * pi * k / eps * t
            u[j1] = u[j1] + amp * ca.sign(aj) * ca.cos(wt)
            u[j2] = u[j2] + amp * ca.sin(wt)
        g = ca.vertcat(0, 2.0, 5.0 * ca.sin(t), 0, 0, 0)
        return g + ca.mtimes(ca.horzcat(*f), ca.vertcat(*u))

    auv = functions("auv", t, x, ca.solve(frame, -gamma * x), auv_xdot, 0.1, AUV_SAMPLED_EPS)

    # Front-wheel car, Fig. 2 with valid frequencies: eps 0.5, gains (15, 15, 15/7, 3),
    # kappa 7 for [drive, steer], (kappa1, kappa2) = (1, 4) for [[drive, steer], drive];
    # control errors n1 = 2 cos(10 pi t), n2 = sin(20 pi t) as the drift f1 n1 + f2 n2.
    t = ca.SX.sym("t")
    x = ca.SX.sym("x", 4)
    s, c = ca.sin, ca.cos
    drive = ca.vertcat(c(x[2]) * c(x[3]), s(x[2]) * c(x[3]), s(x[3]), 0)
    steer = ca.vertcat(0, 0, 0, 1)
    b12 = bracket(drive, steer, x)
    frame = ca.horzcat(drive, steer, b12, bracket(b12, drive, x))
    gains = ca.vertcat(15.0, 15.0, 15.0 / 7.0, 3.0)

    def car_xdot(a, eps):
        kappa, k1, k2 = 7.0, 1.0, 4.0
        u = [a[0], a[1]]
        amp = 2.0 * ca.sqrt(pi * kappa * ca.fabs(a[2]) / eps)
        wt = 2.0 * pi * kappa / eps * t
        u[0] = u[0] + amp * ca.sign(a[2]) * ca.cos(wt)
        u[1] = u[1] + amp * ca.sin(wt)
        # Signed cube root (CasADi has no cbrt).
        v = 2.0 * pi * pi * (k1 + k2) * (k2 - k1) / (eps * eps) * a[3]
        cst = 2.0 * ca.sign(v) * ca.power(ca.fabs(v), 1.0 / 3.0)
        c1 = ca.cos(2.0 * pi * k1 / eps * t)
        s2 = ca.sin(2.0 * pi * k2 / eps * t)
        u[0] = u[0] + cst * c1
        u[1] = u[1] + cst * s2
        u[0] = u[0] + cst * c1 * s2
        g = drive * (2.0 * ca.cos(10.0 * pi * t)) + steer * ca.sin(20.0 * pi * t)
        return g + drive * u[0] + steer * u[1]

    car = functions("car", t, x, gains * ca.solve(frame, -x), car_xdot, 0.5, CAR_SAMPLED_EPS)
    return auv, car


def build_rk4_driver(ca, auv, car):
    """CasADi's generated C of every right-hand side, compiled with the C RK4 loop
    (rk4_driver.c) and the hand-derived closed forms (hand_auv.h)."""
    os.makedirs(OUT, exist_ok=True)
    cg = ca.CodeGenerator("casadi_closed_loop.c", {"with_header": True})
    for fun in auv + car:
        cg.add(fun)
    cwd = os.getcwd()
    os.chdir(OUT)
    try:
        cg.generate()
    finally:
        os.chdir(cwd)
    exes = []
    # -march=native as for every C peer; the second build for the baseline x86-64 that liestab
    # is built for (cargo's default), to tell the instruction set from the code.
    for name, flags in (("rk4_driver", ["-O3", "-march=native"]), ("rk4_driver_baseline", ["-O3"])):
        exe = os.path.join(OUT, name)
        subprocess.check_call(
            ["gcc"] + flags + ["-o", exe, os.path.join(os.path.dirname(__file__), "rk4_driver.c"),
                               os.path.join(OUT, "casadi_closed_loop.c"), "-I", OUT, "-lm"]
        )
        exes.append(exe)
    return exes


# The C driver's right-hand sides: name, steps, steps per period (sampled), x0.
C_RUNS = (
    ("auv", AUV_STEPS, AUV_STEPS_PER_PERIOD, AUV_X0),
    ("car", CAR_STEPS, CAR_STEPS_PER_PERIOD, CAR_X0),
    ("auv_sampled", AUV_SAMPLED_STEPS, AUV_STEPS_PER_PERIOD, AUV_X0),
    ("car_sampled", CAR_SAMPLED_STEPS, CAR_STEPS_PER_PERIOD, CAR_X0),
    ("auv_hand", AUV_STEPS, AUV_STEPS_PER_PERIOD, AUV_X0),
)


def run_rk4_driver(exes):
    native, baseline = exes
    out = {}
    for name, steps, per, x0 in C_RUNS:
        args = [name, str(steps), "10", str(RK4_REPEATS), str(per)] + [repr(v) for v in x0]
        out[name] = json.loads(subprocess.check_output([native] + args).decode())
        if name == "auv_hand":
            out["auv_hand_baseline"] = json.loads(subprocess.check_output([baseline] + args).decode())
    return out


def cvodes_closed_loop(ca, auv_rhs):
    """CasADi's own adaptive integrator (CVODES, BDF with Newton) on Fig. 1a."""
    out = {}
    t = ca.SX.sym("t")
    x = ca.SX.sym("x", 6)
    dae = {"t": t, "x": x, "ode": auv_rhs(t, x)}
    for rtol in (1e-6, 1e-8):
        opts = {"reltol": rtol, "abstol": rtol / 100, "max_num_steps": 1000000}
        integ = ca.integrator("cvodes_auv", "cvodes", dae, 0.0, 10.0, opts)
        times = []
        final = None
        for _ in range(5):
            start = time.perf_counter()
            final = integ(x0=AUV_X0)["xf"]
            times.append(time.perf_counter() - start)
        times.sort()
        out[f"cvodes_rtol{rtol:g}"] = {"median_s": times[len(times) // 2],
                                       "final": [float(v) for v in final.full().ravel()]}
    return out


def build_liestab():
    subprocess.check_call(["cargo", "build", "--release", "-q", "-p", "liestab-peers"], cwd=ROOT)


def liestab_closed_loop_rk4():
    exe = os.path.join(ROOT, "target", "release", "closed_loop_rk4")
    out = subprocess.check_output([exe, str(RK4_REPEATS)]).decode()
    return json.loads(out)


def keep_least(best, new):
    """Merges one run's results into `best`, keeping each entry's least median (a shared
    machine only adds time); the final states of repeated runs must be the same bits."""
    for key, value in new.items():
        if "median_s" in value:
            if key not in best:
                best[key] = dict(value, medians_s=[value["median_s"]])
                continue
            old = best[key]
            if old["final"] != value["final"]:
                raise SystemExit(f"{key}: the final state changed between runs")
            old["medians_s"].append(value["median_s"])
            old["median_s"] = min(old["medians_s"])
        else:
            keep_least(best.setdefault(key, {}), value)


def scipy_closed_loop(rtol, atol, max_step):
    import numpy as np
    import sympy as sp
    from scipy.integrate import solve_ivp

    xs = sp.symbols("x1:7")
    X = sp.Matrix(xs)
    s, c, t = sp.sin, sp.cos, sp.tan
    x4, x5, x6 = xs[3], xs[4], xs[5]
    f = [
        sp.Matrix([c(x5) * c(x6), c(x5) * s(x6), -s(x5), 0, 0, 0]),
        sp.Matrix([0, 0, 0, 1, 0, 0]),
        sp.Matrix([0, 0, 0, s(x4) * t(x5), c(x4), s(x4) / c(x5)]),
        sp.Matrix([0, 0, 0, c(x4) * t(x5), -s(x4), c(x4) / c(x5)]),
    ]

    def bracket(a, b):
        return b.jacobian(X) * a - a.jacobian(X) * b

    frame = sp.Matrix.hstack(f[0], f[1], f[2], f[3], bracket(f[0], f[2]), bracket(f[0], f[3]))
    fields = sp.Matrix.hstack(*f)
    frame_fn = sp.lambdify([xs], frame, "numpy")
    fields_fn = sp.lambdify([xs], fields, "numpy")
    gamma, eps, kappas = 10.0, 0.1, (1.0, 2.0)
    pairs = ((0, 2), (0, 3))  # [f1, f3], [f1, f4]

    def rhs(tt, x):
        F = np.asarray(frame_fn(x), dtype=float)
        a = -gamma * np.linalg.solve(F, x)
        u = np.zeros(4)
        u[:4] += a[:4]
        for (j1, j2), k, aj in zip(pairs, kappas, a[4:]):
            amp = 2.0 * np.sqrt(np.pi * k * abs(aj) / eps)
            w = 2.0 * np.pi * k / eps
            u[j1] += amp * np.sign(aj) * np.cos(w * tt)
            u[j2] += amp * np.sin(w * tt)
        g = np.array([0.0, 2.0, 5.0 * np.sin(tt), 0.0, 0.0, 0.0])
        return g + np.asarray(fields_fn(x), dtype=float) @ u

    x0 = np.array([5.0, 10.0, 10.0, 1.5 * np.pi, np.pi / 4, -np.pi])
    times = []
    sol = None
    for _ in range(3):
        start = time.perf_counter()
        sol = solve_ivp(rhs, (0.0, 10.0), x0, method="RK45", rtol=rtol, atol=atol, max_step=max_step)
        times.append(time.perf_counter() - start)
    times.sort()
    return {"median_s": times[len(times) // 2], "nfev": int(sol.nfev), "final": sol.y[:, -1].tolist()}


def liestab_closed_loop(rtol, atol, max_step):
    exe = os.path.join(ROOT, "target", "release", "closed_loop")
    out = subprocess.check_output([exe, str(rtol), str(atol), str(max_step), "21"]).decode()
    return json.loads(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", choices=("frame", "scipy", "rk4"), action="append",
                        help="run only these parts (repeatable; default: all)")
    parser.add_argument("--runs", type=int, default=1,
                        help="run the RK4 comparison this many times, alternating the sides, "
                             "and keep each row's least median (default 1)")
    args = parser.parse_args()
    parts = set(args.only or ("frame", "scipy", "rk4"))
    ensure_venv()
    import numpy as np

    build_liestab()
    report = {"machine": os.uname().machine, "cpus": os.cpu_count(),
              "load_average_at_start": os.getloadavg()}
    if "frame" in parts:
        report["frame"] = casadi_frame_bench()
        fr = report["frame"]
        fr["ratio_liestab_over_casadi"] = fr["liestab_ns"] / fr["casadi_ns"]
        print(f"F(x) underwater: liestab {fr['liestab_ns']:.1f} ns, CasADi {fr['casadi_ns']:.1f} ns "
              f"(ratio {fr['ratio_liestab_over_casadi']:.2f}), max |difference| {fr['max_abs_diff']:.1e}")
    # SciPy's RK45 and liestab's Dormand-Prince are the same method; one tolerance each.
    for rtol, atol in [(1e-6, 1e-8), (1e-8, 1e-10)] if "scipy" in parts else []:
        max_step = 0.1 / (4 * 2)
        sp_res = scipy_closed_loop(rtol, atol, max_step)
        ls_res = liestab_closed_loop(rtol, atol, max_step)
        diff = float(np.max(np.abs(np.array(sp_res["final"]) - np.array(ls_res["final"]))))
        ratio = sp_res["median_s"] / ls_res["median_s"]
        report[f"closed_loop_rtol{rtol:g}"] = {"scipy": sp_res, "liestab": ls_res,
                                               "speedup": ratio, "final_state_max_abs_diff": diff}
        print(f"closed loop Fig. 1a, rtol {rtol:g}: SciPy {sp_res['median_s'] * 1e3:.1f} ms "
              f"({sp_res['nfev']} evaluations), liestab {ls_res['median_s'] * 1e3:.3f} ms "
              f"({ls_res['rhs_evals']} evaluations): {ratio:.0f}x; final states differ by {diff:.1e}")
    if "rk4" in parts:
        rk4_report(report, args.runs)
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "peers.json"), "w") as fh:
        json.dump(report, fh, indent=2)
    print(f"wrote {os.path.join(OUT, 'peers.json')}")


def rk4_report(report, runs):
    """Fixed-step RK4 at equal steps: CasADi's generated C and the hand-derived C against
    liestab, continuous and sampled; liestab's Dormand-Prince per evaluation against its RK4."""
    import casadi as ca
    import numpy as np

    auv, car = casadi_rhs_functions(ca)
    exes = build_rk4_driver(ca, auv, car)
    cas, ls = {}, {}
    for _ in range(max(runs, 1)):
        keep_least(cas, run_rk4_driver(exes))
        keep_least(ls, liestab_closed_loop_rk4())
        keep_least(ls, {"auv_dopri5_rtol1e-8": liestab_closed_loop(1e-8, 1e-10, 0.1 / 8)})
    cas.update(cvodes_closed_loop(ca, auv[0]))
    report["rk4"] = {"casadi": cas, "liestab": ls, "runs": runs,
                     "load_average_at_end": os.getloadavg()}
    least = " (least of {runs} medians)".format(runs=runs) if runs > 1 else ""

    def compare(label, c, way, l):
        diff = float(np.max(np.abs(np.array(c["final"]) - np.array(l["final"]))))
        ratio = l["median_s"] / c["median_s"]
        report["rk4"][f"{label}_{way}_ratio_liestab_over_casadi"] = ratio
        report["rk4"][f"{label}_{way}_final_state_max_abs_diff"] = diff
        print(f"  liestab {way}: {l['median_s'] * 1e3:.3f} ms (ratio {ratio:.2f}), "
              f"final states differ by {diff:.1e}")
        # Equal steps, equal final states: otherwise the ratio compares different runs.
        limit = 1e-9 if way.startswith("f64") else 1e-4
        if not diff <= limit:
            raise SystemExit(f"{label} {way}: final states differ by {diff:.1e} > {limit:g}")

    for name in ("auv", "car"):
        c, l = cas[name], ls[name]
        print(f"RK4 {name}, continuous, {c['rhs_evals']} evaluations: CasADi C "
              f"{c['median_s'] * 1e3:.3f} ms{least}")
        for way in ("f64", "f64_input_errors", "f64_lean", "f32"):
            if way in l:
                compare(name, c, way, l[way])
        c = cas[f"{name}_sampled"]
        print(f"RK4 {name}, sampled, {c['rhs_evals']} evaluations: CasADi C "
              f"{c['median_s'] * 1e3:.3f} ms{least}")
        compare(f"{name}_sampled", c, "f64", l["f64_sampled"])
    for hand, isa in (("auv_hand", "-march=native"), ("auv_hand_baseline", "baseline x86-64")):
        c = cas[hand]
        print(f"RK4 auv, continuous, hand-derived closed forms in C ({isa}): "
              f"{c['median_s'] * 1e3:.3f} ms{least}")
        for way in ("f64", "f64_lean"):
            compare(hand, c, way, ls["auv"][way])

    def per_eval(r):
        return r["median_s"] / r["rhs_evals"]

    # Per right-hand-side evaluation: sampled against continuous, adaptive against RK4.
    per = report["rk4"]["per_evaluation"] = {}
    for name, continuous in (("auv", "f64"), ("car", "f64_input_errors")):
        l = ls[name]
        per[f"{name}_sampled_over_continuous"] = per_eval(l["f64_sampled"]) / per_eval(l[continuous])
        print(f"{name}: sampled / continuous per evaluation {per[f'{name}_sampled_over_continuous']:.3f} "
              f"({per_eval(l['f64_sampled']) * 1e9:.1f} / {per_eval(l[continuous]) * 1e9:.1f} ns)")
    dp = ls["auv_dopri5_rtol1e-8"]
    per["auv_dopri5_over_rk4"] = per_eval(dp) / per_eval(ls["auv"]["f64"])
    print(f"auv: Dormand-Prince rtol 1e-8 / RK4 per evaluation {per['auv_dopri5_over_rk4']:.3f} "
          f"({per_eval(dp) * 1e9:.1f} ns x {dp['rhs_evals']} / {per_eval(ls['auv']['f64']) * 1e9:.1f} ns)")
    for rtol in (1e-6, 1e-8):
        cv = cas[f"cvodes_rtol{rtol:g}"]
        diff = float(np.max(np.abs(np.array(cv["final"]) - np.array(ls["auv"]["f64"]["final"]))))
        cv["final_state_max_abs_diff_to_rk4"] = diff
        print(f"CasADi cvodes Fig. 1a rtol {rtol:g}: {cv['median_s'] * 1e3:.1f} ms "
              f"(final state differs from RK4 by {diff:.1e})")


if __name__ == "__main__":
    main()
