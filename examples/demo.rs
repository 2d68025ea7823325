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

use developable::prelude::*;
use developable::projective_distance;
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
    let folder = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "out/meshes".to_string());
    if let Err(e) = std::fs::create_dir_all(&folder) {
        eprintln!("cannot create {folder}: {e}");
        std::process::exit(1);
    }
    let pl = |a, b, c, d| Plane::from_equation(a, b, c, d);
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let radius = 1.5;
    // Tangent surface of the twisted cubic: its osculating planes, a dual cubic.
    let tangent = DualBezier::new(vec![
        DVec4::new(0.0, 0.0, -1.0, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
        DVec4::new(-1.0, 2.0, -1.0, 0.0),
        DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ])?;
    // Cone x² + y² = z²: tangent planes (cos θ, sin θ, −1, 0), θ ∈ [0, π/2],
    // the dual of a quarter circle (weights 1, 1/√2, 1).
    let cone = DualBezier::new(vec![
        DVec4::new(1.0, 0.0, -1.0, 0.0),
        DVec4::new(w, w, -w, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
    ])?;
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

/// Writes a surface's mesh as `folder/name.obj` (exits on an I/O error).
fn write_mesh(surface: &RationalSurface, name: &str, folder: &str) -> Result<(), Error> {
    let mesh = surface.tessellate(60, 8)?;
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
