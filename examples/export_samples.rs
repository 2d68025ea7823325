//! Writes sample exchange files and the figures a reader must find in
//! them, for `scripts/readback.py` (`OpenCASCADE` and ezdxf):
//!
//! ```text
//! cargo run --release --example export_samples -- OUTDIR
//! python3 scripts/readback.py OUTDIR
//! ```
//!
//! Surfaces (each as STEP and IGES, and all four in `all.stp` / `all.igs`):
//! the (4, 1) patch of the tangent surface of the twisted cubic converted
//! from its dual cubic (osculating planes) between x = 1.2 and x = 2; a
//! converted dual cubic B-spline of four spans; a cylinder over an
//! elliptic arc whose middle weight is −0.3 (knot insertion makes the
//! weights positive); the converted quarter cylinder of radius 1.5. The
//! cylinder as binary and ASCII STL. Drawings as DXF and SVG: a 40 × 20
//! rectangle with a bend line, rulings and a label, and the unrolled
//! cone frustum (an annular sector as one closed polyline).
//!
//! `OUTDIR/expected.json` holds, per file, the poles, weights, knots and
//! multiplicities of [`exchange_net`] (what the file must hold), the STL
//! triangle counts, and per DXF the layers and the CUT outline's area
//! and perimeter.

use std::fs;
use std::path::{Path, PathBuf};

use developable::prelude::*;
use developable::write_iges_with_curves;
use glam::{DVec2, DVec3, DVec4};
use serde_json::{Value, json};

fn main() {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "out/exchange".to_string()),
    );
    if let Err(e) = run(&dir) {
        eprintln!("export_samples: {e}");
        std::process::exit(1);
    }
}

fn run(dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    fs::create_dir_all(dir)?;
    let surfaces = samples()?;
    let mut step = serde_json::Map::new();
    let mut iges = serde_json::Map::new();
    for (name, s) in &surfaces {
        let figures = Value::Array(vec![figures(s)?]);
        let options = StepOptions {
            product: (*name).to_string(),
            file_name: format!("{name}.stp"),
            ..StepOptions::default()
        };
        fs::write(
            dir.join(format!("{name}.stp")),
            write_step(std::slice::from_ref(s), &options)?,
        )?;
        fs::write(
            dir.join(format!("{name}.igs")),
            write_iges(std::slice::from_ref(s), &IgesOptions::default())?,
        )?;
        step.insert(format!("{name}.stp"), figures.clone());
        iges.insert(format!("{name}.igs"), figures);
        println!(
            "{name}: degrees {:?}, poles {:?} -> {:?} in the file",
            s.degrees(),
            s.control_counts(),
            exchange_net(s)?.control_counts()
        );
    }
    let all: Vec<RationalSurface> = surfaces.iter().map(|(_, s)| s.clone()).collect();
    let figures_all = Value::Array(all.iter().map(figures).collect::<Result<_, _>>()?);
    fs::write(
        dir.join("all.stp"),
        write_step(&all, &StepOptions::default())?,
    )?;
    fs::write(
        dir.join("all.igs"),
        write_iges(&all, &IgesOptions::default())?,
    )?;
    step.insert("all.stp".to_string(), figures_all.clone());
    iges.insert("all.igs".to_string(), figures_all);

    // A surface with two curves (entity 126): a quarter circle (rational
    // quadratic) and a rational cubic B-spline. (OpenCASCADE splits a curve
    // at its C⁰ knots, e.g. the double knots of the 9-point NURBS circle,
    // into several edges: the samples have none.)
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let circle = BSplineCurve::from_weighted(
        KnotVector::bezier(2)?,
        &[
            DVec3::new(10.0, 0.0, 5.0),
            DVec3::new(10.0, 10.0, 5.0),
            DVec3::new(0.0, 10.0, 5.0),
        ],
        &[1.0, w, 1.0],
    )?;
    let cubic = BSplineCurve::from_weighted(
        KnotVector::new(3, vec![0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0])?,
        &[
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(5.0, 8.0, 1.0),
            DVec3::new(10.0, -3.0, 2.0),
            DVec3::new(15.0, 4.0, 0.5),
            DVec3::new(20.0, 0.0, 0.0),
        ],
        &[1.0, 0.5, 2.0, 1.0, 1.0],
    )?;
    let curves = [circle, cubic];
    fs::write(
        dir.join("curves.igs"),
        write_iges_with_curves(
            std::slice::from_ref(&surfaces[3].1),
            &curves,
            &IgesOptions::default(),
        )?,
    )?;
    let iges_curves = json!({
        "curves.igs": {
            "faces": 1,
            "curves": curves.iter().map(curve_figures).collect::<Vec<_>>(),
        }
    });

    let mesh = surfaces[3].1.tessellate(24, 4)?;
    let mut binary = Vec::new();
    mesh.write_stl_binary(&mut binary)?;
    fs::write(dir.join("cylinder.stl"), binary)?;
    let mut ascii = Vec::new();
    mesh.write_stl_ascii(&mut ascii)?;
    fs::write(dir.join("cylinder_ascii.stl"), ascii)?;
    let stl = json!({
        "cylinder.stl": {"triangles": mesh.triangles.len(), "ascii": false},
        "cylinder_ascii.stl": {"triangles": mesh.triangles.len(), "ascii": true},
    });

    let mut dxf = serde_json::Map::new();
    for (name, drawing) in drawings()? {
        fs::write(dir.join(format!("{name}.dxf")), write_dxf(&drawing))?;
        fs::write(dir.join(format!("{name}.svg")), write_svg(&drawing))?;
        let cut: Vec<_> = drawing
            .polylines()
            .iter()
            .filter(|p| p.layer() == Layer::Cut)
            .collect();
        let mut layers: Vec<&str> = drawing
            .polylines()
            .iter()
            .map(|p| p.layer().name())
            .collect();
        if !drawing.labels().is_empty() {
            layers.push(Layer::Label.name());
        }
        layers.sort_unstable();
        layers.dedup();
        dxf.insert(
            format!("{name}.dxf"),
            json!({
                "layers": layers,
                "cut_area": cut[0].area().abs(),
                "cut_perimeter": cut[0].length(),
                "cut_points": cut[0].points().len(),
                "polylines": drawing.polylines().len(),
                "labels": drawing.labels().len(),
            }),
        );
    }
    let expected =
        json!({"step": step, "iges": iges, "iges_curves": iges_curves, "stl": stl, "dxf": dxf});
    fs::write(
        dir.join("expected.json"),
        serde_json::to_string_pretty(&expected)?,
    )?;
    println!(
        "wrote {} files and expected.json to {}",
        2 * surfaces.len() + 9,
        dir.display()
    );
    Ok(())
}

