//! The settings of an exported controller, as a plain C struct. This file holds only the
//! struct: the header generator hands it to cbindgen as it is.

/// The settings a controller is built from (`default_settings()` gives the Rust builder's
/// defaults; change the fields you need). The arrays have an entry per state (or frame
/// column) or per input.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings<const N: usize, const M: usize> {
    /// The gain gamma > 0 of every column (used when every `column_gains` entry is 0).
    pub gamma: f64,
    /// A gain per frame column, in frame order; all 0 (the default): `gamma` for every column.
    pub column_gains: [f64; N],
    /// The period eps > 0 of the oscillations.
    pub eps: f64,
    /// The target x* (the origin by default).
    pub target: [f64; N],
    /// The frequencies of each frame column, in frame order: `{kappa, 0}` for a degree-2
    /// column and a degree-4 one with a field thrice, `{kappa1, kappa2}` for a degree-3 column
    /// and a degree-4 one with both fields twice, ignored for a field column. Where every
    /// column of one degree has `{0, 0}` (the default), the frequencies of that degree are
    /// chosen automatically.
    pub frequencies: [[u32; 2]; N],
    /// Nonzero: skip the frequency rules (positivity is still required).
    pub unchecked_frequencies: u32,
    /// The condition estimate of F(x) above which the frame counts as singular; 0 (the
    /// default): 1e10 in double, about 8.4e3 in float.
    pub max_condition: f64,
    /// The largest |u_i| the controller may command, in input order; INFINITY (the default):
    /// no limit.
    pub input_limits: [f64; M],
    /// How each bracket's oscillations are shared among its fields, in input order (only the
    /// ratios matter); all 1 (the default): the paper's law.
    pub amplitude_weights: [f64; M],
}
