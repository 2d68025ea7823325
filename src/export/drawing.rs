//! Flat drawings (polylines by layer, text labels) as DXF R12 and SVG.

use std::fmt::Write as _;

use glam::DVec2;

use super::number::real;
use crate::Error;
use crate::error::{ExportDefect, Index};

/// The layer of a drawing element: what a cutter or a person does with it.
///
/// ```
/// use developable::Layer;
/// assert_eq!(Layer::ALL.map(Layer::name), ["CUT", "BEND", "RULING", "LABEL"]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Layer {
    /// Outlines to cut along.
    Cut,
    /// Lines to bend or fold along.
    Bend,
    /// Rulings (the generators, straight on the flat part too): for
    /// information.
    Ruling,
    /// Text labels.
    Label,
}

impl Layer {
    /// The four layers in file order.
    pub const ALL: [Layer; 4] = [Layer::Cut, Layer::Bend, Layer::Ruling, Layer::Label];

    /// The layer's name in the files: CUT, BEND, RULING, LABEL.
    ///
    /// ```
    /// use developable::Layer;
    /// assert_eq!(Layer::Bend.name(), "BEND");
    /// ```
    #[inline]
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Layer::Cut => "CUT",
            Layer::Bend => "BEND",
            Layer::Ruling => "RULING",
            Layer::Label => "LABEL",
        }
    }

    /// The `AutoCAD` colour index of the DXF layer.
    fn dxf_color(self) -> u8 {
        match self {
            Layer::Cut => 7,
            Layer::Bend => 1,
            Layer::Ruling => 8,
            Layer::Label => 5,
        }
    }

    /// The SVG stroke (or text fill) colour and stroke width in mm.
    fn svg_style(self) -> (&'static str, f64) {
        match self {
            Layer::Cut => ("#000000", 0.25),
            Layer::Bend => ("#d00000", 0.25),
            Layer::Ruling => ("#909090", 0.1),
            Layer::Label => ("#0000c0", 0.1),
        }
    }
}

/// A polyline of a drawing: points in order, open or closed (the last
/// point joined to the first; it is not repeated).
///
/// ```
/// use developable::{Drawing, Layer};
/// use glam::DVec2;
/// let mut d = Drawing::new();
/// d.add_outline(Layer::Cut, vec![DVec2::ZERO, DVec2::new(3.0, 0.0), DVec2::new(3.0, 2.0), DVec2::new(0.0, 2.0)]).unwrap();
/// let p = &d.polylines()[0];
/// assert!(p.is_closed());
/// assert_eq!((p.area(), p.length()), (6.0, 10.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    layer: Layer,
    points: Vec<DVec2>,
    closed: bool,
}

impl Polyline {
    /// The layer.
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_line(Layer::Bend, DVec2::ZERO, DVec2::X).unwrap();
    /// assert_eq!(d.polylines()[0].layer(), Layer::Bend);
    /// ```
    #[inline]
    #[must_use]
    pub fn layer(&self) -> Layer {
        self.layer
    }

    /// The points (a closed polyline does not repeat its first point).
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_line(Layer::Ruling, DVec2::ZERO, DVec2::Y).unwrap();
    /// assert_eq!(d.polylines()[0].points(), &[DVec2::ZERO, DVec2::Y]);
    /// ```
    #[inline]
    #[must_use]
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// Whether the last point joins the first.
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_polyline(Layer::Cut, vec![DVec2::ZERO, DVec2::X, DVec2::Y], false).unwrap();
    /// assert!(!d.polylines()[0].is_closed());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The length: the sum of the segment lengths, with the closing segment
    /// of a closed polyline,
    ///
    /// ```text
    /// L = Σₖ ‖pₖ₊₁ − pₖ‖
    /// ```
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_outline(Layer::Cut, vec![DVec2::ZERO, DVec2::new(3.0, 0.0), DVec2::new(0.0, 4.0)]).unwrap();
    /// assert_eq!(d.polylines()[0].length(), 12.0); // the 3-4-5 triangle
    /// ```
    #[must_use]
    pub fn length(&self) -> f64 {
        let open: f64 = self.points.windows(2).map(|w| (w[1] - w[0]).length()).sum();
        match (self.closed, self.points.first(), self.points.last()) {
            (true, Some(a), Some(b)) => open + (*a - *b).length(),
            _ => open,
        }
    }

