//! STEP AP214 (ISO 10303-21) files of rational B-spline surfaces, and a
//! reader of the same subset.

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;

use glam::DVec3;

use super::number::real;
use super::prepare::exchange_net;
use crate::error::{Argument, ExportDefect};
use crate::{Error, KnotVector, RationalSurface};

/// The settings of [`write_step`]: names and the time stamp in the header,
/// the product's name, and the length uncertainty of the geometric context.
///
/// ```
/// use developable::StepOptions;
/// let o = StepOptions::default();
/// assert_eq!(o.product, "developable");
/// assert!(o.uncertainty.is_none()); // 1e-9 of the model's size
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct StepOptions {
    /// The product's name (PRODUCT id and name), shown by CAD systems.
    pub product: String,
    /// The `FILE_NAME`'s name field.
    pub file_name: String,
    /// The `FILE_NAME`'s time stamp (ISO 8601), fixed by default so that the
    /// same surfaces give the same file.
    pub time_stamp: String,
    /// The length uncertainty (in mm) of the representation context, the
    /// precision a reader applies to the topology; `None`: 1e-9 of the
    /// diagonal of the control points' bounding box (scale-free).
    pub uncertainty: Option<f64>,
}

impl Default for StepOptions {
    fn default() -> Self {
        StepOptions {
            product: "developable".to_string(),
            file_name: "developable.stp".to_string(),
            time_stamp: "2000-01-01T00:00:00".to_string(),
            uncertainty: None,
        }
    }
}

