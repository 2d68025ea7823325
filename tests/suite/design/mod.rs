//! The design constructions (`src/design/`): one module per construction.
mod direct;
//!
//! * `reduce`: lower degree for reference planes through generators or
//!   tangent planes (§5);
//! * `trim`: trimmed (N, 1) patches with non-planar boundaries (§5).

mod reduce;
mod trim;
mod class3;
mod free;
