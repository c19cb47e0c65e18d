//! Expansion time of `#[liestab::system]` (parse, validate, differentiate, CSE, plan and invert
//! the solve's blocks, emit), by calling the symbolic core directly, with the operation counts
//! of the emitted code (`fused`: the symbolic part of `fused_rhs`).
//!
//! `cargo bench -p liestab-symbolic --bench expansion`

use std::hint::black_box;
use std::str::FromStr;

use criterion::{criterion_group, criterion_main, Criterion};
use liestab_symbolic::expand_system;
use proc_macro2::TokenStream;

const CAR: &str = include_str!("../tests/data/car.txt");

const UNDERWATER: &str = include_str!("../tests/data/underwater.txt");

const STRESS: &str = include_str!("../tests/data/stress.txt");

/// `attr` with its written frame replaced by `frame = auto`.
fn auto(attr: &str) -> String {
    let start = attr.find("frame = [").expect("a written frame");
    format!("{}frame = auto", &attr[..start])
}

fn bench(c: &mut Criterion) {
    let written = [("car", CAR), ("underwater_vehicle", UNDERWATER), ("stress_8x3", STRESS)];
    let chosen: Vec<(String, String)> =
        written.iter().map(|(name, attr)| (format!("{name}_auto"), auto(attr))).collect();
    let all = written.iter().map(|&(n, a)| (n.to_string(), a.to_string())).chain(chosen);
    for (name, attr) in all {
        let attr = TokenStream::from_str(&attr).expect("tokens");
        let item = TokenStream::from_str("pub struct S;").expect("tokens");
        let e = expand_system(attr.clone(), item.clone()).expect("expands");
        println!(
            "{name}: {}; {} DAG nodes; fields {}; frame {}; fields+frame {}; fused {}; {} bytes of code",
            e.system.frame_line(),
            e.system.graph.len(),
            e.stats.fields,
            e.stats.frame,
            e.stats.joint,
            e.stats.fused.as_ref().map_or_else(|| format!("not specialised ({:?})", e.stats.solve), |o| o.to_string()),
            e.tokens.to_string().len()
        );
        c.bench_function(&format!("expand/{name}"), |b| {
            b.iter(|| {
                expand_system(black_box(attr.clone()), black_box(item.clone())).map(|e| e.tokens)
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
