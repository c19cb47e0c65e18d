//! The law's constants of one column, fixed when the controller is built: its harmonics and the
//! constant of its amplitude.

use core::f64::consts::PI;

use crate::frequency::column::ColumnFrequency;

/// The harmonics (`[kappa]`, `[kappa1, kappa2]`, `[kappa, 3 kappa]` or
/// `[kappa1, kappa2, 2 kappa1 - kappa2]`) and the amplitude constant (`pi kappa / eps`,
/// `2 pi^2 kappa3 kappa4 / eps^2`, `(kappa w)^3` or `8 kappa1 kappa2 kappa' w^3` with
/// `w = 2 pi / eps`) of a column with `frequency`; `None` where a derived harmonic does not fit
/// a `u32`.
pub(crate) fn column_constants(frequency: ColumnFrequency, eps: f64) -> Option<([u32; 3], f64)> {
    let w = 2.0 * PI / eps;
    Some(match frequency {
        ColumnFrequency::None => ([0; 3], 0.0),
        ColumnFrequency::Degree2(k) => ([k, 0, 0], PI * f64::from(k) / eps),
        ColumnFrequency::Degree3(k1, k2) => {
            let (a, b) = (f64::from(k1), f64::from(k2));
            ([k1, k2, 0], 2.0 * PI * PI * (a + b) * (b - a) / (eps * eps))
        }
        ColumnFrequency::Degree4Thrice(k) => {
            let kw = 2.0 * PI * f64::from(k) / eps;
            ([k, k.checked_mul(3)?, 0], kw * kw * kw)
        }
        ColumnFrequency::Degree4Twice(k1, k2) => {
            let prime = k1.checked_mul(2)?.checked_sub(k2)?;
            let product = f64::from(k1) * f64::from(k2) * f64::from(prime);
            ([k1, k2, prime], 8.0 * product * w * w * w)
        }
    })
}