    /// The signed area of a closed polyline by the shoelace formula
    /// (positive counter-clockwise); zero for an open one,
    ///
    /// ```text
    /// A = ½ Σₖ (xₖ·yₖ₊₁ − xₖ₊₁·yₖ)   (indices mod n)
    /// ```
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_outline(Layer::Cut, vec![DVec2::ZERO, DVec2::new(0.0, 2.0), DVec2::new(2.0, 0.0)]).unwrap();
    /// assert_eq!(d.polylines()[0].area(), -2.0); // clockwise
    /// ```
    #[must_use]
    pub fn area(&self) -> f64 {
        if !self.closed {
            return 0.0;
        }
        let n = self.points.len();
        let twice: f64 = (0..n)
            .map(|k| {
                let (a, b) = (self.points[k], self.points[(k + 1) % n]);
                a.x * b.y - b.x * a.y
            })
            .sum();
        0.5 * twice
    }
}

/// A text label of a drawing: its insertion point (the left end of the
/// base line), text height and string, on the LABEL layer.
///
/// ```
/// use developable::Drawing;
/// use glam::DVec2;
/// let mut d = Drawing::new();
/// d.add_label(DVec2::new(1.0, 2.0), 3.5, "patch 1").unwrap();
/// let l = &d.labels()[0];
/// assert_eq!((l.position(), l.height(), l.text()), (DVec2::new(1.0, 2.0), 3.5, "patch 1"));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    position: DVec2,
    height: f64,
    text: String,
}

impl Label {
    /// The insertion point.
    ///
    /// ```
    /// use developable::Drawing;
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_label(DVec2::Y, 2.0, "A").unwrap();
    /// assert_eq!(d.labels()[0].position(), DVec2::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn position(&self) -> DVec2 {
        self.position
    }

    /// The text height (in the drawing's units, mm).
    ///
    /// ```
    /// use developable::Drawing;
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_label(DVec2::ZERO, 2.5, "A").unwrap();
    /// assert_eq!(d.labels()[0].height(), 2.5);
    /// ```
    #[inline]
    #[must_use]
    pub fn height(&self) -> f64 {
        self.height
    }

    /// The string.
    ///
    /// ```
    /// use developable::Drawing;
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_label(DVec2::ZERO, 2.5, "fold here").unwrap();
    /// assert_eq!(d.labels()[0].text(), "fold here");
    /// ```
    #[inline]
    #[must_use]
    pub fn text(&self) -> &str {
        &self.text
    }
}

/// A flat drawing: 2D polylines on the layers CUT, BEND, RULING, LABEL and
/// text labels, in the model's units written as millimetres, for
/// [`write_dxf`] and [`write_svg`]. Built with the `add_*` methods, which
/// check their input and chain.
///
/// ```text
/// Drawing = { (layer, p₀ … pₙ₋₁, closed) } ∪ { (position, height, text) }
/// ```
///
/// ```
/// use developable::{Drawing, Layer};
/// use glam::DVec2;
/// let mut d = Drawing::new();
/// d.add_outline(Layer::Cut, vec![DVec2::ZERO, DVec2::new(40.0, 0.0), DVec2::new(40.0, 20.0), DVec2::new(0.0, 20.0)])
///     .unwrap()
///     .add_line(Layer::Bend, DVec2::new(20.0, 0.0), DVec2::new(20.0, 20.0))
///     .unwrap()
///     .add_label(DVec2::new(2.0, 2.0), 3.0, "part 1")
///     .unwrap();
/// assert_eq!(d.polylines().len(), 2);
/// assert_eq!(d.bounds(), Some((DVec2::ZERO, DVec2::new(40.0, 20.0))));
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawing {
    polylines: Vec<Polyline>,
    labels: Vec<Label>,
}

impl Drawing {
    /// An empty drawing.
    ///
    /// ```
    /// use developable::Drawing;
    /// let d = Drawing::new();
    /// assert!(d.polylines().is_empty() && d.labels().is_empty() && d.bounds().is_none());
    /// ```
    #[must_use]
    pub fn new() -> Drawing {
        Drawing::default()
    }

