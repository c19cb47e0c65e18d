//! Numerical linear independence of columns at one point (Gram-Schmidt with relative
//! tolerances), for the rank check and the frame search.

/// The first column of the column-major `n x n` matrix `f` that lies in the span of the columns
/// before it, if any.
pub fn dependent_column(f: &[f64], n: usize) -> Option<usize> {
    let scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
    let mut basis = Basis::default();
    for j in 0..n {
        let (v, norm) = basis.residual(&f[j * n..(j + 1) * n]);
        if norm <= 1e-9 * scale {
            return Some(j);
        }
        basis = basis.with(v, norm);
    }
    None
}

/// An orthonormal basis of the span of some columns at one point.
#[derive(Clone, Default, Debug)]
pub struct Basis(Vec<Vec<f64>>);

impl Basis {
    /// The part of `v` orthogonal to the span, and its norm. Two passes of modified
    /// Gram-Schmidt, so that the result is orthogonal to working precision.
    pub fn residual(&self, v: &[f64]) -> (Vec<f64>, f64) {
        let mut v = v.to_vec();
        for _ in 0..2 {
            for b in &self.0 {
                let d: f64 = v.iter().zip(b).map(|(a, b)| a * b).sum();
                v.iter_mut().zip(b).for_each(|(a, b)| *a -= d * b);
            }
        }
        let norm = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        (v, norm)
    }

    /// The basis extended by a residual `v` of norm `norm > 0` (from [`Basis::residual`]).
    pub fn with(&self, v: Vec<f64>, norm: f64) -> Basis {
        let mut out = self.clone();
        out.0.push(v.into_iter().map(|a| a / norm).collect());
        out
    }

    /// How many vectors span it.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True for the span of nothing.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// The rank of unit vectors: how many of them are independent, counting a vector as dependent
/// when the sine of its angle to the span of the others is at most `min_sine`. Greedy with
/// pivoting (the vector farthest from the span so far is taken next); stops at `limit`.
pub fn rank(units: &[&[f64]], min_sine: f64, limit: usize) -> usize {
    let mut basis = Basis::default();
    let mut left: Vec<&[f64]> = units.to_vec();
    while basis.len() < limit {
        let best = left
            .iter()
            .enumerate()
            .map(|(i, v)| (i, basis.residual(v)))
            .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1));
        match best {
            Some((i, (v, norm))) if norm > min_sine => {
                basis = basis.with(v, norm);
                left.swap_remove(i);
            }
            _ => break,
        }
    }
    basis.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rank_of_dependent_and_independent_vectors() {
        let e1 = [1.0, 0.0, 0.0];
        let e2 = [0.0, 1.0, 0.0];
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let d = [s, s, 0.0];
        assert_eq!(rank(&[&e1, &e2, &d], 1e-6, 3), 2);
        assert_eq!(rank(&[&e1, &e2, &[0.0, 0.0, 1.0]], 1e-6, 3), 3);
        assert_eq!(rank(&[&e1, &e2, &[0.0, 0.0, 1.0]], 1e-6, 2), 2);
        assert_eq!(rank(&[], 1e-6, 3), 0);
    }

    #[test]
    fn dependent_column_finds_the_first_combination() {
        // Columns e1, e2, e1 + e2.
        let f = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0];
        assert_eq!(dependent_column(&f, 3), Some(2));
        let id = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        assert_eq!(dependent_column(&id, 3), None);
    }
}