/// The sample surfaces by file name.
fn samples() -> Result<Vec<(&'static str, RationalSurface)>, Error> {
    let pl = |a, b, c, d| Plane::from_equation(a, b, c, d);
    // The osculating planes of the twisted cubic (t, t², t³): U(t) = (−3t², 3t, −1, t³).
    let tangent = DualBezier::new(vec![
        DVec4::new(0.0, 0.0, -1.0, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
        DVec4::new(-1.0, 2.0, -1.0, 0.0),
        DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ])?
    .to_tensor_product(pl(1.0, 0.0, 0.0, -1.2)?, pl(1.0, 0.0, 0.0, -2.0)?)?;
    // A dual cubic B-spline of four spans (a double knot at 0.5).
    let knots = KnotVector::new(
        3,
        vec![0.0, 0.0, 0.0, 0.0, 0.3, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0],
    )?;
    let planes: Vec<DVec4> = (0..7)
        .map(|i| {
            let a = 0.25 * i as f64;
            DVec4::new(a.cos(), a.sin(), 0.1 + 0.05 * i as f64, -1.0 - 0.2 * a)
        })
        .collect();
    let bspline =
        DualBSpline::new(knots, planes)?.to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -1.0)?)?;
    // A cylinder over the elliptic arc with control points (1, 0), (1, 1),
    // (0, 1) and weights 1, −0.3, 1 (the arc's far side).
    let p = |x: f64, y: f64, z: f64, w: f64| DVec4::new(w * x, w * y, w * z, w);
    let negative = RationalSurface::from_bezier_net(vec![
        vec![p(10.0, 0.0, 0.0, 1.0), p(10.0, 0.0, 30.0, 1.0)],
        vec![p(10.0, 10.0, 0.0, -0.3), p(10.0, 10.0, 30.0, -0.3)],
        vec![p(0.0, 10.0, 0.0, 1.0), p(0.0, 10.0, 30.0, 1.0)],
    ])?;
    // The quarter cylinder x² + y² = 1.5², 0 ≤ z ≤ 1.
    let (r, w) = (1.5, std::f64::consts::FRAC_1_SQRT_2);
    let cylinder = DualBezier::new(vec![
        DVec4::new(1.0, 0.0, 0.0, -r),
        DVec4::new(w, w, 0.0, -w * r),
        DVec4::new(0.0, 1.0, 0.0, -r),
    ])?
    .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -1.0)?)?;
    Ok(vec![
        ("tangent", tangent),
        ("bspline", bspline),
        ("negative_weight", negative),
        ("cylinder", cylinder),
    ])
}

