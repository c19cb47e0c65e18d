//! The core's parse, validate and expand steps return a `Result` for every input: random token
//! streams and random mutations of valid systems give `Ok` or an `Err` with a span, never a
//! panic.

use std::str::FromStr;

use liestab_symbolic::{expand_potential_system, expand_system};
use proc_macro2::TokenStream;
use proptest::prelude::*;

const CAR: &str = "state = [x, y, theta, phi], fields = { drive: [cos(theta) * cos(phi), \
    sin(theta) * cos(phi), sin(phi), 0], steer: [0, 0, 0, 1] }, frame = [drive, steer, \
    [drive, steer], [[drive, steer], drive]]";

const CAR_AUTO: &str = "state = [x, y, theta, phi], fields = { drive: [cos(theta) * cos(phi), \
    sin(theta) * cos(phi), sin(phi), 0], steer: [0, 0, 0, 1] }, frame = auto";

/// A frame with a bracket of degree 4, so that mutations reach its checks.
const CHAINED5: &str = "state = [x1, x2, x3, x4, x5], fields = { f1: [1, 0, x2, x3, x4], \
    f2: [0, 1, 0, 0, 0] }, frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]]";

/// Potentials, with and without the time.
const POTENTIALS: [&str; 2] = [
    "state = [x, y, theta], time = t, value = (x - r) * (x - r) + ln(1 + y * y) / (1 + t * t) + theta",
    "state = [x, y], value = powi(x, 2) / 2 + 1 / sqrt(x * x + y * y - r * r)",
];

/// The potential macro's `Result` for `attr` on `item`: never a panic.
fn check_potential(attr: &str, item: &str) -> Result<(), TestCaseError> {
    let (Ok(attr), Ok(item)) = (TokenStream::from_str(attr), TokenStream::from_str(item)) else {
        return Ok(());
    };
    match expand_potential_system(attr, item) {
        Ok(tokens) => prop_assert!(!tokens.is_empty()),
        Err(e) => prop_assert!(!e.to_compile_error().is_empty()),
    }
    Ok(())
}

const UNICYCLE_ITEM: &str = "pub struct Unicycle { pub r: f64, k: u8 }";

/// Tokens that the DSL uses, and some that it does not.
const ALPHABET: &[&str] = &[
    "state", "fields", "frame", "=", ",", ":", "[", "]", "{", "}", "(", ")", "x", "y", "theta",
    "phi", "r", "k", "pi", "drive", "steer", "sin", "cos", "tan", "sec", "powi", "powf", "pow",
    "atan2", "sqrt", "ln", "exp", "abs", "+", "-", "*", "/", "^", "%", "0", "1", "2", "-1", "1.5",
    "1e400", "0.0", "\"s\"", "'c'", ".", ";", "::", "r#type", "if", "fn", "#", "!", "&", "1_000",
    "2f64", "3u8", "x.sin()", "1/0", "ln(0)", "auto", "time", "value", "t",
];

fn check(attr: &str, item: &str) -> Result<(), TestCaseError> {
    let (Ok(attr), Ok(item)) = (TokenStream::from_str(attr), TokenStream::from_str(item)) else {
        return Ok(()); // not even tokens: the compiler would reject it before the macro runs
    };
    match expand_system(attr, item) {
        Ok(e) => {
            prop_assert!(!e.tokens.is_empty());
        }
        Err(e) => {
            let _ = e.span();
            prop_assert!(!e.to_compile_error().is_empty());
            prop_assert!(!e.to_string().is_empty());
        }
    }
    Ok(())
}

/// `base`'s tokens with `edits` applied: `(position, alphabet index, 0 remove / 1 insert /
/// 2 replace)`.
fn mutated(base: &str, edits: &[(usize, usize, u8)]) -> Vec<String> {
    let mut tokens: Vec<String> = TokenStream::from_str(base)
        .unwrap()
        .to_string()
        .split_whitespace()
        .map(String::from)
        .collect();
    for &(pos, sym, op) in edits {
        let pos = pos % (tokens.len() + 1);
        match op {
            0 if pos < tokens.len() => {
                tokens.remove(pos);
            }
            1 => tokens.insert(pos, ALPHABET[sym].to_string()),
            _ if pos < tokens.len() => tokens[pos] = ALPHABET[sym].to_string(),
            _ => {}
        }
    }
    tokens
}

/// Balances brackets so that most random sequences lex.
fn balance(tokens: &[&str]) -> String {
    let mut out = String::new();
    let mut open = Vec::new();
    for t in tokens {
        match *t {
            "[" | "{" | "(" => open.push(match *t {
                "[" => "]",
                "{" => "}",
                _ => ")",
            }),
            "]" | "}" | ")" => {
                if open.last() == Some(t) {
                    open.pop();
                } else {
                    continue;
                }
            }
            _ => {}
        }
        out.push_str(t);
        out.push(' ');
    }
    while let Some(c) = open.pop() {
        out.push_str(c);
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 3000,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x1e57_ab1e),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_token_streams_never_panic(ids in prop::collection::vec(0..ALPHABET.len(), 0..60)) {
        let tokens: Vec<&str> = ids.iter().map(|&i| ALPHABET[i]).collect();
        check(&balance(&tokens), UNICYCLE_ITEM)?;
    }

    #[test]
    fn mutated_systems_never_panic(
        edits in prop::collection::vec((0usize..200, 0..ALPHABET.len(), 0u8..3), 1..6),
        base in 0usize..3,
    ) {
        let tokens = mutated([CAR, CAR_AUTO, CHAINED5][base], &edits);
        let refs: Vec<&str> = tokens.iter().map(String::as_str).collect();
        check(&balance(&refs), UNICYCLE_ITEM)?;
        check(&refs.join(" "), "struct S;")?;
    }

    #[test]
    fn random_items_never_panic(ids in prop::collection::vec(0..ALPHABET.len(), 0..20)) {
        let tokens: Vec<&str> = ids.iter().map(|&i| ALPHABET[i]).collect();
        check(CAR, &balance(&tokens))?;
        check(CAR, &format!("struct S {{ {} }}", balance(&tokens)))?;
    }

    #[test]
    fn mutated_potentials_never_panic(
        edits in prop::collection::vec((0usize..200, 0..ALPHABET.len(), 0u8..3), 1..6),
        base in 0usize..2,
    ) {
        let tokens = mutated(POTENTIALS[base], &edits);
        let refs: Vec<&str> = tokens.iter().map(String::as_str).collect();
        check_potential(&balance(&refs), UNICYCLE_ITEM)?;
        check_potential(&refs.join(" "), "struct S;")?;
    }
}

/// Found by the UI test: the time used but not declared once reached the printer.
#[test]
fn an_undeclared_time_is_an_error() {
    let attr = TokenStream::from_str("state = [x], value = x * t").unwrap();
    let item = TokenStream::from_str("struct S;").unwrap();
    let err = expand_potential_system(attr, item).expect_err("`t` is not declared");
    assert!(err.to_string().starts_with("`t` is not declared"), "{err}");
}
