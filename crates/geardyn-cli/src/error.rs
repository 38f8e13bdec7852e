//! The CLI's error type. Every message names what failed (file, key, value), the rule, and
//! what to do; `main` prints it as one paragraph and exits non-zero.

/// Why a command could not run: the case model's errors (every message names the file, key or
/// value, the rule and the fix), or failed cases of a sweep.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A file, a key, an override, the model or a usage rule (the library's error as it is).
    #[error(transparent)]
    Case(#[from] CaseError),

    /// Some cases of a sweep failed (their rows are written); exit code 1.
    #[error("{0}")]
    CasesFailed(String),
}

pub use geardyn_case::{CaseError, InvalidKey};

impl From<InvalidKey> for CliError {
    fn from(k: InvalidKey) -> Self {
        CliError::Case(CaseError::Invalid(k))
    }
}

impl CliError {
    /// A usage error (exit 2): what cannot be done as asked and what to do.
    pub fn usage(message: impl Into<String>) -> CliError {
        CliError::Case(CaseError::Usage(message.into()))
    }

    /// The library's reason for rejecting what was being built (exit 2).
    pub fn model(context: impl Into<String>, source: geardyn::Error) -> CliError {
        CliError::Case(CaseError::Model { context: context.into(), source })
    }

    /// Process exit code: 2 for bad input (case, key, override, usage), 1 for I/O failures and
    /// for sweeps with failed cases.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Case(CaseError::Io { .. }) | CliError::CasesFailed(_) => 1,
            _ => 2,
        }
    }
}

/// Result alias of the CLI.
pub type CliResult<T> = Result<T, CliError>;
