#!/usr/bin/env python3
"""SciPy reference for tests/it/column_gains.rs (and README's Fig. 2 table): the car of the
paper's Fig. 2 with gains per frame column.

Front-wheel car, frame (drive, steer, [drive, steer], [[drive, steer], drive]), eps = 0.5,
kappa = 7 for the pair and (kappa1, kappa2) = (3, 1) (the paper's, kappa4 < 0) or (1, 4) for
the triple, continuous feedback u = h(t, x(t)), x0 = (5, 3, -pi/2, pi/4), the paper's control
errors n1 = 2 cos(10 pi t), n2 = sin(20 pi t) as the drift g = f1 n1 + f2 n2, 10 s; DOP853 at
rtol 1e-9, atol 1e-12. Prints the mean and the max of |x| over the records t = 0.002 k in
[5, 10] (the test records every 0.002 s and averages the records with t >= 5).

Command (from the repository root, numpy and scipy installed):
    python3 bench/reference/column_gains.py [--rtol 1e-9] [--atol 1e-12]
"""

import argparse
import math

import numpy as np

from systems import FrontWheelCar, Law, simulate

X0 = [5.0, 3.0, -math.pi / 2, math.pi / 4]

# (label, gains per column, triple frequencies, test function in tests/it/column_gains.rs)
CASES = [
    ("published (7; 3, 1)", [15.0, 15.0, 15.0 / 7.0, 15.0 / 4.0], (3, 1),
     "the_printed_car_law_is_the_general_law_with_bracket_gains_15_over_7_and_15_over_4"),
    ("valid (7; 1, 4), gains 15, 15, 15/7, 3", [15.0, 15.0, 15.0 / 7.0, 3.0], (1, 4),
     "valid_frequencies_with_bracket_gains_below_2_over_eps"),
    ("valid (7; 1, 4), gains 15, 15, 2, 2", [15.0, 15.0, 2.0, 2.0], (1, 4),
     "valid_frequencies_with_bracket_gains_below_2_over_eps"),
    ("scalar 15, (7; 3, 1)", [15.0] * 4, (3, 1),
     "a_scalar_gain_overshoots_on_the_bracket_columns_and_says_so"),
    ("scalar 15, (7; 1, 4)", [15.0] * 4, (1, 4),
     "a_scalar_gain_overshoots_on_the_bracket_columns_and_says_so"),
]


def car_drift(t, x):
    return FrontWheelCar.fields(x) @ np.array([2.0 * math.cos(10 * math.pi * t),
                                               math.sin(20 * math.pi * t)])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--rtol", type=float, default=1e-9)
    p.add_argument("--atol", type=float, default=1e-12)
    args = p.parse_args()
    print(f"Fig. 2 (car, continuous, eps 0.5, the paper's disturbances and x0), "
          f"DOP853 rtol {args.rtol:g}, atol {args.atol:g}; |x| over t in [5, 10]")
    records = np.arange(5001) * 0.002
    for label, gains, triple, test in CASES:
        law = Law(FrontWheelCar, gains, 0.5, [7, triple])
        t, xs = simulate(law, X0, 10.0, car_drift, t_eval=records, rtol=args.rtol,
                         atol=args.atol)
        e = np.linalg.norm(xs[t >= 5.0 - 1e-9], axis=1)
        print(f"{label:42s} mean {e.mean():.3f}  max {e.max():.3f}  "
              f"(|x(10)| = {np.linalg.norm(xs[-1]):.4f}; {test})")


if __name__ == "__main__":
    main()
