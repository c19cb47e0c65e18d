//! The crate's one random generator: the deterministic sample states and parameters of the
//! compile-time numeric checks (rank, the automatic frame, the solve's plan), and of tests.

/// A xorshift generator; [`Sampler::default`] has the fixed seed of every expansion, so that
/// every expansion samples the same points.
pub struct Sampler(u64);

impl Default for Sampler {
    fn default() -> Self {
        Sampler(0x9E37_79B9_7F4A_7C15)
    }
}

impl Sampler {
    /// A generator of its own sequence for `seed` (the seed mixed so that small seeds do not
    /// start with small draws).
    pub fn seeded(seed: u64) -> Self {
        // SplitMix64's finaliser; the low bit set keeps the state nonzero.
        let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        Sampler((z ^ (z >> 31)) | 1)
    }

    /// The generator whose xorshift state is `state` (nonzero), for a sequence fixed by a test.
    pub fn with_state(state: u64) -> Self {
        Sampler(state)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A state with every coordinate uniform in `[-radius, radius)`.
    pub fn state(&mut self, n: usize, radius: f64) -> Vec<f64> {
        (0..n).map(|_| radius * (2.0 * self.unit() - 1.0)).collect()
    }

    /// Parameter values, each uniform in `[0.5, 2)`: positive and of order one, as physical
    /// constants in natural units are.
    pub fn params(&mut self, count: usize) -> Vec<f64> {
        (0..count).map(|_| 0.5 + 1.5 * self.unit()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::Sampler;

    #[test]
    fn draws_stay_in_their_ranges_and_seeds_differ() {
        let mut a = Sampler::seeded(5);
        let x = a.state(1000, 0.5);
        assert!(x.iter().all(|v| (-0.5..0.5).contains(v)));
        // Spread over the range: a tenth of the draws in each end tenth, roughly.
        let low = x.iter().filter(|&&v| v < -0.4).count();
        assert!((60..140).contains(&low), "{low} of 1000 below -0.4");
        assert!(a.params(1000).iter().all(|p| (0.5..2.0).contains(p)));
        let (b, c) = (Sampler::seeded(5).unit(), Sampler::seeded(6).unit());
        assert_ne!(b, c);
        assert!(b > 1e-3 && c > 1e-3, "small seeds start with ordinary draws: {b}, {c}");
    }

    #[test]
    fn a_given_state_is_that_sequence_and_uniform_scales_unit() {
        let (mut a, mut b) = (Sampler::default(), Sampler::with_state(0x9E37_79B9_7F4A_7C15));
        assert_eq!(a.unit().to_bits(), b.unit().to_bits());
        // The first draw from state 1: 1 ^ 1 << 13 = 8193, then ^ >> 7 and ^ << 17 by hand.
        let mut s = 1u64;
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        let first = (s >> 11) as f64 / (1u64 << 53) as f64;
        assert_eq!(Sampler::with_state(1).uniform(-2.0, 6.0), -2.0 + 8.0 * first);
        let mut c = Sampler::seeded(9);
        assert!((0..1000).map(|_| c.uniform(-2.0, 6.0)).all(|v| (-2.0..6.0).contains(&v)));
    }
}
