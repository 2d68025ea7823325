//! The main example: curves of points and curves of planes on built-in
//! data, with every printed figure checked.
//!
//! ```text
//! cargo run --release --example demo
//! ```
//!
//! 1. A circle as a rational quadratic built from frame points: points on
//!    the circle, curvature 1/R, torsion 0, osculating conic = the circle.
//! 2. The twisted cubic c(t) = (t, t², t³): torsion against the closed form.
//! 3. Its osculating planes as a dual cubic (a curve of planes): the points
//!    of regression are c(t), the generators are its tangents.
//! 4. A dual B-spline developable: knot refinement, degree elevation and a
//!    projective map leave the family of tangent planes unchanged.
//! 5. The projective variation-diminishing property on both kinds.
//! 6. Developables converted to rational (2m − 2, 1) tensor-product patches:
//!    the tangent surface of the twisted cubic (the patch across its
//!    cuspidal edge is refused by default; one sheet of it converts), a
//!    right circular cone, a cylinder, the cylinder perturbed by 1e-9 and a
//!    dual B-spline, all through one generic function; a table
//!    of kind, degrees, the largest scale-free |K| and the largest distance
//!    of sampled points from their tangent planes, and OBJ meshes written to
//!    the folder given as the first argument (default `out/meshes`).
//! 7. Design constructions (§2, §3, §5), each run once on built-in data
//!    with one checked figure: a direct (2, 1) patch of the cone from two
//!    Hermite ends, a reduced-degree patch between two tangent planes of
//!    the twisted cubic's tangent surface, a trimmed cone patch, the
//!    section blossom against the section's own blossom, a conic in a
//!    tangent plane of the tangent surface and the cubic developable
//!    through two of them, the osculating conic touching a given line at a
//!    given point, a G² continuation, the cone and the cylinder over a
//!    circle, the tangent developable of the twisted cubic and a
//!    developable designed from its traces in two views.
//! 8. Connecting two curves (§6): the developable between the circle r = 1
//!    in z = 0 and the ellipse 1.5 × 0.8 in z = 1 — a table of uniform
//!    patch counts N against the measured errors for G¹ and G², the
//!    adaptive result to 1e-6 (patches, errors, cusps, time), independent
//!    checks of the reported errors, the cusps and developability, the
//!    exact cone between two coaxial circles, an OBJ mesh and an SVG
//!    drawing (`connect.svg`, in the mesh folder).

use developable::prelude::*;
use developable::{ConnectOptions, Connection, Smoothness, connect, projective_distance};
use glam::{DMat4, DVec3, DVec4};

struct Report {
    failed: usize,
}

impl Report {
    /// Prints one line: what was checked, the worst deviation, the bound.
    fn check(&mut self, what: &str, worst: f64, bound: f64) {
        let ok = worst <= bound;
        if !ok {
            self.failed += 1;
        }
        println!(
            "  [{}] {what:<58} max {worst:9.2e} (bound {bound:.0e})",
            if ok { " ok " } else { "FAIL" }
        );
    }
}

fn samples(n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| i as f64 / n as f64)
}

