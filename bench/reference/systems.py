#!/usr/bin/env python3
"""The systems, frames and control law of liestab, written out independently in NumPy.

Nothing here calls liestab: the vector fields, the Lie brackets of the frames (in closed form,
checked below against brackets of finite-difference Jacobians), the coefficients
`a(x) = -Gamma F(x)^{-1} (x - x*)` and the oscillating inputs of the paper's equations (3) to
(5), with the corrections of docs/paper-notes.md:

- a field column `f_i`:                    `u_i += a`;
- a pair column `[f_j1, f_j2]`, `w = 2 pi kappa / eps`:
  `u_j1 += 2 sqrt(pi kappa |a| / eps) sign(a) cos(w t)`,
  `u_j2 += 2 sqrt(pi kappa |a| / eps) sin(w t)`;
- a triple column `[[f_l1, f_l2], f_l3]`, `w_i = 2 pi kappa_i / eps`, `kappa3 = kappa1 + kappa2`,
  `kappa4 = kappa2 - kappa1`, `c = 2 cbrt(2 pi^2 kappa3 kappa4 a / eps^2)` (signed cube root):
  `u_l1 += c cos(w1 t)`, `u_l2 += c sin(w2 t)`, `u_l3 += c cos(w1 t) sin(w2 t)`.

Continuous feedback is `u = h(t, x(t))` (`a` evaluated at the current state); sampled feedback
(the theorem's pi_eps-solutions) samples the state at `t_j = j eps` and holds `a(x(t_j))` over
`[t_j, t_j + eps]`, integrated period by period. The integrator is SciPy's `solve_ivp` with
`method="DOP853"`.

Run `python3 bench/reference/systems.py` for the self-checks (brackets against finite
differences, the closed-form determinants, and the one-period displacement `eps F(x0) a`).
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

PI = math.pi


# --- systems ---------------------------------------------------------------------------------
#
# A system is: n, m, fields(x) -> (n, m) array whose columns are f_1..f_m, frame(x) -> (n, n)
# array, and the description of the frame's columns: ("field", i), ("pair", j1, j2) or
# ("triple", l1, l2, l3), input indices from 0.


class Underwater:
    """The paper's underwater vehicle (section 4.1), frame (f1, f2, f3, f4, [f1,f3], [f1,f4])."""

    n, m = 6, 4
    columns = [("field", 0), ("field", 1), ("field", 2), ("field", 3),
               ("pair", 0, 2), ("pair", 0, 3)]

    @staticmethod
    def fields(x):
        s4, c4, s5, c5, s6, c6 = (np.sin(x[3]), np.cos(x[3]), np.sin(x[4]), np.cos(x[4]),
                                  np.sin(x[5]), np.cos(x[5]))
        g = np.zeros((6, 4))
        g[:, 0] = [c5 * c6, c5 * s6, -s5, 0, 0, 0]
        g[:, 1] = [0, 0, 0, 1, 0, 0]
        g[:, 2] = [0, 0, 0, s4 * s5 / c5, c4, s4 / c5]
        g[:, 3] = [0, 0, 0, c4 * s5 / c5, -s4, c4 / c5]
        return g

    @staticmethod
    def brackets(x):
        s4, c4, s5, c5, s6, c6 = (np.sin(x[3]), np.cos(x[3]), np.sin(x[4]), np.cos(x[4]),
                                  np.sin(x[5]), np.cos(x[5]))
        b13 = [s4 * s6 + s5 * c4 * c6, -s4 * c6 + s5 * s6 * c4, c4 * c5, 0, 0, 0]
        b14 = [c4 * s6 - s4 * s5 * c6, -s4 * s5 * s6 - c4 * c6, -s4 * c5, 0, 0, 0]
        return [np.array(b13), np.array(b14)]

    @classmethod
    def frame(cls, x):
        return np.column_stack([cls.fields(x)] + cls.brackets(x))


class FrontWheelCar:
    """The paper's car (section 4.2): state (x, y, theta, phi), fields drive and steer,
    frame (drive, steer, [drive, steer], [[drive, steer], drive])."""

    n, m = 4, 2
    columns = [("field", 0), ("field", 1), ("pair", 0, 1), ("triple", 0, 1, 0)]

    @staticmethod
    def fields(x):
        th, ph = x[2], x[3]
        g = np.zeros((4, 2))
        g[:, 0] = [np.cos(th) * np.cos(ph), np.sin(th) * np.cos(ph), np.sin(ph), 0]
        g[:, 1] = [0, 0, 0, 1]
        return g

    @staticmethod
    def brackets(x):
        th, ph = x[2], x[3]
        b12 = [np.sin(ph) * np.cos(th), np.sin(th) * np.sin(ph), -np.cos(ph), 0]
        b121 = [np.sin(th), -np.cos(th), 0, 0]
        return [np.array(b12), np.array(b121)]

    @classmethod
    def frame(cls, x):
        return np.column_stack([cls.fields(x)] + cls.brackets(x))


