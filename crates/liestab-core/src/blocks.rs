//! The block-triangular structure of a frame and the pivot rule of its LU.
//!
//! Frames of nonholonomic systems are sparse (the underwater vehicle's splits into a 3 x 3, a
//! 2 x 2 and a 1 x 1 block). Permuting `F` to block triangular form (a perfect matching of rows
//! to columns, then the strongly connected components of the dependency graph) is exact: it
//! uses only entries that are identically zero, which the macro knows. The macro inverts small
//! blocks symbolically and the runtime factorises the others; both take the blocks, their
//! order and the order of rows and columns within each from [`BlockStructure::new`], and the
//! pivot choice from [`pivot_replaces`], so the pivots that emitted code reports are those the
//! runtime's LU finds.

/// The largest number of states `N` (and of frame columns) that liestab handles: its
/// structures use fixed-size storage, so that the controller runs without an allocator.
pub const MAX_STATES: usize = 32;

/// The largest diagonal block that is factorised by an LU unrolled for its size (the
/// runtime's, called from the macro's emitted solve or from the controller); larger blocks
/// take the general LU loop. Beyond it the unrolled code grows as the cube of the size while
/// the general loop's bookkeeping becomes a small part of its time.
pub const MAX_UNROLLED_BLOCK: usize = 8;

/// Why a frame has no block structure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StructureError {
    /// More than [`MAX_STATES`] rows.
    TooLarge(usize),
    /// No perfect matching of rows to columns: the frame is singular at every state.
    StructurallySingular,
}

/// The diagonal blocks of a square pattern in solving order: each block needs only the
/// unknowns of earlier blocks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlockStructure {
    /// Rows and columns in solving order; block `k` is positions `ends[k-1]..ends[k]`.
    rows: [usize; MAX_STATES],
    cols: [usize; MAX_STATES],
    ends: [usize; MAX_STATES],
    blocks: usize,
}

impl BlockStructure {
    /// The structure of the `n x n` pattern `nonzero(i, j)` (false where entry `(i, j)` is
    /// identically zero).
    pub fn new(n: usize, nonzero: impl Fn(usize, usize) -> bool) -> Result<Self, StructureError> {
        if n > MAX_STATES {
            return Err(StructureError::TooLarge(n));
        }
        let mut pattern = [[false; MAX_STATES]; MAX_STATES];
        for (i, row) in pattern.iter_mut().enumerate().take(n) {
            for (j, e) in row.iter_mut().enumerate().take(n) {
                *e = nonzero(i, j);
            }
        }
        let row_of_col =
            perfect_matching(n, &pattern).ok_or(StructureError::StructurallySingular)?;
        // Unknown `c` depends on unknown `d` if the row matched to `c` involves `d`.
        let mut deps = [[false; MAX_STATES]; MAX_STATES];
        for (c, dc) in deps.iter_mut().enumerate().take(n) {
            for (d, e) in dc.iter_mut().enumerate().take(n) {
                *e = d != c && pattern[row_of_col[c]][d];
            }
        }
        let (cols, ends, blocks) = tarjan(n, &deps);
        let mut rows = [0; MAX_STATES];
        for p in 0..n {
            rows[p] = row_of_col[cols[p]];
        }
        Ok(BlockStructure { rows, cols, ends, blocks })
    }

    /// The number of diagonal blocks.
    pub fn len(&self) -> usize {
        self.blocks
    }

    /// True for the structure of an empty frame.
    pub fn is_empty(&self) -> bool {
        self.blocks == 0
    }

    /// Block `k`'s rows and columns (unknowns), in the order the LU takes them; `None` past
    /// the last block.
    pub fn block(&self, k: usize) -> Option<(&[usize], &[usize])> {
        if k >= self.blocks {
            return None;
        }
        let start = if k == 0 { 0 } else { self.ends[k - 1] };
        let end = self.ends[k];
        Some((&self.rows[start..end], &self.cols[start..end]))
    }

    /// The blocks in solving order, as `(rows, cols)`.
    pub fn blocks(&self) -> impl Iterator<Item = (&[usize], &[usize])> + '_ {
        (0..self.blocks).filter_map(|k| self.block(k))
    }
}

