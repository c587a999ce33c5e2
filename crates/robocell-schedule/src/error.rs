//! The one error type of the scheduling crate.
//!
//! Only malformed input is an error. A cycle that cannot run (a no-wait machine the
//! robot cannot reach in time, a load onto a full machine) is a valid question with the
//! answer "infeasible", so it is an [`crate::Evaluation`] with a reason, never an error.

/// Malformed input: the message names the argument and the offending entry.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScheduleError {
    /// An argument has the wrong shape or value.
    #[error("{argument}: {message}")]
    Input {
        /// The argument's name as the caller spells it (`travel_empty`, `order` …).
        argument: String,
        /// What is wrong, with the expected and the actual value.
        message: String,
    },
}

impl ScheduleError {
    /// An input error about `argument`.
    pub fn input(argument: impl Into<String>, message: impl Into<String>) -> Self {
        ScheduleError::Input {
            argument: argument.into(),
            message: message.into(),
        }
    }
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, ScheduleError>;
