//! The shared jet at a cusp breakpoint of a G² connection ([notes](crate::math)
//! §6): the second-order data given to both patches that meet there are
//! chosen, not sampled, so that the two class-3 spans approximate the
//! envelope at order 4 instead of 2.
//!
//! At a cusp of the line of regression the dual curve of the envelope's
//! tangent planes has a stationary osculating plane,
//!
//! ```text
//! det[τ, τ′, τ″, τ‴] = 0   ⇔   R′ = τ ∧ τ′ ∧ τ‴ ∥ R = τ ∧ τ′ ∧ τ″
//! ```
//!
//! while a class-3 dual cubic has det[U, U′, U″, U‴] = const ≠ 0: no cubic
//! matches the data's third order there, and the Hermite cubic through the
//! exact jets converges only like h² on a span that ends at the cusp. Both
//! neighbouring patches stay exactly G² to each other as long as they share
//! one jet (τ, τ′, τ″) at the breakpoint, and nothing requires that jet to
//! be the envelope's own: keeping τ and τ′ (the tangent plane and the
//! generator) and moving τ″ in the two directions that change the cone (the
//! point of regression along the generator and the curvature) gives two
//! free numbers, chosen to minimise the larger error of the two spans.
//! Measured on the circle–ellipse case (spans of length h next to a cusp,
//! C₀'s parameter, quarter = 1):
//!
//! ```text
//! h          1/4       1/8       1/16      1/32      1/64
//! exact jet  8.4e-5    2.0e-5    4.9e-6    1.2e-6    3.0e-7    (order 2)
//! shared jet 5.0e-6    3.5e-7    2.2e-8    1.4e-9    8.6e-11   (order 4)
//! ```

use glam::DVec4;

use super::connect::{Candidate, Context, Span, SpanSource};
use crate::{ConnectOptions, EnvelopeJet, Error};

/// One side of a cusp breakpoint: `near`, the parameter at which the cusp's
/// jet applies (the cusp itself, or the trace's end for the left side of a
/// closed curve's start), and `limit`, the farthest the span may reach.
#[derive(Clone, Copy, Debug)]
pub(super) struct Side {
    pub(super) near: f64,
    pub(super) limit: f64,
}

/// What [`cusp_unit`] decides for one cusp: the shared jet, the spans next
/// to it that met the tolerances (measured in full), and the far ends of
/// the sides (new breakpoints).
pub(super) struct CuspUnit {
    pub(super) jet: EnvelopeJet,
    pub(super) spans: Vec<Span>,
    pub(super) ends: Vec<f64>,
}

/// Rounds of (optimise the jet, measure, shorten the sides over tolerance).
const ROUNDS: usize = 6;

/// Objective evaluations per round of [`minimize`]: a rough first round
/// (the sides at their longest, usually far over the tolerance: it only
/// gives the error to shorten them by), then the full count.
const EVALUATIONS: [usize; 2] = [15, 40];

/// Error aimed at when a side is shortened, as a fraction of the tolerance
/// (model e ∝ h⁴, measured above).
const AIM: f64 = 0.6;

/// Samples of the objective along each side (interior, uniform).
const OBJECTIVE_SAMPLES: usize = 6;

/// The two directions in which τ″ may move at a cusp: an orthonormal basis
/// of the complement of span(τ, τ′), taken in coordinates centred on the
/// generator's midpoint and scaled by its length (so the choice does not
/// depend on the model's position or units), mapped back, and scaled by
/// ‖τ‖ in those coordinates.
///
/// ```text
/// A(n, d) = (L·n, n·M + d),   qᵢ ⊥ Aτ, Aτ′, ‖qᵢ‖ = 1,   δᵢ = ‖Aτ‖·A⁻¹qᵢ
/// ```
fn directions(jet: &EnvelopeJet) -> Option<[DVec4; 2]> {
    let m = 0.5 * (jet.frame.p0 + jet.frame.p1);
    let l = (jet.frame.p1 - jet.frame.p0).length();
    if !(l > 0.0 && l.is_finite()) {
        return None;
    }
    let to = |v: DVec4| DVec4::new(l * v.x, l * v.y, l * v.z, v.truncate().dot(m) + v.w);
    let back = |v: DVec4| {
        let n = v.truncate() / l;
        DVec4::new(n.x, n.y, n.z, v.w - n.dot(m))
    };
    let [t0, t1, _] = jet.planes;
    let size = to(t0).length();
    let mut basis: Vec<DVec4> = Vec::with_capacity(4);
    for v in [to(t0), to(t1), DVec4::X, DVec4::Y, DVec4::Z, DVec4::W] {
        let mut w = v;
        for q in &basis {
            w -= w.dot(*q) * *q;
        }
        let len = w.length();
        // A direction left with less than 1e-3 of its length lies (nearly)
        // in the span already found.
        if len > 1e-3 * v.length() && len.is_finite() {
            basis.push(w / len);
        }
        if basis.len() == 4 {
            break;
        }
    }
    if basis.len() < 4 || !(size > 0.0 && size.is_finite()) {
        return None;
    }
    Some([size * back(basis[2]), size * back(basis[3])])
}

