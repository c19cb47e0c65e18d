//! C ABI support for liestab's controllers: what `liestab::export_c!` expands to calls this
//! crate. A C program gets a controller for one declared system through a header that
//! cbindgen generates (module `header`, feature `header`, in a build script), with status codes for every error.
//!
//! - `status.rs`, `status_map.rs`: [`Status`], which error is which code, the messages;
//! - `settings.rs`, `from_settings.rs`: [`Settings`], the plain C struct a controller is
//!   built from, and the builder calls it stands for;
//! - `handle.rs`: [`Handle`], the controller behind a C handle (safe code);
//! - `raw.rs`: every read and write through a C pointer (the only `unsafe` code);
//! - `entry.rs`: the entry points the exported functions call, each behind `guard.rs`;
//! - `names.rs`: the system's names as static C strings;
//! - `header.rs` (feature `header`): the header, generated with cbindgen.
//!
//! Without the default `std` feature the crate is `no_std` and allocation-free: `init`
//! builds a controller into the caller's storage (`create` then returns
//! [`Status::NoAllocator`]).

#![cfg_attr(not(feature = "std"), no_std)]
// Unsafe only where a C pointer is read or written (`raw.rs`, which allows it).
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod entry;
mod from_settings;
mod guard;
mod handle;
#[cfg(feature = "header")]
pub mod header;
pub mod names;
mod raw;
mod settings;
mod status;
mod status_map;

pub use handle::Handle;
pub use liestab_macros::export_c;
pub use settings::Settings;
pub use status::Status;

/// Items the generated code refers to; not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use liestab_runtime::ControlAffine;

    /// The number of states of `S` (`N` and `M` inferred from its one implementation).
    pub const fn states<S: ControlAffine<N, M>, const N: usize, const M: usize>() -> usize {
        N
    }

    /// The number of inputs of `S`.
    pub const fn inputs<S: ControlAffine<N, M>, const N: usize, const M: usize>() -> usize {
        M
    }
}
