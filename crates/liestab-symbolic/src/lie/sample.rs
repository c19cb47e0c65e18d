//! The deterministic sample states and parameters of the compile-time numeric checks.

/// A xorshift generator with a fixed seed, so that every expansion samples the same points.
pub struct Sampler(u64);

impl Default for Sampler {
    fn default() -> Self {
        Sampler(0x9E37_79B9_7F4A_7C15)
    }
}

impl Sampler {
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
