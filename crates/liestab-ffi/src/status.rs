//! The status code every entry point returns. This file holds only the enum: the header
//! generator hands it to cbindgen as it is, so the C enum is this one, variant for variant.

/// What an entry point did: `OK` (0) or why it refused. Every error of the Rust API maps to
/// one code (`status_message` gives a sentence for it; `last_error` the full message).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Done.
    Ok = 0,
    /// A pointer argument is NULL.
    NullPointer = 1,
    /// A pointer argument is not aligned for its type.
    MisalignedPointer = 2,
    /// The storage given to `init` is smaller than `controller_size()`.
    StorageTooSmall = 3,
    /// `create` needs an allocator: the library was built without `std` (use `init`).
    NoAllocator = 4,
    /// `inputs` or `coefficients` before a successful `sample` (or after a failed one).
    NotSampled = 5,
    /// A setting is out of range: gamma, a column gain, eps, max_condition, a target entry, an
    /// input limit or an amplitude weight (not positive, not finite, or not representable
    /// in the controller's float type).
    InvalidParameter = 10,
    /// The frequencies break the rules (count, kind, positivity, distinctness, resonances).
    InvalidFrequency = 11,
    /// The frame F(x) is singular, or too badly conditioned, at the target.
    SingularAtTarget = 12,
    /// The frame F(x) is not finite at the target (a NaN or infinite parameter).
    NonFiniteFrameAtTarget = 13,
    /// The system cannot be controlled as declared (too many states, a frame column without
    /// a law).
    UnsupportedSystem = 14,
    /// The potential does not fit the system or is not finite at the target.
    InvalidPotential = 15,
    /// F(x) is singular or badly conditioned at the sampled state.
    SingularFrame = 20,
    /// The state has a NaN or infinite entry.
    NonFiniteState = 21,
    /// The potential's gradient is not finite at the state.
    NonFiniteGradient = 22,
    /// The time is not finite, or so large that the oscillators' phase is lost (pass the time
    /// since the last sample).
    InvalidTime = 23,
    /// An input overflows the controller's float type.
    Overflow = 24,
    /// The input limits cannot be met in the controller's float type.
    LimitsUnreachable = 25,
    /// A fixed-step loop was asked for no step or too many.
    InvalidSteps = 26,
    /// A panic was caught at the boundary (a bug in liestab: please report it).
    Panic = 99,
}