fn main() -> Result<(), Error> {
    let mut r = Report { failed: 0 };

    println!("1. circle of radius 2 as a rational quadratic from frame points");
    let radius = 2.0;
    let p = |x: f64, y: f64| Point::from_cartesian(DVec3::new(x, y, 0.0));
    let controls = [p(radius, 0.0)?, p(radius, radius)?, p(0.0, radius)?];
    // Frame points of a quarter circle: the leg points dividing in ratio 1 : 1/√2.
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let frame = |a: DVec3, b: DVec3| Point::from_cartesian((a + w * b) / (1.0 + w));
    let pts = controls.map(|c| c.to_cartesian().unwrap_or_default());
    let frames = [frame(pts[0], pts[1])?, frame(pts[2], pts[1])?];
    let circle = BezierCurve::from_frames(&controls, &frames)?;
    let mut on = 0.0_f64;
    let mut kappa = 0.0_f64;
    let mut tau = 0.0_f64;
    for t in samples(50) {
        on = on.max((circle.point(t)?.length() - radius).abs());
        kappa = kappa.max((circle.curvature(t)? - 1.0 / radius).abs());
        tau = tau.max(circle.torsion(t).map_or(0.0, f64::abs));
    }
    r.check("distance of points from the circle", on, 1e-14);
    r.check("curvature − 1/R", kappa, 1e-14);
    r.check("torsion", tau, 1e-14);
    let conic = circle.osculating_conic(0.3)?;
    r.check(
        "osculating conic at t = 0.3: curvature − 1/R",
        (conic.curvature(0.0)? - 1.0 / radius).abs(),
        1e-13,
    );

    println!("2. the twisted cubic c(t) = (t, t², t³), t ∈ [0, 1]");
    let cubic = BezierCurve::from_weighted(
        &[
            DVec3::ZERO,
            DVec3::new(1.0 / 3.0, 0.0, 0.0),
            DVec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0),
            DVec3::ONE,
        ],
        &[1.0; 4],
    )?;
    let c = |t: f64| DVec3::new(t, t * t, t * t * t);
    let mut pos = 0.0_f64;
    let mut tors = 0.0_f64;
    for t in samples(40) {
        pos = pos.max((cubic.point(t)? - c(t)).length());
        // τ = 3 / (9t⁴ + 9t² + 1) for the twisted cubic.
        let closed = 3.0 / (9.0 * t.powi(4) + 9.0 * t * t + 1.0);
        tors = tors.max((cubic.torsion(t)? - closed).abs());
    }
    r.check("points against (t, t², t³)", pos, 1e-15);
    r.check("torsion against 3/(9t⁴ + 9t² + 1)", tors, 1e-13);

    println!("3. its osculating planes t³ − 3t²x + 3ty − z = 0 as a dual cubic");
    // V(t) = (−3t², 3t, −1, t³) in Bernstein form.
    let dual = DualBezier::new(vec![
        DVec4::new(0.0, 0.0, -1.0, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
        DVec4::new(-1.0, 2.0, -1.0, 0.0),
        DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ])?;
    let mut reg = 0.0_f64;
    let mut gen_err = 0.0_f64;
    for t in samples(40) {
        let x = dual.regression_point(t)?;
        reg = reg.max(
            x.to_cartesian()
                .map_or(f64::INFINITY, |x| (x - c(t)).length()),
        );
        let tangent = cubic.tangent_line(t)?;
        let g = dual.generator(t)?;
        let (a, b) = g.points();
        gen_err = gen_err.max(if tangent.contains(a) && tangent.contains(b) {
            0.0
        } else {
            1.0
        });
    }
    r.check("points of regression against c(t)", reg, 1e-13);
    r.check("generators off the tangents of c (count)", gen_err, 0.0);

    println!("4. a dual B-spline developable (degree 3, 7 control planes)");
    let knots = KnotVector::new(
        3,
        vec![0.0, 0.0, 0.0, 0.0, 0.3, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0],
    )?;
    let planes: Vec<DVec4> = (0..7)
        .map(|i| {
            let a = 0.5 * i as f64;
            DVec4::new(a.cos(), a.sin(), 0.4 + 0.1 * i as f64, -1.0 - 0.2 * a)
        })
        .collect();
    let u = DualBSpline::new(knots, planes)?;
    let refined = u.refine(&[0.1, 0.5, 0.75, 0.75])?;
    let elevated = u.elevated()?;
    let m = Projectivity::new(DMat4::from_cols(
        DVec4::new(1.0, 0.1, 0.0, 0.05),
        DVec4::new(0.0, 1.0, 0.2, 0.0),
        DVec4::new(0.3, 0.0, 1.0, 0.1),
        DVec4::new(0.5, -1.0, 0.0, 1.0),
    ))?;
    let mapped = u.transformed(&m)?;
    let (mut e1, mut e2, mut e3) = (0.0_f64, 0.0_f64, 0.0_f64);
    for t in samples(60) {
        let v = u.eval_homogeneous(t)?;
        e1 = e1.max(projective_distance(v, refined.eval_homogeneous(t)?));
        e2 = e2.max(projective_distance(v, elevated.eval_homogeneous(t)?));
        let image = m.apply(u.eval(t)?).homogeneous();
        e3 = e3.max(projective_distance(image, mapped.eval_homogeneous(t)?));
    }
    r.check("refinement: tangent planes unchanged", e1, 1e-14);
    r.check("degree elevation: tangent planes unchanged", e2, 1e-14);
    r.check("projective map: map∘U = (mapped U)", e3, 1e-14);
    let g = u.generator(0.42)?;
    r.check(
        "generator at 0.42 lies in U(0.42) (0 = yes)",
        if g.lies_in(u.eval(0.42)?) { 0.0 } else { 1.0 },
        0.0,
    );

    println!("5. projective variation diminishing");
    let curve = BSplineCurve::from_weighted(
        KnotVector::clamped_uniform(3, 6)?,
        &[
            DVec3::new(0.0, 0.0, -1.0),
            DVec3::new(1.0, 0.0, 2.0),
            DVec3::new(2.0, 1.0, -2.0),
            DVec3::new(3.0, 0.0, 2.0),
            DVec3::new(4.0, 1.0, -1.0),
            DVec3::new(5.0, 0.0, 1.0),
        ],
        &[1.0, 0.5, 2.0, 1.0, -1.5, 1.0], // weights of both signs
    )?;
    let h = developable::Plane::XY;
    let roots = curve.roots(h).unwrap_or_default();
    let bound = curve.sign_changes(h);
    println!(
        "  a point curve meets z = 0 at {} parameter(s), its control polygon {} time(s)",
        roots.len(),
        bound
    );
    r.check(
        "roots in excess of sign changes",
        roots.len().saturating_sub(bound) as f64,
        0.0,
    );
    let x = Point::from_cartesian(DVec3::new(1.5, 1.5, 0.0))?;
    let through = u.roots(x).unwrap_or_default();
    println!(
        "  {} tangent plane(s) of the developable pass through (1.5, 1.5, 0); bound {}",
        through.len(),
        u.sign_changes(x)
    );
    r.check(
        "tangent planes in excess of sign changes",
        through.len().saturating_sub(u.sign_changes(x)) as f64,
        0.0,
    );
    let mut residual = 0.0_f64;
    for &t in &through {
        let v = u.eval(t)?;
        println!("  root t = {t:.17}, U(t)·X = {:e}", v.incidence(x));
        residual = residual
            .max(v.incidence(x).abs() / (v.homogeneous().length() * x.homogeneous().length()));
    }
    r.check("|U(t)·X| / (‖U‖‖X‖) at the roots", residual, 1e-14);

    developables(&mut r, &cubic, &u)?;
    design(&mut r, &cubic)?;
    connecting(&mut r)?;

    if r.failed > 0 {
        eprintln!("{} check(s) failed", r.failed);
        std::process::exit(1);
    }
    println!("all checks passed");
    Ok(())
}

/// One row of the developables table.
struct Row {
    name: &'static str,
    kind: String,
    degrees: (usize, usize),
    max_k: f64,
    max_dist: f64,
}

/// Samples a converted patch on a grid: the largest scale-free |K|·L²
/// (away from the line of regression, where K is undefined) and the largest
/// Euclidean distance of a surface point from its tangent plane U(t),
/// divided by L (L: diagonal of the sampled points' bounding box).
fn measure<C: PlaneCurve>(surface: &RationalSurface, dual: &C) -> Result<(f64, f64), Error> {
    let (t0, t1) = surface.domain_t();
    let n = 40;
    let mut pts = Vec::new();
    for i in 0..=n {
        for j in 0..=10 {
            let t = t0 + (t1 - t0) * i as f64 / n as f64;
            let u = j as f64 / 10.0;
            pts.push((t, u, surface.point(t, u)?));
        }
    }
    let (lo, hi) = pts.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(p.2), hi.max(p.2)),
    );
    let size = (hi - lo).length();
    let (mut max_k, mut max_dist) = (0.0_f64, 0.0_f64);
    for &(t, u, p) in &pts {
        let plane = dual.tangent_plane(t)?;
        let x = Point::from_cartesian(p)?;
        max_dist = max_dist.max(plane.signed_distance(x).map_or(f64::INFINITY, f64::abs) / size);
        let regression = dual.regression_point(t).ok().and_then(|r| r.to_cartesian());
        let near_edge = regression.is_some_and(|r| (r - p).length() < 0.05 * size);
        if !near_edge && let Ok(k) = surface.gaussian_curvature(t, u) {
            max_k = max_k.max(k.abs() * size * size);
        }
    }
    Ok((max_k, max_dist))
}

