/* Times a(x) = F(x)^{-1} (x* - x) (target 0, gain 1) and F(x) of one generated system:
 * CasADi's generated C (casadi_a, casadi_F) against liestab's generated Rust through its C
 * entry points (liestab_a: Controller::coefficients, with its checks; liestab_a_general: the
 * same through the runtime's block LU of the evaluated frame; liestab_frame), in the
 * same loop over 1024 varying states, consuming every result. First compares the two on every
 * state. Prints one JSON object: per function and side the least, over ROUNDS alternating
 * rounds, of the median of REPS repetitions, in nanoseconds per evaluation.
 * Built by bench/scaling/run.py with -DNSTATES=n -DSCALE=s (states uniform in [-s, s]^n).
 * Also prints the time of liestab_new (Controller::builder(..).build(), whose frequency rule
 * checks grow steeply with the number of bracket columns).
 * `harness count WHICH ITERS` (WHICH one of c_a, l_a, l_g, c_f, l_f) only runs that function ITERS
 * times, for counting its instructions under callgrind. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "casadi_sys.h"

void *liestab_new(void);
int liestab_a(const void *controller, const double *x, double *out);
int liestab_a_general(const void *controller, const double *x, double *out);
void liestab_frame(const double *x, double *out);

#define STATES 1024
#define REPS 11
#ifndef ROUNDS
#define ROUNDS 3
#endif
#define NN (NSTATES * NSTATES)

static double states[STATES][NSTATES];
static volatile double sink;
static const void *ctrl;

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double d = *(const double *)a - *(const double *)b;
    return (d > 0) - (d < 0);
}

static casadi_int iw_a[casadi_a_SZ_IW > 0 ? casadi_a_SZ_IW : 1];
static casadi_real w_a[casadi_a_SZ_W > 0 ? casadi_a_SZ_W : 1];
static casadi_int iw_f[casadi_F_SZ_IW > 0 ? casadi_F_SZ_IW : 1];
static casadi_real w_f[casadi_F_SZ_W > 0 ? casadi_F_SZ_W : 1];

static void c_a(const double *x, double *out) {
    const casadi_real *arg[1] = {x};
    casadi_real *res[1] = {out};
    casadi_a(arg, res, iw_a, w_a, 0);
}
static void c_f(const double *x, double *out) {
    const casadi_real *arg[1] = {x};
    casadi_real *res[1] = {out};
    casadi_F(arg, res, iw_f, w_f, 0);
}
static void l_a(const double *x, double *out) { liestab_a(ctrl, x, out); }
static void l_g(const double *x, double *out) { liestab_a_general(ctrl, x, out); }
static void l_f(const double *x, double *out) { liestab_frame(x, out); }

/* Median ns per call of f over REPS repetitions of iters calls each. */
static double bench(void (*f)(const double *, double *), int width, long iters) {
    static double out[NN];
    double acc = 0.0, t[REPS];
    for (int r = 0; r < REPS; r++) {
        double start = now();
        for (long i = 0; i < iters; i++) {
            f(states[i & (STATES - 1)], out);
            acc += out[(i * 7) % width] + out[width - 1];
        }
        t[r] = (now() - start) / iters * 1e9;
    }
    sink = acc;
    qsort(t, REPS, sizeof(double), cmp);
    return t[REPS / 2];
}

/* Calls per repetition so that one takes about 10 ms. */
static long calibrate(void (*f)(const double *, double *), int width) {
    double ns = bench(f, width, 2000);
    long iters = (long)(1e7 / (ns > 1.0 ? ns : 1.0));
    return iters < 2000 ? 2000 : iters;
}

static double max_diff(void (*f)(const double *, double *), void (*g)(const double *, double *),
                       int width, double *rel) {
    static double a[NN], b[NN];
    double d = 0.0, r = 0.0;
    for (int i = 0; i < STATES; i++) {
        f(states[i], a);
        g(states[i], b);
        for (int k = 0; k < width; k++) {
            double e = fabs(a[k] - b[k]);
            d = fmax(d, e);
            r = fmax(r, e / fmax(1.0, fabs(a[k])));
        }
    }
    *rel = r;
    return d;
}

/* Runs one function `iters` times (for callgrind); 0, or 2 for an unknown name. */
static int count(const char *which, long iters) {
    const char *names[5] = {"c_a", "l_a", "l_g", "c_f", "l_f"};
    void (*fs[5])(const double *, double *) = {c_a, l_a, l_g, c_f, l_f};
    int widths[5] = {NSTATES, NSTATES, NSTATES, NN, NN};
    for (int k = 0; k < 5; k++)
        if (strcmp(which, names[k]) == 0) {
            static double out[NN];
            double acc = 0.0;
            for (long i = 0; i < iters; i++) {
                fs[k](states[i & (STATES - 1)], out);
                acc += out[widths[k] - 1];
            }
            sink = acc;
            return 0;
        }
    return 2;
}

int main(int argc, char **argv) {
    uint64_t s = 0x2545F4914F6CDD1DULL;
    for (int i = 0; i < STATES; i++)
        for (int k = 0; k < NSTATES; k++) {
            s ^= s << 13; s ^= s >> 7; s ^= s << 17;
            states[i][k] = SCALE * (2.0 * ((s >> 11) * (1.0 / 9007199254740992.0)) - 1.0);
        }
    double built = now();
    ctrl = liestab_new();
    double build_ms = (now() - built) * 1e3;
    if (!ctrl) {
        printf("{\"error\": \"liestab's controller did not build\"}\n");
        return 1;
    }
    if (argc == 4 && strcmp(argv[1], "count") == 0) return count(argv[2], atol(argv[3]));
    int refused = 0;
    double out[NSTATES];
    for (int i = 0; i < STATES; i++) refused += liestab_a(ctrl, states[i], out) != 0;
    double rel_a, rel_f, rel_g;
    double diff_a = max_diff(c_a, l_a, NSTATES, &rel_a);
    double diff_g = max_diff(c_a, l_g, NSTATES, &rel_g);
    double diff_f = max_diff(c_f, l_f, NN, &rel_f);
    long it_ca = calibrate(c_a, NSTATES), it_la = calibrate(l_a, NSTATES);
    long it_lg = calibrate(l_g, NSTATES);
    long it_cf = calibrate(c_f, NN), it_lf = calibrate(l_f, NN);
    double ca = INFINITY, la = INFINITY, lg = INFINITY, cf = INFINITY, lf = INFINITY;
    for (int r = 0; r < ROUNDS; r++) {
        ca = fmin(ca, bench(c_a, NSTATES, it_ca));
        la = fmin(la, bench(l_a, NSTATES, it_la));
        lg = fmin(lg, bench(l_g, NSTATES, it_lg));
        cf = fmin(cf, bench(c_f, NN, it_cf));
        lf = fmin(lf, bench(l_f, NN, it_lf));
    }
    printf("{\"casadi_a_ns\": %.3f, \"liestab_a_ns\": %.3f, \"liestab_a_general_ns\": %.3f, "
           "\"casadi_F_ns\": %.3f, \"liestab_F_ns\": %.3f, \"max_abs_diff_a\": %.3e, "
           "\"max_rel_diff_a\": %.3e, \"max_abs_diff_a_general\": %.3e, "
           "\"max_rel_diff_a_general\": %.3e, \"max_abs_diff_F\": %.3e, "
           "\"max_rel_diff_F\": %.3e, \"refused\": %d, \"controller_build_ms\": %.3f}\n",
           ca, la, lg, cf, lf, diff_a, rel_a, diff_g, rel_g, diff_f, rel_f, refused, build_ms);
    return 0;
}