    /// Adds a polyline on `layer`. Errors: [`ExportDefect::PolylinePoints`]
    /// for fewer than two points (three when `closed`), [`Error::NonFinite`]
    /// naming the point's index for a NaN or infinite coordinate.
    ///
    /// ```
    /// use developable::{Drawing, Error, ExportDefect, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// assert_eq!(d.add_polyline(Layer::Cut, vec![DVec2::ZERO, DVec2::X], true).unwrap_err(),
    ///     Error::Export(ExportDefect::PolylinePoints { min: 3, found: 2 }));
    /// d.add_polyline(Layer::Ruling, vec![DVec2::ZERO, DVec2::X, DVec2::ONE], false).unwrap();
    /// assert_eq!(d.polylines()[0].length(), 2.0);
    /// ```
    pub fn add_polyline(
        &mut self,
        layer: Layer,
        points: Vec<DVec2>,
        closed: bool,
    ) -> Result<&mut Self, Error> {
        let min = if closed { 3 } else { 2 };
        if points.len() < min {
            return Err(Error::Export(ExportDefect::PolylinePoints {
                min,
                found: points.len(),
            }));
        }
        for (k, p) in points.iter().enumerate() {
            if let Some(&value) = p.to_array().iter().find(|c| !c.is_finite()) {
                return Err(Error::NonFinite {
                    at: Index::Element(k),
                    value,
                });
            }
        }
        self.polylines.push(Polyline {
            layer,
            points,
            closed,
        });
        Ok(self)
    }

