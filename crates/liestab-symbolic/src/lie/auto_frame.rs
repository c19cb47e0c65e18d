//! `frame = auto`: choosing `n` frame columns among the fields and their brackets up to
//! degree 4, regular at the origin and at sample states near it.
//!
//! The candidates are the Hall basis elements that the control law covers
//! ([`frame_candidates`]), added one degree at a time: the
//! fields (degree 1), then `[f_i, f_j]` (degree 2) only if the fields cannot make a frame, then
//! `[[f_i, f_j], f_k]` (degree 3) only if the fields and the brackets of degree 2 cannot, then
//! the brackets of degree 4 of two fields (`[[[f_i, f_j], f_i], f_i]`, `[[[f_i, f_j], f_i],
//! f_j]`, `[[[f_i, f_j], f_j], f_j]`) only if those of degree 3 and lower cannot. Each
//! candidate is evaluated at [`SAMPLES`] parameter draws in `[0.5, 2]`, each at the origin and
//! at a state with coordinates in `[-SAMPLE_RADIUS, SAMPLE_RADIUS]`. A search picks columns
//! one at a time: among the candidates independent of those already picked at every point,
//! the lowest degree, then (in degree 4) a bracket whose prefix is picked (`[[[a, b], c], d]`
//! extending a column `[[a, b], c]`), then the best conditioning (the largest smallest sine,
//! over the points, of the angle between the candidate and the span of those picked), then the
//! earliest in Hall order. Scores that agree to [`SCORE_QUANTUM`] tie. When that greedy choice
//! cannot be completed to `n` columns the search backtracks to the next choice. The result is
//! listed in Hall order.
//!
//! The prefix rule keeps brackets nested as the paper's frames are. For the robot with two
//! off-hooked trailers it picks `[[[f1, f2], f1], f1]` (with it, `det F(0) = (d0 + l1)(d0 +
//! l2)(d1 + l2) / (l1^4 l2^4)`) over `[[[f1, f2], f2], f2]`, whose prefix `[[f1, f2], f2]` is
//! `-f1` at x = 0: better conditioned at the sampled parameters, but `det F(0)` is then
//! proportional to `d0^2`, singular for a trailer hitched at the axle.

use liestab_core::FrameColumn;

use super::bracket::BracketCache;
use super::column::column_name;
use super::hall::{frame_candidates, MAX_FRAME_DEGREE};
use super::rank::{rank, Basis};
use crate::expr::eval::eval;
use crate::expr::{Graph, Id};
use crate::rng::Sampler;

/// Sample states besides the origin.
pub const SAMPLES: usize = 8;
/// Every coordinate of a sample state lies in `[-SAMPLE_RADIUS, SAMPLE_RADIUS]`.
pub const SAMPLE_RADIUS: f64 = 0.5;
/// A column is independent of others at a point when the sine of its angle to their span is
/// above this. Far below what the runtime accepts (condition numbers up to `1e10`) would need.
const MIN_SINE: f64 = 1e-6;
/// A column vanishes at a point when its norm is at most this fraction of the largest
/// field's there (exact zeros at the origin, such as `x1 e5`, evaluate to rounding noise).
const VANISH: f64 = 1e-9;
/// Conditioning scores (sines, in `[0, 1]`) that agree to this much tie.
pub const SCORE_QUANTUM: f64 = 1e-6;
/// Search steps (partial frames examined) before the search gives up. The greedy path alone
/// takes `n`; backtracking is for fields whose brackets degenerate at some samples.
const SEARCH_BUDGET: usize = 5_000;

/// The system's fields, as the search needs them.
pub struct Fields<'a> {
    /// The graph holding the fields; the search brackets them in a copy.
    pub graph: &'a Graph,
    /// `fields[i][k]`: entry `k` of field `i`.
    pub fields: &'a [Vec<Id>],
    /// Field names, for messages.
    pub names: &'a [String],
    /// State variable names, for messages.
    pub state: &'a [String],
    /// How many parameters the expressions use.
    pub params: usize,
}

