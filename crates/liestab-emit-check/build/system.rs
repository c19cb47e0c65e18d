//! Systems: their frame columns, and the code written for each (the macro invocation, the
//! oracle) and for the checkers.

use std::fmt::Write as _;

use crate::expr::{Ex, Names, FUNCTIONS};
use crate::STATES_PER_SYSTEM;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Col {
    Field(usize),
    Degree2(usize, usize),
    Degree3(usize, usize, usize),
    Degree4(usize, usize, usize, usize),
}

impl Col {
    pub(crate) fn rust(self) -> String {
        match self {
            Col::Field(i) => format!("::liestab::FrameColumn::field({i})"),
            Col::Degree2(a, b) => format!("::liestab::FrameColumn::bracket({a}, {b})"),
            Col::Degree3(a, b, c) => format!("::liestab::FrameColumn::word([{a}, {b}, {c}])"),
            Col::Degree4(a, b, c, d) => {
                format!("::liestab::FrameColumn::word([{a}, {b}, {c}, {d}])")
            }
        }
    }

    pub(crate) fn dsl(self, f: &[String]) -> String {
        match self {
            Col::Field(i) => f[i].clone(),
            Col::Degree2(a, b) => format!("[{}, {}]", f[a], f[b]),
            Col::Degree3(a, b, c) => format!("[[{}, {}], {}]", f[a], f[b], f[c]),
            Col::Degree4(a, b, c, d) => format!("[[[{}, {}], {}], {}]", f[a], f[b], f[c], f[d]),
        }
    }

    /// The word of `letters` (1 to 4 fields).
    pub(crate) fn of(letters: &[usize]) -> Option<Col> {
        Some(match *letters {
            [i] => Col::Field(i),
            [a, b] => Col::Degree2(a, b),
            [a, b, c] => Col::Degree3(a, b, c),
            [a, b, c, d] => Col::Degree4(a, b, c, d),
            _ => return None,
        })
    }
}

pub(crate) struct Sys {
    pub(crate) name: String,
    pub(crate) doc: String,
    pub(crate) names: Names,
    pub(crate) param_values: Vec<f64>,
    pub(crate) fields: Vec<Vec<Ex>>,
    pub(crate) frame: Vec<Col>,
    /// The macro's arguments.
    pub(crate) attr: String,
    /// Adds a type parameter and a non-`f64` field to the struct.
    pub(crate) generic: bool,
}

impl Sys {
    pub(crate) fn count(&self, pred: &dyn Fn(&Ex) -> bool) -> usize {
        let mut c = 0;
        for e in self.fields.iter().flatten() {
            e.visit(&mut |x| c += usize::from(pred(x)));
        }
        c
    }
}

pub(crate) fn write_system(out: &mut String, s: &Sys) {
    let (n, m) = (s.names.state.len(), s.fields.len());
    let name = &s.name;
    let generics = if s.generic { "<Tag>" } else { "" };
    let _ = writeln!(out, "/// {}", s.doc);
    let _ = writeln!(out, "#[liestab::system(\n{}\n)]", s.attr.trim_end());
    out.push_str("#[derive(Clone)]\n");
    if s.names.params.is_empty() && !s.generic {
        let _ = writeln!(out, "pub struct {name};");
    } else {
        let _ = writeln!(out, "pub struct {name}{generics} {{");
        for p in &s.names.params {
            let _ = writeln!(out, "    pub {p}: f64,");
        }
        if s.generic {
            let _ = writeln!(out, "    pub tag: ::core::marker::PhantomData<Tag>,");
        }
        out.push_str("}\n");
    }
    let _ = writeln!(
        out,
        "impl{generics} ::liestab_emit_check::Oracle<{n}, {m}> for {name}{generics} {{"
    );
    let cols: Vec<String> = s.frame.iter().map(|c| c.rust()).collect();
    let _ =
        writeln!(out, "    const COLUMNS: [::liestab::FrameColumn; {n}] = [{}];", cols.join(", "));
    let _ = writeln!(out, "    const SOURCE: &'static str = r####\"{}\"####;", s.attr.trim_end());
    let _ = writeln!(
        out,
        "    fn oracle_fields<D: ::liestab_emit_check::Scalar>(&self, x: &[D; {n}]) -> [[D; {n}]; {m}] {{"
    );
    out.push_str("        [\n");
    for f in &s.fields {
        let entries: Vec<String> = f.iter().map(|e| e.rust(&s.names)).collect();
        let _ = writeln!(out, "            [{}],", entries.join(", "));
    }
    out.push_str("        ]\n    }\n}\n\n");
}

pub(crate) fn write_checker(
    out: &mut String,
    func: &str,
    what: &str,
    systems: &[Sys],
    seed_base: u64,
) {
    let comparisons: usize = systems
        .iter()
        .map(|s| {
            let (n, m) = (s.names.state.len(), s.fields.len());
            STATES_PER_SYSTEM * 2 * n * (n + m)
        })
        .sum();
    let upper = func.trim_start_matches("check_").to_uppercase();
    let _ = writeln!(out, "/// Number of systems that [`{func}`] checks.");
    let _ = writeln!(out, "pub const {upper}_SYSTEMS: usize = {};", systems.len());
    let _ = writeln!(out, "/// Number of comparisons with num-dual that [`{func}`] makes.");
    let _ = writeln!(out, "pub const {upper}_COMPARISONS: usize = {comparisons};");
    let _ = writeln!(out, "/// Checks {what} at {STATES_PER_SYSTEM} random states each.");
    let _ = writeln!(out, "pub fn {func}(report: &mut ::liestab_emit_check::Report) {{");
    for (i, s) in systems.iter().enumerate() {
        let mut init: Vec<String> = s
            .names
            .params
            .iter()
            .zip(&s.param_values)
            .map(|(p, v)| format!("{p}: {v:?}"))
            .collect();
        let ty = if s.generic {
            init.push("tag: ::core::marker::PhantomData".into());
            format!("{}::<u8>", s.name)
        } else {
            s.name.clone()
        };
        let value = if init.is_empty() { ty } else { format!("{ty} {{ {} }}", init.join(", ")) };
        // Brackets of degree 4 need the oracle's third derivatives.
        let degree4 = s.frame.iter().any(|c| matches!(c, Col::Degree4(..)));
        let check = if degree4 { "check_system_degree4" } else { "check_system" };
        let _ = writeln!(
            out,
            "    ::liestab_emit_check::{check}(&{value}, {:?}, {}, {STATES_PER_SYSTEM}, report);",
            s.name,
            seed_base + i as u64
        );
    }
    out.push_str("}\n\n");
}

pub(crate) fn function_uses(systems: &[Sys]) -> Vec<(&'static str, usize)> {
    FUNCTIONS
        .iter()
        .map(|&f| {
            (f, systems.iter().map(|s| s.count(&|e| matches!(e, Ex::Call(g, ..) if *g == f))).sum())
        })
        .collect()
}
