//! The front end: from the attribute's tokens and the struct to lowered formulas and frame
//! words, with every mistake reported at its tokens.
//!
//! * [`attr`]: parsing the attribute's arguments into a syntax tree that keeps every span;
//! * [`item`]: the struct, whose named `f64` fields are the parameters;
//! * [`validate`]: every key present, the declared names valid;
//! * [`lower`]: one expression into the graph; [`fields`]: every field's formulas;
//! * [`frame`]: a written frame's columns as bracket words;
//! * [`potential`]: `#[liestab::potential]`'s attribute, lowered with its gradient;
//! * [`errors`]: collecting several errors, and "did you mean" hints.

pub mod attr;
pub mod errors;
pub mod fields;
pub mod frame;
pub mod item;
pub mod lower;
pub mod potential;
pub mod validate;
