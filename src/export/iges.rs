//! IGES 5.3 files of rational B-spline surfaces (entity 128) and curves
//! (entity 126).

use std::fmt::Write as _;

use glam::DVec3;

use super::number::real;
use super::prepare::exchange_net;
use super::step::cartesian_net;
use crate::error::{Argument, ExportDefect};
use crate::{BSplineCurve, CurveForm, Error, PointCurve, RationalCurve, RationalSurface};

/// The longest text field of the global section (so that every field fits
/// one 72-column record with its Hollerith prefix).
const MAX_TEXT: usize = 64;

/// The settings of [`write_iges`]: the texts and time stamp of the global
/// section and the minimum resolution.
///
/// ```
/// use developable::IgesOptions;
/// let o = IgesOptions::default();
/// assert_eq!(o.time_stamp, "20000101.000000"); // fixed: the same surfaces give the same file
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct IgesOptions {
    /// The file name of global parameter 4.
    pub file_name: String,
    /// The author (global parameter 21).
    pub author: String,
    /// The organization (global parameter 22).
    pub organization: String,
    /// The time stamp `YYYYMMDD.HHNNSS` of global parameters 18 and 25.
    pub time_stamp: String,
    /// The minimum user-intended resolution (global parameter 19, in mm);
    /// `None`: 1e-9 of the diagonal of the control points' bounding box.
    pub resolution: Option<f64>,
}

impl Default for IgesOptions {
    fn default() -> Self {
        IgesOptions {
            file_name: "developable.igs".to_string(),
            author: String::new(),
            organization: String::new(),
            time_stamp: "20000101.000000".to_string(),
            resolution: None,
        }
    }
}

/// Writes the surfaces as an IGES 5.3 file: one rational B-spline surface
/// (entity 128, form 0) per surface, in millimetres (global unit flag 2),
/// in fixed 80-column records of the S, G, D, P and T sections
/// ([notes on exchange files](crate::exchange)). Each surface is first put
/// into [`exchange_net`] form (clamped knots, positive weights); its
/// parameter record is
///
/// ```text
/// 128, K1, K2, M1, M2, 0, 0, 0, 0, 0, s₋ₘ₁ … s_{K1+1}, t₋ₘ₂ … t_{K2+1},
///      W(0,0), W(1,0), …, X(0,0), Y(0,0), Z(0,0), X(1,0), …, U0, U1, V0, V1;
/// ```
///
/// with K1 + 1 = n + 1 poles of degree M1 = p in the crate's t (IGES's
/// first parameter, varying fastest), K2 + 1 and M2 = q in u, the full
/// knot vectors, poles pᵢⱼ = (X, Y, Z)/W and weights as shortest round-trip
/// decimals (`1.`, `1.5E-7`).
///
/// Errors: [`ExportDefect::NoSurfaces`]; the errors of [`exchange_net`];
/// [`ExportDefect::ControlPointAtInfinity`]; [`ExportDefect::IgesText`] for
/// an option text longer than 64 characters; [`Error::InvalidArgument`]
/// for a resolution that is not positive and finite.
///
/// ```
/// use developable::{IgesOptions, RationalSurface, write_iges};
/// use glam::DVec4;
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
/// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
/// let text = write_iges(&[s], &IgesOptions::default()).unwrap();
/// assert!(text.lines().all(|l| l.len() == 80));
/// // One directory entry (two D records) of type 128, and the weight √½ exactly.
/// assert_eq!(text.lines().filter(|l| &l[72..73] == "D").count(), 2);
/// assert!(text.lines().any(|l| l.starts_with("     128") && &l[72..73] == "D"));
/// assert!(text.contains("0.7071067811865476,"));
/// ```
pub fn write_iges(surfaces: &[RationalSurface], options: &IgesOptions) -> Result<String, Error> {
    write_iges_with_curves(surfaces, &[], options)
}

