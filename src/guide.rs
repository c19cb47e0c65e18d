//! The README and the guide's chapters (docs/guide) as doctests: every Rust block in them is
//! compiled and run by `cargo test --doc`, so that no example in the docs can rot.

/// README.md.
#[doc = include_str!("../README.md")]
mod readme {}

macro_rules! chapters {
    ($($name:ident => $file:literal,)*) => {
        $(
            #[doc = include_str!(concat!("../docs/guide/src/", $file))]
            mod $name {}
        )*
    };
}

chapters! {
    introduction => "introduction.md",
    getting_started => "getting-started.md",
    declaring_systems => "declaring-systems.md",
    controllers => "controllers.md",
    accuracy => "accuracy.md",
    input_limits => "input-limits.md",
    potentials => "potentials.md",
    sweeps => "sweeps.md",
    microcontrollers => "microcontrollers.md",
    c_abi => "c-abi.md",
    performance => "performance.md",
    paper => "paper.md",
}
