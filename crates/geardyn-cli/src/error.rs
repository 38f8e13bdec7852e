//! The CLI's error type. Every message names what failed (file, key, value), the rule, and
//! what to do; `main` prints it as one paragraph and exits non-zero.

use std::path::PathBuf;

/// Why a command could not run.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A file could not be read or written.
    #[error("cannot {action} `{path}`: {source}")]
    Io {
        /// "read", "write", "create" …
        action: &'static str,
        /// The file concerned.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },

    /// The case file is not valid TOML or does not fit the schema (unknown key, wrong type).
    /// The message from the TOML parser carries line, column and a caret under the fault.
    #[error("case file `{path}` is not valid: {message}")]
    Parse {
        /// The case file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },

    /// A `--set` override could not be applied.
    #[error("--set {arg}: {message}")]
    Override {
        /// The argument as given.
        arg: String,
        /// What is wrong with it and what to do.
        message: String,
    },

    /// A key has a value outside its rule.
    #[error("{0}")]
    Invalid(#[from] InvalidKey),

    /// The case is well-formed but describes something the model rejects.
    #[error("{context}: {source}")]
    Model {
        /// What was being built.
        context: String,
        /// The library's reason.
        source: geardyn::Error,
    },

    /// Some cases of a sweep failed (their rows are written); exit code 1.
    #[error("{0}")]
    CasesFailed(String),

    /// Anything else that stops a command (a named example that does not exist, …).
    #[error("{0}")]
    Usage(String),
}

pub use geardyn_case::InvalidKey;

impl From<geardyn_case::CaseError> for CliError {
    /// The case model's errors keep their messages; only the exit code is the CLI's.
    fn from(e: geardyn_case::CaseError) -> Self {
        use geardyn_case::CaseError as E;
        match e {
            E::Io { action, path, source } => CliError::Io { action, path, source },
            E::Parse { path, message } => CliError::Parse { path, message },
            E::Override { arg, message } => CliError::Override { arg, message },
            E::Invalid(k) => CliError::Invalid(k),
            E::Model { context, source } => CliError::Model { context, source },
            E::Usage(message) => CliError::Usage(message),
        }
    }
}

impl CliError {
    /// Process exit code: 2 for bad input (case, key, override, usage), 1 for I/O failures and
    /// for sweeps with failed cases.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Io { .. } | CliError::CasesFailed(_) => 1,
            _ => 2,
        }
    }
}

/// Result alias of the CLI.
pub type CliResult<T> = Result<T, CliError>;
