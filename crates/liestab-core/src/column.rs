//! What a column of the frame `F(x)` is: a field or a Lie bracket of fields, written as a
//! bracket word.
//!
//! # Vocabulary
//!
//! liestab names a bracket by its **degree**, the number of fields in it, and nothing else:
//!
//! | degree | column | the paper's set |
//! |---|---|---|
//! | 1 | the field `f_a` | S1 |
//! | 2 | the bracket `[f_a, f_b]` | S2 |
//! | 3 | the bracket `[[f_a, f_b], f_c]` | S3 |
//! | 4 | the bracket `[[[f_a, f_b], f_c], f_d]` | (beyond the paper) |
//!
//! Brackets are left-normed: each one brackets the previous word with one more field.
//! A right-normed bracket such as `[f_1, [f_1, f_2]]` is the left-normed `[[f_1, f_2], f_1]`
//! with the opposite sign. The convention is `[f, g] = Dg f - Df g`.

use core::fmt;

/// The largest degree that a [`FrameColumn`] can hold.
pub const MAX_DEGREE: usize = 4;

/// A column of `F(x)`: the left-normed bracket word `[[f_a, f_b], f_c]`, by field index, of
/// degree 1 (a field) to [`MAX_DEGREE`].
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FrameColumn {
    // Ordered by degree, then by letters (the derived order); unused letters stay zero, so
    // that the derived comparisons are those of the words.
    degree: usize,
    letters: [usize; MAX_DEGREE],
}

impl FrameColumn {
    /// The field `f_i` (degree 1).
    pub const fn field(i: usize) -> Self {
        Self::word([i])
    }

    /// The bracket `[f_a, f_b]` (degree 2).
    pub const fn bracket(a: usize, b: usize) -> Self {
        Self::word([a, b])
    }

    /// The word of `D` fields, `[a, b, c]` for `[[f_a, f_b], f_c]`; `D` from 1 to
    /// [`MAX_DEGREE`] (checked when the program is compiled).
    pub const fn word<const D: usize>(letters: [usize; D]) -> Self {
        const { assert!(D >= 1 && D <= MAX_DEGREE, "a frame column has degree 1 to MAX_DEGREE") };
        let mut out = [0; MAX_DEGREE];
        let mut k = 0;
        while k < D {
            out[k] = letters[k];
            k += 1;
        }
        FrameColumn { letters: out, degree: D }
    }

    /// The word of the given fields, or `None` for an empty word or one longer than
    /// [`MAX_DEGREE`].
    pub fn from_letters(letters: &[usize]) -> Option<Self> {
        if letters.is_empty() || letters.len() > MAX_DEGREE {
            return None;
        }
        let mut out = [0; MAX_DEGREE];
        out[..letters.len()].copy_from_slice(letters);
        Some(FrameColumn { letters: out, degree: letters.len() })
    }

    /// The number of fields in the word: 1 for a field, 2 for `[f_a, f_b]`, and so on.
    // Inlined across crates: the control law matches on the columns of a constant frame in
    // every evaluation, and folds the match only when it sees through these accessors.
    #[inline]
    pub const fn degree(&self) -> usize {
        self.degree
    }

    /// True for a field (degree 1).
    #[inline]
    pub const fn is_field(&self) -> bool {
        self.degree == 1
    }

    /// The field indices, innermost first: `[a, b, c]` for `[[f_a, f_b], f_c]`.
    #[inline]
    pub fn letters(&self) -> &[usize] {
        &self.letters[..self.degree]
    }

    /// The `k`-th field index of the word (innermost first); `None` beyond its degree.
    #[inline]
    pub const fn letter(&self, k: usize) -> Option<usize> {
        if k < self.degree {
            Some(self.letters[k])
        } else {
            None
        }
    }

    /// The word without its last field (`[f_a, f_b]` for `[[f_a, f_b], f_c]`), so that the
    /// column is `[prefix, f_last]`; `None` for a field.
    pub fn prefix(&self) -> Option<Self> {
        (self.degree > 1).then(|| {
            let mut p = *self;
            p.degree -= 1;
            p.letters[p.degree] = 0;
            p
        })
    }

    /// The last (outermost) field index.
    #[inline]
    pub const fn last(&self) -> usize {
        self.letters[self.degree - 1]
    }