/// One point at which the candidates are compared.
struct Point {
    x: Vec<f64>,
    p: Vec<f64>,
    origin: bool,
    /// The largest field norm there: what "vanishes" is relative to.
    scale: f64,
}

/// A candidate column with its direction at every point.
struct Candidate {
    kind: FrameColumn,
    /// Symbolically zero: never evaluated.
    zero: bool,
    /// Its `n` entries.
    entries: Vec<Id>,
    /// Unit direction per point; `None` where it vanishes or is not finite.
    at: Vec<Option<Vec<f64>>>,
}

/// Chooses the frame, in Hall order, or explains why there is none.
pub fn choose_frame(sys: &Fields) -> Result<Vec<FrameColumn>, String> {
    let n = sys.fields.first().map_or(0, Vec::len);
    let points = sample_points(sys, n)?;
    let mut graph = sys.graph.clone();
    let mut brackets = BracketCache::default();
    let mut cands: Vec<Candidate> = Vec::new();
    let mut exhausted = false;
    for d in 1..=MAX_FRAME_DEGREE {
        for kind in frame_candidates(sys.fields.len(), d) {
            cands.push(candidate(&mut graph, sys.fields, &mut brackets, kind));
        }
        evaluate(&graph, &mut cands, &points, n);
        let mut search = Search { cands: &cands, n, steps: 0, exhausted: false };
        let mut chosen = Vec::with_capacity(n);
        let mut excluded = vec![false; cands.len()];
        let bases = vec![Basis::default(); points.len()];
        if search.run(&bases, &mut chosen, &mut excluded) {
            chosen.sort_unstable();
            return Ok(chosen.into_iter().map(|c| cands[c].kind).collect());
        }
        exhausted |= search.exhausted;
    }
    Err(no_frame_message(sys, &cands, &points, n, exhausted))
}

/// The origin and the sample states, each with a parameter draw. Samples where a field is not
/// finite are dropped; the origin is required.
fn sample_points(sys: &Fields, n: usize) -> Result<Vec<Point>, String> {
    let outputs: Vec<Id> = sys.fields.iter().flatten().copied().collect();
    let mut rng = Sampler::default();
    let mut points = Vec::with_capacity(2 * SAMPLES);
    for _ in 0..SAMPLES {
        let x = rng.state(n, SAMPLE_RADIUS);
        let p = rng.params(sys.params);
        points.push(Point { x: vec![0.0; n], p: p.clone(), origin: true, scale: 0.0 });
        points.push(Point { x, p, origin: false, scale: 0.0 });
    }
    let mut kept = Vec::with_capacity(points.len());
    for mut point in points {
        let vals = eval(sys.graph, &outputs, &point.x, &point.p);
        if let Some(bad) = vals.iter().position(|v| !v.is_finite()) {
            if point.origin {
                return Err(format!(
                    "`frame = auto` chooses a frame that is regular at x = 0, but field `{}` is not finite there (its entry for `{}`); shift the state so that the target is a point where the fields are defined, or write the frame",
                    sys.names.get(bad / n.max(1)).map_or("?", String::as_str),
                    sys.state.get(bad % n.max(1)).map_or("?", String::as_str),
                ));
            }
            continue;
        }
        point.scale = vals
            .chunks(n.max(1))
            .map(|f| f.iter().map(|v| v * v).sum::<f64>().sqrt())
            .fold(f64::MIN_POSITIVE, f64::max);
        kept.push(point);
    }
    Ok(kept)
}

/// The candidate `kind`, its entries added to `graph`.
fn candidate(
    graph: &mut Graph,
    fields: &[Vec<Id>],
    brackets: &mut BracketCache,
    kind: FrameColumn,
) -> Candidate {
    let entries = brackets.entries(graph, fields, kind);
    let zero = entries.iter().all(|&e| graph.is_zero(e));
    Candidate { kind, zero, entries, at: Vec::new() }
}