class RollingPenny:
    """A disc rolling upright: state (x, y, theta, phi), fields roll = (r cos phi, r sin phi,
    1, 0) and steer = e4, frame (roll, steer, [roll, steer], [[roll, steer], steer])."""

    n, m = 4, 2
    columns = [("field", 0), ("field", 1), ("pair", 0, 1), ("triple", 0, 1, 1)]

    def __init__(self, r=0.5):
        self.r = r

    def fields(self, x):
        ph = x[3]
        g = np.zeros((4, 2))
        g[:, 0] = [self.r * np.cos(ph), self.r * np.sin(ph), 1, 0]
        g[:, 1] = [0, 0, 0, 1]
        return g

    def brackets(self, x):
        ph = x[3]
        b12 = [self.r * np.sin(ph), -self.r * np.cos(ph), 0, 0]
        b122 = [-self.r * np.cos(ph), -self.r * np.sin(ph), 0, 0]
        return [np.array(b12), np.array(b122)]

    def frame(self, x):
        return np.column_stack([self.fields(x)] + self.brackets(x))


# --- the control law -------------------------------------------------------------------------


class Law:
    """The oscillating feedback for `system` with gains per column `gains` (a scalar gamma
    is `[gamma] * n`), period `eps` and one frequency entry per bracket column, in frame
    order: `kappa` for a pair, `(kappa1, kappa2)` for a triple."""

    def __init__(self, system, gains, eps, frequencies, target=None):
        self.sys = system
        self.gains = np.asarray(gains, dtype=float)
        self.eps = float(eps)
        self.target = np.zeros(system.n) if target is None else np.asarray(target, dtype=float)
        brackets = [c for c in system.columns if c[0] != "field"]
        assert len(frequencies) == len(brackets), "one frequency entry per bracket column"
        self.freq = []
        it = iter(frequencies)
        for c in system.columns:
            self.freq.append(None if c[0] == "field" else next(it))

    def coefficients(self, x):
        """`a(x) = -Gamma F(x)^{-1} (x - x*)`."""
        return -self.gains * np.linalg.solve(self.sys.frame(x), x - self.target)

    def inputs(self, t, a):
        """`u = h(t, a)` for frozen coefficients `a`."""
        eps = self.eps
        u = np.zeros(self.sys.m)
        for j, col in enumerate(self.sys.columns):
            aj = a[j]
            if col[0] == "field":
                u[col[1]] += aj
            elif col[0] == "pair":
                kappa = self.freq[j]
                w = 2 * PI * kappa / eps
                amp = 2 * math.sqrt(PI * kappa * abs(aj) / eps)
                u[col[1]] += amp * np.sign(aj) * math.cos(w * t)
                u[col[2]] += amp * math.sin(w * t)
            else:
                k1, k2 = self.freq[j]
                k3, k4 = k1 + k2, k2 - k1
                w1, w2 = 2 * PI * k1 / eps, 2 * PI * k2 / eps
                c = 2 * np.cbrt(2 * PI**2 * k3 * k4 * aj / eps**2)
                cw1, sw2 = math.cos(w1 * t), math.sin(w2 * t)
                u[col[1]] += c * cw1
                u[col[2]] += c * sw2
                u[col[3]] += c * cw1 * sw2
        return u


def no_drift(t, x):
    return np.zeros_like(x)


def simulate(law, x0, t_end, drift=no_drift, feedback="continuous", t_eval=None, rtol=1e-10,
             atol=1e-12):
    """The closed loop `xdot = g(t, x) + G(x) h(t, .)` with DOP853. Returns `(times, states)`
    at `t_eval` (states as rows). Continuous feedback integrates `[0, t_end]` in one call;
    sampled feedback integrates each period `[j eps, (j + 1) eps]` with `a(x(j eps))` held."""
    x0 = np.asarray(x0, dtype=float)
    t_eval = np.asarray(t_eval if t_eval is not None else [0.0, t_end], dtype=float)
    if feedback == "continuous":

        def rhs(t, x):
            return drift(t, x) + law.sys.fields(x) @ law.inputs(t, law.coefficients(x))

        sol = solve_ivp(rhs, (0.0, t_end), x0, method="DOP853", t_eval=t_eval, rtol=rtol,
                        atol=atol)
        if sol.status != 0:
            raise RuntimeError(sol.message)
        return sol.t, sol.y.T
    if feedback != "sampled":
        raise ValueError(feedback)
    periods = int(round(t_end / law.eps))
    assert abs(periods * law.eps - t_end) < 1e-9, "t_end must be a whole number of periods"
    out = np.full((len(t_eval), law.sys.n), np.nan)
    x = x0
    for j in range(periods):
        t0, t1 = j * law.eps, (j + 1) * law.eps
        a = law.coefficients(x)

        def rhs(t, y, a=a):
            return drift(t, y) + law.sys.fields(y) @ law.inputs(t, a)

        inside = (t_eval >= t0 - 1e-12) & (t_eval <= t1 + 1e-12) & np.isnan(out[:, 0])
        sol = solve_ivp(rhs, (t0, t1), x, method="DOP853", rtol=rtol, atol=atol,
                        dense_output=True)
        if sol.status != 0:
            raise RuntimeError(sol.message)
        if inside.any():
            out[inside] = sol.sol(np.clip(t_eval[inside], t0, t1)).T
        x = sol.y[:, -1]
    return t_eval, out


