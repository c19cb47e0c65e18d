//! Frequencies as given to the builder, kept until it checks them.

use liestab_core::MAX_STATES;

/// Frequencies given to the builder: the first [`MAX_STATES`] values and how many were given.
#[derive(Clone, Debug)]
pub(crate) struct Given<V> {
    pub(crate) values: heapless::Vec<V, MAX_STATES>,
    pub(crate) given: usize,
}

impl<V> Given<V> {
    pub(crate) fn new(values: impl IntoIterator<Item = V>) -> Self {
        let mut out = Given { values: heapless::Vec::new(), given: 0 };
        for v in values {
            // More values than columns is reported by the count alone.
            let _ = out.values.push(v);
            out.given += 1;
        }
        out
    }
}
