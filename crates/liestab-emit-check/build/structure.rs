//! The frame of a random system: which fields are columns and which brackets, of degree 1 to
//! 3 ([`structure`]) or with one of degree 4 ([`structure_degree4`]).

use crate::rng::Rng;
use crate::system::Col;

/// The frame of a random system: which fields are columns and which brackets, in an order of
/// coordinates that makes the base fields below give a triangular frame.
pub(crate) struct Structure {
    /// `coord[i]`: the coordinate of visible field `i`.
    pub(crate) coord: Vec<Option<usize>>,
    /// Columns in coordinate order.
    pub(crate) columns: Vec<Col>,
}

pub(crate) fn structure(rng: &mut Rng, n: usize, m: usize) -> Structure {
    loop {
        let v = rng.range(1, m.min(n));
        let mut order: Vec<usize> = (0..m).collect();
        rng.shuffle(&mut order);
        let mut coord = vec![None; m];
        for (c, &i) in order[..v].iter().enumerate() {
            coord[i] = Some(c);
        }
        let mut columns: Vec<Col> = order[..v].iter().map(|&i| Col::Field(i)).collect();
        let brackets = n - v;
        let mut pairs = Vec::new();
        for a in 0..m {
            for b in a + 1..m {
                if coord[a].is_some() || coord[b].is_some() {
                    pairs.push(if rng.chance(0.5) { (a, b) } else { (b, a) });
                }
            }
        }
        rng.shuffle(&mut pairs);
        if brackets > 0 && pairs.is_empty() {
            continue;
        }
        let k1 = if brackets == 0 { 0 } else { rng.range(1, brackets.min(pairs.len())) };
        let mut triples = Vec::new();
        for &(a, b) in &pairs[..k1] {
            for c in 0..m {
                triples.push(if rng.chance(0.7) { (a, b, c) } else { (b, a, c) });
            }
        }
        rng.shuffle(&mut triples);
        let k2 = brackets - k1;
        if triples.len() < k2 {
            continue;
        }
        columns.extend(pairs[..k1].iter().map(|&(a, b)| Col::Degree2(a, b)));
        columns.extend(triples[..k2].iter().map(|&(a, b, c)| Col::Degree3(a, b, c)));
        let involved = |i: usize| {
            columns.iter().any(|c| match *c {
                Col::Field(f) => f == i,
                Col::Degree2(a, b) => a == i || b == i,
                Col::Degree3(a, b, c) => a == i || b == i || c == i,
                Col::Degree4(..) => unreachable!("no degree 4 here"),
            })
        };
        if (0..m).all(involved) {
            return Structure { coord, columns };
        }
    }
}

/// The frame of a random system with one bracket of degree 4, `[[[a, b], c], d]` with `c` and
/// `d` among `a` and `b` (the words that the control law covers), and its prefixes
/// `[[a, b], c]` and `[a, b]` (the base fields need them): with one of `a`, `b` visible
/// (`n = 4`), and for `n = 5` the other one visible too, a second bracket of degree 3, or
/// (`m = 3`) the third field visible.
pub(crate) fn structure_degree4(rng: &mut Rng, n: usize, m: usize) -> Structure {
    let mut order: Vec<usize> = (0..m).collect();
    rng.shuffle(&mut order);
    let (a, b) = (order[0], order[1]);
    let (c, d) = (rng.pick(&[a, b]), rng.pick(&[a, b]));
    let shown = rng.pick(&[a, b]);
    let other = if shown == a { b } else { a };
    let mut visible = vec![shown];
    let mut second_degree3 = None;
    if n == 5 {
        if m == 3 {
            visible.push(order[2]);
        } else if rng.chance(0.5) {
            visible.push(other);
        } else {
            second_degree3 = Some(if c == a { b } else { a });
        }
    }
    let mut coord = vec![None; m];
    let mut columns = Vec::with_capacity(n);
    for (k, &i) in visible.iter().enumerate() {
        coord[i] = Some(k);
        columns.push(Col::Field(i));
    }
    columns.push(Col::Degree2(a, b));
    columns.push(Col::Degree3(a, b, c));
    columns.extend(second_degree3.map(|e| Col::Degree3(a, b, e)));
    columns.push(Col::Degree4(a, b, c, d));
    Structure { coord, columns }
}