fn kind_name(kind: DevelopableKind) -> String {
    match kind {
        DevelopableKind::Cone(v) => match v.to_cartesian() {
            Some(c) => format!("cone at ({:.3}, {:.3}, {:.3})", c.x, c.y, c.z),
            None => "cone".into(),
        },
        DevelopableKind::Cylinder(d) => format!("cylinder ∥ ({:.3}, {:.3}, {:.3})", d.x, d.y, d.z),
        k => k.name().into(),
    }
}

fn developables(r: &mut Report, cubic: &BezierCurve, bspline: &DualBSpline) -> Result<(), Error> {
    println!("6. developables converted to rational (2m − 2, 1) tensor-product patches");
    let folder = mesh_folder();
    let pl = |a, b, c, d| Plane::from_equation(a, b, c, d);
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let radius = 1.5;
    let (tangent, cone) = (twisted_cubic_planes()?, quarter_cone()?);
    // Cylinder x² + y² = R²: tangent planes (cos θ, sin θ, 0, −R).
    let cylinder_planes = |eps: f64| {
        vec![
            DVec4::new(1.0, 0.0, 0.0, -radius),
            DVec4::new(w, w, eps, -w * radius),
            DVec4::new(0.0, 1.0, 0.0, -radius),
        ]
    };
    let cylinder = DualBezier::new(cylinder_planes(0.0))?;
    let perturbed = DualBezier::new(cylinder_planes(1e-9))?;
    // Between x = −1 and x = 2 every generator of the tangent surface
    // passes its point of regression (x = t ∈ [0, 1]): the patch contains
    // the cuspidal edge, where the surface folds. The conversion refuses it
    // unless asked; the patch between x = 1.2 and x = 2 is one smooth sheet.
    let (wide_a, wide_b) = (pl(1.0, 0.0, 0.0, 1.0)?, pl(1.0, 0.0, 0.0, -2.0)?);
    let cusp = tangent.cuspidal_intervals(wide_a, wide_b)?;
    let refused = matches!(
        tangent.to_tensor_product(wide_a, wide_b),
        Err(Error::CuspidalEdge { .. })
    );
    println!("  twisted cubic between x = −1 and x = 2: cuspidal edge for t in {cusp:?}");
    r.check(
        "the patch across the cuspidal edge is refused by default",
        if refused && cusp == [(0.0, 1.0)] {
            0.0
        } else {
            1.0
        },
        0.0,
    );
    let folded = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    let both_sheets = tangent.to_tensor_product_with(wide_a, wide_b, &folded)?;
    let (one_a, one_b) = (pl(1.0, 0.0, 0.0, -1.2)?, wide_b);
    r.check(
        "no cuspidal edge between x = 1.2 and x = 2",
        tangent.cuspidal_intervals(one_a, one_b)?.len() as f64,
        0.0,
    );
    let mut rows = vec![
        row("twisted cubic", &tangent, one_a, one_b, &folder)?,
        row(
            "cone",
            &cone,
            pl(0.0, 0.0, 1.0, -0.5)?,
            pl(0.0, 0.0, 1.0, -2.0)?,
            &folder,
        )?,
        row(
            "cylinder",
            &cylinder,
            Plane::XY,
            pl(0.0, 0.0, 1.0, -1.0)?,
            &folder,
        )?,
        row(
            "cylinder + 1e-9",
            &perturbed,
            Plane::XY,
            pl(0.0, 0.0, 1.0, -1.0)?,
            &folder,
        )?,
        row(
            "dual B-spline",
            bspline,
            pl(0.0, 0.0, 1.0, 0.5)?,
            pl(0.0, 0.0, 1.0, -0.5)?,
            &folder,
        )?,
    ];
    let (max_k, max_dist) = measure(&both_sheets, &tangent)?;
    write_mesh(&both_sheets, "twisted cubic, both sheets", &folder)?;
    rows.push(Row {
        name: "… both sheets",
        kind: kind_name(tangent.classify().kind),
        degrees: both_sheets.degrees(),
        max_k,
        max_dist,
    });
    println!(
        "  {:<16} {:<40} {:>7} {:>14} {:>16}",
        "surface", "kind", "degree", "max |K|·L²", "max dist / L"
    );
    for row in &rows {
        println!(
            "  {:<16} {:<40} {:>7} {:>14.2e} {:>16.2e}",
            row.name,
            row.kind,
            format!("({}, {})", row.degrees.0, row.degrees.1),
            row.max_k,
            row.max_dist
        );
    }
    for row in &rows {
        r.check(&format!("{}: scale-free |K|", row.name), row.max_k, 1e-9);
        r.check(
            &format!("{}: distance from tangent planes", row.name),
            row.max_dist,
            1e-13,
        );
    }
    // The tangent surface contains the cubic's tangents c(t) + s·c′(t).
    let surface = both_sheets;
    let mut off = 0.0_f64;
    for i in 0..=20 {
        let t = i as f64 / 20.0;
        let [c, d, _, _] = cubic.cartesian_derivatives(t)?;
        let g = tangent.generator(t)?;
        for j in 0..=4 {
            let x = surface.point(t, j as f64 / 4.0)?;
            let p = Point::from_cartesian(x)?;
            off = off.max(if g.contains(p) { 0.0 } else { 1.0 });
            // Distance of x from the tangent line of c at t.
            let dist = (x - c).cross(d).length() / d.length();
            off = off.max(dist);
        }
    }
    r.check(
        "twisted cubic patch lies on the tangents c + s·c′",
        off,
        1e-13,
    );
    // Points of the cone and cylinder patches satisfy their equations.
    let (mut on_cone, mut on_cyl) = (0.0_f64, 0.0_f64);
    let cone_s = cone.to_tensor_product(pl(0.0, 0.0, 1.0, -0.5)?, pl(0.0, 0.0, 1.0, -2.0)?)?;
    let cyl_s = cylinder.to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -1.0)?)?;
    let mut mean = 0.0_f64;
    for i in 0..=20 {
        for j in 0..=4 {
            let (t, u) = (i as f64 / 20.0, j as f64 / 4.0);
            let p = cone_s.point(t, u)?;
            on_cone = on_cone.max(((p.x * p.x + p.y * p.y).sqrt() - p.z.abs()).abs());
            let q = cyl_s.point(t, u)?;
            on_cyl = on_cyl.max(((q.x * q.x + q.y * q.y).sqrt() - radius).abs());
            mean = mean.max((cyl_s.mean_curvature(t, u)?.abs() - 0.5 / radius).abs());
        }
    }
    r.check("cone patch on x² + y² = z²", on_cone, 1e-14);
    r.check("cylinder patch on x² + y² = R²", on_cyl, 1e-14);
    r.check("cylinder mean curvature |H| − 1/(2R)", mean, 1e-13);
    println!("  OBJ meshes written to {folder}/");
    Ok(())
}

