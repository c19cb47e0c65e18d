//! Excursions within one sampling period: how far each input's integral, and each state,
//! moves from its value at the sample `t_j`, as closed forms of the held coefficients.
//!
//! Over `s` in `[0, tau]`, `tau <= eps`, with `w = 2 pi / eps`, a term contributes at most:
//! a constant `c`, `|c| eps`; `A cos(k w s)`, `|A| / (k w)`; `A sin(k w s)`, `2 |A| / (k w)`;
//! `A cos(k1 w s) sin(k2 w s) = A (sin((k2 + k1) w s) + sin((k2 - k1) w s)) / 2`,
//! `|A| (1 / ((k1 + k2) w) + 1 / (|k2 - k1| w))` (the second part absent when `k1 = k2`). An
//! input's bound is the sum over its terms. The phases start at 0 because `t_j` is a multiple
//! of `eps`.

use nalgebra::SVector;

use super::controller::Controller;
use super::terms::Wave;
use crate::real::Real;
use crate::system::ControlAffine;

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// An upper bound of `|integral_0^tau u_i(t_j + s) ds|` over `tau` in `[0, eps]` for held
    /// coefficients `a` (as [`crate::Sample::coefficients`] holds them) and a sampling time `t_j`
    /// that is a multiple of `eps`: the sum of the bounds of input `i`'s terms (reached, up to
    /// rounding, when the input has a single sine, cosine or constant).
    pub fn input_excursions(&self, a: &SVector<T, N>) -> SVector<T, M> {
        let mut out = SVector::<T, M>::zeros();
        for j in 0..N {
            for term in self.column_terms(j, self.column_amplitude(j, a[j]).0) {
                out[term.input] += term.size * self.wave_integral(term.wave);
            }
        }
        out
    }

    /// The largest `|integral_0^tau wave(s) ds|` over `tau` in `[0, eps]`, for phases that
    /// start at 0 (a harmonic 0, which no valid frequency has, as a constant or zero).
    fn wave_integral(&self, wave: Wave) -> T {
        let two = T::one() + T::one();
        // 1 / (k w) = unit / k.
        let unit = self.eps / T::two_pi();
        let k = |v: u32| -> T { nalgebra::convert(f64::from(v)) };
        match wave {
            Wave::Constant | Wave::Cos(0) => self.eps,
            Wave::Cos(h) => unit / k(h),
            Wave::Sin(0) | Wave::CosSin(_, 0) => T::zero(),
            Wave::Sin(h) => two * unit / k(h),
            Wave::CosSin(h1, h2) if h1 == h2 => unit / k(h1 + h2),
            Wave::CosSin(h1, h2) => unit / k(h1 + h2) + unit / k(h1.abs_diff(h2)),
        }
    }

    /// `E_k = sum_i |f_ik(x)| B_i` with `B` the [`Controller::input_excursions`] of `a`: the
    /// excursion `|x_k(t) - x_k(t_j)|` within the period of the driftless closed loop sampled
    /// at `x = x(t_j)`, to first order in the amplitudes.
    ///
    /// It is not a bound: it neglects the change of the fields along the period, terms of
    /// about `eps sum_il |(Df_i f_l)_k| P_l B_i` (`P` the [`Controller::input_peaks`]), and
    /// these are the brackets' motion. Where the fields' own first-order motion vanishes, they
    /// are all there is: the unicycle's `y` at heading 0, the chained form's bracket states
    /// at 0. [`Controller::state_excursions_with_field_bounds`] is a bound. Asserted
    /// (`crates/liestab-runtime/tests/it/excursion.rs`, unicycle, car, chained form,
    /// `eps P <= 1e-2`): `|x(t) - x(t_j)| <= 1.1 |E|` in the Euclidean norm; a single
    /// component can exceed its `E_k` several times.
    pub fn state_excursions(&self, x: &SVector<T, N>, a: &SVector<T, N>) -> SVector<T, N> {
        let f = self.system.fields(x);
        let b = self.input_excursions(a);
        SVector::from_fn(|k, _| (0..M).fold(T::zero(), |e, i| e + f[(k, i)].abs() * b[i]))
    }

    /// An upper bound of `|x_k(t) - x_k(t_j)|` within the period of the driftless closed loop
    /// with held coefficients `a` (`t_j` a multiple of `eps`), given `field_sup[k][i] >=
    /// |f_ik|` and `lie_sup[k][i][l] >= |(Df_i f_l)_k|` on every state the period visits
    /// (everywhere, for fields that are bounded with their derivatives):
    /// `E_k = sum_i B_i (field_sup[k][i] + eps sum_l lie_sup[k][i][l] P_l)`, with `B` the
    /// [`Controller::input_excursions`] and `P` the [`Controller::input_peaks`] of `a`.
    ///
    /// It is the integration by parts `integral f_ik(x) u_i = f_ik(x) U_i - integral
    /// (Df_i xdot)_k U_i` with `U_i` the input's integral, each part bounded.
    pub fn state_excursions_with_field_bounds(
        &self,
        a: &SVector<T, N>,
        field_sup: &[[T; M]; N],
        lie_sup: &[[[T; M]; M]; N],
    ) -> SVector<T, N> {
        let b = self.input_excursions(a);
        let p = self.input_peaks(a);
        SVector::from_fn(|k, _| {
            (0..M).fold(T::zero(), |e, i| {
                let change = (0..M).fold(T::zero(), |s, l| s + lie_sup[k][i][l] * p[l]);
                e + b[i] * (field_sup[k][i] + self.eps * change)
            })
        })
    }
}
