//! The C ABI's integration tests in one binary: the entry points as C calls them, and an
//! `export_c!` expansion.

mod entry;
mod export;
