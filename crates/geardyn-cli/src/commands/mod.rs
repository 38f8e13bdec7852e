//! One module per subcommand.

pub mod analyze;
pub mod compare;
pub mod dataset;
pub mod examples;
pub mod friction;
pub mod geometry;
pub mod modes;
pub mod response;
pub mod shell;
pub mod simulate;
pub mod ste;
pub mod stiffness;
pub mod sweep;
pub mod wear;