/// Converts one developable (Bézier or B-spline: the same generic code),
/// measures it and writes its mesh.
fn row<C: PlaneCurve>(
    name: &'static str,
    dual: &C,
    alpha: Plane,
    beta: Plane,
    folder: &str,
) -> Result<Row, Error> {
    let surface = dual.to_tensor_product(alpha, beta)?;
    let (max_k, max_dist) = measure(&surface, dual)?;
    write_mesh(&surface, name, folder)?;
    Ok(Row {
        name,
        kind: kind_name(dual.classify().kind),
        degrees: surface.degrees(),
        max_k,
        max_dist,
    })
}

/// The output folder: the first argument, default `out/meshes` (created;
/// exits on an I/O error).
fn mesh_folder() -> String {
    let folder = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "out/meshes".to_string());
    if let Err(e) = std::fs::create_dir_all(&folder) {
        eprintln!("cannot create {folder}: {e}");
        std::process::exit(1);
    }
    folder
}

/// Writes a surface's mesh as `folder/name.obj` (exits on an I/O error).
fn write_mesh(surface: &RationalSurface, name: &str, folder: &str) -> Result<(), Error> {
    write_mesh_with(surface, name, folder, 60)
}

/// [`write_mesh`] with `nt` intervals along t.
fn write_mesh_with(
    surface: &RationalSurface,
    name: &str,
    folder: &str,
    nt: usize,
) -> Result<(), Error> {
    let mesh = surface.tessellate(nt, 8)?;
    let path = format!(
        "{folder}/{}.obj",
        name.replace([' ', '+', '-', ','], "_").replace("__", "_")
    );
    let written = std::fs::File::create(&path).and_then(|mut f| mesh.write_obj(&mut f));
    if let Err(e) = written {
        eprintln!("cannot write {path}: {e}");
        std::process::exit(1);
    }
    Ok(())
}

