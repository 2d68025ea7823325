//! The integration tests of `developable`: one test crate, one module per
//! subject of `src/`, each with its properties, analytic fixtures and
//! robustness tests side by side.
//!
//! * `projective`: points, planes, lines, the wedge, projectivities;
//! * `curve`: knot vectors and bases, Bézier and B-spline curves of points
//!   and of planes, derivatives, frames, projective maps, roots, osculating
//!   conics, closed forms, bad and arbitrary input;
//! * `developable`: dual curves as developables — frames, classification,
//!   line of regression, sections, convexity, continuity, the conversion to
//!   tensor-product surfaces, and their error paths;
//! * `surface`: rational surfaces (tessellation, grids; transposing, the
//!   Cartesian form, edge contact and the developability test on converted
//!   developables);
//! * `design`: the design constructions of the paper (§2, §3, §5);
//! * `export`: exchange files (the STEP round trip and positive weights on
//!   converted developables, STL ASCII against binary);
//! * `serde` (feature `serde`): JSON round trips and validation.
//!
//! `support` holds the shared strategies, comparisons and shapes. Every
//! property runs 256 cases by default; `DEV_CASES=n` in the environment
//! overrides the count (for a long run). Run one subject with
//! `cargo test --test suite curve::`.

mod support;

mod curve;
mod design;
mod developable;
mod export;
mod projective;
#[cfg(feature = "serde")]
mod serde;
mod surface;
mod unroll;
