//! liestab's integration tests, one module per subject, in one test binary.

mod api;
mod auto_frame;
mod column_gains;
mod control_law;
mod defaults;
mod degree4_frames;
mod degree4_loops;
mod derivative_props;
mod docs;
mod errors;
mod examples;
mod firmware;
mod first_hour;
mod fused_solve;
mod input_limits;
mod layout;
mod limits_edges;
mod oracle;
mod oscillator_constants;
mod pictures;
mod potential;
mod refusals;
mod resonance;
mod sweep;
mod trailer_kit;
mod ui;
