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

Usage: python3 bench/peers/run.py    (installs CasADi, SymPy, SciPy into target/peers-venv)
"""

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
RK4_REPEATS = 51


def casadi_rhs_functions(ca):
    """The closed-loop right-hand sides xdot = g(t, x) + f(x) u(t, x) as SX functions."""
    pi = ca.pi

    def bracket(a, b, x):  # [a, b] = Db a - Da b
        return ca.mtimes(ca.jacobian(b, x), a) - ca.mtimes(ca.jacobian(a, x), b)

    # Underwater vehicle, Fig. 1a: gamma 10, eps 0.1, kappa (1, 2), drift (0, 2, 5 sin t, 0, 0, 0).
    t = ca.SX.sym("t")
    x = ca.SX.sym("x", 6)
    f = auv_fields_casadi(ca, x)
    frame = ca.horzcat(f[0], f[1], f[2], f[3], bracket(f[0], f[2], x), bracket(f[0], f[3], x))
    gamma, eps = 10.0, 0.1
    a = ca.solve(frame, -gamma * x)
    u = [a[0], a[1], a[2], a[3]]
    for (j1, j2), k, aj in zip(((0, 2), (0, 3)), (1.0, 2.0), (a[4], a[5])):
        amp = 2.0 * ca.sqrt(pi * k * ca.fabs(aj) / eps)
        wt = 2.0 * pi * k / eps * t
        u[j1] = u[j1] + amp * ca.sign(aj) * ca.cos(wt)
        u[j2] = u[j2] + amp * ca.sin(wt)
    g = ca.vertcat(0, 2.0, 5.0 * ca.sin(t), 0, 0, 0)
    xdot = g + ca.mtimes(ca.horzcat(*f), ca.vertcat(*u))
    auv = ca.Function("auv_rhs", [t, x], [xdot], {"cse": True})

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
    eps = 0.5
    gains = ca.vertcat(15.0, 15.0, 15.0 / 7.0, 3.0)
    a = gains * ca.solve(frame, -x)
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
    xdot = g + drive * u[0] + steer * u[1]
    car = ca.Function("car_rhs", [t, x], [xdot], {"cse": True})
    return auv, car


def casadi_closed_loop():
    """CasADi's generated C of both right-hand sides under a C RK4 loop; cvodes for Fig. 1a."""
    import casadi as ca

    auv, car = casadi_rhs_functions(ca)
    os.makedirs(OUT, exist_ok=True)
    cg = ca.CodeGenerator("casadi_closed_loop.c", {"with_header": True})
    cg.add(auv)
    cg.add(car)
    cwd = os.getcwd()
    os.chdir(OUT)
    try:
        cg.generate()
    finally:
        os.chdir(cwd)
    exe = os.path.join(OUT, "rk4_driver")
    subprocess.check_call(
        ["gcc", "-O3", "-march=native", "-o", exe, os.path.join(os.path.dirname(__file__), "rk4_driver.c"),
         os.path.join(OUT, "casadi_closed_loop.c"), "-I", OUT, "-lm"]
    )
    out = {}
    for name, steps, x0 in (("auv", AUV_STEPS, AUV_X0), ("car", CAR_STEPS, CAR_X0)):
        res = subprocess.check_output([exe, name, str(steps), "10", str(RK4_REPEATS)] + [repr(v) for v in x0])
        out[name] = json.loads(res.decode())
    # CasADi's own adaptive integrator (CVODES, BDF with Newton) on Fig. 1a.
    t = ca.SX.sym("t")
    x = ca.SX.sym("x", 6)
    dae = {"t": t, "x": x, "ode": auv(t, x)}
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


def liestab_closed_loop_rk4():
    subprocess.check_call(["cargo", "build", "--release", "-q", "-p", "liestab-peers"], cwd=ROOT)
    exe = os.path.join(ROOT, "target", "release", "closed_loop_rk4")
    out = subprocess.check_output([exe, str(RK4_REPEATS)]).decode()
    return json.loads(out)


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
    subprocess.check_call(["cargo", "build", "--release", "-q", "-p", "liestab-peers"], cwd=ROOT)
    exe = os.path.join(ROOT, "target", "release", "closed_loop")
    out = subprocess.check_output([exe, str(rtol), str(atol), str(max_step), "21"]).decode()
    return json.loads(out)


def main():
    ensure_venv()
    import numpy as np

    report = {"machine": os.uname().machine, "cpus": os.cpu_count()}
    report["frame"] = casadi_frame_bench()
    fr = report["frame"]
    fr["ratio_liestab_over_casadi"] = fr["liestab_ns"] / fr["casadi_ns"]
    print(f"F(x) underwater: liestab {fr['liestab_ns']:.1f} ns, CasADi {fr['casadi_ns']:.1f} ns "
          f"(ratio {fr['ratio_liestab_over_casadi']:.2f}), max |difference| {fr['max_abs_diff']:.1e}")
    # SciPy's RK45 and liestab's Dormand-Prince are the same method; one tolerance each.
    for rtol, atol in [(1e-6, 1e-8), (1e-8, 1e-10)]:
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
    # Fixed-step RK4 at equal steps: CasADi's generated C against liestab.
    cas = casadi_closed_loop()
    ls = liestab_closed_loop_rk4()
    report["rk4"] = {"casadi": cas, "liestab": ls}
    for name in ("auv", "car"):
        c, l = cas[name], ls[name]
        print(f"RK4 {name}, {c['rhs_evals']} evaluations: CasADi C {c['median_s'] * 1e3:.3f} ms")
        for way in ("f64", "f64_input_errors", "f64_lean", "f32"):
            if way not in l:
                continue
            diff = float(np.max(np.abs(np.array(c["final"]) - np.array(l[way]["final"]))))
            ratio = l[way]["median_s"] / c["median_s"]
            report["rk4"][f"{name}_{way}_ratio_liestab_over_casadi"] = ratio
            report["rk4"][f"{name}_{way}_final_state_max_abs_diff"] = diff
            print(f"  liestab {way}: {l[way]['median_s'] * 1e3:.3f} ms (ratio {ratio:.2f}), "
                  f"final states differ by {diff:.1e}")
            # Equal steps, equal final states: otherwise the ratio compares different runs.
            limit = 1e-9 if way.startswith("f64") else 1e-4
            if not diff <= limit:
                raise SystemExit(f"{name} {way}: final states differ by {diff:.1e} > {limit:g}")
    for rtol in (1e-6, 1e-8):
        cv = cas[f"cvodes_rtol{rtol:g}"]
        diff = float(np.max(np.abs(np.array(cv["final"]) - np.array(ls["auv"]["f64"]["final"]))))
        cv["final_state_max_abs_diff_to_rk4"] = diff
        print(f"CasADi cvodes Fig. 1a rtol {rtol:g}: {cv['median_s'] * 1e3:.1f} ms "
              f"(final state differs from RK4 by {diff:.1e})")
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "peers.json"), "w") as fh:
        json.dump(report, fh, indent=2)
    print(f"wrote {os.path.join(OUT, 'peers.json')}")


if __name__ == "__main__":
    main()