/// [`write_iges`] with rational B-spline curves as well: one entity 126 per
/// curve after the surfaces' entities 128 (a flat outline, a boundary, a
/// line of regression), each with its knots, weights and control points
/// as the curve holds them, and its parameter range.
///
/// ```text
/// 126, K, M, 0, closed, 0, 0, T(−M) … T(N + M), W(0) … W(K), X₀, Y₀, Z₀ … , V(0), V(1), 0, 0, 1
/// K = n − 1 (n control points), M = degree, closed = 1 when C(V(0)) = C(V(1))
/// ```
///
/// Errors: [`ExportDefect::NoSurfaces`] when both slices are empty; a
/// curve's weight that is not positive or a control point at infinity
/// ([`ExportDefect::CurveControlPoint`]; a curve whose weights are all
/// negative is written with them negated, the same curve); the errors of
/// [`write_iges`].
///
/// ```
/// use developable::prelude::*;
/// use developable::{IgesOptions, write_iges_with_curves};
/// use glam::DVec3;
/// let circle = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap();
/// let text = write_iges_with_curves(&[], &[circle], &IgesOptions::default()).unwrap();
/// assert!(text.lines().all(|l| l.len() == 80));
/// // One entity 126 (two D records), closed (PROP2 = 1), with the weight √½.
/// assert!(text.lines().any(|l| l.starts_with("     126") && &l[72..73] == "D"));
/// assert!(text.contains("126,8,2,0,1,0,0,"));
/// assert!(text.contains("0.7071067811865476,"));
/// ```
pub fn write_iges_with_curves(
    surfaces: &[RationalSurface],
    curves: &[BSplineCurve],
    options: &IgesOptions,
) -> Result<String, Error> {
    if surfaces.is_empty() && curves.is_empty() {
        return Err(Error::Export(ExportDefect::NoSurfaces));
    }
    let mut nets = Vec::with_capacity(surfaces.len());
    for (k, s) in surfaces.iter().enumerate() {
        let e = exchange_net(s)?;
        let points = cartesian_net(&e, k)?;
        nets.push((e, points));
    }
    let mut polygons = Vec::with_capacity(curves.len());
    for (k, c) in curves.iter().enumerate() {
        polygons.push(curve_polygon(c, k)?);
    }
    let (lo, hi) = nets
        .iter()
        .flat_map(|(_, p)| p.iter().flatten())
        .chain(polygons.iter().flat_map(|(p, _)| p.iter()))
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(*p), hi.max(*p))
        });
    let resolution = match options.resolution {
        Some(r) if r > 0.0 && r.is_finite() => r,
        Some(r) => {
            return Err(Error::InvalidArgument {
                what: Argument::Tolerance,
                value: r,
            });
        }
        None => {
            let d = (hi - lo).length();
            if d > 0.0 && d.is_finite() {
                1e-9 * d
            } else {
                1e-9
            }
        }
    };
    let max_coordinate = lo.abs().max(hi.abs()).max_element();
    let version = format!("developable {}", env!("CARGO_PKG_VERSION"));
    let text = |s: &str| -> Result<String, Error> {
        let s: String = s
            .chars()
            .map(|c| if (' '..='~').contains(&c) { c } else { '?' })
            .collect();
        if s.len() > MAX_TEXT {
            return Err(Error::Export(ExportDefect::IgesText {
                length: s.len(),
                max: MAX_TEXT,
            }));
        }
        // An empty text is the parameter's default: nothing between the delimiters.
        Ok(if s.is_empty() {
            s
        } else {
            format!("{}H{s}", s.len())
        })
    };
    let global = vec![
        "1H,".to_string(),
        "1H;".to_string(),
        text("developable")?,
        text(&options.file_name)?,
        text(&version)?,
        text(&version)?,
        "32".to_string(),
        "38".to_string(),
        "6".to_string(),
        "308".to_string(),
        "15".to_string(),
        text("developable")?,
        "1.".to_string(),
        "2".to_string(),
        "2HMM".to_string(),
        "1".to_string(),
        "1.".to_string(),
        text(&options.time_stamp)?,
        real(resolution),
        real(max_coordinate),
        text(&options.author)?,
        text(&options.organization)?,
        "11".to_string(),
        "0".to_string(),
        text(&options.time_stamp)?,
    ];
    let mut out = String::new();
    let start = "developable: rational B-spline surfaces, IGES 5.3 entity 128, in mm";
    let _ = writeln!(out, "{start:<72}S{:>7}", 1);
    let g = records(&global, 72);
    for (k, line) in g.iter().enumerate() {
        let _ = writeln!(out, "{line:<72}G{:>7}", k + 1);
    }
    // Parameter records first (to know their lines), then the directory.
    let mut directory = String::new();
    let mut parameters = String::new();
    let mut p_line = 1;
    let entities: Vec<(usize, Vec<String>)> = nets
        .iter()
        .map(|(s, points)| (128, entity_128(s, points)))
        .chain(
            curves
                .iter()
                .zip(&polygons)
                .map(|(c, (points, weights))| (126, entity_126(c, points, weights))),
        )
        .collect();
    for (k, (kind, fields)) in entities.iter().enumerate() {
        let kind = *kind;
        let de = 2 * k + 1;
        let lines = records(fields, 64);
        for line in &lines {
            let _ = writeln!(parameters, "{line:<64} {de:>7}P{p_line:>7}");
            p_line += 1;
        }
        let first = p_line - lines.len();
        let _ = writeln!(
            directory,
            "{:>8}{first:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}D{de:>7}",
            kind, 0, 0, 0, 0, 0, 0, "00000000"
        );
        let _ = writeln!(
            directory,
            "{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}D{:>7}",
            kind,
            0,
            0,
            lines.len(),
            0,
            "",
            "",
            "",
            k + 1,
            de + 1
        );
    }
    out.push_str(&directory);
    out.push_str(&parameters);
    let _ = writeln!(
        out,
        "S{:>7}G{:>7}D{:>7}P{:>7}{:40}T{:>7}",
        1,
        g.len(),
        2 * entities.len(),
        p_line - 1,
        "",
        1
    );
    Ok(out)
}

