"""One-period displacements of degree-4 constructions (issue 21), on the free nilpotent system
of rank 2 and step 4, where each of the eight Hall brackets is a coordinate direction at x = 0.

    python3 bench/reference/degree4.py

Fields (x in R^8): f1 = e1, f2 = e2 + x1 e3 + x1^2/2 e4 + x1 x2 e5 + x1^3/6 e6 + x1^2 x2/2 e7
+ x1 x2^2/2 e8. At x = 0 the frame (f1, f2, [f1,f2], [[f1,f2],f1], [[f1,f2],f2],
[[[f1,f2],f1],f1], [[[f1,f2],f1],f2], [[[f1,f2],f2],f2]) is diag(1, 1, 1, -1, -1, 1, 1, 1)
(checked by SymPy in `check_realization`), every bracket of degree 5 vanishes, and the three
degree-4 brackets are constant, so a one-period flow from 0 whose lower-degree content cancels
lands exactly on its degree-4 part. Bracket convention [f, g] = Dg f - Df g.

Constructions (omega = 2 pi / eps, alpha the column's coefficient, s = sign(alpha)), each of
which moves the state by exactly eps * alpha * (its bracket) per period:
  [[[a,b],a],a]: u_a += 2 T cos(k w t), u_b -= 6 s T sin(3 k w t), T = (k w)^(3/4) |alpha|^(1/4)
                 (arXiv:2403.03341, written there for [f1,[f1,[f1,f2]]], which is the same bracket)
  [[[a,b],b],b]: u_b += 2 T cos(k w t), u_a += 6 s T sin(3 k w t)   (the above with a, b swapped)
  [[[a,b],a],b] (= [[[a,b],b],a] by Jacobi): u_a += A cos(p w t), u_b += A cos(q1 w t)
                 + s A sin(q2 w t) with q1 + q2 = 2 p and A = (8 p q1 q2 w^3 |alpha|)^(1/4);
                 in general the displacement is eps A^2 B C / (8 p q1 q2 w^3) for amplitudes
                 A (u_a), B (cos), C (sin). It needs no other resonance of order <= 4 among
                 (p; q1, q2): (3; 1, 5) fails (3 = 1 + 1 + 1 puts a term on [[[a,b],b],b]).
Nothing here checks the frequencies of several columns together: that is the rule to derive.
"""

import numpy as np
from scipy.integrate import solve_ivp

NAMES = ["f1", "f2", "[f1,f2]", "[[f1,f2],f1]", "[[f1,f2],f2]", "[[[f1,f2],f1],f1]",
         "[[[f1,f2],f1],f2]", "[[[f1,f2],f2],f2]"]
# Frame at 0 is diag(SIGN): coordinate k of a displacement d is SIGN[k] * d[k] in the frame.
SIGN = np.array([1, 1, 1, -1, -1, 1, 1, 1.0])
RTOL, ATOL = 1e-13, 1e-15


def check_realization():
    import sympy as sp
    x = sp.symbols("x1:9")
    X = sp.Matrix(x)

    def br(f, g):
        return g.jacobian(X) * f - f.jacobian(X) * g

    f1 = sp.Matrix([1, 0, 0, 0, 0, 0, 0, 0])
    x1, x2 = x[0], x[1]
    f2 = sp.Matrix([0, 1, x1, x1**2 / 2, x1 * x2, x1**3 / 6, x1**2 * x2 / 2, x1 * x2**2 / 2])
    f12 = br(f1, f2)
    f121, f122 = br(f12, f1), br(f12, f2)
    top = [br(f121, f1), br(f121, f2), br(f122, f2)]
    cols = [f1, f2, f12, f121, f122] + top
    at0 = sp.Matrix.hstack(*cols).subs({v: 0 for v in x})
    assert at0 == sp.diag(*SIGN.astype(int).tolist()), at0
    assert all(sp.simplify(br(c, f)) == sp.zeros(8, 1) for c in top for f in (f1, f2))
    assert sp.simplify(br(f122, f1) - top[1]) == sp.zeros(8, 1)  # Jacobi: [[[a,b],b],a]
    print("realization: frame at 0 = diag(1, 1, 1, -1, -1, 1, 1, 1), degree 5 vanishes")


def displacement(u, eps):
    def rhs(t, x):
        x1, x2 = x[0], x[1]
        a, b = u(t)
        f2 = np.array([0, 1, x1, x1**2 / 2, x1 * x2, x1**3 / 6, x1**2 * x2 / 2, x1 * x2**2 / 2])
        return np.array([a, 0, 0, 0, 0, 0, 0, 0.0]) + f2 * b

    s = solve_ivp(rhs, (0, eps), np.zeros(8), method="DOP853", rtol=RTOL, atol=ATOL)
    return s.y[:, -1] * SIGN / eps


def main():
    check_realization()
    print(f"DOP853 rtol {RTOL}, atol {ATOL}; frame coefficients of x(eps) / eps:")
    worst = 0.0
    for eps in (0.1, 0.01):
        w = 2 * np.pi / eps
        for alpha in (0.7, -0.3):
            s = np.sign(alpha)
            for k in (1, 2):
                T = (k * w) ** 0.75 * abs(alpha) ** 0.25
                cases = {
                    5: lambda t: (2 * T * np.cos(k * w * t), -6 * s * T * np.sin(3 * k * w * t)),
                    7: lambda t: (6 * s * T * np.sin(3 * k * w * t), 2 * T * np.cos(k * w * t)),
                }
                for col, u in cases.items():
                    d = displacement(u, eps)
                    want = np.zeros(8)
                    want[col] = alpha
                    worst = max(worst, np.abs(d - want).max())
                    print(f"  eps {eps:<5} k {k} alpha {alpha:+.1f} {NAMES[col]:>18}: "
                          f"{d[col]:+.12f}, others {np.abs(np.delete(d, col)).max():.1e}")
            for p, q1, q2 in ((4, 1, 7), (6, 5, 7), (5, 3, 7)):
                A = (8 * p * q1 * q2 * w**3 * abs(alpha)) ** 0.25
                u = lambda t: (A * np.cos(p * w * t), A * np.cos(q1 * w * t) + s * A * np.sin(q2 * w * t))
                d = displacement(u, eps)
                want = np.zeros(8)
                want[6] = alpha
                worst = max(worst, np.abs(d - want).max())
                print(f"  eps {eps:<5} ({p}; {q1}, {q2}) alpha {alpha:+.1f} {NAMES[6]:>18}: "
                      f"{d[6]:+.12f}, others {np.abs(np.delete(d, 6)).max():.1e}")
    print(f"largest deviation from eps * alpha * bracket, divided by eps: {worst:.1e}")


if __name__ == "__main__":
    main()
