//! Converts a dual Bézier or B-spline developable, read as JSON on standard
//! input, into its rational tensor-product form of degree (2m − 2, 1),
//! written as JSON on standard output (schema in `examples/README.md`).
//!
//! The `developable` field is the library's own serialized form of a dual
//! curve, `{"degree", "knots" (absent for Bézier), "control"}` — a
//! serialized `DualBSpline` or `DualBezier` is valid input — plus an
//! optional `"frames"` (frame planes, one per leg). The names of the first
//! schema (`control_planes`, `frame_planes`) are still read.
//!
//! ```text
//! cargo run --release --features serde --example convert < in.json > out.json
//! ```
//!
//! On bad input it writes one line to standard error, nothing to standard
//! output, and exits with status 1.

use std::io::{Read, Write};

use developable::prelude::*;
use glam::DVec4;
use serde::{Deserialize, Serialize};

#[path = "shared/dual_input.rs"]
mod dual_input;
use dual_input::{DevelopableInput, build, planes};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    developable: DevelopableInput,
    reference_planes: [[f64; 4]; 2],
    #[serde(default)]
    samples: Vec<f64>,
}

#[derive(Serialize)]
struct Output {
    surface: SurfaceOutput,
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    vertex: Option<[f64; 4]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    regression: Option<CurveOutput>,
    cuspidal_edge: Vec<[f64; 2]>,
    samples: Vec<SampleOutput>,
}

#[derive(Serialize)]
struct SurfaceOutput {
    degree_t: usize,
    degree_u: usize,
    knots_t: Vec<f64>,
    knots_u: Vec<f64>,
    control_points: Vec<[[f64; 4]; 2]>,
}

#[derive(Serialize)]
struct CurveOutput {
    degree: usize,
    knots: Vec<f64>,
    control_points: Vec<[f64; 4]>,
}

#[derive(Serialize)]
struct SampleOutput {
    t: f64,
    tangent_plane: [f64; 4],
    generator: [[f64; 4]; 2],
    #[serde(skip_serializing_if = "Option::is_none")]
    regression_point: Option<[f64; 4]>,
}

/// The coordinates of a control vector, as they are: flipping the sign of
/// one control point of a rational net or curve would change the shape.
fn array(v: DVec4) -> [f64; 4] {
    v.to_array()
}

/// The coordinates of a single element (a point or a plane), with the sign
/// that makes the last coordinate non-negative (X and −X are the same
/// element).
fn element_array(v: DVec4) -> [f64; 4] {
    if v.w < 0.0 {
        (-v).to_array()
    } else {
        v.to_array()
    }
}

fn curve_output(degree: usize, knots: &[f64], control: &[DVec4]) -> CurveOutput {
    CurveOutput {
        degree,
        knots: knots.to_vec(),
        control_points: control.iter().map(|v| array(*v)).collect(),
    }
}

fn sample(u: &DualBSpline, t: f64, alpha: Plane, beta: Plane) -> Result<SampleOutput, String> {
    let e = |e: Error| format!("sample t = {t}: {e}");
    let tangent = u.tangent_plane(t).map_err(e)?;
    let generator = u.generator(t).map_err(e)?;
    // Two points of the generator: where it meets α and β when it does.
    let (p, q) = generator
        .meet_two(alpha, beta)
        .filter(|(p, q)| !p.coincides(*q))
        .unwrap_or_else(|| generator.points());
    Ok(SampleOutput {
        t,
        tangent_plane: element_array(tangent.homogeneous()),
        generator: [
            element_array(p.homogeneous()),
            element_array(q.homogeneous()),
        ],
        regression_point: u
            .regression_point(t)
            .ok()
            .map(|x| element_array(x.homogeneous())),
    })
}

fn run(text: &str) -> Result<String, String> {
    let input: Input = serde_json::from_str(text).map_err(|e| format!("bad JSON: {e}"))?;
    let refs = planes(&input.reference_planes, "reference plane")?;
    let (alpha, beta) = (refs[0], refs[1]);
    let u = build(&input.developable)?;
    let e = |e: Error| e.to_string();
    // Convert a patch with a cuspidal edge too, and report where it is.
    let options = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    let surface = u.to_tensor_product_with(alpha, beta, &options).map_err(e)?;
    let cuspidal_edge = u
        .cuspidal_intervals(alpha, beta)
        .map_err(e)?
        .into_iter()
        .map(|(a, b)| [a, b])
        .collect();
    let classification = u.classify();
    let regression = u
        .line_of_regression()
        .ok()
        .map(|r| curve_output(r.degree(), r.knots().knots(), r.control_vectors()));
    let (kind, vertex) = match classification.kind {
        DevelopableKind::Tangent => ("tangent", None),
        DevelopableKind::Cone(x) => ("cone", Some(element_array(x.homogeneous()))),
        DevelopableKind::Cylinder(d) => ("cylinder", Some(element_array(d.extend(0.0)))),
        // A single plane is the extreme case of a pencil: no surface.
        DevelopableKind::Pencil(_) | DevelopableKind::Plane(_) => ("pencil", None),
    };
    let (start, end) = u.domain();
    let samples = input
        .samples
        .iter()
        .map(|&t| {
            if !(t >= start && t <= end) {
                return Err(format!(
                    "sample t = {t} outside the domain [{start}, {end}]"
                ));
            }
            sample(&u, t, alpha, beta)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let rows = (0..surface.control_counts().0)
        .map(|i| {
            Ok([
                array(surface.control_point(i, 0).ok_or("missing control point")?),
                array(surface.control_point(i, 1).ok_or("missing control point")?),
            ])
        })
        .collect::<Result<Vec<_>, &str>>()?;
    let output = Output {
        surface: SurfaceOutput {
            degree_t: surface.degrees().0,
            degree_u: surface.degrees().1,
            knots_t: surface.knots_t().knots().to_vec(),
            knots_u: surface.knots_u().knots().to_vec(),
            control_points: rows,
        },
        kind,
        vertex,
        regression: if kind == "tangent" { regression } else { None },
        cuspidal_edge,
        samples,
    };
    serde_json::to_string(&output).map_err(|e| format!("cannot write JSON: {e}"))
}

fn main() {
    let mut text = String::new();
    if let Err(e) = std::io::stdin().read_to_string(&mut text) {
        eprintln!("error: cannot read standard input: {e}");
        std::process::exit(1);
    }
    match run(&text) {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            if writeln!(stdout, "{out}").is_err() {
                std::process::exit(1);
            }
        }
        Err(message) => {
            eprintln!("error: {}", message.replace('\n', " "));
            std::process::exit(1);
        }
    }
}
