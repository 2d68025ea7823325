//! The flat pattern as a drawing for the cutter ([`Drawing`]: DXF R12 and
//! SVG through the export layer).

use glam::DVec2;

use super::pattern::FlatPattern;
use crate::{Drawing, Error, Layer};

impl FlatPattern {
    /// The flat pattern as a [`Drawing`] in the pattern's frame (the
    /// model's units, written as millimetres): the closed outline on layer
    /// CUT ([`FlatPattern::outline`]), each crease's ruling on BEND, the
    /// other rulings of [`FlatPattern::rulings`] on RULING, and one label
    /// on LABEL (the flat area of the outline) centred on the outline's
    /// centroid, 3 % of the part size high.
    ///
    /// ```text
    /// BEND = { [map(t, 0), map(t, 1)] : t ∈ creases },   RULING = rulings ∖ BEND
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use developable::{Layer, UnrollOptions, unroll};
    /// use glam::DVec4;
    /// // A plate folded once along x = 1: two unit squares, one crease.
    /// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
    /// let knots_t = KnotVector::new(1, vec![0.0, 0.0, 1.0, 2.0, 2.0]).unwrap();
    /// let knots_u = KnotVector::new(1, vec![0.0, 0.0, 1.0, 1.0]).unwrap();
    /// let s = RationalSurface::new(knots_t, knots_u, vec![
    ///     vec![p(0.0, 0.0, 0.0), p(0.0, 1.0, 0.0)],
    ///     vec![p(1.0, 0.0, 0.0), p(1.0, 1.0, 0.0)],
    ///     vec![p(1.0, 0.0, 1.0), p(1.0, 1.0, 1.0)],
    /// ]).unwrap();
    /// let d = unroll(&s, &UnrollOptions::default()).unwrap().drawing().unwrap();
    /// let cut: Vec<_> = d.polylines().iter().filter(|p| p.layer() == Layer::Cut).collect();
    /// assert!(cut.len() == 1 && cut[0].is_closed());
    /// assert!((cut[0].area().abs() - 2.0).abs() < 1e-12);
    /// let bends = d.polylines().iter().filter(|p| p.layer() == Layer::Bend).count();
    /// assert_eq!(bends, 1);
    /// ```
    pub fn drawing(&self) -> Result<Drawing, Error> {
        let outline = self.outline()?;
        let mut d = Drawing::new();
        let mut bends: Vec<[DVec2; 2]> = Vec::with_capacity(self.creases().len());
        for &t in self.creases() {
            bends.push([self.map(t, 0.0)?, self.map(t, 1.0)?]);
        }
        for &[a, b] in &bends {
            d.add_line(Layer::Bend, a, b)?;
        }
        let size = self.size();
        let same = |x: DVec2, y: DVec2| x.distance(y) <= 1e-9 * size;
        for [a, b] in self.rulings()? {
            if !bends.iter().any(|&[p, q]| same(a, p) && same(b, q)) {
                d.add_line(Layer::Ruling, a, b)?;
            }
        }
        let n = outline.len();
        let (mut area, mut c) = (0.0, DVec2::ZERO);
        for k in 0..n {
            let (p, q) = (outline[k], outline[(k + 1) % n]);
            let cross = p.perp_dot(q);
            area += 0.5 * cross;
            c += (p + q) * cross / 6.0;
        }
        let centre = if area.abs() > 0.0 {
            c / area
        } else {
            outline[0]
        };
        let text = format!("area {:.6}", area.abs());
        // Centred on the centroid: a character is about 0.6 of the height wide.
        let height = 0.03 * size;
        let start = centre - DVec2::new(0.3 * height * text.chars().count() as f64, 0.5 * height);
        d.add_label(start, height, text)?;
        d.add_outline(Layer::Cut, outline)?;
        Ok(d)
    }
}
