//! A validated system: names, fields and frame columns as graph nodes, ready for emission.
//!
//! [`System::build`] (in `build`) makes one from the parsed attribute, phase by phase.

mod build;

use crate::expr::eval::eval;
use crate::expr::{Graph, Id};
use crate::lie::auto_frame::{self, choose_frame};
use crate::lie::column::frame_line;
use crate::lie::rank::dependent_column;
use crate::rng::Sampler;

pub use crate::front::item::{struct_info, StructInfo};
pub use liestab_core::FrameColumn;

/// One column of the frame.
#[derive(Clone, Debug)]
pub struct Column {
    /// Which field or bracket.
    pub kind: FrameColumn,
    /// As the user wrote it, e.g. `[drive, steer]`.
    pub name: String,
    /// Its `n` entries.
    pub entries: Vec<Id>,
}

/// A system ready for emission.
#[derive(Clone, Debug)]
pub struct System {
    /// All expressions, shared.
    pub graph: Graph,
    /// State variable names.
    pub state: Vec<String>,
    /// Parameter names (the struct's `f64` fields).
    pub params: Vec<String>,
    /// Field names, in declared order (one per input).
    pub field_names: Vec<String>,
    /// `fields[i][k]`: entry `k` of field `i`.
    pub fields: Vec<Vec<Id>>,
    /// The frame's columns in declared order.
    pub columns: Vec<Column>,
    /// True when `frame = auto` chose the columns.
    pub frame_chosen: bool,
}

impl System {
    /// All outputs of the frame, column by column.
    pub fn frame_outputs(&self) -> Vec<Id> {
        self.columns.iter().flat_map(|c| c.entries.iter().copied()).collect()
    }

    /// All outputs of the fields, field by field.
    pub fn field_outputs(&self) -> Vec<Id> {
        self.fields.iter().flatten().copied().collect()
    }

    /// `F(x)` at one state, column-major, evaluated in `f64`.
    pub fn eval_frame(&self, state: &[f64], params: &[f64]) -> Vec<f64> {
        eval(&self.graph, &self.frame_outputs(), state, params)
    }

    /// The `frame = [...]` line of the frame that `frame = auto` chooses, if there is one.
    pub fn auto_frame(&self) -> Option<String> {
        let input = auto_frame::Fields {
            graph: &self.graph,
            fields: &self.fields,
            names: &self.field_names,
            state: &self.state,
            params: self.params.len(),
        };
        choose_frame(&input).ok().map(|kinds| frame_line(&kinds, &self.field_names))
    }

    /// For a written frame that is singular at the origin (at every parameter draw) while
    /// `frame = auto` finds a regular one there: that frame's `frame = [...]` line.
    pub fn origin_suggestion(&self) -> Option<String> {
        if self.frame_chosen {
            return None;
        }
        let n = self.state.len();
        let mut rng = Sampler::default();
        let origin = vec![0.0; n];
        let singular = (0..4).all(|_| {
            let f = self.eval_frame(&origin, &rng.params(self.params.len()));
            f.iter().any(|v| !v.is_finite()) || dependent_column(&f, n).is_some()
        });
        if !singular {
            return None;
        }
        self.auto_frame().filter(|line| *line != self.frame_line())
    }

    /// The `frame = [...]` line that writes this system's frame in the attribute.
    pub fn frame_line(&self) -> String {
        let kinds: Vec<FrameColumn> = self.columns.iter().map(|c| c.kind).collect();
        frame_line(&kinds, &self.field_names)
    }
}
