//! From [`Settings`] to a [`Controller`]: the defaults and the builder calls they stand for.

use liestab_runtime::{
    BuildError, ColumnFrequency, ControlAffine, Controller, ControllerBuilder, Real,
};
use nalgebra::SVector;

use crate::settings::Settings;

impl<const N: usize, const M: usize> Default for Settings<N, M> {
    /// The Rust builder's defaults: gamma 1, eps 0.1, target 0, automatic frequencies, no
    /// limits, equal weights.
    fn default() -> Self {
        Settings {
            gamma: 1.0,
            column_gains: [0.0; N],
            eps: 0.1,
            target: [0.0; N],
            frequencies: [[0; 2]; N],
            unchecked_frequencies: 0,
            max_condition: 0.0,
            input_limits: [f64::INFINITY; M],
            amplitude_weights: [1.0; M],
        }
    }
}

impl<const N: usize, const M: usize> Settings<N, M> {
    /// Builds the controller in `T`, as the builder calls these settings stand for.
    ///
    /// # Errors
    /// The builder's [`BuildError`].
    pub fn build<S: ControlAffine<N, M>, T: Real>(
        &self,
        system: S,
    ) -> Result<Controller<S, N, M, T>, BuildError> {
        self.builder(system).build_in::<T>()
    }

    /// The builder these settings stand for (a default value is not passed on, so that the
    /// controller is the default builder's to the bit).
    pub fn builder<S: ControlAffine<N, M>>(&self, system: S) -> ControllerBuilder<S, N, M> {
        let mut b = Controller::builder(system)
            .gamma(self.gamma)
            .eps(self.eps)
            .target(SVector::from(self.target));
        if self.column_gains.iter().any(|g| *g != 0.0) {
            b = b.column_gains(self.column_gains);
        }
        if self.max_condition != 0.0 {
            b = b.max_condition(self.max_condition);
        }
        if self.input_limits.iter().any(|l| *l != f64::INFINITY) {
            b = b.input_limits(self.input_limits);
        }
        if self.amplitude_weights.iter().any(|w| *w != 1.0) {
            b = b.amplitude_weights(self.amplitude_weights);
        }
        if self.unchecked_frequencies != 0 {
            b = b.unchecked_frequencies();
        }
        self.with_frequencies(b)
    }

    /// Passes on the frequencies of each degree that has a nonzero entry.
    fn with_frequencies<S: ControlAffine<N, M>>(
        &self,
        mut b: ControllerBuilder<S, N, M>,
    ) -> ControllerBuilder<S, N, M> {
        let columns = |degree: usize| {
            S::FRAME.into_iter().zip(self.frequencies).filter(move |(c, _)| c.degree() == degree)
        };
        let given = |degree: usize| columns(degree).any(|(_, f)| f != [0, 0]);
        if given(2) {
            b = b.degree2_frequencies(columns(2).map(|(_, f)| f[0]));
        }
        if given(3) {
            b = b.degree3_frequencies(columns(3).map(|(_, f)| (f[0], f[1])));
        }
        if given(4) {
            // A word of three fields gets `None`: the builder refuses the frame.
            b = b.degree4_frequencies(
                columns(4).map(|(c, f)| ColumnFrequency::for_column(&c, f[0], f[1])),
            );
        }
        b
    }
}
