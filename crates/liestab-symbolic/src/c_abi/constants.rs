//! The header's constants: the dimensions, an index per state, input and frame column, each
//! documented with its name and formula.

use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;

use super::args::Export;

/// What the header says about the system, read from its `ControlAffine` constants.
#[derive(Clone, Debug, Default)]
pub struct Names {
    /// `STATE_NAMES`.
    pub states: Vec<String>,
    /// `FIELD_NAMES`.
    pub inputs: Vec<String>,
    /// `COLUMN_NAMES`, e.g. `[drive, steer]`.
    pub columns: Vec<String>,
    /// `FIELD_FORMULAS`: field `i`'s entries.
    pub field_formulas: Vec<Vec<String>>,
    /// `FRAME_FORMULAS`: column `j`'s entries.
    pub frame_formulas: Vec<Vec<String>>,
}

/// A C identifier for a column: the field names of its bracket, upper case, joined by `_`
/// (`[[drive, steer], drive]` is `DRIVE_STEER_DRIVE`; distinct words give distinct names).
fn column_ident(column: &str) -> String {
    let words: Vec<&str> = column
        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty())
        .collect();
    words.join("_").to_uppercase()
}

fn constant(name: &str, value: usize, doc: &str) -> TokenStream {
    let ident = Ident::new(name, Span::call_site());
    quote! {
        #[doc = #doc]
        pub const #ident: usize = #value;
    }
}

/// `STATES`, `INPUTS`, then `STATE_<name>`, `INPUT_<name>` and `COLUMN_<word>` indices.
pub fn header_constants(export: &Export, names: &Names) -> TokenStream {
    let upper = export.prefix.to_uppercase();
    let list = |v: &[String]| v.join(", ");
    let mut out = constant(
        &format!("{upper}_STATES"),
        names.states.len(),
        &format!(" The number of states: {}.", list(&names.states)),
    );
    out.extend(constant(
        &format!("{upper}_INPUTS"),
        names.inputs.len(),
        &format!(" The number of inputs (fields): {}.", list(&names.inputs)),
    ));
    for (k, name) in names.states.iter().enumerate() {
        let doc = format!(" The index of the state `{name}`.");
        out.extend(constant(&format!("{upper}_STATE_{}", name.to_uppercase()), k, &doc));
    }
    for (i, name) in names.inputs.iter().enumerate() {
        let formula = names.field_formulas.get(i).map(|f| list(f)).unwrap_or_default();
        let doc = format!(" The index of the input `{name}`, whose field is [{formula}].");
        out.extend(constant(&format!("{upper}_INPUT_{}", name.to_uppercase()), i, &doc));
    }
    for (j, name) in names.columns.iter().enumerate() {
        let formula = names.frame_formulas.get(j).map(|f| list(f)).unwrap_or_default();
        let doc = format!(" The index of the frame column `{name}` = [{formula}].");
        out.extend(constant(&format!("{upper}_COLUMN_{}", column_ident(name)), j, &doc));
    }
    out
}