/// Writes the surfaces as a STEP AP214 file (ISO 10303-21, schema
/// `AUTOMOTIVE_DESIGN`), one `ADVANCED_FACE` per surface in one `OPEN_SHELL`
/// of a `SHELL_BASED_SURFACE_MODEL`, in millimetres
/// ([notes on exchange files](crate::exchange)). Each surface is first put
/// into [`exchange_net`] form (clamped knots, positive weights); its face
/// is the complex instance
///
/// ```text
/// (BOUNDED_SURFACE() B_SPLINE_SURFACE(p, q, ((#P₀₀, …), …), .UNSPECIFIED., .F., .F., .F.)
///  B_SPLINE_SURFACE_WITH_KNOTS((mults t), (mults u), (knots t), (knots u), .UNSPECIFIED.)
///  GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_SURFACE(((w₀₀, …), …))
///  REPRESENTATION_ITEM('') SURFACE())
/// ```
///
/// (STEP's u is the crate's t, its v the crate's u: `control_points_list[i][j]`
/// = pᵢⱼ), bounded by an `EDGE_LOOP` of the four boundary curves (rational
/// B-spline curves on the poles of the first and last rows and columns,
/// counter-clockwise in (t, u); an edge that collapses to a point, such as
/// a cone's apex, is left out). Poles pᵢⱼ = (X, Y, Z)/W, weights, and
/// knots are written as shortest round-trip decimals, so a reader gets the
/// exact figures back ([`read_step`]).
///
/// Errors: [`ExportDefect::NoSurfaces`] for an empty slice; the errors of
/// [`exchange_net`]; [`ExportDefect::ControlPointAtInfinity`] for a pole
/// whose weight is too small for a Cartesian point;
/// [`Error::InvalidArgument`] for an uncertainty that is not positive and
/// finite.
///
/// ```
/// use developable::{RationalSurface, StepOptions, read_step, write_step};
/// use glam::DVec4;
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
/// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
/// let text = write_step(&[s.clone(), s.clone()], &StepOptions::default()).unwrap();
/// assert_eq!(text.matches("RATIONAL_B_SPLINE_SURFACE(").count(), 2);
/// assert_eq!(text.matches("ADVANCED_FACE(").count(), 2);
/// assert!(text.contains("SI_UNIT(.MILLI.,.METRE.)"));
/// // The reader gives back the weights and poles exactly.
/// let back = read_step(&text).unwrap();
/// assert_eq!(back.len(), 2);
/// assert_eq!(back[0].weights(), s.weights());
/// assert_eq!(back[0].cartesian_rows(), s.cartesian_rows());
/// ```
pub fn write_step(surfaces: &[RationalSurface], options: &StepOptions) -> Result<String, Error> {
    if surfaces.is_empty() {
        return Err(Error::Export(ExportDefect::NoSurfaces));
    }
    let mut nets = Vec::with_capacity(surfaces.len());
    for (k, s) in surfaces.iter().enumerate() {
        let e = exchange_net(s)?;
        let points = cartesian_net(&e, k)?;
        nets.push((e, points));
    }
    let uncertainty = match options.uncertainty {
        Some(u) if u > 0.0 && u.is_finite() => u,
        Some(u) => {
            return Err(Error::InvalidArgument {
                what: Argument::Tolerance,
                value: u,
            });
        }
        None => {
            let (lo, hi) = nets
                .iter()
                .flat_map(|(_, p)| p.iter().flatten())
                .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(*p), hi.max(*p))
                });
            let diagonal = (hi - lo).length();
            if diagonal > 0.0 && diagonal.is_finite() {
                1e-9 * diagonal
            } else {
                1e-9
            }
        }
    };
    let mut out = Out::default();
    let app = out.add(
        "APPLICATION_CONTEXT('core data for automotive mechanical design processes')".to_string(),
    );
    out.add(format!(
        "APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000,#{app})"
    ));
    let product_context = out.add(format!("PRODUCT_CONTEXT('',#{app},'mechanical')"));
    let definition_context = out.add(format!(
        "PRODUCT_DEFINITION_CONTEXT('part definition',#{app},'design')"
    ));
    let name = string(&options.product);
    let product = out.add(format!("PRODUCT({name},{name},'',(#{product_context}))"));
    out.add(format!(
        "PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(#{product}))"
    ));
    let formation = out.add(format!("PRODUCT_DEFINITION_FORMATION('','',#{product})"));
    let definition = out.add(format!(
        "PRODUCT_DEFINITION('design','',#{formation},#{definition_context})"
    ));
    let shape = out.add(format!("PRODUCT_DEFINITION_SHAPE('','',#{definition})"));
    let length = out.add("(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.))".to_string());
    let angle = out.add("(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.))".to_string());
    let solid = out.add("(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT())".to_string());
    let measure = out.add(format!(
        "UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE({}),#{length},'distance_accuracy_value','confusion accuracy')",
        real(uncertainty)
    ));
    let context = out.add(format!(
        "(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#{measure}))\
         GLOBAL_UNIT_ASSIGNED_CONTEXT((#{length},#{angle},#{solid}))REPRESENTATION_CONTEXT('',''))"
    ));
    let origin = out.add("CARTESIAN_POINT('',(0.,0.,0.))".to_string());
    let z = out.add("DIRECTION('',(0.,0.,1.))".to_string());
    let x = out.add("DIRECTION('',(1.,0.,0.))".to_string());
    let placement = out.add(format!("AXIS2_PLACEMENT_3D('',#{origin},#{z},#{x})"));
    let mut faces = Vec::with_capacity(nets.len());
    for (s, points) in &nets {
        faces.push(face(&mut out, s, points));
    }
    let shell = out.add(format!("OPEN_SHELL('',({}))", refs(&faces)));
    let model = out.add(format!("SHELL_BASED_SURFACE_MODEL('',(#{shell}))"));
    let representation = out.add(format!(
        "MANIFOLD_SURFACE_SHAPE_REPRESENTATION({name},(#{placement},#{model}),#{context})"
    ));
    out.add(format!(
        "SHAPE_DEFINITION_REPRESENTATION(#{shape},#{representation})"
    ));
    let mut text = String::with_capacity(out.text.len() + 512);
    text.push_str("ISO-10303-21;\nHEADER;\n");
    text.push_str("FILE_DESCRIPTION(('developable rational B-spline surfaces'),'2;1');\n");
    let _ = writeln!(
        text,
        "FILE_NAME({},{},(''),(''),'developable {}','developable','');",
        string(&options.file_name),
        string(&options.time_stamp),
        env!("CARGO_PKG_VERSION")
    );
    text.push_str(
        "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n",
    );
    text.push_str(&out.text);
    text.push_str("ENDSEC;\nEND-ISO-10303-21;\n");
    Ok(text)
}

/// The Cartesian poles `[i][j]` of a net, or the error naming the pole at
/// infinity.
pub(super) fn cartesian_net(s: &RationalSurface, surface: usize) -> Result<Vec<Vec<DVec3>>, Error> {
    s.cartesian_rows()
        .into_iter()
        .enumerate()
        .map(|(i, row)| {
            row.into_iter()
                .enumerate()
                .map(|(j, p)| {
                    p.ok_or(Error::Export(ExportDefect::ControlPointAtInfinity {
                        surface,
                        i,
                        j,
                    }))
                })
                .collect()
        })
        .collect()
}

