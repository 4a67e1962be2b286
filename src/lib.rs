//! circumnav: a lab for vector-field guidance of fixed-wing UAVs that circle
//! a moving ground target at a standoff radius while avoiding obstacles.
//!
//! The maths is the seed paper's, corrected and set out in `docs/maths.md`;
//! a comment citing `maths §N` (or `maths §N.M`) means section N (or
//! subsection N.M) of that document. Dependencies point one way: [`field`] ←
//! [`sim`] ← everything that does I/O.

pub mod decl;
pub mod field;
pub mod output;
pub mod presets;
pub mod record;
pub mod render;
pub mod report;
pub mod sim;
pub mod sweep;
pub mod ui;
