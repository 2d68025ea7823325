//! The design constructions (`src/design/`): one module per construction.
//!
//! * `direct`: the (2, 1) patch from first-order Hermite data (§5, Fig. 8–10);
//! * `reduce`: lower degree for reference planes through generators or
//!   tangent planes (§5);
//! * `trim`: trimmed (N, 1) patches with non-planar boundaries (§5);
//! * `class3`: conics on class-3 developables and the cubic developable
//!   through two conics (§5, eq. 14–16);
//! * `envelope`: the developable connecting two curves, traced (§6);
//! * `free`: the developables duality gives for free (§2).

mod class3;
mod direct;
mod envelope;
mod free;
mod hermite;
mod reduce;
mod trim;
