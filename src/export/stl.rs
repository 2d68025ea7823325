//! STL files (binary and ASCII) of triangle meshes.

use std::io;

use glam::{DVec3, Vec3};

use crate::error::ExportDefect;
use crate::{Error, Mesh};

impl Mesh {
    /// Writes the mesh as binary STL: an 80-byte header (which never
    /// starts with `solid`), the triangle count as u32, and per triangle the
    /// facet normal and three vertices as little-endian f32 and a zero u16
    /// attribute — 84 + 50·n bytes. The facet normal is the unit
    ///
    /// ```text
    /// n = (b − a) × (c − a) / ‖(b − a) × (c − a)‖
    /// ```
    ///
    /// of the counter-clockwise triangle (a, b, c), computed in f64 — the
    /// right-hand rule, on the side of the mesh's vertex normals for a mesh
    /// from [`RationalSurface::tessellate`](crate::RationalSurface::tessellate);
    /// zero for a triangle of zero area (a cone's apex). Coordinates are
    /// rounded to f32 (the format's only precision).
    ///
    /// Errors ([`io::ErrorKind::InvalidInput`] wrapping an
    /// [`Error::Export`]): [`ExportDefect::VertexIndex`] for a triangle
    /// index out of range, [`ExportDefect::NonFiniteVertex`] for a vertex
    /// that is not finite in f32; more than `u32::MAX` triangles is
    /// [`Error::MeshTooLarge`]. And the writer's own errors.
    ///
    /// ```
    /// use developable::Mesh;
    /// use glam::DVec3;
    /// let m = Mesh { vertices: vec![DVec3::ZERO, DVec3::X, DVec3::Y], normals: vec![DVec3::Z; 3],
    ///     triangles: vec![[0, 1, 2]] };
    /// let mut stl = Vec::new();
    /// m.write_stl_binary(&mut stl).unwrap();
    /// assert_eq!(stl.len(), 84 + 50);
    /// // The facet normal (0, 0, 1) right after the count.
    /// assert_eq!(&stl[84..96], &[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x80, 0x3f]);
    /// ```
    pub fn write_stl_binary(&self, w: &mut impl io::Write) -> io::Result<()> {
        let facets = self.facets()?;
        let mut header = [b' '; 80];
        let title = b"binary STL written by developable (millimetres)";
        header[..title.len()].copy_from_slice(title);
        w.write_all(&header)?;
        let count = u32::try_from(facets.len()).map_err(|_| {
            invalid(Error::MeshTooLarge {
                nt: facets.len(),
                nu: 1,
            })
        })?;
        w.write_all(&count.to_le_bytes())?;
        let mut record = [0u8; 50];
        for facet in &facets {
            for (k, v) in facet.iter().enumerate() {
                for (c, x) in v.to_array().iter().enumerate() {
                    let at = 12 * k + 4 * c;
                    record[at..at + 4].copy_from_slice(&x.to_le_bytes());
                }
            }
            w.write_all(&record)?;
        }
        Ok(())
    }

    /// Writes the mesh as ASCII STL (`solid developable` … `endsolid
    /// developable`, one `facet normal` block per triangle) with the same
    /// f32 figures as [`Mesh::write_stl_binary`], each as the shortest
    /// decimal that reads back as that f32, so the two files hold the same
    /// numbers. Errors as [`Mesh::write_stl_binary`].
    ///
    /// ```text
    /// facet normal nx ny nz
    ///   outer loop
    ///     vertex x y z   (three times)
    ///   endloop
    /// endfacet
    /// ```
    ///
    /// ```
    /// use developable::Mesh;
    /// use glam::DVec3;
    /// let m = Mesh { vertices: vec![DVec3::ZERO, DVec3::X, DVec3::new(0.0, 0.1, 0.0)], normals: vec![DVec3::Z; 3],
    ///     triangles: vec![[0, 1, 2]] };
    /// let mut stl = Vec::new();
    /// m.write_stl_ascii(&mut stl).unwrap();
    /// let text = String::from_utf8(stl).unwrap();
    /// assert!(text.contains("facet normal 0.0 0.0 1.0\n"));
    /// assert!(text.contains("vertex 0.0 0.1 0.0\n")); // 0.1 as an f32
    /// assert_eq!(text.matches("endfacet").count(), 1);
    /// ```
    pub fn write_stl_ascii(&self, w: &mut impl io::Write) -> io::Result<()> {
        let facets = self.facets()?;
        writeln!(w, "solid developable")?;
        for [n, a, b, c] in &facets {
            writeln!(w, "  facet normal {:?} {:?} {:?}", n.x, n.y, n.z)?;
            writeln!(w, "    outer loop")?;
            for v in [a, b, c] {
                writeln!(w, "      vertex {:?} {:?} {:?}", v.x, v.y, v.z)?;
            }
            writeln!(w, "    endloop")?;
            writeln!(w, "  endfacet")?;
        }
        writeln!(w, "endsolid developable")
    }

