//! How one run of a sweep ended, and its name in a table's `outcome` column.

use crate::sim::verdict::Verdict;

/// How one run of a sweep ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RunOutcome {
    /// The run reached `t_end`; its verdict.
    Finished(Verdict),
    /// The run stopped early (singular frame, non-finite state, norm bound, ...): the message.
    Stopped(String),
    /// The controller could not be built (invalid parameters or frequencies): the message.
    Invalid(String),
}

/// The five ways a run ends, without their values.
#[derive(Clone, Copy, PartialEq)]
enum Ending {
    Converged,
    Settled,
    Diverged,
    Stopped,
    Invalid,
}

/// Each ending's name: the one table that names are written from and read back with.
const NAMES: [(Ending, &str); 5] = [
    (Ending::Converged, "converged"),
    (Ending::Settled, "settled"),
    (Ending::Diverged, "diverged"),
    (Ending::Stopped, "stopped"),
    (Ending::Invalid, "invalid"),
];

/// What a table's row holds besides the outcome's name, to rebuild it.
pub(crate) struct RowFigures {
    pub(crate) initial_error: f64,
    pub(crate) final_error: f64,
    pub(crate) practical_radius: f64,
    pub(crate) message: String,
}

impl RunOutcome {
    fn ending(&self) -> Ending {
        match self {
            RunOutcome::Finished(Verdict::Converged { .. }) => Ending::Converged,
            RunOutcome::Finished(Verdict::Settled { .. }) => Ending::Settled,
            RunOutcome::Finished(Verdict::Diverged { .. }) => Ending::Diverged,
            RunOutcome::Stopped(_) => Ending::Stopped,
            RunOutcome::Invalid(_) => Ending::Invalid,
        }
    }

    /// `converged`, `settled`, `diverged`, `stopped` or `invalid`.
    pub fn name(&self) -> &'static str {
        let ending = self.ending();
        NAMES.iter().find(|(e, _)| *e == ending).map_or("", |(_, name)| name)
    }

    /// The outcome named `name` ([`RunOutcome::name`]) with the row's figures; `None` for an
    /// unknown name.
    pub(crate) fn from_name(name: &str, row: RowFigures) -> Option<RunOutcome> {
        let RowFigures { initial_error, final_error, practical_radius, message } = row;
        let (ending, _) = NAMES.iter().find(|(_, n)| *n == name)?;
        Some(match ending {
            Ending::Converged => {
                RunOutcome::Finished(Verdict::Converged { initial_error, final_error })
            }
            Ending::Settled => {
                RunOutcome::Finished(Verdict::Settled { initial_error, radius: practical_radius })
            }
            Ending::Diverged => {
                RunOutcome::Finished(Verdict::Diverged { initial_error, final_error })
            }
            Ending::Stopped => RunOutcome::Stopped(message),
            Ending::Invalid => RunOutcome::Invalid(message),
        })
    }
}
