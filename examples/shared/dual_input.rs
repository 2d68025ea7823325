//! The JSON of a dual developable, shared by the `convert` and `unroll`
//! examples: `{"degree", "knots" (absent for Bézier), "control"}` — a
//! serialized `DualBSpline` or `DualBezier` — plus an optional `"frames"`
//! (frame planes, one per leg); the first schema's names
//! (`control_planes`, `frame_planes`) are still read.

use developable::prelude::*;
use glam::DVec4;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DevelopableInput {
    degree: usize,
    #[serde(default)]
    knots: Option<Vec<f64>>,
    #[serde(alias = "control_planes")]
    control: Vec<[f64; 4]>,
    #[serde(default, alias = "frame_planes")]
    frames: Option<Vec<[f64; 4]>>,
}

/// The planes of `v`, named `what i` in an error.
pub fn planes(v: &[[f64; 4]], what: &str) -> Result<Vec<Plane>, String> {
    v.iter()
        .enumerate()
        .map(|(i, p)| {
            Plane::from_homogeneous(DVec4::from_array(*p)).map_err(|e| format!("{what} {i}: {e}"))
        })
        .collect()
}

/// The developable as one dual B-spline: a Bézier developable is the
/// one-span B-spline over the knots [0^{m+1}, 1^{m+1}], and converts to
/// the same Bézier patch.
pub fn build(d: &DevelopableInput) -> Result<DualBSpline, String> {
    let control = planes(&d.control, "control plane")?;
    let frames = d
        .frames
        .as_ref()
        .map(|f| planes(f, "frame plane"))
        .transpose()?;
    let e = |e: Error| e.to_string();
    let knots = match &d.knots {
        None => {
            if control.len().checked_sub(1) != Some(d.degree) {
                return Err(format!(
                    "a Bézier developable of degree {} needs degree + 1 control planes, found {}",
                    d.degree,
                    control.len()
                ));
            }
            KnotVector::bezier(d.degree).map_err(e)?
        }
        Some(knots) => KnotVector::new(d.degree, knots.clone()).map_err(e)?,
    };
    match frames {
        Some(f) => DualBSpline::from_frames(knots, &control, &f),
        None => DualBSpline::from_elements(knots, &control),
    }
    .map_err(e)
}
