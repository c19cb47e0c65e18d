/* Fig. 1a's closed-loop right-hand side written by hand from the closed forms of
 * docs/paper-notes.md: the underwater vehicle's fields, F(x)^{-1} by its two 3 x 3 blocks
 * (the position block is the rotation [X, Z, -Y] of the body axes, so its inverse is the
 * transpose; the Euler-rate block inverts to a1 = b4 - s5 b6, a2 = c4 b5 + s4 c5 b6,
 * a3 = -s4 b5 + c4 c5 b6 without a division), the oscillators of equation (4) with one
 * sincos and the double angle, and the drift (0, 2, 5 sin t, 0, 0, 0). No checks, no
 * condition estimate: the lower bound of what the law costs in C.
 *
 * gamma 10, eps 0.1, kappa (1, 2) for the columns [f1, f3] and [f1, f4], target 0. */
#ifndef HAND_AUV_H
#define HAND_AUV_H

#include <math.h>

static inline void hand_auv_rhs(double t, const double *x, double *xdot) {
    const double gamma = 10.0, eps = 0.1;
    const double pi = 3.14159265358979323846;
    double s4, c4, s5, c5, s6, c6;
    sincos(x[3], &s4, &c4);
    sincos(x[4], &s5, &c5);
    sincos(x[5], &s6, &c6);
    const double r5 = 1.0 / c5, t5 = s5 * r5;
    const double b0 = -x[0], b1 = -x[1], b2 = -x[2], b3 = -x[3], b4 = -x[4], b5 = -x[5];
    /* Position block: a = R^T b with R = [X, Z, -Y]. */
    const double a0 = gamma * (c5 * c6 * b0 + c5 * s6 * b1 - s5 * b2);
    const double a4 = gamma * ((s4 * s6 + s5 * c4 * c6) * b0 + (s5 * s6 * c4 - s4 * c6) * b1
                               + c4 * c5 * b2);
    const double a5 = gamma * ((c4 * s6 - s4 * s5 * c6) * b0 - (s4 * s5 * s6 + c4 * c6) * b1
                               - s4 * c5 * b2);
    /* Euler-rate block. */
    const double a1 = gamma * (b3 - s5 * b5);
    const double a2 = gamma * (c4 * b4 + s4 * c5 * b5);
    const double a3 = gamma * (c4 * c5 * b5 - s4 * b4);
    /* Oscillators: kappa 1 and 2 of the base angle 2 pi t / eps. */
    double s, c;
    sincos(2.0 * pi / eps * t, &s, &c);
    const double s2 = (s + s) * c, c2 = c * c - s * s;
    const double amp4 = 2.0 * sqrt(pi * 1.0 / eps * fabs(a4));
    const double amp5 = 2.0 * sqrt(pi * 2.0 / eps * fabs(a5));
    const double u0 = a0 + amp4 * copysign(1.0, a4) * c + amp5 * copysign(1.0, a5) * c2;
    const double u1 = a1;
    const double u2 = a2 + amp4 * s;
    const double u3 = a3 + amp5 * s2;
    /* xdot = g + f1 u1 + f2 u2 + f3 u3 + f4 u4. */
    const double p = s4 * u2 + c4 * u3;
    xdot[0] = c5 * c6 * u0;
    xdot[1] = 2.0 + c5 * s6 * u0;
    xdot[2] = 5.0 * sin(t) - s5 * u0;
    xdot[3] = u1 + t5 * p;
    xdot[4] = c4 * u2 - s4 * u3;
    xdot[5] = r5 * p;
}

#endif
