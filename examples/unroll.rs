//! Unrolls a developable, read as JSON on standard input, into its flat
//! pattern, and writes the exchange files a plate shop and a CAD system
//! read (schema in `examples/README.md`):
//!
//! ```text
//! cargo run --release --features serde --example unroll -- OUTDIR < in.json > report.json
//! ```
//!
//! The input is either a `convert` input document (a dual developable and
//! its two reference planes) or `{"surface": …}` in the schema of
//! `convert`'s output surface; an optional `"rulings_per_span"` (default 10)
//! sets how many rulings per knot span are drawn besides the creases. It
//! writes `OUTDIR/surface.step`, `surface.igs`, `surface.stl` (binary),
//! `flat.dxf` and `flat.svg` (OUTDIR is created if missing) and prints one
//! JSON report: the 3D and flat areas and boundary lengths, the isometry
//! figures, the closed flat outline and the flat rulings.
//!
//! On bad input (malformed JSON, a surface that is not developable, a patch
//! that reaches its line of regression) it writes one line to standard
//! error, nothing to standard output, and exits with status 1.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use developable::prelude::*;
use developable::{
    IgesOptions, StepOptions, UnrollOptions, unroll, write_dxf, write_iges, write_step, write_svg,
};
use glam::{DVec2, DVec4};
use serde::{Deserialize, Serialize};

#[path = "shared/dual_input.rs"]
mod dual_input;
use dual_input::{DevelopableInput, build, planes};

/// A `convert` input document.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DualInput {
    developable: DevelopableInput,
    reference_planes: [[f64; 4]; 2],
    /// `convert`'s sample parameters: accepted, not used.
    #[serde(default, rename = "samples")]
    _samples: Vec<f64>,
    #[serde(default)]
    rulings_per_span: Option<usize>,
}

/// `{"surface": …}` as `convert` writes it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SurfaceInput {
    surface: SurfaceJson,
    #[serde(default)]
    rulings_per_span: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SurfaceJson {
    degree_t: usize,
    degree_u: usize,
    knots_t: Vec<f64>,
    knots_u: Vec<f64>,
    control_points: Vec<Vec<[f64; 4]>>,
}

#[derive(Serialize)]
struct Report {
    area_3d: f64,
    area_flat: f64,
    boundary_lengths_3d: [f64; 4],
    boundary_lengths_flat: [f64; 4],
    isometry: IsometryReport,
    outline: Vec<[f64; 2]>,
    rulings: Vec<[[f64; 2]; 2]>,
}

#[derive(Serialize)]
struct IsometryReport {
    length: f64,
    area: f64,
    angle: f64,
}

/// The developable's (2m − 2, 1) patch, converted as `convert` does (a
/// patch holding its cuspidal edge is converted too: the unrolling then
/// refuses it with the figures).
fn converted(input: &DualInput) -> Result<RationalSurface, String> {
    let e = |e: Error| e.to_string();
    let u = build(&input.developable)?;
    let refs = planes(&input.reference_planes, "reference plane")?;
    let options = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    u.to_tensor_product_with(refs[0], refs[1], &options)
        .map_err(e)
}

/// The surface of `{"surface": …}`: rows of control points per t-index
/// (u = 0 first), homogeneous (w·x, w·y, w·z, w).
fn surface(s: &SurfaceJson) -> Result<RationalSurface, String> {
    let e = |e: Error| e.to_string();
    if s.degree_u != 1 {
        return Err(format!(
            "a developable for unrolling is a (p, 1) surface: degree_u = {}",
            s.degree_u
        ));
    }
    let knots_t = KnotVector::new(s.degree_t, s.knots_t.clone()).map_err(e)?;
    let knots_u = KnotVector::new(s.degree_u, s.knots_u.clone()).map_err(e)?;
    let rows = s
        .control_points
        .iter()
        .map(|r| r.iter().map(|p| DVec4::from_array(*p)).collect())
        .collect();
    RationalSurface::new(knots_t, knots_u, rows).map_err(e)
}

fn xy(p: DVec2) -> [f64; 2] {
    [p.x, p.y]
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> Result<(), String> {
    let path: PathBuf = dir.join(name);
    std::fs::write(&path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn run(text: &str, dir: &Path) -> Result<String, String> {
    let value: serde_json::Value =
        serde_json::from_str(text).map_err(|e| format!("bad JSON: {e}"))?;
    let (surface, rulings_per_span) = if value.get("surface").is_some() {
        let input: SurfaceInput =
            serde_json::from_value(value).map_err(|e| format!("bad JSON: {e}"))?;
        (surface(&input.surface)?, input.rulings_per_span)
    } else {
        let input: DualInput =
            serde_json::from_value(value).map_err(|e| format!("bad JSON: {e}"))?;
        (converted(&input)?, input.rulings_per_span)
    };
    let e = |e: Error| e.to_string();
    let mut options = UnrollOptions::default();
    if let Some(n) = rulings_per_span {
        options.rulings_per_span = n;
    }
    let flat = unroll(&surface, &options).map_err(e)?;
    let isometry = flat.isometry().map_err(e)?;
    let outline = flat.outline().map_err(e)?;
    let rulings = flat.rulings().map_err(e)?;

    // The exchange files.
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let surfaces = std::slice::from_ref(&surface);
    write(
        dir,
        "surface.step",
        write_step(surfaces, &StepOptions::default())
            .map_err(e)?
            .as_bytes(),
    )?;
    write(
        dir,
        "surface.igs",
        write_iges(surfaces, &IgesOptions::default())
            .map_err(e)?
            .as_bytes(),
    )?;
    let spans = surface.knots_t().distinct().len().saturating_sub(1).max(1);
    let mesh = surface.tessellate((16 * spans).min(4096), 8).map_err(e)?;
    let mut stl = Vec::new();
    mesh.write_stl_binary(&mut stl)
        .map_err(|e| format!("cannot write STL: {e}"))?;
    write(dir, "surface.stl", &stl)?;
    let drawing = flat.drawing().map_err(e)?;
    write(dir, "flat.dxf", write_dxf(&drawing).as_bytes())?;
    write(dir, "flat.svg", write_svg(&drawing).as_bytes())?;

    let report = Report {
        area_3d: flat.area_3d().map_err(e)?,
        area_flat: flat.area_flat().map_err(e)?,
        boundary_lengths_3d: flat.boundary_lengths_3d().map_err(e)?,
        boundary_lengths_flat: flat.boundary_lengths_flat().map_err(e)?,
        isometry: IsometryReport {
            length: isometry.length,
            area: isometry.area,
            angle: isometry.angle,
        },
        outline: outline.into_iter().map(xy).collect(),
        rulings: rulings.into_iter().map(|[a, b]| [xy(a), xy(b)]).collect(),
    };
    serde_json::to_string(&report).map_err(|e| format!("cannot write JSON: {e}"))
}

fn main() {
    let Some(dir) = std::env::args_os().nth(1) else {
        eprintln!("error: usage: unroll OUTDIR < in.json > report.json");
        std::process::exit(1);
    };
    let mut text = String::new();
    if let Err(e) = std::io::stdin().read_to_string(&mut text) {
        eprintln!("error: cannot read standard input: {e}");
        std::process::exit(1);
    }
    match run(&text, Path::new(&dir)) {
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