    /// Adds a closed polyline (an outline) on `layer`: [`Drawing::add_polyline`]
    /// with `closed`.
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_outline(Layer::Cut, vec![DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap();
    /// assert_eq!(d.polylines()[0].area(), 0.5);
    /// ```
    pub fn add_outline(&mut self, layer: Layer, points: Vec<DVec2>) -> Result<&mut Self, Error> {
        self.add_polyline(layer, points, true)
    }

    /// Adds the segment from `a` to `b` on `layer` (a LINE in DXF).
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_line(Layer::Bend, DVec2::ZERO, DVec2::new(0.0, 5.0)).unwrap();
    /// assert_eq!(d.polylines()[0].length(), 5.0);
    /// ```
    pub fn add_line(&mut self, layer: Layer, a: DVec2, b: DVec2) -> Result<&mut Self, Error> {
        self.add_polyline(layer, vec![a, b], false)
    }

    /// Adds a text label on the LABEL layer. Line breaks and other control
    /// characters are written as spaces. Errors: [`Error::NonFinite`] for
    /// the position, [`ExportDefect::LabelHeight`] for a height that is not
    /// positive and finite.
    ///
    /// ```
    /// use developable::{Drawing, Error, ExportDefect};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// assert_eq!(d.add_label(DVec2::ZERO, 0.0, "x").unwrap_err(),
    ///     Error::Export(ExportDefect::LabelHeight { height: 0.0 }));
    /// assert!(d.labels().is_empty());
    /// ```
    pub fn add_label(
        &mut self,
        position: DVec2,
        height: f64,
        text: impl Into<String>,
    ) -> Result<&mut Self, Error> {
        if let Some(&value) = position.to_array().iter().find(|c| !c.is_finite()) {
            return Err(Error::NonFinite {
                at: Index::Element(0),
                value,
            });
        }
        if !(height > 0.0 && height.is_finite()) {
            return Err(Error::Export(ExportDefect::LabelHeight { height }));
        }
        self.labels.push(Label {
            position,
            height,
            text: text.into(),
        });
        Ok(self)
    }

    /// The polylines in the order added.
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_line(Layer::Cut, DVec2::ZERO, DVec2::X).unwrap().add_line(Layer::Bend, DVec2::ZERO, DVec2::Y).unwrap();
    /// assert_eq!(d.polylines()[1].layer(), Layer::Bend);
    /// ```
    #[inline]
    #[must_use]
    pub fn polylines(&self) -> &[Polyline] {
        &self.polylines
    }

    /// The labels in the order added.
    ///
    /// ```
    /// use developable::Drawing;
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_label(DVec2::ZERO, 1.0, "a").unwrap().add_label(DVec2::X, 1.0, "b").unwrap();
    /// assert_eq!(d.labels()[1].text(), "b");
    /// ```
    #[inline]
    #[must_use]
    pub fn labels(&self) -> &[Label] {
        &self.labels
    }

    /// The bounding box (min, max) of the polylines' points and the labels'
    /// insertion points; `None` for an empty drawing.
    ///
    /// ```
    /// use developable::{Drawing, Layer};
    /// use glam::DVec2;
    /// let mut d = Drawing::new();
    /// d.add_line(Layer::Cut, DVec2::new(-1.0, 2.0), DVec2::new(3.0, -4.0)).unwrap();
    /// assert_eq!(d.bounds(), Some((DVec2::new(-1.0, -4.0), DVec2::new(3.0, 2.0))));
    /// ```
    #[must_use]
    pub fn bounds(&self) -> Option<(DVec2, DVec2)> {
        self.polylines
            .iter()
            .flat_map(|p| p.points.iter().copied())
            .chain(self.labels.iter().map(|l| l.position))
            .fold(None, |acc, p| match acc {
                None => Some((p, p)),
                Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
            })
    }
}

/// A label's text with control characters as spaces.
fn plain(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// Writes the drawing as a DXF R12 (AC1009) file: HEADER (`$ACADVER`
/// AC1009, `$INSBASE`, `$EXTMIN`, `$EXTMAX`), TABLES (LTYPE CONTINUOUS,
/// LAYER 0, CUT, BEND, RULING, LABEL, STYLE STANDARD), ENTITIES and EOF
/// ([notes on exchange files](crate::exchange)). A two-point open polyline
/// is a LINE; every other is a POLYLINE with its VERTEX records and SEQEND,
/// flag 70 = 1 when closed (the first point is not repeated); a label is a
/// TEXT. Coordinates are shortest round-trip decimals, z = 0:
///
/// ```text
///   0 / POLYLINE / 8 / CUT / 66 / 1 / 10 / 0. / 20 / 0. / 30 / 0. / 70 / 1
///   0 / VERTEX / 8 / CUT / 10 / x / 20 / y / 30 / 0.     (per point)
///   0 / SEQEND / 8 / CUT
/// ```
///
/// R12 has no unit variable (`$INSUNITS` and `$MEASUREMENT` came with
/// later versions): the numbers are millimetres by this crate's convention.
///
/// ```
/// use developable::{Drawing, Layer, write_dxf};
/// use glam::DVec2;
/// let mut d = Drawing::new();
/// d.add_outline(Layer::Cut, vec![DVec2::ZERO, DVec2::new(40.0, 0.0), DVec2::new(40.0, 20.0), DVec2::new(0.0, 20.0)]).unwrap()
///     .add_line(Layer::Bend, DVec2::new(20.0, 0.0), DVec2::new(20.0, 20.0)).unwrap();
/// let dxf = write_dxf(&d);
/// assert!(dxf.contains("$ACADVER\n  1\nAC1009\n"));
/// assert_eq!(dxf.matches("\nVERTEX\n").count(), 4);
/// assert_eq!(dxf.matches("\nLINE\n").count(), 1);
/// assert!(dxf.ends_with("  0\nEOF\n"));
/// ```
#[must_use]
pub fn write_dxf(drawing: &Drawing) -> String {
    let mut out = String::new();
    let mut g = |code: u16, value: &str| {
        let _ = writeln!(out, "{code:>3}\n{value}");
    };
    let (lo, hi) = drawing.bounds().unwrap_or((DVec2::ZERO, DVec2::ZERO));
    g(0, "SECTION");
    g(2, "HEADER");
    g(9, "$ACADVER");
    g(1, "AC1009");
    for (name, p) in [("$INSBASE", DVec2::ZERO), ("$EXTMIN", lo), ("$EXTMAX", hi)] {
        g(9, name);
        g(10, &real(p.x));
        g(20, &real(p.y));
        g(30, "0.");
    }
    g(0, "ENDSEC");
    g(0, "SECTION");
    g(2, "TABLES");
    g(0, "TABLE");
    g(2, "LTYPE");
    g(70, "1");
    g(0, "LTYPE");
    g(2, "CONTINUOUS");
    g(70, "0");
    g(3, "Solid line");
    g(72, "65");
    g(73, "0");
    g(40, "0.");
    g(0, "ENDTAB");
    g(0, "TABLE");
    g(2, "LAYER");
    g(70, &(Layer::ALL.len() + 1).to_string());
    let layers =
        std::iter::once(("0", 7)).chain(Layer::ALL.iter().map(|l| (l.name(), l.dxf_color())));
    for (name, color) in layers {
        g(0, "LAYER");
        g(2, name);
        g(70, "0");
        g(62, &color.to_string());
        g(6, "CONTINUOUS");
    }
    g(0, "ENDTAB");
    g(0, "TABLE");
    g(2, "STYLE");
    g(70, "1");
    g(0, "STYLE");
    g(2, "STANDARD");
    g(70, "0");
    g(40, "0.");
    g(41, "1.");
    g(50, "0.");
    g(71, "0");
    g(42, "2.5");
    g(3, "txt");
    g(4, "");
    g(0, "ENDTAB");
    g(0, "ENDSEC");
    g(0, "SECTION");
    g(2, "ENTITIES");
    for p in &drawing.polylines {
        let layer = p.layer.name();
        if let ([a, b], false) = (p.points.as_slice(), p.closed) {
            g(0, "LINE");
            g(8, layer);
            g(10, &real(a.x));
            g(20, &real(a.y));
            g(30, "0.");
            g(11, &real(b.x));
            g(21, &real(b.y));
            g(31, "0.");
            continue;
        }
        g(0, "POLYLINE");
        g(8, layer);
        g(66, "1");
        g(10, "0.");
        g(20, "0.");
        g(30, "0.");
        g(70, if p.closed { "1" } else { "0" });
        for v in &p.points {
            g(0, "VERTEX");
            g(8, layer);
            g(10, &real(v.x));
            g(20, &real(v.y));
            g(30, "0.");
        }
        g(0, "SEQEND");
        g(8, layer);
    }
    for l in &drawing.labels {
        g(0, "TEXT");
        g(8, Layer::Label.name());
        g(10, &real(l.position.x));
        g(20, &real(l.position.y));
        g(30, "0.");
        g(40, &real(l.height));
        g(1, &plain(&l.text));
    }
    g(0, "ENDSEC");
    g(0, "EOF");
    out
}

/// The margin around the drawing in an SVG file, in mm.
const SVG_MARGIN: f64 = 2.0;

/// Writes the drawing as an SVG file, one unit = 1 mm: `width` and
/// `height` in mm (the bounding box with a 2 mm margin), a `viewBox` in the
/// same units, y negated (SVG's y runs down, so the drawing is not
/// mirrored), and one `<g>` per non-empty layer with `id` CUT, BEND,
/// RULING or LABEL. Closed polylines are `<polygon>`s, open ones
/// `<polyline>`s, labels `<text>` (escaped):
///
/// ```text
/// (x, y) ↦ (x, −y),   viewBox = (x_min − m, −y_max − m, w + 2m, h + 2m)
/// ```
///
/// ```
/// use developable::{Drawing, Layer, write_svg};
/// use glam::DVec2;
/// let mut d = Drawing::new();
/// d.add_outline(Layer::Cut, vec![DVec2::ZERO, DVec2::new(40.0, 0.0), DVec2::new(40.0, 20.0), DVec2::new(0.0, 20.0)]).unwrap()
///     .add_label(DVec2::new(2.0, 2.0), 3.0, "A < B").unwrap();
/// let svg = write_svg(&d);
/// assert!(svg.contains(r#"width="44mm" height="24mm" viewBox="-2 -22 44 24""#));
/// assert!(svg.contains(r#"<g id="CUT""#) && svg.contains("<polygon points=\"0,-0 40,-0 40,-20 0,-20\"/>"));
/// assert!(svg.contains("A &lt; B"));
/// ```
#[must_use]
pub fn write_svg(drawing: &Drawing) -> String {
    let (lo, hi) = drawing.bounds().unwrap_or((DVec2::ZERO, DVec2::ZERO));
    let (w, h) = (
        hi.x - lo.x + 2.0 * SVG_MARGIN,
        hi.y - lo.y + 2.0 * SVG_MARGIN,
    );
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}mm\" height=\"{h}mm\" viewBox=\"{} {} {w} {h}\">",
        lo.x - SVG_MARGIN,
        -hi.y - SVG_MARGIN
    );
    for layer in Layer::ALL {
        let lines: Vec<&Polyline> = drawing
            .polylines
            .iter()
            .filter(|p| p.layer == layer)
            .collect();
        let labels = if layer == Layer::Label {
            drawing.labels.as_slice()
        } else {
            &[]
        };
        if lines.is_empty() && labels.is_empty() {
            continue;
        }
        let (color, width) = layer.svg_style();
        let _ = writeln!(
            out,
            "  <g id=\"{}\" fill=\"none\" stroke=\"{color}\" stroke-width=\"{width}\">",
            layer.name()
        );
        for p in lines {
            let points = p
                .points
                .iter()
                .map(|v| format!("{},{}", v.x, -v.y))
                .collect::<Vec<_>>()
                .join(" ");
            let element = if p.closed { "polygon" } else { "polyline" };
            let _ = writeln!(out, "    <{element} points=\"{points}\"/>");
        }
        for l in labels {
            let _ = writeln!(
                out,
                "    <text x=\"{}\" y=\"{}\" font-size=\"{}\" font-family=\"sans-serif\" fill=\"{color}\" stroke=\"none\">{}</text>",
                l.position.x,
                -l.position.y,
                l.height,
                escape(&plain(&l.text))
            );
        }
        out.push_str("  </g>\n");
    }
    out.push_str("</svg>\n");
    out
}

/// XML text with `&`, `<`, `>` and `"` escaped.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Drawing {
        let mut d = Drawing::new();
        d.add_outline(
            Layer::Cut,
            vec![
                DVec2::ZERO,
                DVec2::new(0.1, 0.0),
                DVec2::new(0.1, 1e-7),
                DVec2::new(0.0, 0.3),
            ],
        )
        .unwrap()
        .add_line(Layer::Bend, DVec2::new(0.05, 0.0), DVec2::new(0.05, 0.2))
        .unwrap()
        .add_polyline(
            Layer::Ruling,
            vec![DVec2::ZERO, DVec2::X, DVec2::ONE],
            false,
        )
        .unwrap()
        .add_label(DVec2::new(0.01, 0.01), 0.02, "two\nlines & more")
        .unwrap();
        d
    }

    #[test]
    fn dxf_group_codes_pair_up() {
        let dxf = write_dxf(&sample());
        let lines: Vec<&str> = dxf.lines().collect();
        assert_eq!(lines.len() % 2, 0);
        for pair in lines.chunks(2) {
            let code: u16 = pair[0]
                .trim()
                .parse()
                .unwrap_or_else(|_| panic!("group code {:?}", pair[0]));
            assert_eq!(pair[0].len(), 3);
            if matches!(code, 10 | 20 | 30 | 11 | 21 | 31 | 40) {
                pair[1].parse::<f64>().unwrap();
            }
        }
        assert!(dxf.contains("  0\nSECTION\n  2\nHEADER\n  9\n$ACADVER\n  1\nAC1009\n"));
        for name in ["CUT", "BEND", "RULING", "LABEL"] {
            assert!(
                dxf.contains(&format!("  0\nLAYER\n  2\n{name}\n")),
                "{name}"
            );
        }
        assert_eq!(dxf.matches("\nPOLYLINE\n").count(), 2);
        assert_eq!(dxf.matches("\nSEQEND\n").count(), 2);
        assert_eq!(dxf.matches("\nVERTEX\n").count(), 7);
        assert!(dxf.contains(" 70\n1\n  0\nVERTEX\n  8\nCUT\n"));
        assert!(dxf.contains(" 20\n1.E-7\n"));
        assert!(dxf.contains("  1\ntwo lines & more\n"));
    }

    #[test]
    fn svg_is_flipped_not_mirrored() {
        let svg = write_svg(&sample());
        // (0.1, 1e-7) is written with y negated.
        assert!(svg.contains("0.1,-0.0000001"));
        assert!(svg.contains("<g id=\"BEND\""));
        assert!(svg.contains("two lines &amp; more"));
        assert_eq!(svg.matches("<g ").count(), 4);
        assert_eq!(svg.matches("<polygon").count(), 1);
        assert_eq!(svg.matches("<polyline").count(), 2);
        let empty = write_svg(&Drawing::new());
        assert!(empty.contains("width=\"4mm\""));
    }

    #[test]
    fn measures_and_errors() {
        let d = sample();
        let cut = &d.polylines()[0];
        assert!((cut.area() - 0.5 * (0.1 * 1e-7 + 0.1 * 0.3)).abs() < 1e-18);
        assert_eq!(d.polylines()[2].area(), 0.0);
        let mut e = Drawing::new();
        assert!(matches!(
            e.add_line(Layer::Cut, DVec2::ZERO, DVec2::new(f64::NAN, 0.0)),
            Err(Error::NonFinite {
                at: Index::Element(1),
                ..
            })
        ));
        assert!(
            e.add_label(DVec2::new(0.0, f64::INFINITY), 1.0, "x")
                .is_err()
        );
        assert!(e.add_label(DVec2::ZERO, f64::NAN, "x").is_err());
        assert_eq!(
            e.add_polyline(Layer::Cut, vec![DVec2::ZERO], false)
                .unwrap_err(),
            Error::Export(ExportDefect::PolylinePoints { min: 2, found: 1 })
        );
        assert_eq!(e, Drawing::new());
    }
}
