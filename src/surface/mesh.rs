//! Triangle meshes of rational surfaces along their generators.

use std::io;

use glam::DVec3;

use super::RationalSurface;
use super::curvature::normal_or_zero;
use crate::Error;

/// An indexed triangle mesh: vertices, one normal per vertex (the zero
/// vector where the surface normal is undefined), and counter-clockwise
/// triangles of 0-based vertex indices.
///
/// ```
/// use developable::Mesh;
/// use glam::DVec3;
/// let m = Mesh { vertices: vec![DVec3::ZERO, DVec3::X, DVec3::Y], normals: vec![DVec3::Z; 3],
///     triangles: vec![[0, 1, 2]] };
/// // Counter-clockwise about the normal.
/// let [a, b, c] = m.triangles[0].map(|i| m.vertices[i as usize]);
/// assert!((b - a).cross(c - a).dot(m.normals[0]) > 0.0);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Mesh {
    /// The vertex positions.
    pub vertices: Vec<DVec3>,
    /// Unit normals, one per vertex; zero where undefined (a singular
    /// point such as a cone's apex).
    pub normals: Vec<DVec3>,
    /// Triangles as 0-based indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// Writes the mesh as Wavefront OBJ text: one `v x y z` line per
    /// vertex, one `vn x y z` line per normal, one `f a//a b//b c//c` line
    /// per triangle with 1-based indices (plain `f a b c` when the normals
    /// do not match the vertices one to one). Numbers are written in Rust's
    /// shortest round-trip form. Nothing is checked: indices are written as
    /// they are.
    ///
    /// ```
    /// use developable::Mesh;
    /// use glam::DVec3;
    /// let m = Mesh { vertices: vec![DVec3::ZERO, DVec3::X, DVec3::Y], normals: vec![DVec3::Z; 3],
    ///     triangles: vec![[0, 1, 2]] };
    /// let mut obj = Vec::new();
    /// m.write_obj(&mut obj).unwrap();
    /// assert_eq!(String::from_utf8(obj).unwrap(),
    ///     "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n");
    /// ```
    pub fn write_obj(&self, w: &mut impl io::Write) -> io::Result<()> {
        for v in &self.vertices {
            writeln!(w, "v {} {} {}", v.x, v.y, v.z)?;
        }
        for n in &self.normals {
            writeln!(w, "vn {} {} {}", n.x, n.y, n.z)?;
        }
        let with_normals = self.normals.len() == self.vertices.len();
        for triangle in &self.triangles {
            let [a, b, c] = triangle.map(|i| u64::from(i) + 1);
            if with_normals {
                writeln!(w, "f {a}//{a} {b}//{b} {c}//{c}")?;
            } else {
                writeln!(w, "f {a} {b} {c}")?;
            }
        }
        Ok(())
    }
}

/// The k-th of n + 1 equally spaced samples of [a, b], exactly b at k = n.
fn sample(a: f64, b: f64, k: usize, n: usize) -> f64 {
    if k == n {
        b
    } else {
        a + (b - a) * (k as f64 / n as f64)
    }
}