/// The entity instances written so far, numbered from 1.
#[derive(Default)]
struct Out {
    text: String,
    count: usize,
}

impl Out {
    /// Appends `#id=record;` and returns the id.
    fn add(&mut self, record: String) -> usize {
        self.count += 1;
        let _ = writeln!(self.text, "#{}={record};", self.count);
        self.count
    }
}

/// `#a,#b,…`.
fn refs(ids: &[usize]) -> String {
    ids.iter()
        .map(|id| format!("#{id}"))
        .collect::<Vec<_>>()
        .join(",")
}

/// A STEP string literal: quotes doubled, backslashes doubled, characters
/// outside printable ASCII as `\X2\hhhh\X0\` (UTF-16).
fn string(s: &str) -> String {
    let mut out = String::from("'");
    for c in s.chars() {
        match c {
            '\'' => out.push_str("''"),
            '\\' => out.push_str("\\\\"),
            ' '..='~' => out.push(c),
            _ => {
                out.push_str("\\X2\\");
                let mut units = [0u16; 2];
                for unit in c.encode_utf16(&mut units) {
                    let _ = write!(out, "{unit:04X}");
                }
                out.push_str("\\X0\\");
            }
        }
    }
    out.push('\'');
    out
}

/// `(m₀,m₁,…)` and `(k₀,k₁,…)`: multiplicities and distinct knots.
fn knot_lists(knots: &KnotVector) -> (String, String) {
    let distinct = knots.distinct();
    let mults = distinct
        .iter()
        .map(|(_, m)| m.to_string())
        .collect::<Vec<_>>()
        .join(",");
    let values = distinct
        .iter()
        .map(|(v, _)| real(*v))
        .collect::<Vec<_>>()
        .join(",");
    (format!("({mults})"), format!("({values})"))
}

/// The rational B-spline curve on the poles `ids` with `weights`.
fn curve(out: &mut Out, knots: &KnotVector, ids: &[usize], weights: &[f64]) -> usize {
    let (mults, values) = knot_lists(knots);
    let w = weights
        .iter()
        .map(|w| real(*w))
        .collect::<Vec<_>>()
        .join(",");
    out.add(format!(
        "(BOUNDED_CURVE()B_SPLINE_CURVE({},({}),.UNSPECIFIED.,.F.,.F.)\
         B_SPLINE_CURVE_WITH_KNOTS({mults},{values},.UNSPECIFIED.)CURVE()\
         GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_CURVE(({w}))REPRESENTATION_ITEM(''))",
        knots.degree(),
        refs(ids)
    ))
}

