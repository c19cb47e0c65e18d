//! Times the expansion of one `#[liestab::system(...)]` attribute, read from a file, by calling
//! the symbolic core as the macro does, phase by phase: parsing, building the system
//! (validation, lowering, derivatives, brackets, the solve's plan) and emitting the
//! implementation (CSE, block inverses, tokens). Prints one JSON object with the least and
//! median time of each phase over the repetitions and the emitted code's measures.
//!
//! `liestab-scaling-timer ATTR_FILE [REPETITIONS]`; with `LIESTAB_SCALING_DUMP=FILE` it also
//! writes the expanded tokens to FILE (to read the emitted code).

use std::process::ExitCode;
use std::str::FromStr;
use std::time::Instant;

use liestab_symbolic::emit::{emit_impl, EmitStats};
use liestab_symbolic::front::attr::parse_attr;
use liestab_symbolic::system::struct_info;
use liestab_symbolic::System;
use proc_macro2::{Span, TokenStream};

/// One expansion's phase times in milliseconds, and what it produced.
struct Run {
    parse_ms: f64,
    build_ms: f64,
    emit_ms: f64,
    tokens_bytes: usize,
    stats: EmitStats,
    dag_nodes: usize,
    frame_line: String,
}

fn ms(since: Instant) -> f64 {
    since.elapsed().as_secs_f64() * 1e3
}

/// Expands the attribute once, timing each phase.
fn expand_once(attr_src: &str) -> Result<Run, String> {
    let start = Instant::now();
    let attr = TokenStream::from_str(attr_src).map_err(|e| e.to_string())?;
    let strukt: syn::ItemStruct = syn::parse_str("pub struct S;").map_err(|e| e.to_string())?;
    let info = struct_info(&strukt).map_err(|e| e.to_string())?;
    let parsed = parse_attr(attr).map_err(|e| e.to_string())?;
    let parse_ms = ms(start);
    let start = Instant::now();
    let system = System::build(parsed, &info, Span::call_site()).map_err(|e| e.to_string())?;
    let build_ms = ms(start);
    let start = Instant::now();
    let (tokens, stats) = emit_impl(&system, &strukt).map_err(|e| e.to_string())?;
    let text = tokens.to_string();
    let tokens_bytes = text.len();
    if let Ok(dump) = std::env::var("LIESTAB_SCALING_DUMP") {
        std::fs::write(&dump, &text).map_err(|e| format!("{dump}: {e}"))?;
    }
    let emit_ms = ms(start);
    let dag_nodes = system.graph.len();
    let frame_line = system.frame_line();
    Ok(Run { parse_ms, build_ms, emit_ms, tokens_bytes, stats, dag_nodes, frame_line })
}

/// The least and the median of `v`.
fn least_and_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[0], v[v.len() / 2])
}

fn json_phase(name: &str, v: Vec<f64>) -> String {
    let (least, median) = least_and_median(v);
    format!("\"{name}_ms\": {least:.4}, \"{name}_median_ms\": {median:.4}")
}

fn report(runs: &[Run]) -> String {
    let first = &runs[0];
    let phase = |f: fn(&Run) -> f64| runs.iter().map(f).collect::<Vec<_>>();
    let fused = first.stats.fused.as_ref().map_or(0, |o| o.total());
    format!(
        "{{{}, {}, {}, {}, \"tokens_bytes\": {}, \"dag_nodes\": {}, \"fields_ops\": {}, \
         \"frame_ops\": {}, \"fused_ops\": {}, \"fused\": {}, \"not_fused_because\": \"{}\", \
         \"frame_line\": \"{}\"}}",
        json_phase("total", phase(|r| r.parse_ms + r.build_ms + r.emit_ms)),
        json_phase("parse", phase(|r| r.parse_ms)),
        json_phase("build", phase(|r| r.build_ms)),
        json_phase("emit", phase(|r| r.emit_ms)),
        first.tokens_bytes,
        first.dag_nodes,
        first.stats.fields.total(),
        first.stats.frame.total(),
        fused,
        first.stats.fused.is_some(),
        first.stats.solve.as_ref().map_or(String::new(), |u| format!("{u:?}").replace('"', "'")),
        first.frame_line.replace('"', "'"),
    )
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let Some(path) = args.get(1) else {
        eprintln!("usage: liestab-scaling-timer ATTR_FILE [REPETITIONS]");
        return ExitCode::FAILURE;
    };
    let reps: usize = args.get(2).and_then(|r| r.parse().ok()).unwrap_or(5).max(1);
    let src = match std::fs::read_to_string(path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{path}: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut runs = Vec::with_capacity(reps);
    for _ in 0..reps {
        match expand_once(&src) {
            Ok(r) => runs.push(r),
            Err(e) => {
                eprintln!("{path}: expansion failed: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    println!("{}", report(&runs));
    ExitCode::SUCCESS
}