/// The Cartesian control points and positive weights of curve k (all
/// weights negative: negated, the same curve).
fn curve_polygon(c: &BSplineCurve, k: usize) -> Result<(Vec<DVec3>, Vec<f64>), Error> {
    let v = c.control_vectors();
    let sign = if v.iter().all(|p| p.w < 0.0) {
        -1.0
    } else {
        1.0
    };
    let mut points = Vec::with_capacity(v.len());
    let mut weights = Vec::with_capacity(v.len());
    for (i, p) in v.iter().enumerate() {
        // + 0 turns −0 (from a negative weight) into 0.
        let (w, x) = (sign * p.w, p.truncate() / p.w + DVec3::ZERO);
        if !(w > 0.0 && w.is_finite() && x.is_finite()) {
            return Err(Error::Export(ExportDefect::CurveControlPoint {
                curve: k,
                i,
                weight: sign * p.w,
            }));
        }
        points.push(x);
        weights.push(w);
    }
    Ok((points, weights))
}

/// The parameters of entity 126 for a curve with its Cartesian control
/// points and positive weights.
fn entity_126(c: &BSplineCurve, points: &[DVec3], weights: &[f64]) -> Vec<String> {
    let (t0, t1) = c.domain();
    let closed = match (c.point(t0), c.point(t1)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    let mut v: Vec<String> = vec![
        126,
        points.len() - 1,
        c.degree(),
        0,
        usize::from(closed),
        0,
        0,
    ]
    .into_iter()
    .map(|k| k.to_string())
    .collect();
    v.extend(c.knot_vector().knots().iter().map(|k| real(*k)));
    v.extend(weights.iter().map(|w| real(*w)));
    for p in points {
        v.extend([real(p.x), real(p.y), real(p.z)]);
    }
    v.extend([real(t0), real(t1), real(0.0), real(0.0), real(1.0)]);
    v
}

/// The parameters of entity 128 for a net in exchange form.
fn entity_128(s: &RationalSurface, points: &[Vec<DVec3>]) -> Vec<String> {
    let (nt, nu) = s.control_counts();
    let (p, q) = s.degrees();
    let mut v: Vec<String> = vec![128, nt - 1, nu - 1, p, q, 0, 0, 0, 0, 0]
        .into_iter()
        .map(|k| k.to_string())
        .collect();
    v.extend(s.knots_t().knots().iter().map(|k| real(*k)));
    v.extend(s.knots_u().knots().iter().map(|k| real(*k)));
    for j in 0..nu {
        for i in 0..nt {
            v.push(real(s.weight(i, j).unwrap_or(1.0)));
        }
    }
    for j in 0..nu {
        for row in points.iter().take(nt) {
            let c = row[j];
            v.extend([real(c.x), real(c.y), real(c.z)]);
        }
    }
    let ((t0, t1), (u0, u1)) = (s.domain_t(), s.domain_u());
    v.extend([real(t0), real(t1), real(u0), real(u1)]);
    v
}

/// The fields joined by `,` and closed by `;`, packed into records of at
/// most `width` characters, broken only after a delimiter.
fn records(fields: &[String], width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for (k, f) in fields.iter().enumerate() {
        let token = format!("{f}{}", if k + 1 == fields.len() { ';' } else { ',' });
        let last = lines.last_mut().expect("at least one line");
        if last.len() + token.len() > width && !last.is_empty() {
            lines.push(token);
        } else {
            last.push_str(&token);
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;

    #[test]
    fn curves_need_positive_weights_and_keep_their_figures() {
        let knots = crate::KnotVector::bezier(2).unwrap();
        let mixed = BSplineCurve::new(
            knots.clone(),
            vec![
                DVec4::new(0.0, 0.0, 0.0, 1.0),
                DVec4::new(-1.0, -1.0, 0.0, -1.0),
                DVec4::new(2.0, 0.0, 0.0, 1.0),
            ],
        )
        .unwrap();
        assert!(matches!(
            write_iges_with_curves(&[], &[mixed], &IgesOptions::default()),
            Err(Error::Export(ExportDefect::CurveControlPoint {
                curve: 0,
                i: 1,
                ..
            }))
        ));
        // All weights negative: the same curve, written with them negated.
        let negated = BSplineCurve::new(
            knots,
            vec![
                DVec4::new(0.0, 0.0, 0.0, -1.0),
                DVec4::new(-0.5, -0.5, 0.0, -0.5),
                DVec4::new(-2.0, 0.0, 0.0, -1.0),
            ],
        )
        .unwrap();
        let text = write_iges_with_curves(&[], &[negated], &IgesOptions::default()).unwrap();
        let data: String = text
            .lines()
            .filter(|l| &l[72..73] == "P")
            .map(|l| l[..64].trim_end())
            .collect();
        assert!(
            data.starts_with(
                "126,2,2,0,0,0,0,0.,0.,0.,1.,1.,1.,1.,0.5,1.,0.,0.,0.,1.,1.,0.,2.,0.,0.,"
            ),
            "{data}"
        );
        assert!(text.lines().all(|l| l.len() == 80));
        assert!(matches!(
            write_iges_with_curves(&[], &[], &IgesOptions::default()),
            Err(Error::Export(ExportDefect::NoSurfaces))
        ));
    }

    use crate::fixtures::quarter_cylinder as cylinder;

    #[test]
    fn fixed_columns_and_sections() {
        let big = crate::KnotVector::clamped_uniform(3, 40).unwrap();
        let rows = (0..40)
            .map(|i| {
                let x = i as f64 / 39.0;
                vec![
                    DVec4::new(x, 0.1 * x * x, 1.0 / 3.0, 1.0),
                    DVec4::new(x, 1.0, x.sin(), 1.0),
                ]
            })
            .collect();
        let s = RationalSurface::new(big, crate::KnotVector::bezier(1).unwrap(), rows).unwrap();
        let text = write_iges(&[cylinder(), s], &IgesOptions::default()).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        let mut counts = std::collections::BTreeMap::new();
        for l in &lines {
            assert_eq!(l.len(), 80, "{l}");
            let section = &l[72..73];
            let n = counts.entry(section.to_string()).or_insert(0usize);
            *n += 1;
            assert_eq!(l[73..].trim_start().parse::<usize>().unwrap(), *n, "{l}");
            if section == "P" {
                assert_eq!(&l[64..65], " ");
                let de: usize = l[65..72].trim().parse().unwrap();
                assert!(de == 1 || de == 3);
                assert!(l[..64].trim_end().ends_with([',', ';']));
            }
        }
        assert_eq!(counts["S"], 1);
        assert_eq!(counts["D"], 4);
        assert_eq!(counts["T"], 1);
        let t = lines.last().unwrap();
        assert_eq!(
            &t[..32],
            &format!("S{:>7}G{:>7}D{:>7}P{:>7}", 1, counts["G"], 4, counts["P"])
        );
        // The second entity's parameter pointer and line count add up.
        let d3 = lines.iter().find(|l| l.ends_with("D      3")).unwrap();
        let d4 = lines.iter().find(|l| l.ends_with("D      4")).unwrap();
        let first: usize = d3[8..16].trim().parse().unwrap();
        let count: usize = d4[24..32].trim().parse().unwrap();
        assert_eq!(first + count - 1, counts["P"]);
        assert!(text.contains("2HMM,"));
    }

    #[test]
    fn parameters_in_order() {
        let text = write_iges(&[cylinder()], &IgesOptions::default()).unwrap();
        let data: String = text
            .lines()
            .filter(|l| &l[72..73] == "P")
            .map(|l| l[..64].trim_end())
            .collect();
        let fields: Vec<&str> = data.trim_end_matches(';').split(',').collect();
        assert_eq!(
            &fields[..10],
            &["128", "2", "1", "2", "1", "0", "0", "0", "0", "0"]
        );
        assert_eq!(
            &fields[10..20],
            &["0.", "0.", "0.", "1.", "1.", "1.", "0.", "0.", "1.", "1."]
        );
        // Weights: first index fastest.
        assert_eq!(
            &fields[20..26],
            &[
                "1.",
                "0.7071067811865476",
                "1.",
                "1.",
                "0.7071067811865476",
                "1."
            ]
        );
        assert_eq!(&fields[26..29], &["2.", "0.", "0."]);
        assert_eq!(fields.len(), 10 + 10 + 6 + 18 + 4);
    }

    #[test]
    fn errors() {
        assert_eq!(
            write_iges(&[], &IgesOptions::default()),
            Err(Error::Export(ExportDefect::NoSurfaces))
        );
        let long = IgesOptions {
            author: "x".repeat(65),
            ..IgesOptions::default()
        };
        assert_eq!(
            write_iges(&[cylinder()], &long),
            Err(Error::Export(ExportDefect::IgesText {
                length: 65,
                max: 64
            }))
        );
        let bad = IgesOptions {
            resolution: Some(f64::NAN),
            ..IgesOptions::default()
        };
        assert!(matches!(
            write_iges(&[cylinder()], &bad),
            Err(Error::InvalidArgument { .. })
        ));
    }
}