/// The `ADVANCED_FACE` of one surface (in exchange form) with its poles.
fn face(out: &mut Out, s: &RationalSurface, points: &[Vec<DVec3>]) -> usize {
    let (nt, nu) = s.control_counts();
    let weights = s.weights();
    let ids: Vec<Vec<usize>> = points
        .iter()
        .map(|row| {
            row.iter()
                .map(|p| {
                    out.add(format!(
                        "CARTESIAN_POINT('',({},{},{}))",
                        real(p.x),
                        real(p.y),
                        real(p.z)
                    ))
                })
                .collect()
        })
        .collect();
    let (p, q) = s.degrees();
    let (mults_t, knots_t) = knot_lists(s.knots_t());
    let (mults_u, knots_u) = knot_lists(s.knots_u());
    let net = ids
        .iter()
        .map(|row| format!("({})", refs(row)))
        .collect::<Vec<_>>()
        .join(",");
    let w = weights
        .iter()
        .map(|row| {
            format!(
                "({})",
                row.iter().map(|w| real(*w)).collect::<Vec<_>>().join(",")
            )
        })
        .collect::<Vec<_>>()
        .join(",");
    let surface = out.add(format!(
        "(BOUNDED_SURFACE()B_SPLINE_SURFACE({p},{q},({net}),.UNSPECIFIED.,.F.,.F.,.F.)\
         B_SPLINE_SURFACE_WITH_KNOTS({mults_t},{mults_u},{knots_t},{knots_u},.UNSPECIFIED.)\
         GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_SURFACE(({w}))REPRESENTATION_ITEM('')SURFACE())"
    ));
    // Corner vertices, shared where two corners coincide.
    let mut vertices: Vec<(DVec3, usize)> = Vec::new();
    let mut vertex = |out: &mut Out, i: usize, j: usize| -> usize {
        let p = points[i][j];
        if let Some(&(_, id)) = vertices.iter().find(|(q, _)| *q == p) {
            return id;
        }
        let id = out.add(format!("VERTEX_POINT('',#{})", ids[i][j]));
        vertices.push((p, id));
        id
    };
    // The four boundaries counter-clockwise in (t, u): (poles, weights, knots, forward).
    let column = |j: usize| -> (Vec<usize>, Vec<f64>, Vec<DVec3>) {
        (
            (0..nt).map(|i| ids[i][j]).collect(),
            (0..nt).map(|i| weights[i][j]).collect(),
            (0..nt).map(|i| points[i][j]).collect(),
        )
    };
    let row = |i: usize| -> (Vec<usize>, Vec<f64>, Vec<DVec3>) {
        (ids[i].clone(), weights[i].clone(), points[i].clone())
    };
    let boundaries = [
        (column(0), s.knots_t(), (0, 0), (nt - 1, 0), true),
        (
            row(nt - 1),
            s.knots_u(),
            (nt - 1, 0),
            (nt - 1, nu - 1),
            true,
        ),
        (
            column(nu - 1),
            s.knots_t(),
            (0, nu - 1),
            (nt - 1, nu - 1),
            false,
        ),
        (row(0), s.knots_u(), (0, 0), (0, nu - 1), false),
    ];
    let mut edges = Vec::with_capacity(4);
    for ((pole_ids, w, pts), knots, start, end, forward) in boundaries {
        if pts.iter().all(|p| *p == pts[0]) {
            continue; // collapsed to a point
        }
        let c = curve(out, knots, &pole_ids, &w);
        let (a, b) = (vertex(out, start.0, start.1), vertex(out, end.0, end.1));
        let edge = out.add(format!("EDGE_CURVE('',#{a},#{b},#{c},.T.)"));
        let sense = if forward { ".T." } else { ".F." };
        edges.push(out.add(format!("ORIENTED_EDGE('',*,*,#{edge},{sense})")));
    }
    let the_loop = out.add(format!("EDGE_LOOP('',({}))", refs(&edges)));
    let bound = out.add(format!("FACE_OUTER_BOUND('',#{the_loop},.T.)"));
    out.add(format!("ADVANCED_FACE('',(#{bound}),#{surface},.T.)"))
}

// ---------------------------------------------------------------------------
// Reader
// ---------------------------------------------------------------------------

/// A parameter of a STEP instance.
#[derive(Clone, Debug, PartialEq)]
enum Value {
    Ref(usize),
    Number(f64),
    Integer(i64),
    Text(String),
    Enumeration(String),
    List(Vec<Value>),
    Typed(String, Vec<Value>),
    Unset,
    Derived,
}

/// The partial entities of an instance: (name, parameters).
type Parts = Vec<(String, Vec<Value>)>;

/// Reads the rational (and polynomial) B-spline surfaces of a STEP file
/// in the subset [`write_step`] writes: every instance with a
/// `B_SPLINE_SURFACE_WITH_KNOTS` part (complex with
/// `RATIONAL_B_SPLINE_SURFACE`, or the simple polynomial entity), in the
/// order of their instance ids, each rebuilt by
/// [`RationalSurface::from_weighted`] from its poles pᵢⱼ, weights wᵢⱼ and
/// knots:
///
/// ```text
/// Pᵢⱼ = (wᵢⱼ·pᵢⱼ, wᵢⱼ),   knots = (k₀ repeated m₀ times, k₁ repeated m₁ times, …)
/// ```
///
/// The reals are parsed by Rust's correctly rounded parser, so the
/// shortest round-trip decimals of [`write_step`] give back the exact
/// figures. Topology, units and products are not interpreted.
///
/// Errors: [`ExportDefect::StepSyntax`] (with the line) for text that is
/// not ISO 10303-21 or has no DATA section; [`ExportDefect::StepInstance`]
/// for a surface whose attributes or referenced points are missing or of
/// the wrong form; the errors of [`KnotVector::new`] and
/// [`RationalSurface::from_weighted`] for inconsistent figures.
///
/// ```
/// use developable::{ExportDefect, Error, RationalSurface, StepOptions, read_step, write_step};
/// use glam::DVec3;
/// let points = vec![vec![DVec3::ZERO, DVec3::Y], vec![DVec3::X, DVec3::new(1.0, 1.0, 0.1)]];
/// let s = RationalSurface::from_weighted_bezier(&points, &[vec![1.0, 0.3], vec![2.0, 1.0 / 3.0]]).unwrap();
/// let back = read_step(&write_step(&[s.clone()], &StepOptions::default()).unwrap()).unwrap();
/// assert_eq!(back, vec![s]); // bit for bit
/// assert_eq!(read_step("ISO-10303-21;\nDATA;\n#1=FOO(;\n"),
///     Err(Error::Export(ExportDefect::StepSyntax { line: 3 })));
/// ```
pub fn read_step(text: &str) -> Result<Vec<RationalSurface>, Error> {
    let records = parse(text)?;
    let mut surfaces = Vec::new();
    for (&id, parts) in &records {
        if parts
            .iter()
            .any(|(name, _)| name == "B_SPLINE_SURFACE_WITH_KNOTS")
        {
            surfaces.push(surface_of(id, parts, &records)?);
        }
    }
    Ok(surfaces)
}