/// The LU's pivot rule: a candidate magnitude replaces the best so far only when it is
/// strictly larger, so ties keep the earlier row (and a NaN never replaces).
#[inline(always)]
pub fn pivot_replaces<T: PartialOrd>(candidate: T, best: T) -> bool {
    candidate > best
}

type Pattern = [[bool; MAX_STATES]; MAX_STATES];

/// `row_of_col[c]`: a row matched to each column with a structural non-zero (Kuhn's augmenting
/// paths), if a perfect matching exists.
fn perfect_matching(n: usize, pattern: &Pattern) -> Option<[usize; MAX_STATES]> {
    fn augment(
        n: usize,
        c: usize,
        pattern: &Pattern,
        seen: &mut [bool; MAX_STATES],
        col_of_row: &mut [Option<usize>; MAX_STATES],
    ) -> bool {
        for r in 0..n {
            if pattern[r][c] && !seen[r] {
                seen[r] = true;
                if col_of_row[r].is_none_or(|c2| augment(n, c2, pattern, seen, col_of_row)) {
                    col_of_row[r] = Some(c);
                    return true;
                }
            }
        }
        false
    }
    let mut col_of_row = [None; MAX_STATES];
    for c in 0..n {
        if !augment(n, c, pattern, &mut [false; MAX_STATES], &mut col_of_row) {
            return None;
        }
    }
    let mut row_of_col = [0; MAX_STATES];
    for (r, c) in col_of_row.iter().enumerate().take(n) {
        row_of_col[(*c)?] = r;
    }
    Some(row_of_col)
}

/// Strongly connected components of `deps` (`deps[c][d]`: `c` needs `d`), each component after
/// every component it needs (Tarjan's algorithm emits them in that order): the vertices in that
/// order, the end of each component in it, and the number of components.
fn tarjan(n: usize, deps: &Pattern) -> ([usize; MAX_STATES], [usize; MAX_STATES], usize) {
    let mut walk = Tarjan::new(n);
    for v in 0..n {
        if walk.index[v].is_none() {
            walk.visit(v, deps);
        }
    }
    (walk.order, walk.ends, walk.components)
}

/// Tarjan's depth-first walk: the vertices' visit numbers and low links, the stack of the
/// vertices whose component is still open, and the components found so far.
struct Tarjan {
    n: usize,
    index: [Option<usize>; MAX_STATES],
    low: [usize; MAX_STATES],
    on_stack: [bool; MAX_STATES],
    stack: [usize; MAX_STATES],
    depth: usize,
    next: usize,
    order: [usize; MAX_STATES],
    placed: usize,
    ends: [usize; MAX_STATES],
    components: usize,
}

impl Tarjan {
    fn new(n: usize) -> Self {
        Tarjan {
            n,
            index: [None; MAX_STATES],
            low: [0; MAX_STATES],
            on_stack: [false; MAX_STATES],
            stack: [0; MAX_STATES],
            depth: 0,
            next: 0,
            order: [0; MAX_STATES],
            placed: 0,
            ends: [n; MAX_STATES],
            components: 0,
        }
    }

    /// Numbers `v`, walks the vertices it needs, and closes its component if `v` is its root.
    fn visit(&mut self, v: usize, deps: &Pattern) {
        self.index[v] = Some(self.next);
        self.low[v] = self.next;
        self.next += 1;
        // Each vertex is pushed once, so the stack never holds more than n.
        self.stack[self.depth] = v;
        self.depth += 1;
        self.on_stack[v] = true;
        for w in 0..self.n {
            if !deps[v][w] {
                continue;
            }
            match self.index[w] {
                None => {
                    self.visit(w, deps);
                    self.low[v] = self.low[v].min(self.low[w]);
                }
                Some(iw) if self.on_stack[w] => self.low[v] = self.low[v].min(iw),
                Some(_) => {}
            }
        }
        if Some(self.low[v]) == self.index[v] {
            self.close_component(v);
        }
    }