/// Section 7: every design construction once on built-in data, with one
/// checked figure each.
fn design(r: &mut Report, cubic: &BezierCurve) -> Result<(), Error> {
    println!("7. design constructions (§2, §3, §5)");
    let pl = |a, b, c, d| Plane::from_equation(a, b, c, d);
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let c = |t: f64| DVec3::new(t, t * t, t * t * t);
    let dc = |t: f64| DVec3::new(1.0, 2.0 * t, 3.0 * t * t);
    // The osculating planes V(t) = (−3t², 3t, −1, t³) of the twisted cubic,
    // and the same family as a dual cubic over [0, 1].
    let osc = |t: f64| DVec4::new(-3.0 * t * t, 3.0 * t, -1.0, t * t * t);
    let (tangent, cone) = (twisted_cubic_planes()?, quarter_cone()?);
    let off_cone = |p: DVec3| (p.x.hypot(p.y) - p.z.abs()).abs();
    let grid = |nt: usize, nu: usize| {
        (0..=nt)
            .flat_map(move |i| (0..=nu).map(move |j| (i as f64 / nt as f64, j as f64 / nu as f64)))
    };
    let order_name = |k: Option<usize>| k.map_or("none".to_string(), |k| k.to_string());

    // Direct (2, 1) patch from the cone's generators and tangent planes at
    // θ = 0 and θ = π/2, between α: z = 1 and β: 2z = x + 3. They meet in
    // the line x = −1, z = 1 of the cone's tangent plane x + z = 0 (outside
    // the patch), so the patch is the cone itself.
    let (alpha, beta) = (pl(0.0, 0.0, 1.0, -1.0)?, pl(-1.0, 0.0, 2.0, -3.0)?);
    let (start, end) = (
        HermiteEnd::of_curve(&cone, 0.0)?,
        HermiteEnd::of_curve(&cone, 1.0)?,
    );
    let s = direct_patch(alpha, beta, start, end)?;
    let mut worst = s.developability_defect()?;
    for (t, u) in grid(40, 8) {
        worst = worst.max(off_cone(s.point(t, u)?));
    }
    r.check(
        &format!(
            "direct {:?} cone patch: developability, off x²+y²=z²",
            s.degrees()
        ),
        worst,
        1e-14,
    );

    // Reduced degree: the tangent planes U(2), U(3) of the twisted cubic's
    // tangent surface (outside [0, 1], both on one side of the cuspidal
    // edge) as reference planes. Each row loses the double base point of
    // its generator: a (2, 1) patch instead of (4, 1).
    let (alpha, beta) = (
        Plane::from_homogeneous(osc(2.0))?,
        Plane::from_homogeneous(osc(3.0))?,
    );
    let reduced = to_tensor_product_reduced(&tangent, alpha, beta)?;
    let (_, dist) = measure(&reduced.surface, &tangent)?;
    let degrees = reduced.surface.degrees();
    r.check(
        &format!("reduced patch in U(2), U(3): degree {degrees:?}, off U(t) / L"),
        if degrees == (2, 1) {
            dist
        } else {
            f64::INFINITY
        },
        1e-14,
    );

    // Trimmed: the cone patch between z = 0.5 and z = 2 cut along the
    // graphs u₀(t) = 0.1 + 0.3t and u₁(t) = 0.9B₀²(t) + 0.5B₁²(t) + 0.8B₂²(t).
    let patch = cone.to_tensor_product(pl(0.0, 0.0, 1.0, -0.5)?, pl(0.0, 0.0, 1.0, -2.0)?)?;
    let u0 = ScalarBezier::new(vec![0.1, 0.4])?;
    let u1 = ScalarBezier::new(vec![0.9, 0.5, 0.8])?;
    let trimmed = trimmed_patch(&patch, &u0, &u1)?;
    let mut worst = 0.0_f64;
    for (t, v) in grid(40, 8) {
        worst = worst.max(off_cone(trimmed.point(t, v)?));
    }
    for t in samples(40) {
        worst = worst.max((trimmed.point(t, 0.0)? - patch.point(t, u0.eval(t)?)?).length());
        worst = worst.max((trimmed.point(t, 1.0)? - patch.point(t, u1.eval(t)?)?).length());
    }
    r.check(
        &format!(
            "trimmed {:?} cone patch: off the cone, edges − S(t, uⱼ)",
            trimmed.degrees()
        ),
        worst,
        1e-13,
    );

    // Section blossom (eq. 13) against the blossom of the section curve,
    // relative, up to the section's sign.
    let gamma = pl(0.2, 0.3, 1.0, -0.5)?;
    let section = tangent.section(gamma)?;
    let mut worst = 0.0_f64;
    for args in [
        [0.1, 0.4, 0.6, 0.9],
        [0.0, 0.0, 1.0, 1.0],
        [0.3; 4],
        [-0.5, 0.2, 1.1, 2.0],
    ] {
        let a = developable::section_blossom(&tangent, gamma, &args)?;
        let b = section.blossom(&args)?;
        worst = worst.max((a - b).length().min((a + b).length()) / b.length());
    }
    r.check(
        "section blossom − blossom of the section (relative, ±)",
        worst,
        1e-14,
    );

    // The conic of the tangent surface in its tangent plane U(¼): its
    // points lie in U(¼) and K(s) on the generator c(s) + λ·c′(s).
    let t0 = 0.25;
    let k = developable::tangent_plane_conic(&tangent, t0)?;
    let plane = tangent.tangent_plane(t0)?;
    let mut worst = 0.0_f64;
    for s in samples(40) {
        let x = k.point(s)?;
        let off_plane = plane
            .signed_distance(Point::from_cartesian(x)?)
            .map_or(f64::INFINITY, f64::abs);
        let off_generator = (x - c(s)).cross(dc(s)).length() / dc(s).length();
        worst = worst.max(off_plane).max(off_generator);
    }
    r.check(
        "conic in the tangent plane U(¼): off U(¼), off c + λ·c′",
        worst,
        1e-14,
    );

    // The cubic developable through the conics in U(0.2) and U(0.7) has
    // the twisted cubic as its line of regression.
    let (k1, k2) = (
        developable::tangent_plane_conic(&tangent, 0.2)?,
        developable::tangent_plane_conic(&tangent, 0.7)?,
    );
    let through = developable::cubic_developable_through_conics(
        &k1,
        &k2,
        &developable::ConicJoin::default(),
    )?;
    let mut worst = 0.0_f64;
    for t in samples(40) {
        worst = worst.max((through.line_of_regression.point(t)? - c(t)).length());
    }
    r.check(
        "cubic developable through two conics: regression − c(t)",
        worst,
        1e-13,
    );

    // The osculating conic of c at t = ½ that touches the line ℓ through
    // A = (1, 1, 7/8) with direction (0, 1, 3/2), both in the osculating
    // plane: second-order contact with c, its end at A with tangent ℓ.
    let a = DVec3::new(1.0, 1.0, 0.875);
    let dir = DVec3::new(0.0, 1.0, 1.5);
    let ell = Line::from_points(Point::from_cartesian(a)?, Point::from_cartesian(a + dir)?)
        .expect("two distinct points");
    let conic = cubic
        .osculating_conics(0.5)?
        .touching(Point::from_cartesian(a)?, ell)?;
    let (head, _) = cubic.split(0.5)?;
    let order = contact_order(&head, &conic, 4);
    let g2 = geometric_continuity(&head, &conic);
    let [at, d_at, _, _] = conic.cartesian_derivatives(1.0)?;
    let miss = (at - a)
        .length()
        .max(d_at.normalize().cross(dir.normalize()).length());
    r.check(
        &format!(
            "conic touching ℓ at A ({g2:?}, order {}): end, tangent",
            order_name(order)
        ),
        if order == Some(2) && g2 == Continuity::G2 {
            miss
        } else {
            f64::INFINITY
        },
        1e-13,
    );

    // A G² continuation of the osculating planes at t = 1 by a dual cubic
    // (ratio 0.8, shift 0.3, weight −0.2, a free fourth plane).
    let join = G2Continuation {
        ratio: 0.8,
        shift: 0.3,
        weight: -0.2,
    };
    let [c0, c1, c2] = tangent.g2_continuation(3, join)?;
    let next = DualBezier::new(vec![
        c0.vector(),
        c1.vector(),
        c2.vector(),
        DVec4::new(-6.0, 3.0, -1.0, 4.0),
    ])?;
    let order = contact_order(&tangent, &next, 4);
    r.check(
        &format!(
            "G² continuation: contact order {}, orders short of 2",
            order_name(order)
        ),
        order.map_or(3, |k| 2_usize.saturating_sub(k)) as f64,
        0.0,
    );

    // A quarter circle of radius R in z = R (weights 1, 1/√2, 1). The cone
    // over it from the origin is x² + y² = z², the cylinder over it ∥ z is
    // x² + y² = R²; both cut z = R in the circle, parameter by parameter.
    let radius = 1.5;
    let circle = BezierCurve::from_weighted(
        &[
            DVec3::new(radius, 0.0, radius),
            DVec3::new(radius, radius, radius),
            DVec3::new(0.0, radius, radius),
        ],
        &[1.0, w, 1.0],
    )?;
    let level = pl(0.0, 0.0, 1.0, -radius)?;
    let over = circle.projecting_cone(Point::ORIGIN)?;
    let cut = over.section(level)?;
    let mut worst = 0.0_f64;
    for t in samples(40) {
        worst = worst.max((cut.point(t)? - circle.point(t)?).length() / radius);
        // A tangent plane (a, b, c, d) of x² + y² = z²: a² + b² = c², d = 0.
        let v = over.eval_homogeneous(t)?;
        let v = v / v.length();
        worst = worst
            .max((v.x * v.x + v.y * v.y - v.z * v.z).abs())
            .max(v.w.abs());
    }
    r.check(
        "cone over the circle: section − circle, planes off cone",
        worst,
        1e-14,
    );
    let cyl = developable::cylinder(&circle, DVec3::Z)?;
    let cut = cyl.section(level)?;
    let mut worst = 0.0_f64;
    for t in samples(40) {
        worst = worst.max((cut.point(t)? - circle.point(t)?).length() / radius);
        // A tangent plane of x² + y² = R²: c = 0 and |d| = R·√(a² + b²).
        let v = cyl.eval_homogeneous(t)?;
        let v = v / v.length();
        worst = worst
            .max(v.z.abs())
            .max((v.w.abs() / v.x.hypot(v.y) - radius).abs() / radius);
    }
    r.check(
        "cylinder over the circle: section − circle, planes off it",
        worst,
        1e-14,
    );

    // The tangent developable of the twisted cubic in point form.
    let h = 0.5;
    let s = developable::tangent_developable(cubic, h)?;
    let mut worst = 0.0_f64;
    for (t, u) in grid(40, 8) {
        worst = worst.max((s.point(t, u)? - (c(t) + u * h * dc(t))).length());
    }
    r.check(
        &format!(
            "tangent developable {:?}: S(t, u) − (c + u·h·c′)",
            s.degrees()
        ),
        worst,
        1e-14,
    );

    // The cone designed from two views: the traces of its control and
    // frame planes in α: z = 0.5 and β: z = 2 give back its tangent planes.
    let (alpha, beta) = (pl(0.0, 0.0, 1.0, -0.5)?, pl(0.0, 0.0, 1.0, -2.0)?);
    let traces = |v: DVec4| -> Result<(Line, Line), Error> {
        let e = Plane::from_homogeneous(v)?;
        let trace =
            |reference| Line::from_planes(e, reference).expect("no plane of the cone is z = const");
        Ok((trace(alpha), trace(beta)))
    };
    let b = cone.control_vectors();
    let control = b
        .iter()
        .map(|v| traces(*v))
        .collect::<Result<Vec<_>, _>>()?;
    let frames = b
        .windows(2)
        .map(|v| traces(v[0] + v[1]))
        .collect::<Result<Vec<_>, _>>()?;
    let designed = developable::developable_from_traces(alpha, beta, &control, &frames)?;
    let mut worst = 0.0_f64;
    for t in samples(40) {
        let (v, u) = (designed.eval_homogeneous(t)?, cone.eval_homogeneous(t)?);
        worst = worst.max(projective_distance(v, u));
    }
    r.check(
        "cone from its two-view traces: tangent planes − U(t)",
        worst,
        1e-14,
    );
    Ok(())
}