# --- self-checks -----------------------------------------------------------------------------


def _jac(f, x, h=1e-4):
    n = len(x)
    cols = []
    for k in range(n):
        e = np.zeros(n)
        e[k] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.column_stack(cols)


def _bracket(f, g, x):
    """`[f, g](x) = Dg(x) f(x) - Df(x) g(x)`, by central differences."""
    return _jac(g, x) @ f(x) - _jac(f, x) @ g(x)


def check_brackets(system, x):
    """Largest difference between the closed-form bracket columns and finite differences."""
    field = [lambda y, i=i: system.fields(y)[:, i] for i in range(system.m)]
    closed = system.brackets(x)
    worst = 0.0
    k = 0
    for col in system.columns:
        if col[0] == "pair":
            fd = _bracket(field[col[1]], field[col[2]], x)
        elif col[0] == "triple":
            inner = lambda y, c=col: _bracket(field[c[1]], field[c[2]], y)
            fd = _bracket(inner, field[col[3]], x)
        else:
            continue
        worst = max(worst, np.max(np.abs(fd - closed[k])))
        k += 1
    return worst


def one_period_error(system, x0, a, eps, frequencies):
    """`|x(eps) - x0 - eps F(x0) a| / eps` for frozen `a`, no drift (the law's defining
    property; error about eps^(1/2) for pairs and (eps |a|)^(1/3) for triples)."""
    law = Law(system, np.ones(system.n), eps, frequencies)
    a = np.asarray(a, dtype=float)

    def rhs(t, y):
        return system.fields(y) @ law.inputs(t, a)

    sol = solve_ivp(rhs, (0.0, eps), x0, method="DOP853", rtol=1e-12, atol=1e-14)
    return np.linalg.norm(sol.y[:, -1] - x0 - eps * system.frame(x0) @ a) / eps


def main():
    rng = np.random.default_rng(1)
    ok = True
    for name, system in [("underwater vehicle", Underwater), ("front-wheel car", FrontWheelCar),
                         ("rolling penny r = 0.5", RollingPenny(0.5))]:
        x = rng.uniform(-1, 1, system.n)
        err = check_brackets(system, x)
        print(f"{name}: closed-form brackets vs finite differences: {err:.1e}")
        ok &= err < 1e-6
    x = rng.uniform(-1, 1, 6)
    d = np.linalg.det(Underwater.frame(x))
    print(f"underwater det F = {d:.12f}, 1 / cos x5 = {1 / math.cos(x[4]):.12f}")
    ok &= abs(d - 1 / math.cos(x[4])) < 1e-10
    d = np.linalg.det(FrontWheelCar.frame(rng.uniform(-1, 1, 4)))
    print(f"car det F = {d:.12f} (closed form -1)")
    ok &= abs(d + 1) < 1e-10
    print("one-period displacement |x(eps) - x0 - eps F(x0) a| / eps:")
    cases = [
        ("car, only a[[f1,f2],f1] = 1, kappa (7; 1, 4)", FrontWheelCar, [0, 0, 0, 1], [7, (1, 4)]),
        ("car, a = (0.3, -0.2, 0.5, -0.4), kappa (7; 1, 4)", FrontWheelCar,
         [0.3, -0.2, 0.5, -0.4], [7, (1, 4)]),
        ("penny, a = (0.3, -0.2, 0.5, -0.4), kappa (1; 2, 5)", RollingPenny(0.5),
         [0.3, -0.2, 0.5, -0.4], [1, (2, 5)]),
        ("vehicle, a = (0.1, -0.2, 0.3, 0.2, -0.5, 0.4), kappa (1, 2)", Underwater,
         [0.1, -0.2, 0.3, 0.2, -0.5, 0.4], [1, 2]),
    ]
    for label, system, a, freq in cases:
        x0 = rng.uniform(-0.5, 0.5, system.n)
        errs = [one_period_error(system, x0, a, eps, freq) for eps in (1e-2, 1e-3, 1e-4)]
        print(f"  {label}: " + ", ".join(f"{e:.3f}" for e in errs) + " at eps = 1e-2, 1e-3, 1e-4")
        ok &= errs[2] < errs[0] and errs[2] < 0.1
    print("all checks passed" if ok else "A CHECK FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
