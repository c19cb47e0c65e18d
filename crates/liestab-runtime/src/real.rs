//! The float types that the control law computes in.

/// The float types that generated code and the controller run on (`f32`, `f64`, and any
/// other nalgebra `RealField` that is `Copy`).
pub trait Real: nalgebra::RealField + Copy {}

impl<T: nalgebra::RealField + Copy> Real for T {}
