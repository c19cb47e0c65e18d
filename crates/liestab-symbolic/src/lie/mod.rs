//! Lie brackets and the frame: the bracket and its cache (`bracket`), the Hall basis (`hall`),
//! the automatic choice of a frame (`auto_frame`), numerical rank (`rank`) and columns
//! written with the fields' names (`column`).
//!
//! A frame column is a bracket word of the fields ([`FrameColumn`](liestab_core::FrameColumn)),
//! named by its **degree**, the number of fields in it: the field `f_a` has degree 1,
//! `[f_a, f_b]` degree 2, `[[f_a, f_b], f_c]` degree 3 and `[[[f_a, f_b], f_c], f_d]` degree 4,
//! the highest the control law supports ([`hall::MAX_FRAME_DEGREE`]), for two fields only
//! ([`hall::law_covers`]).

pub mod auto_frame;
pub mod bracket;
pub mod column;
pub mod hall;
pub mod rank;