/// The surface of instance `id`.
fn surface_of(
    id: usize,
    parts: &Parts,
    records: &BTreeMap<usize, Parts>,
) -> Result<RationalSurface, Error> {
    let bad = || Error::Export(ExportDefect::StepInstance { id });
    let part = |name: &str| {
        parts
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    };
    // (degrees, net, knots) as parameter slices: complex or simple form.
    let (shape, knots, weights): (&[Value], &[Value], Option<&Value>) = if parts.len() == 1 {
        let v = part("B_SPLINE_SURFACE_WITH_KNOTS").ok_or_else(bad)?;
        if v.len() < 12 {
            return Err(bad());
        }
        (&v[1..], &v[8..], None)
    } else {
        let shape = part("B_SPLINE_SURFACE").ok_or_else(bad)?;
        let knots = part("B_SPLINE_SURFACE_WITH_KNOTS").ok_or_else(bad)?;
        let weights = part("RATIONAL_B_SPLINE_SURFACE").and_then(|v| v.first());
        (shape, knots, weights)
    };
    if shape.len() < 3 || knots.len() < 4 {
        return Err(bad());
    }
    let p = integer(&shape[0]).ok_or_else(bad)?;
    let q = integer(&shape[1]).ok_or_else(bad)?;
    let net = list(&shape[2]).ok_or_else(bad)?;
    let mut points = Vec::with_capacity(net.len());
    for row in net {
        let row = list(row).ok_or_else(bad)?;
        let mut out = Vec::with_capacity(row.len());
        for v in row {
            let Value::Ref(r) = v else { return Err(bad()) };
            out.push(point(*r, records)?);
        }
        points.push(out);
    }
    let weights: Vec<Vec<f64>> = match weights {
        Some(w) => list(w)
            .ok_or_else(bad)?
            .iter()
            .map(|row| list(row).and_then(|r| r.iter().map(number).collect::<Option<Vec<f64>>>()))
            .collect::<Option<_>>()
            .ok_or_else(bad)?,
        None => points.iter().map(|row| vec![1.0; row.len()]).collect(),
    };
    let kt = knot_vector(p, &knots[0], &knots[2]).ok_or_else(bad)??;
    let ku = knot_vector(q, &knots[1], &knots[3]).ok_or_else(bad)??;
    RationalSurface::from_weighted(kt, ku, &points, &weights)
}

/// The knot vector of degree `degree` from multiplicities and knots.
fn knot_vector(degree: usize, mults: &Value, knots: &Value) -> Option<Result<KnotVector, Error>> {
    let mults = list(mults)?;
    let knots = list(knots)?;
    if mults.len() != knots.len() {
        return None;
    }
    let mut all = Vec::new();
    for (m, k) in mults.iter().zip(knots) {
        let (m, k) = (integer(m)?, number(k)?);
        if m > 64 {
            return None;
        }
        all.extend(std::iter::repeat_n(k, m));
    }
    Some(KnotVector::new(degree, all))
}