/// The jet with τ″ moved by x₀δ₀ + x₁δ₁ (δ from [`directions`] divided by
/// h², so x is the change relative to τ on a span of length h).
fn moved(jet: &EnvelopeJet, d: [DVec4; 2], h2: f64, x: [f64; 2]) -> EnvelopeJet {
    let mut j = *jet;
    j.planes[2] += (x[0] * d[0] + x[1] * d[1]) / h2;
    j
}

/// The longest a side may be, relative to the shortest: one jet serves
/// both, and the move that suits a long side is too large for a short one
/// (whose error then does not fall as it is shortened).
const BALANCE: f64 = 2.0;

/// Shortens the sides longer than [`BALANCE`] times the shortest.
fn balance(h: &mut [f64]) {
    let shortest = h.iter().map(|h| h.abs()).fold(f64::INFINITY, f64::min);
    for hk in h {
        if hk.abs() > BALANCE * shortest {
            *hk = BALANCE * shortest * hk.signum();
        }
    }
}

/// Nelder–Mead minimisation in two variables from `x0` with initial step
/// `step`, at most `evaluations` calls; non-finite values count as +∞.
fn minimize(
    mut f: impl FnMut([f64; 2]) -> f64,
    x0: [f64; 2],
    step: f64,
    evaluations: usize,
) -> ([f64; 2], f64) {
    let mut g = |x: [f64; 2]| {
        let v = f(x);
        if v.is_nan() { f64::INFINITY } else { v }
    };
    let mut s = [x0, [x0[0] + step, x0[1]], [x0[0], x0[1] + step]];
    let mut v = [g(s[0]), g(s[1]), g(s[2])];
    let mut used = 3;
    let lerp =
        |a: [f64; 2], b: [f64; 2], t: f64| [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    while used < evaluations {
        let mut idx = [0, 1, 2];
        idx.sort_by(|&i, &j| v[i].total_cmp(&v[j]));
        let [b, m, w] = idx;
        if v[w] - v[b] <= 1e-3 * v[b] {
            break;
        }
        let c = lerp(s[b], s[m], 0.5);
        let r = lerp(c, s[w], -1.0);
        let fr = g(r);
        used += 1;
        if fr < v[b] {
            let e = lerp(c, s[w], -2.0);
            let fe = g(e);
            used += 1;
            (s[w], v[w]) = if fe < fr { (e, fe) } else { (r, fr) };
        } else if fr < v[m] {
            (s[w], v[w]) = (r, fr);
        } else {
            let k = lerp(c, s[w], 0.5);
            let fk = g(k);
            used += 1;
            if fk < v[w] {
                (s[w], v[w]) = (k, fk);
            } else {
                for i in [m, w] {
                    s[i] = lerp(s[b], s[i], 0.5);
                    v[i] = g(s[i]);
                    used += 1;
                }
            }
        }
    }
    let best = (0..3).min_by(|&i, &j| v[i].total_cmp(&v[j])).unwrap_or(0);
    (s[best], v[best])
}

/// The shared jet at the cusp breakpoint `at` and the spans next to it on
/// `sides` (each at most as long as its limit allows): the sides start as
/// long as allowed; each round chooses the jet by [`minimize`] (objective:
/// the larger row → curve distance of the sides' patches at
/// [`OBJECTIVE_SAMPLES`], over the tolerance), measures the patches in
/// full ([`SpanSource::span_of`]) and shortens every side over the
/// tolerance by the model e ∝ h⁴ to [`AIM`] of it (a side within the
/// tolerance keeps its length). After [`ROUNDS`] the
/// sides not yet within tolerance are left to the refinement (with the
/// last jet). Where the jet has no free directions (a degenerate
/// generator) the envelope's own jet is kept.
pub(super) fn cusp_unit(
    ctx: &Context<'_>,
    at: f64,
    sides: &[Side],
    o: &ConnectOptions,
) -> Result<CuspUnit, Error> {
    let exact = ctx.env.jet(at)?;
    let mut h: Vec<f64> = sides.iter().map(|s| s.limit - s.near).collect();
    balance(&mut h);
    let unit = |jet: EnvelopeJet, h: &[f64], spans: Vec<Span>| CuspUnit {
        jet,
        spans,
        ends: sides.iter().zip(h).map(|(s, h)| s.near + h).collect(),
    };
    let Some(d) = directions(&exact) else {
        return Ok(unit(exact, &h, Vec::new()));
    };
    let mut jet = exact;
    for round in 0..ROUNDS {
        let far: Vec<EnvelopeJet> = sides
            .iter()
            .zip(&h)
            .map(|(s, h)| ctx.env.jet(s.near + h))
            .collect::<Result<_, _>>()?;
        let h2 = h.iter().map(|h| h.abs()).fold(0.0, f64::max).powi(2);
        if !(h2 > 0.0 && h2.is_finite()) {
            break;
        }
        let build = |j: &EnvelopeJet, k: usize| -> Result<Candidate, Error> {
            let (s, hk) = (sides[k], h[k]);
            if hk > 0.0 {
                ctx.candidate_from(s.near, s.near + hk, j, &far[k])
            } else {
                ctx.candidate_from(s.near + hk, s.near, &far[k], j)
            }
        };
        // Foot-point parameters of the last evaluation, the next one's
        // guesses (the candidates change little between evaluations, so
        // Newton's method starts next to the answer).
        let mut guesses: Vec<f64> = Vec::with_capacity(sides.len() * 2 * OBJECTIVE_SAMPLES);
        for (k, s) in sides.iter().enumerate() {
            let (lo, hi) = (s.near.min(s.near + h[k]), s.near.max(s.near + h[k]));
            let (pa, pb) = (ctx.env.phi(lo)?, ctx.env.phi(hi)?);
            let (pa, pb) = ctx.unwrapped(pa, pb);
            for i in 1..OBJECTIVE_SAMPLES {
                let f = i as f64 / OBJECTIVE_SAMPLES as f64;
                guesses.push(lo + f * (hi - lo));
                guesses.push(pa + f * (pb - pa));
            }
        }
        let mut objective = |x: [f64; 2]| {
            let j = moved(&exact, d, h2, x);
            let mut worst = 0.0f64;
            let mut g = guesses.iter_mut();
            for k in 0..sides.len() {
                let Ok(c) = build(&j, k) else {
                    return f64::INFINITY;
                };
                for i in 1..OBJECTIVE_SAMPLES {
                    let s = i as f64 / OBJECTIVE_SAMPLES as f64;
                    for row in 0..2 {
                        let Some(guess) = g.next() else {
                            return f64::INFINITY;
                        };
                        match ctx.row_foot(&c, s, row, *guess) {
                            Ok((t, e)) => {
                                *guess = t;
                                worst = worst.max(e);
                            }
                            Err(_) => return f64::INFINITY,
                        }
                    }
                }
            }
            worst / o.tolerance
        };
        let e0 = objective([0.0, 0.0]);
        // The best move is about as large, relative to τ, as the error of
        // the exact jet relative to the generator.
        let l = (exact.frame.p1 - exact.frame.p0).length();
        let step = if e0.is_finite() {
            (e0 * o.tolerance / l).max(1e-12)
        } else {
            1e-6
        };
        let (x, _) = minimize(&mut objective, [0.0, 0.0], step, EVALUATIONS[round.min(1)]);
        jet = moved(&exact, d, h2, x);
        let mut spans = Vec::with_capacity(sides.len());
        let mut errors = Vec::with_capacity(sides.len());
        for k in 0..sides.len() {
            let e = match build(&jet, k).and_then(|c| ctx.span_of(c)) {
                Ok(s) => {
                    let e = (s.distance[0].max(s.distance[1]) / o.tolerance)
                        .max(s.angle / o.angle_tolerance);
                    spans.push(s);
                    e
                }
                Err(_) => f64::INFINITY,
            };
            errors.push(e);
        }
        if errors.iter().all(|&e| e <= 1.0) {
            return Ok(unit(jet, &h, spans));
        }
        for (hk, &e) in h.iter_mut().zip(&errors) {
            if e > 1.0 {
                let f = if e.is_finite() {
                    (AIM / e).powf(0.25).clamp(0.2, 0.8)
                } else {
                    0.5
                };
                *hk *= f;
            }
        }
        balance(&mut h);
    }
    Ok(unit(jet, &h, Vec::new()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        BSplineCurve, CurveForm, Envelope, RationalCurve, Smoothness, TraceOptions, plane_of,
    };
    use glam::DVec3;

    /// Circle r = 1 in z = 0 to ellipse 1.5 × 0.8 in z = 1: the largest
    /// distance of the two spans [−h, 0], [0, h] next to the cusp at θ = 0,
    /// with the envelope's jet and with the shared jet of [`cusp_unit`].
    fn errors_next_to_the_cusp(h: f64) -> (f64, f64) {
        let c0 = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap();
        let c1 = BSplineCurve::ellipse(DVec3::Z, 1.5 * DVec3::X, 0.8 * DVec3::Y).unwrap();
        let env = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap();
        let planes = [plane_of(&c0, 1e-9).unwrap(), plane_of(&c1, 1e-9).unwrap()];
        // A tolerance the first round meets: the sides keep their length.
        let o = ConnectOptions::new(Smoothness::G2, 1e-2);
        let ctx = Context::new(&env, [&c0, &c1], planes, &o);
        let (ts, te) = env.theta_range();
        let sides = [
            Side {
                near: te,
                limit: te - h,
            },
            Side {
                near: ts,
                limit: ts + h,
            },
        ];
        let unit = cusp_unit(&ctx, ts, &sides, &o).unwrap();
        assert_eq!(unit.ends, vec![te - h, ts + h]);
        let worst = |spans: &[Span]| {
            spans
                .iter()
                .map(|s| s.distance[0].max(s.distance[1]))
                .fold(0.0, f64::max)
        };
        let exact = [
            ctx.candidate_from(te - h, te, &env.jet(te - h).unwrap(), &env.jet(te).unwrap()),
            ctx.candidate_from(ts, ts + h, &env.jet(ts).unwrap(), &env.jet(ts + h).unwrap()),
        ]
        .map(|c| ctx.span_of(c.unwrap()).unwrap());
        (worst(&exact), worst(&unit.spans))
    }

    #[test]
    fn a_shared_jet_restores_order_four_at_a_cusp() {
        let (exact8, shared8) = errors_next_to_the_cusp(1.0 / 8.0);
        let (exact16, shared16) = errors_next_to_the_cusp(1.0 / 16.0);
        // The envelope's own jet: order 2 (2² = 4); the shared one: ≥ 3.5.
        assert!(exact8 / exact16 < 5.0, "{exact8:e} {exact16:e}");
        assert!(
            shared8 / shared16 > 2f64.powf(3.5),
            "{shared8:e} {shared16:e}"
        );
        assert!(shared8 < exact8 / 20.0, "{shared8:e} {exact8:e}");
    }

    #[test]
    fn directions_complete_the_jet_and_ignore_units() {
        let c0 = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap();
        let c1 = BSplineCurve::ellipse(DVec3::Z, 1.5 * DVec3::X, 0.8 * DVec3::Y).unwrap();
        let env = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap();
        let j = env.jet(0.3).unwrap();
        let d = directions(&j).unwrap();
        // τ, τ′, δ₀, δ₁ span R⁴.
        let m = glam::DMat4::from_cols(j.planes[0], j.planes[1], d[0], d[1]);
        let scale = j.planes[0].length() * j.planes[1].length() * d[0].length() * d[1].length();
        assert!(m.determinant().abs() > 1e-3 * scale);
        // The same model in millimetres: the directions scale with the planes.
        let mm = |c: &BSplineCurve| {
            let p: Vec<DVec4> = c
                .control_vectors()
                .iter()
                .map(|v| DVec4::new(1e3 * v.x, 1e3 * v.y, 1e3 * v.z, v.w))
                .collect();
            BSplineCurve::new(c.knot_vector().clone(), p).unwrap()
        };
        let (m0, m1) = (mm(&c0), mm(&c1));
        let env_mm = Envelope::trace_convex(&m0, &m1, TraceOptions::default()).unwrap();
        let jm = env_mm.jet(0.3).unwrap();
        let dm = directions(&jm).unwrap();
        // Plane (n, d) in metres is (n, 1e3·d) in millimetres, up to a factor.
        for (a, b) in d.iter().zip(&dm) {
            let a_mm = DVec4::new(a.x, a.y, a.z, 1e3 * a.w);
            let r = b.length() / a_mm.length();
            assert!((a_mm * r - *b).length() <= 1e-9 * b.length(), "{a_mm} {b}");
        }
    }

    #[test]
    fn minimize_finds_a_quadratic_minimum() {
        let (x, v) = minimize(
            |x| (x[0] - 1.0).powi(2) + 3.0 * (x[1] + 2.0).powi(2) + 0.5,
            [0.0, 0.0],
            0.1,
            400,
        );
        assert!(
            (x[0] - 1.0).abs() < 1e-2 && (x[1] + 2.0).abs() < 1e-2,
            "{x:?}"
        );
        assert!((v - 0.5).abs() < 1e-3);
    }

    #[test]
    fn minimize_survives_nan_and_infinity() {
        let (x, v) = minimize(
            |x| {
                if x[0] > 0.05 {
                    f64::NAN
                } else {
                    x[0].abs() + x[1].abs()
                }
            },
            [0.0, 0.0],
            0.1,
            100,
        );
        assert!(v.is_finite() && x[0] <= 0.05);
    }
}
