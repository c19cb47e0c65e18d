#!/usr/bin/env python3
"""SciPy reference for tests/it/defaults.rs: the paper's Fig. 1a and 1b (underwater vehicle).

Continuous feedback u = h(t, x(t)), gamma = 10, eps = 0.1, kappa (1, 2) for [f1, f3] and
[f1, f4], x0 = (5, 10, 10, 3 pi / 2, pi / 4, -pi), 10 s; DOP853 at rtol 1e-10, atol 1e-12.

- Fig. 1b, drift (0, x1^3, x2^3 sin t, 0, 0, 0): |x(t)| at t = 1, 2, 4, 8, 10
  (tests/it/defaults.rs, FIG_1B_SCIPY);
- Fig. 1a, drift (0, 2, 5 sin t, 0, 0, 0): |x(10)| (tests/it/defaults.rs, FIG_1A_SCIPY_FINAL).

Command (from the repository root, numpy and scipy installed):
    python3 bench/reference/defaults.py [--rtol 1e-10] [--atol 1e-12] [--converged]

`--converged` adds Fig. 1b at rtol 1e-13, atol 1e-16: the tail (t = 8, 10) is limited by
atol 1e-12 once |x| is near 1e-6 (8.6e-6 and 7.8e-7 there against 7.9e-6 and 5.6e-7 converged).
"""

import argparse
import math

import numpy as np

from systems import Law, Underwater, simulate

X0 = [5.0, 10.0, 10.0, 1.5 * math.pi, math.pi / 4, -math.pi]
TIMES = [1.0, 2.0, 4.0, 8.0, 10.0]


def drift_1a(t, x):
    return np.array([0.0, 2.0, 5.0 * math.sin(t), 0.0, 0.0, 0.0])


def drift_1b(t, x):
    return np.array([0.0, x[0] ** 3, x[1] ** 3 * math.sin(t), 0.0, 0.0, 0.0])


def report_1b(label, t, norms):
    print(f"{label}: [" + ", ".join(f"({ti:.1f}, {e:.2g})" for ti, e in zip(t, norms)) + "]")
    print("  (full digits: " + ", ".join(f"|x({ti:g})| = {e:.6e}" for ti, e in zip(t, norms)) + ")")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--rtol", type=float, default=1e-10)
    p.add_argument("--atol", type=float, default=1e-12)
    p.add_argument("--converged", action="store_true",
                   help="also Fig. 1b at rtol 1e-13, atol 1e-16 (the tail without the atol limit)")
    args = p.parse_args()
    law = Law(Underwater, [10.0] * 6, 0.1, [1, 2])
    print(f"Fig. 1 (underwater vehicle, continuous, gamma 10, eps 0.1, kappa (1, 2)), "
          f"DOP853 rtol {args.rtol:g}, atol {args.atol:g}")
    t, xs = simulate(law, X0, 10.0, drift_1b, t_eval=TIMES, rtol=args.rtol, atol=args.atol)
    assert np.all(np.abs(xs[:, 4]) < math.pi / 2), "left the domain |x5| < pi/2"
    norms = np.linalg.norm(xs, axis=1)
    report_1b("FIG_1B_SCIPY", t, norms)
    t, xs = simulate(law, X0, 10.0, drift_1a, t_eval=[10.0], rtol=args.rtol, atol=args.atol)
    assert np.all(np.abs(xs[:, 4]) < math.pi / 2), "left the domain |x5| < pi/2"
    e = np.linalg.norm(xs[-1])
    print(f"FIG_1A_SCIPY_FINAL: {e:.6f}  (full digits: {e:.10f})")
    if args.converged:
        t, xs = simulate(law, X0, 10.0, drift_1b, t_eval=TIMES, rtol=1e-13, atol=1e-16)
        report_1b("Fig. 1b at rtol 1e-13, atol 1e-16", t, np.linalg.norm(xs, axis=1))


if __name__ == "__main__":
    main()