/// The coordinates of `CARTESIAN_POINT` instance `id`.
fn point(id: usize, records: &BTreeMap<usize, Parts>) -> Result<DVec3, Error> {
    let bad = || Error::Export(ExportDefect::StepInstance { id });
    let parts = records.get(&id).ok_or_else(bad)?;
    let [(name, v)] = parts.as_slice() else {
        return Err(bad());
    };
    if name != "CARTESIAN_POINT" || v.len() != 2 {
        return Err(bad());
    }
    let c = list(&v[1]).ok_or_else(bad)?;
    let c: Vec<f64> = c
        .iter()
        .map(number)
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    match c.as_slice() {
        [x, y, z] => Ok(DVec3::new(*x, *y, *z)),
        _ => Err(bad()),
    }
}

fn list(v: &Value) -> Option<&[Value]> {
    match v {
        Value::List(l) => Some(l),
        _ => None,
    }
}

fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Number(x) => Some(*x),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn integer(v: &Value) -> Option<usize> {
    match v {
        Value::Integer(i) => usize::try_from(*i).ok(),
        _ => None,
    }
}

/// The instances of the DATA section by id.
fn parse(text: &str) -> Result<BTreeMap<usize, Parts>, Error> {
    let mut p = Parser {
        text: text.as_bytes(),
        at: 0,
        line: 1,
    };
    // Skip to the DATA section.
    loop {
        p.skip_space();
        if p.at >= p.text.len() {
            return Err(p.error());
        }
        if p.text[p.at..].starts_with(b"DATA;") {
            p.at += 5;
            break;
        }
        p.skip_statement()?;
    }
    let mut records = BTreeMap::new();
    let mut seen = HashMap::new();
    loop {
        p.skip_space();
        if p.text[p.at..].starts_with(b"ENDSEC;") {
            break;
        }
        if p.at >= p.text.len() || p.text[p.at] != b'#' {
            return Err(p.error());
        }
        let line = p.line;
        p.at += 1;
        let id = p.digits().ok_or_else(|| p.error())?;
        p.skip_space();
        p.expect(b'=')?;
        p.skip_space();
        let parts = if p.peek() == Some(b'(') {
            p.at += 1;
            let mut parts = Vec::new();
            loop {
                p.skip_space();
                if p.peek() == Some(b')') {
                    p.at += 1;
                    break;
                }
                parts.push(p.entity()?);
            }
            parts
        } else {
            vec![p.entity()?]
        };
        p.skip_space();
        p.expect(b';')?;
        if seen.insert(id, line).is_some() {
            return Err(Error::Export(ExportDefect::StepSyntax { line }));
        }
        records.insert(id, parts);
    }
    Ok(records)
}

/// A cursor over the file's bytes, counting lines.
struct Parser<'a> {
    text: &'a [u8],
    at: usize,
    line: usize,
}

