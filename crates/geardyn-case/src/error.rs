//! The case model's error: every message names what failed (file, key, value), the rule, and
//! what to do. Front ends (the CLI, the Python module) show it as one paragraph; the Python
//! module maps [`InvalidKey`]'s fields onto `CaseError.key/.value/.rule/.fix`.

use std::path::PathBuf;

/// Why a case could not be read, checked, built or run.
#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    /// A file could not be read.
    #[error("cannot {action} `{path}`: {source}")]
    Io {
        /// "read case file", "read the stiffness table" …
        action: &'static str,
        /// The file concerned.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },

    /// The case text is not valid TOML or does not fit the schema (unknown key, wrong type).
    /// The message from the TOML parser carries line, column and a caret under the fault.
    #[error("case file `{path}` is not valid: {message}")]
    Parse {
        /// The case file (or the name given to a case built from text or a value).
        path: PathBuf,
        /// The parser's message and what to do.
        message: String,
    },

    /// An override `key.path=value` could not be applied.
    #[error("--set {arg}: {message}")]
    Override {
        /// The override as given.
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

    /// A request that cannot be carried out as given (a sweep variation written wrongly, …).
    #[error("{0}")]
    Usage(String),
}

/// A case-file key whose value breaks a rule.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("`{key} = {value}`: {rule}; {fix}")]
pub struct InvalidKey {
    /// Key path, e.g. `pinion.teeth`.
    pub key: String,
    /// The value as the user wrote it (or `(missing)`).
    pub value: String,
    /// The rule it breaks.
    pub rule: String,
    /// What to do.
    pub fix: String,
}

impl CaseError {
    /// The key path the error is about, when it is about one key: the key of an
    /// [`InvalidKey`], or the `key.path` of the override `key.path=value` that failed (the
    /// whole argument when it has no `=`).
    pub fn key(&self) -> Option<&str> {
        match self {
            CaseError::Invalid(k) => Some(&k.key),
            CaseError::Override { arg, .. } => {
                Some(arg.split_once('=').map_or(arg.as_str(), |(k, _)| k).trim())
            }
            _ => None,
        }
    }

    /// A [`CaseError::Model`] with its context.
    pub fn model(context: impl Into<String>) -> impl FnOnce(geardyn::Error) -> CaseError {
        let context = context.into();
        move |source| CaseError::Model { context, source }
    }
}

/// Result alias of the case model.
pub type CaseResult<T> = Result<T, CaseError>;
