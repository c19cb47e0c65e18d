//! The frequency rules of the controller (Assumption 3 of the paper, strengthened as in the
//! notes), in one place:
//!
//! - `column.rs`: the frequencies of one column ([`ColumnFrequency`]), the formulas of its
//!   derived frequencies, harmonics and amplitude, and [`MAX_KAPPA`];
//! - `kind.rs`: what a column takes by its word (a field, a bracket with a law, or none);
//! - `list.rs`: every frequency of a frame as a linear form in its column's free integers;
//! - `rule.rs`: which resonances are rejected ([`ResonanceRule`]);
//! - `validate.rs`: the checks ([`validate`]), and of one column added to valid ones;
//! - `resonance.rs`: the search for a rejected resonance;
//! - `error.rs`: the error that names the offending relation ([`FrequencyError`]);
//! - `given.rs`: the frequencies as given to the builder, before they are checked;
//! - `choose.rs`: the automatic choice of the smallest valid integers around the given ones,
//!   and the nearest valid choice an error suggests.

pub(crate) mod choose;
pub(crate) mod column;
pub(crate) mod error;
pub(crate) mod given;
pub(crate) mod kind;
pub(crate) mod list;
mod resonance;
pub(crate) mod rule;
pub(crate) mod validate;

#[cfg(test)]
mod tests;

pub use column::{ColumnFrequency, MAX_KAPPA};
pub use error::{FrequencyError, Hint, Relation};
pub use rule::ResonanceRule;
pub use validate::validate;

#[cfg(test)]
mod degree4_tests;

#[cfg(test)]
mod column_tests;

#[cfg(test)]
mod resonance_tests;