impl Parser<'_> {
    fn error(&self) -> Error {
        Error::Export(ExportDefect::StepSyntax { line: self.line })
    }

    fn peek(&self) -> Option<u8> {
        self.text.get(self.at).copied()
    }

    fn bump(&mut self) -> Option<u8> {
        let c = self.peek()?;
        self.at += 1;
        if c == b'\n' {
            self.line += 1;
        }
        Some(c)
    }

    fn expect(&mut self, c: u8) -> Result<(), Error> {
        if self.peek() == Some(c) {
            self.bump();
            Ok(())
        } else {
            Err(self.error())
        }
    }

    /// Skips white space and comments.
    fn skip_space(&mut self) {
        loop {
            match self.peek() {
                Some(c) if c.is_ascii_whitespace() => {
                    self.bump();
                }
                Some(b'/') if self.text.get(self.at + 1) == Some(&b'*') => {
                    self.at += 2;
                    while self.peek().is_some() && !self.text[self.at..].starts_with(b"*/") {
                        self.bump();
                    }
                    self.at = (self.at + 2).min(self.text.len());
                }
                _ => return,
            }
        }
    }

    /// Skips a header statement up to its `;` (outside strings).
    fn skip_statement(&mut self) -> Result<(), Error> {
        while let Some(c) = self.bump() {
            match c {
                b';' => return Ok(()),
                b'\'' => self.string_tail()?,
                _ => {}
            }
        }
        Err(self.error())
    }

    fn digits(&mut self) -> Option<usize> {
        let start = self.at;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.at += 1;
        }
        std::str::from_utf8(&self.text[start..self.at])
            .ok()?
            .parse()
            .ok()
    }

    fn keyword(&mut self) -> Result<String, Error> {
        let start = self.at;
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_' || c == b'-')
        {
            self.at += 1;
        }
        if start == self.at {
            return Err(self.error());
        }
        Ok(String::from_utf8_lossy(&self.text[start..self.at]).to_ascii_uppercase())
    }

    /// `NAME(params)`.
    fn entity(&mut self) -> Result<(String, Vec<Value>), Error> {
        let name = self.keyword()?;
        self.skip_space();
        let Value::List(params) = self.list()? else {
            return Err(self.error());
        };
        Ok((name, params))
    }

    /// `(v, v, …)`.
    fn list(&mut self) -> Result<Value, Error> {
        self.expect(b'(')?;
        let mut out = Vec::new();
        self.skip_space();
        if self.peek() == Some(b')') {
            self.bump();
            return Ok(Value::List(out));
        }
        loop {
            self.skip_space();
            out.push(self.value()?);
            self.skip_space();
            match self.bump() {
                Some(b',') => {}
                Some(b')') => return Ok(Value::List(out)),
                _ => return Err(self.error()),
            }
        }
    }

    /// Reads the rest of a string after its opening quote.
    fn string_tail(&mut self) -> Result<(), Error> {
        loop {
            match self.bump() {
                Some(b'\'') if self.peek() == Some(b'\'') => {
                    self.bump();
                }
                Some(b'\'') => return Ok(()),
                Some(_) => {}
                None => return Err(self.error()),
            }
        }
    }

    fn value(&mut self) -> Result<Value, Error> {
        match self.peek() {
            Some(b'(') => self.list(),
            Some(b'#') => {
                self.bump();
                self.digits().map(Value::Ref).ok_or_else(|| self.error())
            }
            Some(b'$') => {
                self.bump();
                Ok(Value::Unset)
            }
            Some(b'*') => {
                self.bump();
                Ok(Value::Derived)
            }
            Some(b'\'') => {
                self.bump();
                let start = self.at;
                self.string_tail()?;
                let raw =
                    String::from_utf8_lossy(&self.text[start..self.at - 1]).replace("''", "'");
                Ok(Value::Text(raw))
            }
            Some(b'.') => {
                self.bump();
                let name = self.keyword()?;
                self.expect(b'.')?;
                Ok(Value::Enumeration(name))
            }
            Some(c) if c == b'-' || c == b'+' || c.is_ascii_digit() => {
                let start = self.at;
                while self.peek().is_some_and(|c| {
                    c.is_ascii_digit() || matches!(c, b'-' | b'+' | b'.' | b'E' | b'e')
                }) {
                    self.at += 1;
                }
                let s =
                    std::str::from_utf8(&self.text[start..self.at]).map_err(|_| self.error())?;
                if s.contains('.') {
                    // "1." and "1.E-7" are STEP reals; Rust's parser wants no bare point before E.
                    let s = s.replacen(".E", ".0E", 1).replacen(".e", ".0e", 1);
                    let x: f64 = s.parse().map_err(|_| self.error())?;
                    if x.is_finite() {
                        Ok(Value::Number(x))
                    } else {
                        Err(self.error())
                    }
                } else {
                    s.parse().map(Value::Integer).map_err(|_| self.error())
                }
            }
            Some(c) if c.is_ascii_alphabetic() => {
                let name = self.keyword()?;
                self.skip_space();
                let Value::List(v) = self.list()? else {
                    return Err(self.error());
                };
                Ok(Value::Typed(name, v))
            }
            _ => Err(self.error()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;

    use crate::fixtures::quarter_cylinder as cylinder;

    #[test]
    fn records_are_well_formed() {
        let text = write_step(&[cylinder()], &StepOptions::default()).unwrap();
        assert!(text.starts_with("ISO-10303-21;\nHEADER;\n"));
        assert!(text.ends_with("ENDSEC;\nEND-ISO-10303-21;\n"));
        let data = text.split("DATA;\n").nth(1).unwrap();
        let mut expected = 1;
        for line in data.lines().take_while(|l| *l != "ENDSEC;") {
            assert!(
                line.starts_with(&format!("#{expected}=")) && line.ends_with(';'),
                "{line}"
            );
            assert_eq!(
                line.matches('(').count(),
                line.matches(')').count(),
                "{line}"
            );
            expected += 1;
        }
        // Four edges, four vertices, one face; every reference defined.
        assert_eq!(text.matches("EDGE_CURVE(").count(), 4);
        assert_eq!(text.matches("VERTEX_POINT(").count(), 4);
        for r in data.split('#').skip(1) {
            let id: usize = r
                .chars()
                .take_while(char::is_ascii_digit)
                .collect::<String>()
                .parse()
                .unwrap();
            assert!(id < expected, "#{id} undefined");
        }
        assert!(
            text.contains("B_SPLINE_SURFACE_WITH_KNOTS((3,3),(2,2),(0.,1.),(0.,1.),.UNSPECIFIED.)")
        );
        assert!(text.contains(
            "RATIONAL_B_SPLINE_SURFACE(((1.,1.),(0.7071067811865476,0.7071067811865476),(1.,1.)))"
        ));
    }

    #[test]
    fn round_trip_is_bit_exact() {
        let kt = KnotVector::new(
            3,
            vec![0., 0., 0., 0., 0.3, 0.3, 1.0 / 7.0 + 0.5, 1., 1., 1., 1.],
        )
        .unwrap();
        let n = kt.control_count();
        let rows: Vec<Vec<DVec4>> = (0..n)
            .map(|i| {
                let x = i as f64 / 3.0;
                let w = 0.7 + 0.1 * (i as f64).sin();
                vec![
                    DVec4::new(w * x, 0.1 * w, w * x * x, w),
                    DVec4::new(w * x, 1.3 * w, -w / 7.0, w),
                ]
            })
            .collect();
        let s = RationalSurface::new(kt, KnotVector::bezier(1).unwrap(), rows).unwrap();
        let text = write_step(&[s.clone(), cylinder()], &StepOptions::default()).unwrap();
        let back = read_step(&text).unwrap();
        let cartesian = |s: &RationalSurface| {
            let pts: Vec<Vec<DVec3>> = s
                .cartesian_rows()
                .into_iter()
                .map(|r| r.into_iter().map(Option::unwrap).collect())
                .collect();
            RationalSurface::from_weighted(
                s.knots_t().clone(),
                s.knots_u().clone(),
                &pts,
                &s.weights(),
            )
            .unwrap()
        };
        assert_eq!(back, vec![cartesian(&s), cartesian(&cylinder())]);
    }

    #[test]
    fn collapsed_edge_is_left_out_and_strings_escaped() {
        let c = cylinder();
        let rows: Vec<Vec<DVec4>> = c
            .rows()
            .into_iter()
            .map(|r| vec![DVec4::new(0.0, 0.0, 5.0, 1.0) * r[0].w, r[1]])
            .collect();
        let apex = RationalSurface::from_bezier_net(rows).unwrap();
        let options = StepOptions {
            product: "it's ø".to_string(),
            ..StepOptions::default()
        };
        let text = write_step(&[apex], &options).unwrap();
        assert_eq!(text.matches("EDGE_CURVE(").count(), 3);
        assert_eq!(text.matches("VERTEX_POINT(").count(), 3);
        assert!(text.contains("PRODUCT('it''s \\X2\\00F8\\X0\\'"));
        assert_eq!(read_step(&text).unwrap().len(), 1);
    }

    #[test]
    fn errors() {
        assert_eq!(
            write_step(&[], &StepOptions::default()),
            Err(Error::Export(ExportDefect::NoSurfaces))
        );
        let options = StepOptions {
            uncertainty: Some(-1.0),
            ..StepOptions::default()
        };
        assert!(matches!(
            write_step(&[cylinder()], &options),
            Err(Error::InvalidArgument { .. })
        ));
        assert_eq!(
            read_step("no data"),
            Err(Error::Export(ExportDefect::StepSyntax { line: 1 }))
        );
        let text = write_step(&[cylinder()], &StepOptions::default()).unwrap();
        // A surface whose pole is not a point.
        let broken = text.replace("CARTESIAN_POINT('',(2.,0.,0.))", "DIRECTION('',(2.,0.,0.))");
        assert!(matches!(
            read_step(&broken),
            Err(Error::Export(ExportDefect::StepInstance { .. }))
        ));
        // A truncated file.
        let cut = &text[..text.len() / 2];
        assert!(matches!(
            read_step(cut),
            Err(Error::Export(ExportDefect::StepSyntax { .. }))
        ));
        // Knots that do not match the poles.
        let wrong = text.replace(
            "B_SPLINE_SURFACE_WITH_KNOTS((3,3)",
            "B_SPLINE_SURFACE_WITH_KNOTS((4,3)",
        );
        assert!(read_step(&wrong).is_err());
    }
}
