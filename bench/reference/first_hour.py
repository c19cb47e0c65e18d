#!/usr/bin/env python3
"""SciPy reference for tests/it/first_hour.rs: the rolling penny under continuous feedback.

Rolling penny r = 0.5, frame (roll, steer, [roll, steer], [[roll, steer], steer]), liestab's
defaults (gamma = 1, eps = 0.1, automatic frequencies kappa = 1 for the pair and
(kappa1, kappa2) = (2, 5) for the triple), x0 = (0.5, -0.5, 0.5, 0.5), no drift.

- continuous feedback u = h(t, x(t)), DOP853 at rtol 1e-10, atol 1e-12: |x(5)| and |x(10)|
  (tests/it/first_hour.rs, continuous_feedback_has_no_guarantee), and |x(20)| (docs/paper-notes.md);
- for contrast, sampled feedback (a(x(j eps)) held over each period, integrated period by
  period, same tolerances): |x(20)| (the_penny_converges_with_default_settings asserts < 1e-8).

Command (from the repository root, numpy and scipy installed):
    python3 bench/reference/first_hour.py [--rtol 1e-10] [--atol 1e-12] [--no-sampled]
"""

import argparse

import numpy as np

from systems import Law, RollingPenny, simulate

X0 = [0.5, -0.5, 0.5, 0.5]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--rtol", type=float, default=1e-10)
    p.add_argument("--atol", type=float, default=1e-12)
    p.add_argument("--no-sampled", action="store_true", help="skip the sampled run")
    args = p.parse_args()
    law = Law(RollingPenny(0.5), [1.0] * 4, 0.1, [1, (2, 5)])
    print(f"rolling penny r = 0.5, gamma 1, eps 0.1, kappa (1; 2, 5), x0 = {tuple(X0)}, "
          f"DOP853 rtol {args.rtol:g}, atol {args.atol:g}")
    times = [5.0, 10.0, 20.0]
    t, xs = simulate(law, X0, 20.0, t_eval=times, rtol=args.rtol, atol=args.atol)
    e = np.linalg.norm(xs, axis=1)
    print("continuous: " + ", ".join(f"|x({ti:g})| = {ei:.1f}" for ti, ei in zip(t, e))
          + "  (" + ", ".join(f"{ei:.4f}" for ei in e) + ")")
    if not args.no_sampled:
        t, xs = simulate(law, X0, 20.0, feedback="sampled", t_eval=[20.0], rtol=args.rtol,
                         atol=args.atol)
        print(f"sampled: |x(20)| = {np.linalg.norm(xs[-1]):.2e}")


if __name__ == "__main__":
    main()
