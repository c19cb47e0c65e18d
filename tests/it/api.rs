//! The public API of the published crates, item by item, against the lists in `tests/api/`:
//! an item added, removed or changed in signature fails this test until the list is updated
//! (`LIESTAB_BLESS_API=1 cargo test -p liestab-tests --test it api::`), so that the surface
//! changes only on purpose, in a diff a reviewer reads.
//!
//! The lists come from rustdoc's JSON output through the `public-api` crate. That output is
//! unstable: on a stable toolchain it needs `RUSTC_BOOTSTRAP=1`, and `public-api` reads the
//! format of one range of toolchains (a newer rustc may need a newer `public-api`).

use std::path::{Path, PathBuf};
use std::process::Command;

/// The crates whose API users reach: the facade, the runtime it re-exports and the C ABI's
/// support crate (the proc macros are the facade's `system`, `potential` and `export_c`; the
/// symbolic engine is internal).
const CRATES: [&str; 4] = ["liestab", "liestab-runtime", "liestab-core", "liestab-ffi"];

#[test]
fn public_api_is_the_checked_list() {
    let bless = std::env::var_os("LIESTAB_BLESS_API").is_some();
    let mut changed = Vec::new();
    for krate in CRATES {
        let listed = list_of(krate);
        let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("api").join(format!("{krate}.txt"));
        let checked = std::fs::read_to_string(&file).unwrap_or_default();
        if listed == checked {
            continue;
        }
        if bless {
            std::fs::write(&file, &listed).expect("write the API list");
        } else {
            changed.push(difference(krate, &checked, &listed));
        }
    }
    assert!(
        changed.is_empty(),
        "the public API changed; if on purpose, run `LIESTAB_BLESS_API=1 cargo test -p \
         liestab-tests --test it api::` and list the change in CHANGELOG.md\n{}",
        changed.join("\n")
    );
}

/// The public items of `krate`, one per line, sorted.
fn list_of(krate: &str) -> String {
    let json = rustdoc_json(krate);
    let api = public_api::Builder::from_rustdoc_json(&json)
        .omit_blanket_impls(true)
        .omit_auto_trait_impls(true)
        .omit_auto_derived_impls(true)
        .build()
        .unwrap_or_else(|e| {
            panic!("{}: {e} (a newer toolchain may need a newer public-api)", json.display())
        });
    api.to_string()
}

/// Runs rustdoc on `krate` with JSON output, in a target directory of its own (the test's own
/// `cargo` holds the workspace's).
fn rustdoc_json(krate: &str) -> PathBuf {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("../api");
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("../Cargo.toml");
    let out = Command::new(env!("CARGO"))
        .args(["rustdoc", "--quiet", "--lib", "-p", krate, "--manifest-path"])
        .arg(&manifest)
        .arg("--target-dir")
        .arg(&target)
        .args(["--", "-Z", "unstable-options", "--output-format", "json"])
        .env("RUSTC_BOOTSTRAP", "1")
        .env_remove("RUSTDOCFLAGS")
        .output()
        .expect("run cargo rustdoc");
    assert!(
        out.status.success(),
        "cargo rustdoc -p {krate}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    target.join("doc").join(format!("{}.json", krate.replace('-', "_")))
}

/// The lines only in `checked` (removed) and only in `listed` (added).
fn difference(krate: &str, checked: &str, listed: &str) -> String {
    let old: std::collections::BTreeSet<&str> = checked.lines().collect();
    let new: std::collections::BTreeSet<&str> = listed.lines().collect();
    let mut out = format!("{krate}:");
    for line in old.difference(&new) {
        out += &format!("\n  - {line}");
    }
    for line in new.difference(&old) {
        out += &format!("\n  + {line}");
    }
    out
}
