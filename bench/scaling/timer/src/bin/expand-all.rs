//! Prints the expansion of every `#[liestab::system(...)]` and `#[liestab::potential(...)]`
//! struct in the given Rust files, one after the other, each headed by `== FILE: NAME`: to
//! check that a change of the symbolic core leaves the expansions of the project's systems
//! unchanged (run it built against both versions and compare the outputs).
//!
//! `liestab-scaling-expand-all FILE...`

use std::process::ExitCode;

use liestab_symbolic::expand::{expand_potential_system, expand_str};
use proc_macro2::TokenStream;
use quote::ToTokens;
use syn::visit::Visit;

/// The structs with one of the two attributes: (struct name, potential?, attr, item).
struct Found {
    out: Vec<(String, bool, String, String)>,
}

impl<'ast> Visit<'ast> for Found {
    fn visit_item_struct(&mut self, s: &'ast syn::ItemStruct) {
        for (k, attr) in s.attrs.iter().enumerate() {
            let path: Vec<String> =
                attr.path().segments.iter().map(|p| p.ident.to_string()).collect();
            let potential = match path.iter().map(String::as_str).collect::<Vec<_>>()[..] {
                ["liestab", "system"] => false,
                ["liestab", "potential"] => true,
                _ => continue,
            };
            let Ok(list) = attr.meta.require_list() else { continue };
            let mut item = s.clone();
            item.attrs.remove(k);
            self.out.push((
                s.ident.to_string(),
                potential,
                list.tokens.to_string(),
                item.into_token_stream().to_string(),
            ));
        }
        syn::visit::visit_item_struct(self, s);
    }
}

fn main() -> ExitCode {
    let mut failed = false;
    for file in std::env::args().skip(1) {
        let Ok(src) = std::fs::read_to_string(&file) else {
            eprintln!("{file}: unreadable");
            failed = true;
            continue;
        };
        let Ok(ast) = syn::parse_file(&src) else { continue };
        let mut found = Found { out: Vec::new() };
        found.visit_file(&ast);
        for (name, potential, attr, item) in found.out {
            println!("== {file}: {name}");
            let tokens = if potential {
                let parsed: Result<(TokenStream, TokenStream), _> =
                    attr.parse().and_then(|a| item.parse().map(|i| (a, i)));
                parsed
                    .map_err(|e| e.to_string())
                    .and_then(|(a, i)| expand_potential_system(a, i).map_err(|e| e.to_string()))
            } else {
                expand_str(&attr, &item).map(|e| e.tokens).map_err(|e| e.to_string())
            };
            match tokens {
                Ok(t) => println!("{t}"),
                Err(e) => println!("error: {e}"),
            }
        }
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