    /// True when every field index is below `m` (the number of fields).
    pub fn fields_below(&self, m: usize) -> bool {
        self.letters().iter().all(|&i| i < m)
    }

    /// The column written with field names, `[[drive, steer], drive]`; an index without a
    /// name is written `f{index + 1}`.
    pub fn named<'a>(&'a self, names: &'a [&'a str]) -> Named<'a> {
        Named { column: self, names }
    }
}

/// A [`FrameColumn`] displayed with field names (from [`FrameColumn::named`]).
#[derive(Clone, Copy, Debug)]
pub struct Named<'a> {
    column: &'a FrameColumn,
    names: &'a [&'a str],
}

impl fmt::Display for Named<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let letters = self.column.letters();
        for _ in 1..letters.len() {
            f.write_str("[")?;
        }
        for (k, &i) in letters.iter().enumerate() {
            if k > 0 {
                f.write_str(", ")?;
            }
            match self.names.get(i) {
                Some(name) => f.write_str(name)?,
                None => write!(f, "f{}", i + 1)?,
            }
            if k > 0 {
                f.write_str("]")?;
            }
        }
        Ok(())
    }
}

/// Written with the paper's names, `[[f1, f2], f1]` (fields counted from 1).
impl fmt::Display for FrameColumn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.named(&[]).fmt(f)
    }
}

/// Written as the Rust that builds it, `FrameColumn::word([0, 1, 0])`.
impl fmt::Debug for FrameColumn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "FrameColumn::word({:?})", self.letters())
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use std::format;

    use super::*;

    #[test]
    fn words_know_their_degree_letters_and_prefix() {
        let c = FrameColumn::word([0, 1, 0]);
        assert_eq!(c.degree(), 3);
        assert_eq!(c.letters(), &[0, 1, 0]);
        assert_eq!(c.last(), 0);
        assert_eq!(c.letter(1), Some(1));
        assert_eq!(c.letter(3), None);
        assert_eq!(c.prefix(), Some(FrameColumn::bracket(0, 1)));
        assert_eq!(FrameColumn::bracket(0, 1).prefix(), Some(FrameColumn::field(0)));
        assert_eq!(FrameColumn::field(2).prefix(), None);
        assert!(FrameColumn::field(2).is_field());
        assert!(!c.is_field());
        assert_eq!(FrameColumn::from_letters(&[0, 1, 0]), Some(c));
        assert_eq!(FrameColumn::from_letters(&[]), None);
        assert_eq!(FrameColumn::from_letters(&[0, 1, 0, 1, 0]), None);
        assert_eq!(FrameColumn::word([0, 1, 1, 0]).degree(), 4);
        assert!(c.fields_below(2));
        assert!(!c.fields_below(1));
    }

    #[test]
    fn equal_words_are_equal_whatever_their_history() {
        // A prefix clears the dropped letter, so it equals the word built directly.
        assert_eq!(FrameColumn::word([3, 2, 1]).prefix(), Some(FrameColumn::bracket(3, 2)));
        assert_ne!(FrameColumn::bracket(0, 1), FrameColumn::bracket(1, 0));
        assert_ne!(FrameColumn::field(0), FrameColumn::bracket(0, 0));
        // Lower degrees first, then by letters.
        assert!(FrameColumn::field(5) < FrameColumn::bracket(0, 1));
        assert!(FrameColumn::bracket(0, 2) < FrameColumn::bracket(1, 0));
        assert!(FrameColumn::bracket(4, 4) < FrameColumn::word([0, 0, 0]));
    }

    #[test]
    fn columns_are_written_left_normed() {
        let names = ["drive", "steer"];
        assert_eq!(format!("{}", FrameColumn::field(1).named(&names)), "steer");
        assert_eq!(format!("{}", FrameColumn::bracket(0, 1).named(&names)), "[drive, steer]");
        assert_eq!(
            format!("{}", FrameColumn::word([0, 1, 0]).named(&names)),
            "[[drive, steer], drive]"
        );
        assert_eq!(format!("{}", FrameColumn::word([0, 1, 1, 0])), "[[[f1, f2], f2], f1]");
        assert_eq!(format!("{:?}", FrameColumn::word([0, 1, 0])), "FrameColumn::word([0, 1, 0])");
    }
}
