//! Frame elements: the projectively meaningful replacement for weights
//! ([Pottmann & Farin 1995], §3; [notes](crate::math) §2).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use crate::error::Counted;
use glam::DVec4;

use crate::projective::{DEPENDENCE_TOLERANCE, INCIDENCE_TOLERANCE};
use crate::{Element, Error};

/// Normalizes control elements given up to scale with their frame elements:
///
/// ```text
/// D₀ kept;   Fᵢ = α·Dᵢ + β·Dᵢ₊₁ (least squares in span{Dᵢ, Dᵢ₊₁});   Dᵢ₊₁ ← (β/α)·Dᵢ₊₁
/// ```
///
/// so that afterwards Fᵢ ∝ Dᵢ + Dᵢ₊₁. Errors (scale-free tolerances):
/// consecutive elements that coincide ([`DEPENDENCE_TOLERANCE`] on the sine
/// of their angle), a frame off its leg (residual above
/// [`INCIDENCE_TOLERANCE`]·‖Fᵢ‖), a frame at an end of its leg (a
/// component below [`INCIDENCE_TOLERANCE`]·‖Fᵢ‖).
pub(crate) fn normalize_with_frames<E: Element>(
    elements: &[E],
    frames: &[E],
) -> Result<Vec<DVec4>, Error> {
    if elements.len() < 2 {
        return Err(Error::TooFew {
            what: Counted::ControlElements,
            min: 2,
            found: elements.len(),
        });
    }
    if frames.len() + 1 != elements.len() {
        return Err(Error::Count {
            what: Counted::FrameElements,
            expected: elements.len() - 1,
            found: frames.len(),
        });
    }
    let mut out = Vec::with_capacity(elements.len());
    // Unit vectors keep the chain of ratios well scaled.
    let unit = |v: DVec4| {
        let v = v / v.abs().max_element();
        v / v.length()
    };
    out.push(unit(elements[0].vector()));
    for (i, frame) in frames.iter().enumerate() {
        let a = out[i];
        let b = unit(elements[i + 1].vector());
        let f = unit(frame.vector());
        let (aa, ab, bb) = (a.dot(a), a.dot(b), b.dot(b));
        let det = aa * bb - ab * ab;
        // det = ‖a‖²‖b‖² sin²∠(a, b)
        if !(det > (DEPENDENCE_TOLERANCE * DEPENDENCE_TOLERANCE) * aa * bb) {
            return Err(Error::CoincidentElements { index: i });
        }
        let (af, bf) = (a.dot(f), b.dot(f));
        let alpha = (bb * af - ab * bf) / det;
        let beta = (aa * bf - ab * af) / det;
        let residual = (f - alpha * a - beta * b).length();
        if residual > INCIDENCE_TOLERANCE {
            return Err(Error::FrameOffLeg {
                index: i,
                distance: residual,
            });
        }
        if (alpha * a).length() <= INCIDENCE_TOLERANCE || (beta * b).length() <= INCIDENCE_TOLERANCE
        {
            return Err(Error::FrameAtEndpoint { index: i });
        }
        out.push((beta / alpha) * b);
    }
    Ok(out)
}

/// The frame vector Fᵢ = Dᵢ + Dᵢ₊₁ of leg i, `None` when it vanishes
/// (Dᵢ₊₁ = −Dᵢ: the two elements coincide and the leg is undefined).
pub(crate) fn frame_vector(control: &[DVec4], i: usize) -> Option<DVec4> {
    let (a, b) = (*control.get(i)?, *control.get(i + 1)?);
    let f = a + b;
    let scale = a.length().max(b.length());
    (f.length() > DEPENDENCE_TOLERANCE * scale && f.is_finite()).then_some(f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Point;

    fn p(v: [f64; 4]) -> Point {
        Point::from_homogeneous(DVec4::from_array(v)).unwrap()
    }

    #[test]
    fn frames_fix_the_weights() {
        let d = [
            p([0., 0., 0., 1.]),
            p([1., 0., 0., 1.]),
            p([1., 1., 0., 1.]),
        ];
        // Weights 1, 2, 3: D = (0,0,0,1), (2,0,0,2), (3,3,0,3).
        let f = [p([2., 0., 0., 3.]), p([5., 3., 0., 5.])];
        let v = normalize_with_frames(&d, &f).unwrap();
        let ratio = v[1].w / v[0].w;
        assert!((ratio - 2.0).abs() < 1e-14 && (v[2].w / v[0].w - 3.0).abs() < 1e-14);
    }

    #[test]
    fn frame_errors() {
        let d = [p([0., 0., 0., 1.]), p([1., 0., 0., 1.])];
        assert!(matches!(
            normalize_with_frames(&d, &[p([0., 1., 0., 1.])]),
            Err(Error::FrameOffLeg { index: 0, .. })
        ));
        assert_eq!(
            normalize_with_frames(&d, &[p([1., 0., 0., 1.])]),
            Err(Error::FrameAtEndpoint { index: 0 })
        );
        assert_eq!(
            normalize_with_frames(&[d[0], d[0]], &[d[1]]),
            Err(Error::CoincidentElements { index: 0 })
        );
        assert!(matches!(
            normalize_with_frames(&d, &[]),
            Err(Error::Count { .. })
        ));
    }
}
