//! Connects two planar curves, read as JSON on standard input, by a
//! developable surface approximated to a tolerance (G¹ (2, 1) or G² (4, 1)
//! NURBS), written as JSON on standard output (schema in
//! `examples/README.md`).
//!
//! ```text
//! cargo run --release --features serde --example connect < in.json > out.json
//! ```
//!
//! With `"end_caps": true`, open curves whose ends do not correspond get
//! conical end caps (listed in `caps`). On bad input (malformed JSON, a
//! curve that is not planar, curves in one plane, ends that do not
//! correspond without caps, a tolerance that cannot be met within
//! `max_patches`) it writes one line to standard error, nothing to
//! standard output, and exits with status 1.

use std::io::{Read, Write};

use developable::prelude::*;
use developable::{ConnectOptions, CurveEnd, Smoothness, connect, plane_of};
use glam::DVec4;
use serde::{Deserialize, Serialize};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    curves: [CurveInput; 2],
    continuity: Continuity,
    tolerance: f64,
    #[serde(default)]
    angle_tolerance: Option<f64>,
    #[serde(default)]
    max_patches: Option<usize>,
    #[serde(default)]
    patches: Option<usize>,
    #[serde(default)]
    end_caps: bool,
}

#[derive(Clone, Copy, Deserialize, Serialize)]
enum Continuity {
    G1,
    G2,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CurveInput {
    degree: usize,
    #[serde(default)]
    knots: Option<Vec<f64>>,
    control_points: Vec<[f64; 4]>,
}

#[derive(Serialize)]
struct Output {
    surface: SurfaceOutput,
    patches: usize,
    continuity: Continuity,
    breakpoints: Vec<f64>,
    cusps: Vec<f64>,
    caps: Vec<CapOutput>,
    max_boundary_error: [f64; 2],
    max_angle_error: f64,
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
struct CapOutput {
    at: &'static str,
    vertex: [f64; 4],
}

fn curve(c: &CurveInput, which: usize) -> Result<BSplineCurve, String> {
    let e = |e: Error| format!("curve {which}: {e}");
    let control: Vec<DVec4> = c
        .control_points
        .iter()
        .map(|p| DVec4::from_array(*p))
        .collect();
    let knots = match &c.knots {
        None => {
            if control.len().checked_sub(1) != Some(c.degree) {
                return Err(format!(
                    "curve {which}: a Bézier curve of degree {} needs degree + 1 control points, found {}",
                    c.degree,
                    control.len()
                ));
            }
            KnotVector::bezier(c.degree).map_err(e)?
        }
        Some(k) => KnotVector::new(c.degree, k.clone()).map_err(e)?,
    };
    BSplineCurve::new(knots, control).map_err(e)
}

fn run(text: &str) -> Result<String, String> {
    let input: Input = serde_json::from_str(text).map_err(|e| format!("bad JSON: {e}"))?;
    let c0 = curve(&input.curves[0], 0)?;
    let c1 = curve(&input.curves[1], 1)?;
    let continuity = match input.continuity {
        Continuity::G1 => Smoothness::G1,
        Continuity::G2 => Smoothness::G2,
    };
    let mut options = ConnectOptions::new(continuity, input.tolerance);
    if let Some(a) = input.angle_tolerance {
        options.angle_tolerance = a;
    }
    if let Some(n) = input.max_patches {
        options.max_patches = n;
    }
    options.patches = input.patches;
    options.end_caps = input.end_caps;
    // Name the curve that is not planar.
    for (i, c) in [&c0, &c1].into_iter().enumerate() {
        plane_of(c, input.tolerance).map_err(|e| format!("curve {i}: {e}"))?;
    }
    let c = connect(&c0, &c1, &options).map_err(|e| e.to_string())?;
    let caps = c
        .caps
        .iter()
        .map(|cap| CapOutput {
            at: match cap.at {
                CurveEnd::Start => "start",
                CurveEnd::End => "end",
            },
            vertex: cap.vertex.homogeneous().to_array(),
        })
        .collect();
    let s = &c.surface;
    let rows = s
        .rows()
        .into_iter()
        .map(|r| [r[0].to_array(), r[1].to_array()])
        .collect();
    let output = Output {
        surface: SurfaceOutput {
            degree_t: s.degrees().0,
            degree_u: s.degrees().1,
            knots_t: s.knots_t().knots().to_vec(),
            knots_u: s.knots_u().knots().to_vec(),
            control_points: rows,
        },
        patches: c.breakpoints.len() - 1,
        continuity: input.continuity,
        breakpoints: c.breakpoints,
        cusps: c.cusps,
        caps,
        max_boundary_error: c.max_boundary_error,
        max_angle_error: c.max_angle_error,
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