/// The figures a file holds for a surface: its exchange net.
fn figures(s: &RationalSurface) -> Result<Value, Error> {
    let e = exchange_net(s)?;
    let poles: Vec<Vec<[f64; 3]>> = e
        .cartesian_rows()
        .into_iter()
        .map(|row| {
            row.into_iter()
                .map(|p| p.unwrap_or(DVec3::NAN).to_array())
                .collect()
        })
        .collect();
    let (dt, du) = (e.knots_t().distinct(), e.knots_u().distinct());
    Ok(json!({
        "degree_t": e.degrees().0,
        "degree_u": e.degrees().1,
        "poles": poles,
        "weights": e.weights(),
        "knots_t": dt.iter().map(|k| k.0).collect::<Vec<_>>(),
        "mults_t": dt.iter().map(|k| k.1).collect::<Vec<_>>(),
        "knots_u": du.iter().map(|k| k.0).collect::<Vec<_>>(),
        "mults_u": du.iter().map(|k| k.1).collect::<Vec<_>>(),
        "negative_weights_given": s.weights().iter().flatten().any(|&w| w < 0.0),
    }))
}

/// What entity 126 of a curve holds: degree, Cartesian poles, weights,
/// distinct knots and multiplicities.
fn curve_figures(c: &BSplineCurve) -> Value {
    let v = c.control_vectors();
    let k = c.knot_vector().distinct();
    json!({
        "degree": c.degree(),
        "poles": v.iter().map(|p| (p.truncate() / p.w).to_array()).collect::<Vec<_>>(),
        "weights": v.iter().map(|p| p.w).collect::<Vec<_>>(),
        "knots": k.iter().map(|k| k.0).collect::<Vec<_>>(),
        "mults": k.iter().map(|k| k.1).collect::<Vec<_>>(),
    })
}

/// The sample drawings by file name.
fn drawings() -> Result<Vec<(&'static str, Drawing)>, Error> {
    let mut rect = Drawing::new();
    rect.add_outline(
        Layer::Cut,
        vec![
            DVec2::ZERO,
            DVec2::new(40.0, 0.0),
            DVec2::new(40.0, 20.0),
            DVec2::new(0.0, 20.0),
        ],
    )?
    .add_line(Layer::Bend, DVec2::new(20.0, 0.0), DVec2::new(20.0, 20.0))?
    .add_polyline(
        Layer::Ruling,
        vec![
            DVec2::new(10.0, 0.0),
            DVec2::new(10.0, 10.0),
            DVec2::new(10.0, 20.0),
        ],
        false,
    )?
    .add_line(Layer::Ruling, DVec2::new(30.0, 0.0), DVec2::new(30.0, 20.0))?
    .add_label(DVec2::new(2.0, 2.0), 3.0, "rectangle 40 x 20")?;
    // The unrolled frustum between slant distances 30 and 50 of a cone whose
    // full circle of radius 10 lies at slant distance 40: an annular sector
    // of angle 2π·10/40 = π/2, as one closed polyline of 2·33 points.
    let angle = std::f64::consts::TAU * 10.0 / 40.0;
    let n = 32;
    let arc =
        |radius: f64| (0..=n).map(move |k| DVec2::from_angle(angle * k as f64 / n as f64) * radius);
    let mut outline: Vec<DVec2> = arc(50.0).collect();
    outline.extend(arc(30.0).collect::<Vec<_>>().into_iter().rev());
    let mut sector = Drawing::new();
    sector.add_outline(Layer::Cut, outline)?;
    for k in 1..8 {
        let d = DVec2::from_angle(angle * k as f64 / 8.0);
        sector.add_line(Layer::Ruling, d * 30.0, d * 50.0)?;
    }
    sector.add_label(DVec2::new(35.0, 5.0), 2.5, "frustum")?;
    Ok(vec![("rectangle", rect), ("sector", sector)])
}
