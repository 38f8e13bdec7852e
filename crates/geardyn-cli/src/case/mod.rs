//! What the CLI reads besides case files (which the library reads and checks,
//! `geardyn_case::load`): the shipped examples embedded in the binary, and numeric CSV columns.

pub mod columns;
pub mod examples;
