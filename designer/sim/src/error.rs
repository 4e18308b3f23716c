//! The errors of the numeric crate.

/// Everything that stops a simulation, sweep or experiment before it gives a result.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A value outside its accepted range; the message names the flag.
    #[error("{0}")]
    Input(String),
    /// An output cannot be used or written.
    #[error(transparent)]
    Output(#[from] crate::output::Error),
}
