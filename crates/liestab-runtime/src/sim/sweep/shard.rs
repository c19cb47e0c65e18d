//! Which runs of a sweep a table holds.

/// Which runs of a sweep a table holds: shard `index` of `count` (the runs whose index is
/// `index` modulo `count`) of a sweep of `runs` runs. A whole sweep is shard 0 of 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// The shard's number, `0 <= index < count`.
    pub index: usize,
    /// The number of shards the sweep was split into.
    pub count: usize,
    /// The number of runs of the whole sweep (all shards).
    pub runs: usize,
}

impl Shard {
    /// True when run `index` of the sweep belongs to this shard.
    pub fn holds(&self, index: usize) -> bool {
        self.count > 0 && index < self.runs && index % self.count == self.index
    }

    /// The number of runs of this shard.
    pub fn len(&self) -> usize {
        if self.count == 0 || self.index >= self.runs.min(self.count) {
            return 0;
        }
        (self.runs - self.index).div_ceil(self.count)
    }

    /// True when the shard holds no run (more shards than runs).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "shard {} of {} (of a sweep of {} runs)", self.index, self.count, self.runs)
    }
}