/// The tangent surface of the twisted cubic (t, t², t³): its osculating
/// planes as a dual cubic over [0, 1].
fn twisted_cubic_planes() -> Result<DualBezier, Error> {
    DualBezier::new(vec![
        DVec4::new(0.0, 0.0, -1.0, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
        DVec4::new(-1.0, 2.0, -1.0, 0.0),
        DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ])
}

/// The cone x² + y² = z²: tangent planes (cos θ, sin θ, −1, 0), θ ∈ [0, π/2],
/// the dual of a quarter circle (weights 1, 1/√2, 1).
fn quarter_cone() -> Result<DualBezier, Error> {
    let w = std::f64::consts::FRAC_1_SQRT_2;
    DualBezier::new(vec![
        DVec4::new(1.0, 0.0, -1.0, 0.0),
        DVec4::new(w, w, -w, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
    ])
}

/// The ellipse (a·cos, b·sin) in the plane z = h as the standard 9-point
/// rational quadratic NURBS (weights 1, 1/√2, …; knots 0 0 0 1 1 2 2 3 3 4
/// 4 4): parameter k ∈ {0, 1, 2, 3} is the angle k·π/2.
fn ellipse(a: f64, b: f64, h: f64) -> Result<BSplineCurve, Error> {
    BSplineCurve::ellipse(DVec3::new(0.0, 0.0, h), a * DVec3::X, b * DVec3::Y)
}

/// The distance of x from the ellipse (a·cos s, b·sin s, h), independent of
/// the library: Newton's method on (E(s) − x)·E′(s) = 0 from the angle of
/// x in the ellipse's own coordinates (x lies near the ellipse here).
fn distance_to_ellipse(x: DVec3, a: f64, b: f64, h: f64) -> f64 {
    let mut s = (x.y / b).atan2(x.x / a);
    for _ in 0..30 {
        let (sin, cos) = s.sin_cos();
        let (ex, ey) = (a * cos - x.x, b * sin - x.y);
        let (dx, dy) = (-a * sin, b * cos);
        let g = ex * dx + ey * dy;
        let gp = dx * dx + dy * dy - ex * a * cos - ey * b * sin;
        if !(gp > 0.0) {
            break;
        }
        let step = g / gp;
        s -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    let (sin, cos) = s.sin_cos();
    (DVec3::new(a * cos, b * sin, h) - x).length()
}

/// The largest distances of the rows u = 0 and u = 1 of a connection
/// between the circle r = 1 in z = 0 and the ellipse 1.5 × 0.8 in z = 1
/// from those curves, sampled `per_patch` times on every patch and measured
/// in closed form (circle) or by [`distance_to_ellipse`].
fn sampled_row_distance(c: &Connection, per_patch: usize) -> Result<[f64; 2], Error> {
    let mut worst = [0.0_f64; 2];
    for w in c.breakpoints.windows(2) {
        for i in 0..=per_patch {
            let t = w[0] + (w[1] - w[0]) * i as f64 / per_patch as f64;
            let p = c.surface.point(t, 0.0)?;
            worst[0] = worst[0].max((p.x.hypot(p.y) - 1.0).hypot(p.z));
            let q = c.surface.point(t, 1.0)?;
            worst[1] = worst[1].max(distance_to_ellipse(q, 1.5, 0.8, 1.0));
        }
    }
    Ok(worst)
}

/// Section 8: the developable connecting two curves (§6).
fn connecting(r: &mut Report) -> Result<(), Error> {
    println!("8. connecting two curves (§6): circle r = 1 in z = 0 to ellipse 1.5 × 0.8 in z = 1");
    let folder = mesh_folder();
    let (c0, c1) = (ellipse(1.0, 1.0, 0.0)?, ellipse(1.5, 0.8, 1.0)?);
    let uniform = |continuity, n| ConnectOptions {
        patches: Some(n),
        ..ConnectOptions::new(continuity, 1e-6)
    };
    let both = [Smoothness::G1, Smoothness::G2];

    // (a) Uniform breakpoints: the measured errors against N.
    println!(
        "  N uniform patches from θ = 0: max distance of the row u = 1 from C₁, max tangent-plane angle (rad), order"
    );
    println!(
        "  {:>4}  {:>10} {:>10} {:>5}  {:>10} {:>10} {:>5}",
        "N", "G¹ dist", "G¹ angle", "order", "G² dist", "G² angle", "order"
    );
    let mut previous: [Option<f64>; 2] = [None; 2];
    let mut refused = Vec::new();
    for n in [2, 4, 8, 16, 32, 64] {
        let mut cells = String::new();
        for (k, continuity) in both.into_iter().enumerate() {
            match connect(&c0, &c1, &uniform(continuity, n)) {
                Ok(c) => {
                    let d = c.max_boundary_error[1];
                    let order =
                        previous[k].map_or(String::new(), |p| format!("{:.1}", (p / d).log2()));
                    previous[k] = Some(d);
                    cells += &format!("  {d:>10.2e} {:>10.2e} {order:>5}", c.max_angle_error);
                }
                Err(e) => {
                    previous[k] = None;
                    cells += &format!("  {:>27}", "no solution");
                    refused.push((n, continuity, e));
                }
            }
        }
        println!("  {n:>4}{cells}");
    }
    for (n, continuity, e) in &refused {
        println!("  N = {n}, {continuity:?}: {e}");
    }
    r.check(
        "N = 2 refused for G¹ and G² (parallel end tangents)",
        if refused.iter().filter(|(n, ..)| *n == 2).count() == 2 {
            0.0
        } else {
            1.0
        },
        0.0,
    );

    // (b) Adaptive to 1e-6: breakpoints at the knots and the cusps, spans
    // bisected where the measured error is too large.
    let mut adaptive = Vec::new();
    for continuity in both {
        let options = ConnectOptions::new(continuity, 1e-6);
        // The time of the fastest of five runs.
        let timed = || -> Result<(Connection, f64), Error> {
            let start = std::time::Instant::now();
            let c = connect(&c0, &c1, &options)?;
            Ok((c, start.elapsed().as_secs_f64() * 1e3))
        };
        let (c, mut best) = timed()?;
        for _ in 0..4 {
            best = best.min(timed()?.1);
        }
        println!(
            "  adaptive {continuity:?} to 1e-6: {} patches, distance to C₀ {:.2e}, to C₁ {:.2e}, angle {:.2e} rad, cusps at θ = {:?}, {best:.2} ms",
            c.patches(),
            c.max_boundary_error[0],
            c.max_boundary_error[1],
            c.max_angle_error,
            c.cusps
                .iter()
                .map(|t| (t * 1e12).round() / 1e12)
                .collect::<Vec<_>>()
        );
        adaptive.push(c);
    }

    // (c) Checks.
    for c in &adaptive {
        let name = format!("{:?}", c.continuity);
        r.check(
            &format!("adaptive {name}: reported boundary distance ≤ 1e-6"),
            c.max_boundary_error[0].max(c.max_boundary_error[1]),
            1e-6,
        );
        let sampled = sampled_row_distance(c, 200)?;
        let excess = (0..2)
            .map(|j| sampled[j] / c.max_boundary_error[j] - 1.0)
            .fold(f64::NEG_INFINITY, f64::max);
        r.check(
            &format!("adaptive {name}: sampled row distance / reported − 1"),
            excess,
            1e-3,
        );
        let cusps = if c.cusps.len() == 4 {
            c.cusps
                .iter()
                .enumerate()
                .map(|(k, &t)| {
                    let on_break = c
                        .breakpoints
                        .iter()
                        .map(|b| (b - t).abs())
                        .fold(f64::INFINITY, f64::min);
                    (t - k as f64).abs().max(on_break)
                })
                .fold(0.0, f64::max)
        } else {
            f64::INFINITY
        };
        r.check(
            &format!("adaptive {name}: 4 cusps at θ = 0, 1, 2, 3, each a breakpoint"),
            cusps,
            1e-12,
        );
        let defect = c.surface.developability_defect()?;
        r.check(
            &format!("adaptive {name}: developability defect (is_developable(1e-9))"),
            if c.surface.is_developable(1e-9)? {
                defect
            } else {
                f64::INFINITY
            },
            1e-13,
        );
    }
    // Two coaxial circles (radii 1 and 2, z = 0 and z = 1): the cone r = 1 + z.
    let big = ellipse(2.0, 2.0, 1.0)?;
    for continuity in both {
        let c = connect(&c0, &big, &ConnectOptions::new(continuity, 1e-9))?;
        let mut worst = c.max_boundary_error[0].max(c.max_boundary_error[1]);
        let (t0, t1) = c.surface.domain_t();
        for i in 0..=200 {
            for j in 0..=4 {
                let t = t0 + (t1 - t0) * i as f64 / 200.0;
                let p = c.surface.point(t, j as f64 / 4.0)?;
                worst = worst.max((p.x.hypot(p.y) - (1.0 + p.z)).abs());
            }
        }
        r.check(
            &format!(
                "coaxial circles, {continuity:?}, {} patches: on r = 1 + z, errors",
                c.patches()
            ),
            worst,
            1e-13,
        );
    }

    // (d), (e) The adaptive G² surface as a mesh and as a drawing.
    let g2 = &adaptive[1];
    write_mesh_with(&g2.surface, "connect circle ellipse G2", &folder, 480)?;
    let path = format!("{folder}/connect.svg");
    if let Err(e) = std::fs::write(&path, connect_svg(&c0, &c1, g2)?) {
        eprintln!("cannot write {path}: {e}");
        std::process::exit(1);
    }
    println!("  written: {folder}/connect_circle_ellipse_G2.obj, {path}");
    Ok(())
}

/// An SVG drawing of a connection in a fixed orthographic view (azimuth
/// 30°, elevation 25°): the boundary curves, the rulings at the
/// breakpoints and 60 evenly spaced ones (fainter where they lie on the
/// far side), the rulings at the cusps of the line of regression, the
/// breakpoints on C₀ and a legend, in a viewBox fitted to the drawing.
fn connect_svg(c0: &BSplineCurve, c1: &BSplineCurve, c: &Connection) -> Result<String, Error> {
    let (az, el) = (30.0_f64.to_radians(), 25.0_f64.to_radians());
    let right = DVec3::new(-az.sin(), az.cos(), 0.0);
    let up = DVec3::new(-el.sin() * az.cos(), -el.sin() * az.sin(), el.cos());
    let toward = right.cross(up); // toward the viewer
    let scale = 150.0;
    let project = |p: DVec3| (scale * p.dot(right), -scale * p.dot(up));
    let dense = |curve: &BSplineCurve| -> Result<Vec<DVec3>, Error> {
        let (a, b) = curve.domain();
        (0..=400)
            .map(|i| curve.point(a + (b - a) * i as f64 / 400.0))
            .collect()
    };
    let (b0, b1) = (dense(c0)?, dense(c1)?);
    let centre = b0.iter().chain(&b1).sum::<DVec3>() / (b0.len() + b1.len()) as f64;
    let mut lo = (f64::INFINITY, f64::INFINITY);
    let mut hi = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    let mut polyline = |points: &[DVec3], style: &str, body: &mut String| {
        let mut d = String::new();
        for &p in points {
            let (x, y) = project(p);
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
            d += &format!("{x:.2},{y:.2} ");
        }
        *body += &format!("  <polyline points=\"{}\" {style}/>\n", d.trim_end());
    };
    let s = &c.surface;
    let ruling = |t: f64| -> Result<[DVec3; 2], Error> { Ok([s.point(t, 0.0)?, s.point(t, 1.0)?]) };
    // A ruling on the far side of the (convex) surface is drawn fainter.
    let far = |g: &[DVec3; 2]| (0.5 * (g[0] + g[1]) - centre).dot(toward) < 0.0;
    let (t0, t1) = s.domain_t();
    let light = "stroke=\"#8fb0d6\" stroke-width=\"0.6\" fill=\"none\"";
    let strong = "stroke=\"#2f5d9b\" stroke-width=\"0.9\" fill=\"none\"";
    let curve = "stroke=\"#111\" stroke-width=\"1.8\" fill=\"none\"";
    let red = "stroke=\"#d01c1c\" stroke-width=\"1.8\" fill=\"none\"";
    let faint = |style: &str, g: &[DVec3; 2]| {
        if far(g) {
            format!("{style} stroke-opacity=\"0.35\"")
        } else {
            style.to_string()
        }
    };
    let mut body = String::new();
    for k in 0..60 {
        let g = ruling(t0 + (t1 - t0) * k as f64 / 60.0)?;
        polyline(&g, &faint(light, &g), &mut body);
    }
    for &b in &c.breakpoints {
        let g = ruling(b)?;
        polyline(&g, &faint(strong, &g), &mut body);
    }
    polyline(&b0, curve, &mut body);
    polyline(&b1, curve, &mut body);
    for &t in &c.cusps {
        let g = ruling(t)?;
        polyline(&g, &faint(red, &g), &mut body);
    }
    for &b in &c.breakpoints {
        let (x, y) = project(c0.point(b)?);
        body += &format!("  <circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"2.2\" fill=\"#2f5d9b\"/>\n");
    }
    for &t in &c.cusps {
        let (x, y) = project(c0.point(t)?);
        body += &format!(
            "  <circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"4.5\" fill=\"none\" stroke=\"#d01c1c\" stroke-width=\"1.6\"/>\n"
        );
    }
    // The legend below the drawing.
    let margin = 16.0;
    let (lx, mut ly) = (lo.0, hi.1 + 2.0 * margin);
    let name = match c.continuity {
        Smoothness::G1 => "G¹ (2, 1)",
        Smoothness::G2 => "G² (4, 1)",
    };
    let mut legend = format!(
        "  <text x=\"{lx:.2}\" y=\"{ly:.2}\" font-size=\"13\" font-weight=\"bold\">{name} connection to 1e-6: {} patches, max distance {:.1e}</text>\n",
        c.patches(),
        c.max_boundary_error[0].max(c.max_boundary_error[1])
    );
    let entries = [
        (
            curve,
            "C₀: circle r = 1 in z = 0 (u = 0); C₁: ellipse 1.5 × 0.8 in z = 1 (u = 1)",
        ),
        (strong, "rulings at the breakpoints (• on C₀)"),
        (light, "60 evenly spaced rulings (fainter: far side)"),
        (
            red,
            "rulings at the cusps of the line of regression (○ on C₀)",
        ),
    ];
    for (style, text) in entries {
        ly += 18.0;
        legend += &format!(
            "  <line x1=\"{lx:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" {style}/>\n  <text x=\"{:.2}\" y=\"{ly:.2}\" font-size=\"12\">{text}</text>\n",
            ly - 4.0,
            lx + 28.0,
            ly - 4.0,
            lx + 36.0
        );
    }
    let width = (hi.0 - lo.0).max(500.0) + 2.0 * margin;
    let height = ly - lo.1 + 2.0 * margin;
    let (x0, y0) = (lo.0 - margin, lo.1 - margin);
    Ok(format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{x0:.2} {y0:.2} {width:.2} {height:.2}\" font-family=\"sans-serif\">\n  <rect x=\"{x0:.2}\" y=\"{y0:.2}\" width=\"{width:.2}\" height=\"{height:.2}\" fill=\"white\"/>\n{body}{legend}</svg>\n"
    ))
}