impl RationalSurface {
    /// A triangle mesh of the surface on the uniform grid of
    /// (`nt` + 1) × (`nu` + 1) parameter samples over the domain (corners
    /// included). Vertex `i·(nu + 1) + j` is S(`t_i`, `u_j`), its normal the
    /// unit normal there (zero where undefined). Each grid cell
    /// `[t_i, t_{i+1}] × [u_j, u_{j+1}]` gives the two triangles
    ///
    /// ```text
    /// (i, j) → (i+1, j) → (i+1, j+1)   and   (i, j) → (i+1, j+1) → (i, j+1)
    /// ```
    ///
    /// counter-clockwise about `S_t × S_u`, so every cell edge at fixed t is a
    /// segment of a u-line — for a (2m − 2, 1) developable a generator
    /// ([notes](crate::math) §4) — and the mesh follows the rulings. 2·nt·nu triangles.
    /// Errors for nt = 0 or nu = 0 ([`Error::Count`]), for a grid beyond
    /// `u32` indices or memory ([`Error::MeshTooLarge`]), and when a sample
    /// lies at infinity ([`Error::Degenerate`]).
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let mesh = s.tessellate(8, 1).unwrap();
    /// assert_eq!((mesh.vertices.len(), mesh.triangles.len()), (18, 16));
    /// // Vertices 2i, 2i + 1 are the ends of a generator: a vertical segment.
    /// let (a, b) = (mesh.vertices[6], mesh.vertices[7]);
    /// assert!((b - a - glam::DVec3::new(0.0, 0.0, 3.0)).length() < 1e-14);
    /// assert!(mesh.vertices.iter().zip(&mesh.normals).all(|(p, n)| n.dot(p.with_z(0.0)) > 0.0)); // outward
    /// ```
    pub fn tessellate(&self, nt: usize, nu: usize) -> Result<Mesh, Error> {
        for (n, what) in [
            (nt, crate::Counted::IntervalsT),
            (nu, crate::Counted::IntervalsU),
        ] {
            if n == 0 {
                return Err(Error::TooFew {
                    what,
                    min: 1,
                    found: 0,
                });
            }
        }
        let too_large = || Error::MeshTooLarge { nt, nu };
        let stride = nu.checked_add(1).ok_or_else(too_large)?;
        let count = nt
            .checked_add(1)
            .and_then(|rows| rows.checked_mul(stride))
            .ok_or_else(too_large)?;
        // Every index fits in u32; then `i·stride + j` below cannot overflow.
        u32::try_from(count - 1).map_err(|_| too_large())?;
        let triangle_count = nt
            .checked_mul(nu)
            .and_then(|c| c.checked_mul(2))
            .ok_or_else(too_large)?;
        let mut mesh = Mesh::default();
        mesh.vertices
            .try_reserve_exact(count)
            .map_err(|_| too_large())?;
        mesh.normals
            .try_reserve_exact(count)
            .map_err(|_| too_large())?;
        mesh.triangles
            .try_reserve_exact(triangle_count)
            .map_err(|_| too_large())?;
        let ((t0, t1), (u0, u1)) = (self.domain_t(), self.domain_u());
        for i in 0..=nt {
            let t = sample(t0, t1, i, nt);
            for j in 0..=nu {
                let u = sample(u0, u1, j, nu);
                let (p, s_t, s_u) = self.first_partials(t, u)?;
                mesh.vertices.push(p);
                mesh.normals.push(normal_or_zero(s_t, s_u));
            }
        }
        let index = |i: usize, j: usize| u32::try_from(i * stride + j).map_err(|_| too_large());
        for i in 0..nt {
            for j in 0..nu {
                let (a, b, c, d) = (
                    index(i, j)?,
                    index(i + 1, j)?,
                    index(i + 1, j + 1)?,
                    index(i, j + 1)?,
                );
                mesh.triangles.push([a, b, c]);
                mesh.triangles.push([a, c, d]);
            }
        }
        Ok(mesh)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;

    #[test]
    fn counts_orientation_and_generators() {
        let s = fixtures::cylinder(2.0, 3.0);
        let mesh = s.tessellate(4, 2).unwrap();
        assert_eq!(mesh.vertices.len(), 15);
        assert_eq!(mesh.normals.len(), 15);
        assert_eq!(mesh.triangles.len(), 16);
        for tri in &mesh.triangles {
            let [a, b, c] = tri.map(|i| mesh.vertices[i as usize]);
            let n = mesh.normals[tri[0] as usize];
            assert!(
                (b - a).cross(c - a).dot(n) > 0.0,
                "counter-clockwise about the normal"
            );
        }
        for (p, n) in mesh.vertices.iter().zip(&mesh.normals) {
            assert!((p.truncate().length() - 2.0).abs() < 1e-14);
            assert!((n.length() - 1.0).abs() < 1e-14);
        }
        // Vertices of one t-row are collinear on the vertical generator.
        for i in 0..=4 {
            let row = &mesh.vertices[i * 3..i * 3 + 3];
            assert!((row[1] - 0.5 * (row[0] + row[2])).length() < 1e-14);
            assert!((row[2] - row[0]).truncate().length() < 1e-14);
        }
        assert_eq!(mesh.vertices[14], s.point(1.0, 1.0).unwrap());
    }

    #[test]
    fn obj_text_of_a_unit_square() {
        let p = |x: f64, y: f64| glam::DVec4::new(x, y, 0.0, 1.0);
        let s = RationalSurface::from_bezier_net(vec![
            vec![p(0.0, 0.0), p(0.0, 1.0)],
            vec![p(1.0, 0.0), p(1.0, 1.0)],
        ])
        .unwrap();
        let mesh = s.tessellate(1, 1).unwrap();
        assert_eq!(mesh.triangles, vec![[0, 2, 3], [0, 3, 1]]);
        let mut obj = Vec::new();
        mesh.write_obj(&mut obj).unwrap();
        assert_eq!(
            String::from_utf8(obj).unwrap(),
            "v 0 0 0\nv 0 1 0\nv 1 0 0\nv 1 1 0\n\
             vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n\
             f 1//1 3//3 4//4\nf 1//1 4//4 2//2\n"
        );
        // Without matching normals the faces reference vertices only;
        // the largest index is written without overflow.
        let bare = Mesh {
            vertices: vec![DVec3::ONE],
            normals: vec![],
            triangles: vec![[0, 0, u32::MAX]],
        };
        let mut obj = Vec::new();
        bare.write_obj(&mut obj).unwrap();
        assert_eq!(
            String::from_utf8(obj).unwrap(),
            "v 1 1 1\nf 1 1 4294967296\n"
        );
    }

    #[test]
    fn singular_vertices_get_zero_normals() {
        let apex = fixtures::cone_to_apex();
        let mesh = apex.tessellate(3, 2).unwrap();
        for i in 0..=3 {
            assert_eq!(mesh.normals[i * 3], DVec3::ZERO, "apex row u = 0");
            assert!((mesh.normals[i * 3 + 1].length() - 1.0).abs() < 1e-14);
        }
    }

    #[test]
    fn errors() {
        let s = fixtures::cylinder(1.0, 1.0);
        assert!(matches!(
            s.tessellate(0, 3),
            Err(Error::TooFew { found: 0, .. })
        ));
        assert!(matches!(
            s.tessellate(3, 0),
            Err(Error::TooFew { found: 0, .. })
        ));
        assert_eq!(
            s.tessellate(usize::MAX, 1).unwrap_err(),
            Error::MeshTooLarge {
                nt: usize::MAX,
                nu: 1
            }
        );
        assert!(matches!(
            s.tessellate(1 << 20, 1 << 20),
            Err(Error::MeshTooLarge { .. })
        ));
        assert!(matches!(
            s.tessellate(1, usize::MAX),
            Err(Error::MeshTooLarge { .. })
        ));
        // u = 1/2 is at infinity.
        let far = fixtures::through_infinity();
        assert!(matches!(
            far.tessellate(2, 2),
            Err(Error::Degenerate {
                what: crate::Undefined::FinitePoint,
                ..
            })
        ));
        assert!(far.tessellate(2, 3).is_ok());
    }
}
