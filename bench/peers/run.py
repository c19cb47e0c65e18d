#!/usr/bin/env python3
"""Peer benchmarks for liestab, measured in one run beside liestab itself.

1. F(x) of the underwater vehicle: CasADi SX (with CSE) generated as C, compiled with gcc -O3,
   timed in a C loop over varying states, beside liestab's generated code called from the same
   loop through its C entry point (bench/peers/src/lib.rs).
2. The closed loop of Fig. 1a (continuous feedback, 10 s): SciPy solve_ivp (RK45) with
   SymPy-lambdified fields and frame, against liestab's Dormand-Prince at the same tolerances;
   the final states are compared to show matching accuracy.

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
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "peers.json"), "w") as fh:
        json.dump(report, fh, indent=2)
    print(f"wrote {os.path.join(OUT, 'peers.json')}")


if __name__ == "__main__":
    main()