/// Evaluates every candidate not yet evaluated, at every point.
fn evaluate(graph: &Graph, cands: &mut [Candidate], points: &[Point], n: usize) {
    let pending: Vec<usize> = (0..cands.len()).filter(|&c| cands[c].at.is_empty()).collect();
    let outputs: Vec<Id> = pending
        .iter()
        .filter(|&&c| !cands[c].zero)
        .flat_map(|&c| cands[c].entries.iter().copied())
        .collect();
    for &c in &pending {
        cands[c].at = Vec::with_capacity(points.len());
    }
    for point in points {
        let vals = eval(graph, &outputs, &point.x, &point.p);
        let mut chunks = vals.chunks(n.max(1));
        for &c in &pending {
            let unit =
                if cands[c].zero { None } else { chunks.next().and_then(|v| unit(v, point)) };
            cands[c].at.push(unit);
        }
    }
}

/// `v` scaled to unit length, or `None` where it vanishes or is not finite.
fn unit(v: &[f64], point: &Point) -> Option<Vec<f64>> {
    let norm = v.iter().map(|a| a * a).sum::<f64>().sqrt();
    (norm.is_finite() && norm > VANISH * point.scale).then(|| v.iter().map(|a| a / norm).collect())
}

/// A depth-first search over partial frames, best choice first.
struct Search<'a> {
    cands: &'a [Candidate],
    n: usize,
    steps: usize,
    exhausted: bool,
}

/// A candidate independent of the partial frame at every point.
struct Choice {
    cand: usize,
    degree: usize,
    /// A bracket of degree 4 whose prefix (the bracket of degree 3 it extends) is not among
    /// the columns picked: tried after those whose prefix is.
    unprefixed: bool,
    /// Smallest sine over the points, quantized.
    score: i64,
    /// Its part orthogonal to the partial frame, and that part's norm, per point.
    residuals: Vec<(Vec<f64>, f64)>,
}

impl Search<'_> {
    /// Extends `chosen` (whose span at every point is `bases`) to `n` columns; `excluded`
    /// marks candidates that an earlier sibling's subtree already covered.
    fn run(&mut self, bases: &[Basis], chosen: &mut Vec<usize>, excluded: &mut [bool]) -> bool {
        if chosen.len() == self.n {
            return true;
        }
        if self.steps >= SEARCH_BUDGET {
            self.exhausted = true;
            return false;
        }
        self.steps += 1;
        let mut choices = self.choices(bases, chosen, excluded);
        if !self.completable(&choices, bases.len(), self.n - chosen.len()) {
            return false;
        }
        choices.sort_by_key(|c| (c.degree, c.unprefixed, std::cmp::Reverse(c.score), c.cand));
        let mut newly_excluded = Vec::new();
        for choice in choices {
            let next: Vec<Basis> =
                bases.iter().zip(choice.residuals).map(|(b, (v, norm))| b.with(v, norm)).collect();
            chosen.push(choice.cand);
            if self.run(&next, chosen, excluded) {
                return true;
            }
            chosen.pop();
            // Frames with this column were all tried; the later siblings need not.
            excluded[choice.cand] = true;
            newly_excluded.push(choice.cand);
            if self.exhausted {
                break;
            }
        }
        for c in newly_excluded {
            excluded[c] = false;
        }
        false
    }

    fn choices(&self, bases: &[Basis], chosen: &[usize], excluded: &[bool]) -> Vec<Choice> {
        let mut out = Vec::new();
        'cand: for (c, cand) in self.cands.iter().enumerate() {
            if cand.zero || excluded[c] || chosen.contains(&c) {
                continue;
            }
            let mut residuals = Vec::with_capacity(bases.len());
            let mut worst = f64::INFINITY;
            for (basis, at) in bases.iter().zip(&cand.at) {
                let Some(unit) = at else { continue 'cand };
                let (v, sine) = basis.residual(unit);
                if sine <= MIN_SINE {
                    continue 'cand;
                }
                worst = worst.min(sine);
                residuals.push((v, sine));
            }
            let score = (worst / SCORE_QUANTUM).round() as i64;
            let degree = cand.kind.degree();
            let unprefixed = degree == 4
                && !chosen.iter().any(|&k| Some(self.cands[k].kind) == cand.kind.prefix());
            out.push(Choice { cand: c, degree, unprefixed, score, residuals });
        }
        out
    }

    /// Whether the choices span `needed` more directions at every point: a necessary
    /// condition for completing the frame, which cuts hopeless branches early.
    fn completable(&self, choices: &[Choice], points: usize, needed: usize) -> bool {
        if choices.len() < needed {
            return false;
        }
        (0..points).all(|p| {
            let units: Vec<Vec<f64>> = choices
                .iter()
                .map(|c| {
                    let (v, norm) = &c.residuals[p];
                    v.iter().map(|a| a / norm).collect()
                })
                .collect();
            let refs: Vec<&[f64]> = units.iter().map(Vec::as_slice).collect();
            rank(&refs, MIN_SINE, needed) >= needed
        })
    }
}

