//! Which [`Status`] each error of the Rust API is, and the static message of each status.

use core::ffi::CStr;

use liestab_runtime::{BuildError, ControlError};

use crate::status::Status;

impl Status {
    /// Every status, in code order (for tables and tests).
    pub const ALL: [Status; 20] = [
        Status::Ok,
        Status::NullPointer,
        Status::MisalignedPointer,
        Status::StorageTooSmall,
        Status::NoAllocator,
        Status::NotSampled,
        Status::InvalidParameter,
        Status::InvalidFrequency,
        Status::SingularAtTarget,
        Status::NonFiniteFrameAtTarget,
        Status::UnsupportedSystem,
        Status::InvalidPotential,
        Status::SingularFrame,
        Status::NonFiniteState,
        Status::NonFiniteGradient,
        Status::InvalidTime,
        Status::Overflow,
        Status::LimitsUnreachable,
        Status::InvalidSteps,
        Status::Panic,
    ];

    /// The status of a code, if it is one (C may pass any integer).
    pub fn from_code(code: i32) -> Option<Status> {
        Status::ALL.into_iter().find(|s| *s as i32 == code)
    }

    /// The status of a build error (exhaustive: a new variant must be given a code here).
    pub fn of_build(e: &BuildError) -> Status {
        match e {
            BuildError::InvalidParameter { .. }
            | BuildError::InvalidSetting { .. }
            | BuildError::NonFiniteTarget { .. } => Status::InvalidParameter,
            BuildError::Frequency(_) | BuildError::DegenerateFrequency { .. } => {
                Status::InvalidFrequency
            }
            BuildError::SingularAtTarget { .. } => Status::SingularAtTarget,
            BuildError::NonFiniteFrameAtTarget { .. } => Status::NonFiniteFrameAtTarget,
            BuildError::TooManyStates { .. } | BuildError::InvalidFrame { .. } => {
                Status::UnsupportedSystem
            }
            BuildError::PotentialState { .. } | BuildError::NonFiniteGradientAtTarget { .. } => {
                Status::InvalidPotential
            }
        }
    }

    /// The status of a control error (exhaustive, as [`Status::of_build`]).
    pub fn of_control<const N: usize>(e: &ControlError<N>) -> Status {
        match e {
            ControlError::SingularFrame { .. } => Status::SingularFrame,
            ControlError::NonFiniteState { .. } => Status::NonFiniteState,
            ControlError::NonFiniteGradient { .. } => Status::NonFiniteGradient,
            ControlError::InvalidTime { .. } => Status::InvalidTime,
            ControlError::Overflow { .. } => Status::Overflow,
            ControlError::LimitsUnreachable { .. } => Status::LimitsUnreachable,
            ControlError::InvalidSteps { .. } => Status::InvalidSteps,
        }
    }

    /// One sentence for the status, NUL-terminated, static.
    pub fn message(self) -> &'static CStr {
        match self {
            Status::Ok => c"ok",
            Status::NullPointer => c"a pointer argument is NULL",
            Status::MisalignedPointer => c"a pointer argument is not aligned for its type",
            Status::StorageTooSmall => c"the storage is smaller than controller_size()",
            Status::NoAllocator => {
                c"create needs an allocator: the library was built without std (use init)"
            }
            Status::NotSampled => c"no valid sample: call sample first (the last one failed)",
            Status::InvalidParameter => c"a setting is out of range",
            Status::InvalidFrequency => c"the frequencies break the rules",
            Status::SingularAtTarget => c"the frame F(x) is singular at the target",
            Status::NonFiniteFrameAtTarget => c"the frame F(x) is not finite at the target",
            Status::UnsupportedSystem => c"the system cannot be controlled as declared",
            Status::InvalidPotential => c"the potential does not fit the system",
            Status::SingularFrame => c"the frame F(x) is singular or badly conditioned",
            Status::NonFiniteState => c"the state is not finite",
            Status::NonFiniteGradient => c"the potential's gradient is not finite",
            Status::InvalidTime => c"the time is not finite or too large for the period",
            Status::Overflow => c"an input overflows the controller's float type",
            Status::LimitsUnreachable => c"the input limits cannot be met",
            Status::InvalidSteps => c"invalid number of RK4 steps",
            Status::Panic => c"internal error: a panic was caught (please report it)",
        }
    }
}