    /// Per triangle: the facet normal and the three vertices in f32.
    fn facets(&self) -> io::Result<Vec<[Vec3; 4]>> {
        let single = |index: usize, v: DVec3| {
            let s = v.as_vec3();
            if s.is_finite() {
                Ok(s)
            } else {
                Err(invalid(Error::Export(ExportDefect::NonFiniteVertex {
                    index,
                })))
            }
        };
        let mut out = Vec::new();
        out.try_reserve_exact(self.triangles.len()).map_err(|_| {
            invalid(Error::MeshTooLarge {
                nt: self.triangles.len(),
                nu: 1,
            })
        })?;
        for (triangle, t) in self.triangles.iter().enumerate() {
            let mut corners = [DVec3::ZERO; 3];
            for (corner, &index) in corners.iter_mut().zip(t) {
                *corner = *self.vertices.get(index as usize).ok_or_else(|| {
                    invalid(Error::Export(ExportDefect::VertexIndex {
                        triangle,
                        index,
                        count: self.vertices.len(),
                    }))
                })?;
            }
            let [a, b, c] = corners;
            let normal = (b - a).cross(c - a).try_normalize().unwrap_or(DVec3::ZERO);
            out.push([
                normal.as_vec3(),
                single(t[0] as usize, a)?,
                single(t[1] as usize, b)?,
                single(t[2] as usize, c)?,
            ]);
        }
        Ok(out)
    }
}

/// An [`io::ErrorKind::InvalidInput`] error carrying the crate's error.
fn invalid(e: Error) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, e)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cylinder_mesh() -> Mesh {
        let s = crate::fixtures::quarter_cylinder();
        s.tessellate(7, 3).unwrap()
    }

    #[test]
    fn binary_size_normals_and_ascii_agree() {
        let m = cylinder_mesh();
        let mut bin = Vec::new();
        m.write_stl_binary(&mut bin).unwrap();
        assert_eq!(bin.len(), 84 + 50 * m.triangles.len());
        assert!(!bin.starts_with(b"solid"));
        assert_eq!(
            u32::from_le_bytes(bin[80..84].try_into().unwrap()) as usize,
            m.triangles.len()
        );
        let mut ascii = Vec::new();
        m.write_stl_ascii(&mut ascii).unwrap();
        let text = String::from_utf8(ascii).unwrap();
        let numbers: Vec<f32> = text
            .lines()
            .filter_map(|l| {
                l.trim()
                    .strip_prefix("facet normal ")
                    .or_else(|| l.trim().strip_prefix("vertex "))
            })
            .flat_map(|l| l.split(' ').map(|x| x.parse::<f32>().unwrap()))
            .collect();
        let from_binary: Vec<f32> = bin[84..]
            .chunks(50)
            .flat_map(|r| {
                (0..12).map(move |k| f32::from_le_bytes(r[4 * k..4 * k + 4].try_into().unwrap()))
            })
            .collect();
        assert_eq!(
            numbers.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            from_binary.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        // Facet normals agree with the vertex normals (outward).
        for (t, r) in m.triangles.iter().zip(bin[84..].chunks(50)) {
            let n = DVec3::new(
                f32::from_le_bytes(r[0..4].try_into().unwrap()).into(),
                f32::from_le_bytes(r[4..8].try_into().unwrap()).into(),
                f32::from_le_bytes(r[8..12].try_into().unwrap()).into(),
            );
            assert!((n.length() - 1.0).abs() < 1e-6);
            assert!(t.iter().all(|&i| n.dot(m.normals[i as usize]) > 0.9));
        }
    }

    #[test]
    fn bad_meshes() {
        let mut m = Mesh {
            vertices: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            normals: vec![],
            triangles: vec![[0, 1, 3]],
        };
        let err = m.write_stl_binary(&mut Vec::new()).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        let inner = err.into_inner().unwrap().downcast::<Error>().unwrap();
        assert_eq!(
            *inner,
            Error::Export(ExportDefect::VertexIndex {
                triangle: 0,
                index: 3,
                count: 3
            })
        );
        m.triangles = vec![[0, 1, 2]];
        m.vertices[1] = DVec3::new(1e300, 0.0, 0.0);
        assert!(m.write_stl_ascii(&mut Vec::new()).is_err());
        // A degenerate triangle gets the zero normal.
        let flat = Mesh {
            vertices: vec![DVec3::ZERO, DVec3::X, DVec3::X * 2.0],
            normals: vec![],
            triangles: vec![[0, 1, 2]],
        };
        let mut text = Vec::new();
        flat.write_stl_ascii(&mut text).unwrap();
        assert!(
            String::from_utf8(text)
                .unwrap()
                .contains("facet normal 0.0 0.0 0.0")
        );
    }
}
