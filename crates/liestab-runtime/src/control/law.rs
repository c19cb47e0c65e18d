//! The oscillating inputs of equations (3) to (5): the base angle reduced modulo the period,
//! each bracket column's terms (degrees 2 to 4), and the inputs for frozen coefficients. Each
//! column's terms are its amplitude (from the coefficient alone) times its oscillation (from
//! the time alone), so that held coefficients take their roots once per period.

use nalgebra::SVector;

use super::controller::Controller;
use super::phase::{fraction, harmonic};
use crate::math::{cbrt, sin_cos_turns, sqrt};
use crate::real::Real;
use crate::system::{ControlAffine, MAX_STATES};

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// `(sin, cos)` of the base angle `2 pi t / eps`, reduced modulo the period first (to an
    /// angle in `[-pi, pi]`): every oscillation is a harmonic of it.
    #[inline]
    pub(crate) fn base_angle(&self, t: T) -> (T, T) {
        // The remainder t - n eps is exact while n eps_hi is (Cody-Waite); the quotient's
        // fraction alone would lose the phase's low bits at large t (2e-5 of the inputs at
        // t = 10 in f32). n is the nearest integer, so the phase is in [-1/2, 1/2].
        let q = t * self.inv_eps;
        let n = q - fraction(q);
        let phase = (t - n * self.eps_split[0] - n * self.eps_split[1]) * self.inv_eps;
        sin_cos_turns(phase)
    }

    /// The terms `(u_j1, u_j2)` of degree-2 column `j` with coefficient `aj`
    /// (equation (4)): `2 sqrt(pi kappa |a| / eps) (sign(a) cos(w t), sin(w t))`.
    #[inline]
    pub(crate) fn degree2_terms(&self, j: usize, aj: T, base: (T, T)) -> (T, T) {
        self.degree2_oscillation(j, self.column_amplitude(j, aj), base)
    }

    /// The terms `(u_l1, u_l2, u_l3)` of degree-3 column `j` with coefficient
    /// `aj` (equation (5)): `c (cos(w1 t), sin(w2 t), cos(w1 t) sin(w2 t))` with the signed
    /// cube root `c = 2 cbrt(2 pi^2 kappa3 kappa4 a / eps^2)`.
    #[inline]
    pub(crate) fn degree3_terms(&self, j: usize, aj: T, base: (T, T)) -> (T, T, T) {
        self.degree3_oscillation(j, self.column_amplitude(j, aj), base)
    }

    /// The terms `(u_a, u_b)` of degree-4 column `j` with coefficient `aj`, for its two fields
    /// in the order the word names them (`a = letters[0]`, `b = letters[1]`); `w = 2 pi / eps`,
    /// `s = sign(aj)`, each moving the state by `eps aj` times the bracket over one period:
    /// - `[[[a, b], a], a]`: `(2 T cos(kappa w t), -6 s T sin(3 kappa w t))` with
    ///   `T = (kappa w)^(3/4) |aj|^(1/4)` (Zuyev and Grushkovskaya, arXiv:2403.03341);
    /// - `[[[a, b], b], b]`: the same with the fields' parts exchanged and `s` reversed,
    ///   `(6 s T sin(3 kappa w t), 2 T cos(kappa w t))`;
    /// - `[[[a, b], a], b]` and `[[[a, b], b], a]` (equal by the Jacobi identity):
    ///   `(A cos(kappa1 w t), A cos(kappa2 w t) + s A sin(kappa' w t))` with
    ///   `kappa' = 2 kappa1 - kappa2` and `A = (8 kappa1 kappa2 kappa' w^3 |aj|)^(1/4)`.
    #[inline]
    pub(crate) fn degree4_terms(&self, j: usize, aj: T, base: (T, T)) -> (T, T) {
        self.degree4_oscillation(j, self.column_amplitude(j, aj), base)
    }

    /// What column `j`'s terms take from its coefficient `aj`, whatever the time: the factor
    /// and the sign `(c, s)` of the terms above (`(aj, 1)` for a field; `(2 sqrt(pi kappa |a| /
    /// eps), sign(a))`, `(2 cbrt(..), 1)`, `(T or A, sign(a))` by degree). Computed once per
    /// period where `a` is held (the square and cube roots are not cheap).
    #[inline]
    pub(crate) fn column_amplitude(&self, j: usize, aj: T) -> (T, T) {
        let two = T::one() + T::one();
        match S::FRAME[j].degree() {
            1 => (aj, T::one()),
            2 => (two * sqrt(self.amplitude[j] * aj.abs()), aj.signum()),
            3 => (two * cbrt(self.amplitude[j] * aj), T::one()),
            _ => (sqrt(sqrt(self.amplitude[j] * aj.abs())), aj.signum()),
        }
    }

    /// [`Controller::column_amplitude`] of every column: what held coefficients contribute
    /// to the inputs ([`Controller::inputs_from_amplitudes`]).
    pub(crate) fn amplitudes(&self, a: &SVector<T, N>) -> Amplitudes<T, N> {
        core::array::from_fn(|j| self.column_amplitude(j, a[j]))
    }

    /// Degree-2 column `j`'s terms from its `(c, s)` at the base angle `base`.
    #[inline]
    fn degree2_oscillation(&self, j: usize, (c, sign): (T, T), base: (T, T)) -> (T, T) {
        let (s, co) = harmonic(base, self.kappa[j][0]);
        let [wa, wb, _] = self.term_weights[j];
        (wa * c * sign * co, wb * c * s)
    }

    /// Degree-3 column `j`'s terms from its `(c, 1)` at the base angle `base`.
    #[inline]
    fn degree3_oscillation(&self, j: usize, (c, _): (T, T), base: (T, T)) -> (T, T, T) {
        let c1 = harmonic(base, self.kappa[j][0]).1;
        let s2 = harmonic(base, self.kappa[j][1]).0;
        let [w1, w2, w3] = self.term_weights[j];
        (w1 * c * c1, w2 * c * s2, w3 * c * c1 * s2)
    }

    /// Degree-4 column `j`'s terms from its `(amplitude, s)` at the base angle `base`.
    #[inline]
    fn degree4_oscillation(&self, j: usize, (amplitude, s): (T, T), base: (T, T)) -> (T, T) {
        let two = T::one() + T::one();
        let [k1, k2, k3] = self.kappa[j];
        let [wa, wb, _] = self.term_weights[j];
        let (ua, ub) = match *S::FRAME[j].letters() {
            [a, _, c, d] if c == d => {
                let cos = two * amplitude * harmonic(base, k1).1;
                let sin = (two + two + two) * amplitude * harmonic(base, k2).0;
                if c == a {
                    (cos, -s * sin)
                } else {
                    (s * sin, cos)
                }
            }
            _ => {
                let ub = harmonic(base, k2).1 + s * harmonic(base, k3).0;
                (amplitude * harmonic(base, k1).1, amplitude * ub)
            }
        };
        (wa * ua, wb * ub)
    }

    /// The oscillating inputs `u = h(t, .)` for frozen coefficients `a` (equations (3)-(5)).
    pub fn inputs_from_coefficients(&self, t: T, a: &SVector<T, N>) -> SVector<T, M> {
        self.inputs_from_amplitudes(self.base_angle(t), &self.amplitudes(a))
    }

    /// The inputs for coefficients whose [`Controller::amplitudes`] are `amplitudes`, at the
    /// base angle's `(sin, cos)` `base` (the integrator's middle stages share it).
    #[inline(always)]
    pub(crate) fn inputs_from_amplitudes(
        &self,
        base: (T, T),
        amplitudes: &Amplitudes<T, N>,
    ) -> SVector<T, M> {
        let mut u = SVector::<T, M>::zeros();
        // Column by column with constant indices: each column's match on its letters (a
        // constant of the system) then folds, and `u` stays in registers; a loop over the
        // columns indexes `u` at run time (a third of a sampled run's own time). The builder
        // refuses more than MAX_STATES columns; the loop keeps any others correct.
        macro_rules! columns {
            ($($j:literal)*) => { $( if $j < N { self.add_column_terms($j, amplitudes[$j], base, &mut u); } )* };
        }
        columns!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31);
        for (j, &cs) in amplitudes.iter().enumerate().skip(MAX_STATES) {
            self.add_column_terms(j, cs, base, &mut u);
        }
        u
    }

    /// Adds column `j`'s terms for its `(c, s)` to the inputs its fields name.
    #[inline(always)]
    fn add_column_terms(&self, j: usize, cs: (T, T), base: (T, T), u: &mut SVector<T, M>) {
        match *S::FRAME[j].letters() {
            [i] => u[i] += cs.0,
            [j1, j2] => {
                let (p, q) = self.degree2_oscillation(j, cs, base);
                u[j1] += p;
                u[j2] += q;
            }
            [l1, l2, l3] => {
                let (p, q, r) = self.degree3_oscillation(j, cs, base);
                u[l1] += p;
                u[l2] += q;
                u[l3] += r;
            }
            [a, b, _, _] => {
                let (p, q) = self.degree4_oscillation(j, cs, base);
                u[a] += p;
                u[b] += q;
            }
            // `build` refuses other degrees.
            _ => {}
        }
    }
}

/// Every column's `(c, s)` for held coefficients ([`Controller::amplitudes`]).
pub(crate) type Amplitudes<T, const N: usize> = [(T, T); N];