    /// Pops the stack down to the root `v` into the order: one component, after every
    /// component it needs.
    fn close_component(&mut self, v: usize) {
        while self.depth > 0 {
            self.depth -= 1;
            let w = self.stack[self.depth];
            self.on_stack[w] = false;
            self.order[self.placed] = w;
            self.placed += 1;
            if w == v {
                break;
            }
        }
        self.ends[self.components] = self.placed;
        self.components += 1;
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use std::{vec, vec::Vec};

    use super::*;

    fn structure(p: &[&[u8]]) -> Result<BlockStructure, StructureError> {
        BlockStructure::new(p.len(), |i, j| p[i][j] == 1)
    }

    /// Every unknown appears in exactly one block, every row too, and a block's rows involve
    /// only unknowns of that block or earlier ones.
    fn assert_triangular(p: &[&[u8]], s: &BlockStructure) {
        let n = p.len();
        let mut block_of_col = vec![usize::MAX; n];
        let mut rows_seen = vec![false; n];
        for (k, (rows, cols)) in s.blocks().enumerate() {
            assert_eq!(rows.len(), cols.len());
            for &c in cols {
                assert_eq!(block_of_col[c], usize::MAX, "column {c} twice");
                block_of_col[c] = k;
            }
            for &r in rows {
                assert!(!rows_seen[r], "row {r} twice");
                rows_seen[r] = true;
            }
        }
        assert!(rows_seen.iter().all(|&r| r));
        for (k, (rows, _)) in s.blocks().enumerate() {
            for &r in rows {
                for (c, &bc) in block_of_col.iter().enumerate() {
                    if p[r][c] == 1 {
                        assert!(bc <= k, "row {r} of block {k} needs column {c} of block {bc}");
                    }
                }
            }
        }
    }

    #[test]
    fn underwater_frame_splits_into_three_blocks() {
        // Columns f1, f2, f3, f4, [f1, f3], [f1, f4]; rows x1..x6.
        let p: &[&[u8]] = &[
            &[1, 0, 0, 0, 1, 1],
            &[1, 0, 0, 0, 1, 1],
            &[1, 0, 0, 0, 1, 1],
            &[0, 1, 1, 1, 0, 0],
            &[0, 0, 1, 1, 0, 0],
            &[0, 0, 1, 1, 0, 0],
        ];
        let s = structure(p).expect("matching");
        assert_triangular(p, &s);
        let mut sizes: Vec<usize> = s.blocks().map(|(r, _)| r.len()).collect();
        sizes.sort();
        assert_eq!(sizes, [1, 2, 3]);
        // f2 is found from row x4 once the Euler-rate block (f3, f4) is known.
        let f2 = s.blocks().position(|(_, c)| c == [1]).expect("f2 alone");
        let euler = s.blocks().position(|(_, c)| c.contains(&2)).expect("f3");
        assert!(euler < f2);
        assert_eq!(s.block(f2), Some((&[3][..], &[1][..])));
    }

    #[test]
    fn scrambled_patterns_get_triangular_orders() {
        let p: &[&[u8]] = &[
            &[0, 1, 0, 0, 1],
            &[1, 0, 0, 0, 0],
            &[0, 0, 1, 1, 0],
            &[1, 1, 0, 0, 0],
            &[0, 0, 1, 0, 1],
        ];
        let s = structure(p).expect("matching");
        assert_triangular(p, &s);
        // The only matching makes a chain: f0 from row 1, f1 from row 3, f4, f2, then f3.
        let order: Vec<usize> = s.blocks().map(|(_, c)| c[0]).collect();
        assert_eq!(order, [0, 1, 4, 2, 3]);
    }

    #[test]
    fn singular_and_oversized_patterns_are_refused() {
        assert_eq!(structure(&[&[1, 1], &[0, 0]]), Err(StructureError::StructurallySingular));
        assert_eq!(
            BlockStructure::new(MAX_STATES + 1, |_, _| true),
            Err(StructureError::TooLarge(MAX_STATES + 1))
        );
        let dense = BlockStructure::new(MAX_STATES, |_, _| true).expect("dense");
        assert_eq!(dense.len(), 1);
        assert_eq!(dense.block(0).map(|(r, _)| r.len()), Some(MAX_STATES));
        assert_eq!(dense.block(1), None);
        assert!(BlockStructure::new(0, |_, _| true).expect("empty").is_empty());
    }

    #[test]
    fn ties_keep_the_earlier_pivot() {
        assert!(pivot_replaces(2.0, 1.0));
        assert!(!pivot_replaces(1.0, 1.0));
        assert!(!pivot_replaces(f64::NAN, 1.0));
        assert!(!pivot_replaces(0.5, 1.0));
    }
}