/// Why no frame exists: the span at the origin, what was tried, and what lies beyond.
fn no_frame_message(
    sys: &Fields,
    cands: &[Candidate],
    points: &[Point],
    n: usize,
    exhausted: bool,
) -> String {
    let name = |c: &Candidate| format!("`{}`", column_name(c.kind, sys.names));
    let origins: Vec<usize> = (0..points.len()).filter(|&p| points[p].origin).collect();
    let spanned = origins
        .iter()
        .map(|&p| {
            let units: Vec<&[f64]> =
                cands.iter().filter_map(|c| c.at.get(p).and_then(|u| u.as_deref())).collect();
            rank(&units, MIN_SINE, n)
        })
        .min()
        .unwrap_or(0);
    let vanishing = |c: &Candidate| !c.zero && origins.iter().any(|&p| c.at[p].is_none());
    let tried: Vec<String> = cands.iter().filter(|c| !c.zero && !vanishing(c)).map(name).collect();
    let mut notes = Vec::new();
    let at_origin: Vec<String> = cands.iter().filter(|c| vanishing(c)).map(name).collect();
    if !at_origin.is_empty() {
        let vanish = verb(at_origin.len(), "vanishes", "vanish");
        notes.push(format!("{} {vanish} at x = 0", list(&at_origin)));
    }
    let zero: Vec<String> = cands.iter().filter(|c| c.zero).map(name).collect();
    if !zero.is_empty() {
        notes.push(format!("{} {} identically zero", list(&zero), verb(zero.len(), "is", "are")));
    }
    let tried = if tried.is_empty() { "none".to_string() } else { tried.join(", ") };
    let notes = if notes.is_empty() { String::new() } else { format!("; {}", notes.join("; ")) };
    if spanned < n {
        let three =
            if sys.fields.len() >= 3 { ", or of degree 4 of three or more fields" } else { "" };
        format!(
            "`frame = auto` found no frame: the fields and their brackets up to degree 4 span {spanned} of {n} directions at x = 0 (tried {tried}{notes}). Either the system is not controllable near x = 0, or it needs brackets that liestab's control law does not cover: of degree 5 or more (as the chained form of order 6 or a car with three trailers do){three}. The law's frame columns are fields, `[a, b]`, `[[a, b], c]` and the brackets of degree 4 of two fields, `[[[a, b], a], a]`, `[[[a, b], a], b]` and `[[[a, b], b], b]`"
        )
    } else {
        let gave_up = if exhausted {
            format!(" (the search stopped after {SEARCH_BUDGET} steps)")
        } else {
            String::new()
        };
        format!(
            "`frame = auto` found no frame: the fields and their brackets up to degree 4 span all {n} directions at x = 0, but no {n} of them are independent at every sampled state near it (|x_k| <= {SAMPLE_RADIUS}){gave_up}; tried {tried}{notes}. Write the frame by hand"
        )
    }
}

/// `` `a`, `b` and `c` ``.
fn list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// The verb that agrees with a subject of `count` items: `one` for a single item, else `many`.
fn verb(count: usize, one: &'static str, many: &'static str) -> &'static str {
    if count == 1 {
        one
    } else {
        many
    }
}
