//! Converts a dual Bézier or B-spline developable, read as JSON on standard
//! input, into its rational tensor-product form of degree (2m − 2, 1),
//! written as JSON on standard output (schema in the README).
//!
//! ```text
//! cargo run --release --features serde --example convert < in.json > out.json
//! ```
//!
//! On bad input it writes one line to standard error, nothing to standard
//! output, and exits with status 1.

use std::io::{Read, Write};

use developable::{
    DevelopableKind, DualBSpline, DualBezier, Error, KnotVector, Line, Plane, PlaneCurve, Point,
    RationalCurve, RationalSurface,
};
use glam::DVec4;
use serde::{Deserialize, Serialize};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    developable: DevelopableInput,
    reference_planes: [[f64; 4]; 2],
    #[serde(default)]
    samples: Vec<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DevelopableInput {
    degree: usize,
    #[serde(default)]
    knots: Option<Vec<f64>>,
    control_planes: Vec<[f64; 4]>,
    #[serde(default)]
    frame_planes: Option<Vec<[f64; 4]>>,
}

#[derive(Serialize)]
struct Output {
    surface: SurfaceOutput,
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    vertex: Option<[f64; 4]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    regression: Option<CurveOutput>,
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

/// Either kind of dual curve, so that the rest of the program is written once.
enum Dual {
    Bezier(DualBezier),
    BSpline(DualBSpline),
}

fn planes(v: &[[f64; 4]], what: &str) -> Result<Vec<Plane>, String> {
    v.iter()
        .enumerate()
        .map(|(i, p)| {
            Plane::try_from_homogeneous(DVec4::from_array(*p))
                .map_err(|e| format!("{what} {i}: {e}"))
        })
        .collect()
}

fn build(d: &DevelopableInput) -> Result<Dual, String> {
    let control = planes(&d.control_planes, "control plane")?;
    let frames = d
        .frame_planes
        .as_ref()
        .map(|f| planes(f, "frame plane"))
        .transpose()?;
    let e = |e: Error| e.to_string();
    match &d.knots {
        None => {
            if control.len().checked_sub(1) != Some(d.degree) {
                return Err(format!(
                    "a Bézier developable of degree {} needs degree + 1 control planes, found {}",
                    d.degree,
                    control.len()
                ));
            }
            let curve = match frames {
                Some(f) => DualBezier::from_frames(&control, &f),
                None => DualBezier::from_elements(&control),
            };
            curve.map(Dual::Bezier).map_err(e)
        }
        Some(knots) => {
            let knots = KnotVector::try_new(knots.clone(), d.degree).map_err(e)?;
            let curve = match frames {
                Some(f) => DualBSpline::from_frames(knots, &control, &f),
                None => DualBSpline::from_elements(knots, &control),
            };
            curve.map(Dual::BSpline).map_err(e)
        }
    }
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

fn sample(
    u: &dyn PlaneCurveDyn,
    t: f64,
    alpha: Plane,
    beta: Plane,
) -> Result<SampleOutput, String> {
    let e = |e: Error| format!("sample t = {t}: {e}");
    let tangent = u.tangent_plane_at(t).map_err(e)?;
    let generator: Line = u.generator_at(t).map_err(e)?;
    // Two points of the generator: where it meets α and β when it does.
    let (p, q) = generator
        .meet_two(alpha, beta)
        .filter(|(p, q)| !developable::Element::coincides(*p, *q))
        .unwrap_or_else(|| generator.points());
    Ok(SampleOutput {
        t,
        tangent_plane: element_array(tangent.homogeneous()),
        generator: [
            element_array(p.homogeneous()),
            element_array(q.homogeneous()),
        ],
        regression_point: u
            .regression_at(t)
            .ok()
            .map(|x: Point| element_array(x.homogeneous())),
    })
}

/// The few plane-curve queries the samples need, for both curve types.
trait PlaneCurveDyn {
    fn tangent_plane_at(&self, t: f64) -> Result<Plane, Error>;
    fn generator_at(&self, t: f64) -> Result<Line, Error>;
    fn regression_at(&self, t: f64) -> Result<Point, Error>;
}

impl<C: PlaneCurve> PlaneCurveDyn for C {
    fn tangent_plane_at(&self, t: f64) -> Result<Plane, Error> {
        self.tangent_plane(t)
    }
    fn generator_at(&self, t: f64) -> Result<Line, Error> {
        self.generator(t)
    }
    fn regression_at(&self, t: f64) -> Result<Point, Error> {
        self.regression_point(t)
    }
}

fn run(text: &str) -> Result<String, String> {
    let input: Input = serde_json::from_str(text).map_err(|e| format!("bad JSON: {e}"))?;
    let refs = planes(&input.reference_planes, "reference plane")?;
    let (alpha, beta) = (refs[0], refs[1]);
    let dual = build(&input.developable)?;
    let e = |e: Error| e.to_string();
    let (surface, classification, regression, curve): (
        RationalSurface,
        _,
        Option<CurveOutput>,
        &dyn PlaneCurveDyn,
    ) = match &dual {
        Dual::Bezier(u) => (
            u.to_tensor_product(alpha, beta).map_err(e)?,
            u.classify(),
            u.line_of_regression().ok().map(|r| {
                let m = r.degree();
                let knots: Vec<f64> = std::iter::repeat_n(0.0, m + 1)
                    .chain(std::iter::repeat_n(1.0, m + 1))
                    .collect();
                curve_output(m, &knots, r.control_vectors())
            }),
            u,
        ),
        Dual::BSpline(u) => (
            u.to_tensor_product(alpha, beta).map_err(e)?,
            u.classify(),
            u.line_of_regression()
                .ok()
                .map(|r| curve_output(r.degree(), r.knots().knots(), r.control_vectors())),
            u,
        ),
    };
    let (kind, vertex) = match classification.kind {
        DevelopableKind::Tangent => ("tangent", None),
        DevelopableKind::Cone(x) => ("cone", Some(element_array(x.homogeneous()))),
        DevelopableKind::Cylinder(d) => ("cylinder", Some(element_array(d.extend(0.0)))),
        // A single plane is the extreme case of a pencil: no surface.
        DevelopableKind::Pencil(_) | DevelopableKind::Plane(_) => ("pencil", None),
    };
    let (start, end) = match &dual {
        Dual::Bezier(u) => u.domain(),
        Dual::BSpline(u) => u.domain(),
    };
    let samples = input
        .samples
        .iter()
        .map(|&t| {
            if !(t >= start && t <= end) {
                return Err(format!(
                    "sample t = {t} outside the domain [{start}, {end}]"
                ));
            }
            sample(curve, t, alpha, beta)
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
