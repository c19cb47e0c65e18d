//! The second phase of [`System::build`](crate::System::build): the fields' formulas lowered
//! into the graph, each field checked for its number of entries and for vanishing.

use super::attr::FieldDef;
use super::errors::Errors;
use super::item::StructInfo;
use super::lower::{lower, Scope};
use crate::expr::{Graph, Id};

/// `fields[i][k]`, entry `k` of field `i`, for every field; `None` if any field has an error
/// (each one recorded in `errors`).
pub fn lower_fields(
    graph: &mut Graph,
    defs: &[FieldDef],
    state_names: &[String],
    info: &StructInfo,
    errors: &mut Errors,
) -> Option<Vec<Vec<Id>>> {
    let n = state_names.len();
    let scope =
        Scope { state: state_names, params: &info.params, other_fields: &info.other_fields };
    let mut fields: Vec<Option<Vec<Id>>> = Vec::with_capacity(defs.len());
    for f in defs {
        if f.entries.len() != n && n > 0 {
            errors.push(
                f.span,
                format!(
                    "field `{}` has {} entr{} but the state has {n} variable{} ({})",
                    f.name,
                    f.entries.len(),
                    if f.entries.len() == 1 { "y" } else { "ies" },
                    if n == 1 { "" } else { "s" },
                    state_names.join(", ")
                ),
            );
        }
        let entries: Vec<Option<Id>> =
            f.entries.iter().map(|e| lower(graph, e, &scope, errors)).collect();
        let entries: Option<Vec<Id>> = entries.into_iter().collect();
        match entries {
            Some(es) if es.len() == n => {
                if n > 0 && es.iter().all(|&e| graph.is_zero(e)) {
                    errors.push(
                        f.name.span(),
                        format!(
                            "field `{}` is identically zero, so its input does nothing",
                            f.name
                        ),
                    );
                }
                fields.push(Some(es));
            }
            _ => fields.push(None),
        }
    }
    fields.into_iter().collect()
}
