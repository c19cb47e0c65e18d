//! Amplitude weights: how a bracket column's oscillations are shared among its fields.
//!
//! A column's word of degree `d` moves the state through the product of its letters'
//! amplitudes, each input `i` counted as often as the word names it (`m_i` times): the
//! one-period displacement is a multilinear integral of the terms, homogeneous of degree
//! `m_i` in input `i`'s. Multiplying input `i`'s terms of the column by `rho_i = w_i / G` with
//! `G = (prod over the letters of w)^(1/d)` keeps `prod rho_i^(m_i) = 1`, so the column moves
//! the state exactly as before, while the amplitudes are shared in proportion to `w`. It is
//! the paper's law for the fields `w_i f_i` and inputs `u_i / w_i` (the frame's columns scale
//! by the product of their letters' weights, the coefficients by its inverse).

use liestab_core::FrameColumn;

use super::limits::checked_positive;
use crate::error::BuildError;
use crate::real::Real;

/// The factor of each term of each column, in the order the law returns them: the two
/// fields of a degree-2 or degree-4 column, the three letters of a degree-3 one (ones for a
/// field column, and everywhere when `weights` is `None`), in the controller's float type.
pub(crate) fn term_weights<T: Real, const N: usize, const M: usize>(
    frame: &[FrameColumn; N],
    weights: Option<[f64; M]>,
) -> Result<[[T; 3]; N], BuildError> {
    let mut out = [[T::one(); 3]; N];
    let Some(w) = weights else { return Ok(out) };
    // In f64, where the ratios are computed.
    checked_positive::<f64, M>(
        "amplitude_weights",
        w,
        "each weight must be positive and finite",
        false,
    )?;
    for (column, factors) in frame.iter().zip(out.iter_mut()) {
        let letters = column.letters();
        let terms: &[usize] = match *letters {
            [a, b] | [a, b, _, _] => &[a, b],
            [_, _, _] => letters,
            _ => continue,
        };
        // In logarithms (no product to overflow), relative to the first letter's weight, so
        // that equal weights give exactly exp(0) = 1.
        let ln =
            |l: usize| nalgebra::ComplexField::ln(w[l]) - nalgebra::ComplexField::ln(w[letters[0]]);
        let mean = letters.iter().map(|&l| ln(l)).sum::<f64>() / letters.len() as f64;
        for (f, &l) in factors.iter_mut().zip(terms) {
            let v = nalgebra::ComplexField::exp(ln(l) - mean);
            *f = nalgebra::convert(v);
            if !(v.is_finite() && v > 0.0 && f.is_finite() && *f > T::zero()) {
                return Err(BuildError::InvalidSetting {
                    name: "amplitude_weights",
                    value: w[l],
                    reason: "the weights' ratios overflow",
                });
            }
        }
    }
    Ok(out)
}
