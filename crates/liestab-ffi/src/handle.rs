//! The controller behind the C handle: the Rust controller, the coefficients held since the
//! last sample, and the last error (for its full message). Safe code only: the pointers are
//! turned into these values in `raw.rs`.

use core::fmt;

use liestab_runtime::{BuildError, ControlAffine, ControlError, Controller, Real};
use nalgebra::SVector;

use crate::settings::Settings;
use crate::status::Status;

/// What `sample` holds for the period: the time, the state and the coefficients `a(x)`.
#[derive(Clone, Copy, Debug)]
struct Held<T, const N: usize> {
    t: T,
    x: SVector<T, N>,
    a: SVector<T, N>,
}

/// The last refusal, kept for its full message.
#[derive(Clone, Debug)]
enum Last<const N: usize> {
    None,
    Status(Status),
    Control(ControlError<N>),
}

/// One exported controller: what the C handle points to.
#[derive(Clone, Debug)]
pub struct Handle<S, const N: usize, const M: usize, T> {
    controller: Controller<S, N, M, T>,
    /// `1 / eps`, so that the time check of `inputs` needs no division.
    inv_eps: T,
    held: Option<Held<T, N>>,
    last: Last<N>,
}

/// `v` as an `f64` for messages (exact for `f32`).
fn to_f64<T: Real>(v: T) -> f64 {
    v.to_subset().unwrap_or(f64::NAN)
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Handle<S, N, M, T> {
    /// Builds the controller from the settings.
    ///
    /// # Errors
    /// The builder's [`BuildError`].
    pub fn new(settings: &Settings<N, M>, system: S) -> Result<Self, BuildError> {
        let controller = settings.build::<S, T>(system)?;
        let inv_eps = T::one() / controller.eps();
        Ok(Handle { controller, inv_eps, held: None, last: Last::None })
    }

    /// The Rust controller.
    pub fn controller(&self) -> &Controller<S, N, M, T> {
        &self.controller
    }

    /// Samples the state at `t` and holds `a(x)` for the period; a refusal drops the held
    /// coefficients (so that `inputs` cannot go on with the previous period's).
    pub fn sample(&mut self, t: T, x: [T; N]) -> Status {
        self.held = None;
        let x = SVector::from(x);
        match self.controller.coefficients(t, &x) {
            Ok(a) => {
                self.held = Some(Held { t, x, a });
                self.ok()
            }
            Err(e) => self.control_error(e),
        }
    }

    /// The inputs at `t` from the held coefficients, checked as `Sample::try_inputs` checks
    /// them: the time's phase must be kept, and every input finite.
    pub fn inputs(&mut self, t: T) -> Result<[T; M], Status> {
        let Some(held) = self.held else { return Err(self.refuse(Status::NotSampled)) };
        // NaN compares as neither less nor greater: refused too.
        let keeps_phase = (t * self.inv_eps).abs() < T::one() / T::default_epsilon();
        if !keeps_phase {
            let eps = to_f64(self.controller.eps());
            let e = ControlError::InvalidTime { t: to_f64(t), eps };
            return Err(self.control_error(e));
        }
        let u = self.controller.inputs_from_coefficients(t, &held.a);
        if u.iter().all(|v| v.is_finite()) {
            self.ok();
            Ok(u.into())
        } else {
            let x = held.x.map(to_f64);
            Err(self.control_error(ControlError::Overflow { t: to_f64(held.t), x }))
        }
    }

    /// The held coefficients `a(x(t_j))`.
    pub fn coefficients(&mut self) -> Result<[T; N], Status> {
        match self.held {
            Some(held) => Ok(held.a.into()),
            None => Err(self.refuse(Status::NotSampled)),
        }
    }

    /// `F(x)`, column `j` at `[j]`.
    pub fn frame(&mut self, x: [T; N]) -> Result<[[T; N]; N], Status> {
        let x = self.finite_state(x)?;
        Ok(self.controller.system().frame(&x).into())
    }

    /// The input fields at `x`, field `i` at `[i]`.
    pub fn fields(&mut self, x: [T; N]) -> Result<[[T; N]; M], Status> {
        let x = self.finite_state(x)?;
        Ok(self.controller.system().fields(&x).into())
    }

    /// The status of the last call (`Ok` after a success).
    pub fn last_status(&self) -> Status {
        match &self.last {
            Last::None => Status::Ok,
            Last::Status(s) => *s,
            Last::Control(e) => Status::of_control(e),
        }
    }

    /// The full message of the last call's refusal (`ok` after a success).
    pub fn last_message(&self) -> impl fmt::Display + '_ {
        LastFmt(&self.last)
    }

    fn finite_state(&mut self, x: [T; N]) -> Result<SVector<T, N>, Status> {
        let x = SVector::from(x);
        if x.iter().all(|v| v.is_finite()) {
            self.ok();
            Ok(x)
        } else {
            // No time goes with a frame or fields: the status's sentence only.
            Err(self.refuse(Status::NonFiniteState))
        }
    }

    fn ok(&mut self) -> Status {
        self.last = Last::None;
        Status::Ok
    }

    fn refuse(&mut self, status: Status) -> Status {
        self.last = Last::Status(status);
        status
    }

    fn control_error(&mut self, e: ControlError<N>) -> Status {
        let status = Status::of_control(&e);
        self.last = Last::Control(e);
        status
    }
}

/// Shows the last refusal: the Rust error's message, or the status's sentence.
struct LastFmt<'a, const N: usize>(&'a Last<N>);

impl<const N: usize> fmt::Display for LastFmt<'_, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Last::None => write!(f, "ok"),
            Last::Status(s) => write!(f, "{}", StatusFmt(*s)),
            Last::Control(e) => write!(f, "{e}"),
        }
    }
}

/// Shows a status's static sentence.
pub(crate) struct StatusFmt(pub(crate) Status);

impl fmt::Display for StatusFmt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // The sentences are ASCII literals.
        f.write_str(self.0.message().to_str().unwrap_or("?"))
    }
}
