//! Pseudo-arc-length continuation (Keller 1977; Allgower & Georg 1990, Numerical Continuation
//! Methods, ch. 2; Seydel 2010, Practical Bifurcation and Stability Analysis, §4.4) of the
//! harmonic-balance solutions y = (c, ν) of R(c, ν) = 0 in the frequency ratio ν:
//!
//! ```text
//!   tangent:    [R_c  R_ν] t = 0,  |t| = 1,  t · t_prev > 0
//!   predictor:  y_p = y_k + Δs t
//!   corrector:  R(y) = 0,  t · (y − y_p) = 0        (Newton on the bordered system)
//! ```
//!
//! Through a turning point ν(s) turns back while the curve goes on, so the branch is followed
//! past the jumps of a sweep. Step control: Δs grows by 1.3 after a corrector of ≤ 3 iterations
//! and shrinks by 0.7 after ≥ 6, is halved after a failure or when the tangent turns by more
//! than ~25°, and is bounded by [Δs_min, Δs_max].

use nalgebra::{DMatrix, DVector};

use super::harmonic_balance::HarmonicBalance;

/// Settings of one continuation run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContinuationOptions {
    /// Frequency ratio ν of the first point.
    pub start: f64,
    /// Frequency ratio ν where the branch ends (above or below `start`: the direction).
    pub end: f64,
    /// Largest arc-length step Δs_max (in the units of (c, ν)).
    pub max_step: f64,
    /// Smallest arc-length step before giving up.
    pub min_step: f64,
    /// Most points on the branch.
    pub max_points: usize,
}

/// One point of the branch.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchPoint {
    /// Harmonic coefficients c.
    pub coefficients: Vec<f64>,
    /// Frequency ratio ν.
    pub nu: f64,
    /// dν/ds of the unit tangent (its sign changes at a turning point).
    pub dnu_ds: f64,
    /// Arc length s from the first point.
    pub arc_length: f64,
}

/// Why a branch ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BranchEnd {
    /// Reached `end`.
    Complete,
    /// Turned back past `start`.
    LeftRange,
    /// Ran onto a branch found before (the same curve from its other end).
    Joined,
    /// The corrector failed at the smallest step, at this ν.
    Stalled(f64),
    /// `max_points` reached at this ν.
    TooManyPoints(f64),
}

/// The branch from `first` (a solution at options.start) towards options.end, stopping where
/// it runs onto a point of `known` (another branch's points).
pub fn continue_branch(
    hb: &HarmonicBalance,
    first: Vec<f64>,
    o: &ContinuationOptions,
    known: &[BranchPoint],
) -> (Vec<BranchPoint>, BranchEnd) {
    let n = hb.unknowns();
    let direction = (o.end - o.start).signum();
    let beyond = |nu: f64, edge: f64| direction * (nu - edge) >= 0.0;
    let mut y = DVector::from_iterator(n + 1, first.iter().copied().chain([o.start]));
    let mut t = DVector::zeros(n + 1);
    t[n] = direction;
    t = tangent(hb, &y, &t).unwrap_or(t);
    let mut points = vec![point(&y, &t, 0.0)];
    let (mut ds, mut s) = (o.max_step, 0.0);
    while points.len() < o.max_points {
        match corrector(hb, &y, &t, ds) {
            Some((y_new, iterations)) => {
                let Some(t_new) = tangent(hb, &y_new, &t) else {
                    ds *= 0.5;
                    continue;
                };
                if t_new.dot(&t) < 0.9 && ds > o.min_step {
                    ds *= 0.5;
                    continue;
                }
                s += (&y_new - &y).norm();
                for (edge, end) in [(o.end, BranchEnd::Complete), (o.start, BranchEnd::LeftRange)] {
                    let crossed = if end == BranchEnd::Complete {
                        beyond(y_new[n], edge)
                    } else {
                        !beyond(y_new[n], edge)
                    };
                    if crossed {
                        let last = land_on(hb, &y, &y_new, edge);
                        points.push(point(&last.unwrap_or(y_new), &t_new, s));
                        return (points, end);
                    }
                }
                points.push(point(&y_new, &t_new, s));
                if on_known(&y_new, known, 0.05 * o.max_step) {
                    return (points, BranchEnd::Joined);
                }
                (y, t) = (y_new, t_new);
                ds = match iterations {
                    0..=3 => (1.3 * ds).min(o.max_step),
                    6.. => (0.7 * ds).max(o.min_step),
                    _ => ds,
                };
            }
            None if ds > o.min_step => ds = (0.5 * ds).max(o.min_step),
            None => return (points, BranchEnd::Stalled(y[n])),
        }
    }
    (points, BranchEnd::TooManyPoints(y[n]))
}

/// Whether y lies within `tolerance` of the polyline through the points of `known`.
fn on_known(y: &DVector<f64>, known: &[BranchPoint], tolerance: f64) -> bool {
    let as_vector =
        |p: &BranchPoint| DVector::from_iterator(y.len(), p.coefficients.iter().copied().chain([p.nu]));
    known.windows(2).any(|w| {
        let (a, b) = (as_vector(&w[0]), as_vector(&w[1]));
        let ab = &b - &a;
        let along = ((y - &a).dot(&ab) / ab.norm_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        (y - (&a + ab * along)).norm() < tolerance
    })
}

/// A branch point from y = (c, ν) and its tangent.
fn point(y: &DVector<f64>, t: &DVector<f64>, arc_length: f64) -> BranchPoint {
    let n = y.len() - 1;
    BranchPoint { coefficients: y.as_slice()[..n].to_vec(), nu: y[n], dnu_ds: t[n], arc_length }
}

/// The bordered Jacobian [R_c R_ν; bᵀ].
fn bordered(hb: &HarmonicBalance, y: &DVector<f64>, border: &DVector<f64>) -> DMatrix<f64> {
    let n = y.len() - 1;
    let (jc, jnu) = hb.jacobian(&y.as_slice()[..n], y[n]);
    let mut a = DMatrix::zeros(n + 1, n + 1);
    a.view_mut((0, 0), (n, n)).copy_from(&jc);
    a.view_mut((0, n), (n, 1)).copy_from(&jnu);
    a.view_mut((n, 0), (1, n + 1)).copy_from(&border.transpose());
    a
}

/// The unit tangent at y oriented along `previous`: [R_c R_ν; previousᵀ] t = (0, 1).
fn tangent(hb: &HarmonicBalance, y: &DVector<f64>, previous: &DVector<f64>) -> Option<DVector<f64>> {
    let n = y.len() - 1;
    let mut rhs = DVector::zeros(n + 1);
    rhs[n] = 1.0;
    let t = bordered(hb, y, previous).lu().solve(&rhs)?;
    let norm = t.norm();
    (norm.is_finite() && norm > 0.0).then(|| t / norm)
}

/// The corrected point from the predictor y + Δs t, and the Newton iterations it took.
fn corrector(
    hb: &HarmonicBalance,
    y: &DVector<f64>,
    t: &DVector<f64>,
    ds: f64,
) -> Option<(DVector<f64>, usize)> {
    let n = y.len() - 1;
    let predicted = y + t * ds;
    let mut z = predicted.clone();
    for iteration in 1..=10 {
        let r = hb.residual(&z.as_slice()[..n], z[n]);
        let mut full = DVector::zeros(n + 1);
        full.rows_mut(0, n).copy_from(&r);
        full[n] = t.dot(&(&z - &predicted));
        let step = bordered(hb, &z, t).lu().solve(&full)?;
        z -= &step;
        if !z.iter().all(|v| v.is_finite()) || z[n] <= 0.0 {
            return None;
        }
        if step.norm() <= 1e-10 * (1.0 + z.norm()) {
            let r = hb.residual(&z.as_slice()[..n], z[n]);
            return (r.norm() <= 1e-8 * (1.0 + z.norm())).then_some((z, iteration));
        }
    }
    None
}

/// The solution at ν = `end` between two branch points a (below) and b (beyond), by Newton at
/// fixed ν from the linear interpolation.
fn land_on(hb: &HarmonicBalance, a: &DVector<f64>, b: &DVector<f64>, end: f64) -> Option<DVector<f64>> {
    let n = a.len() - 1;
    let w = (end - a[n]) / (b[n] - a[n]);
    let guess: Vec<f64> = (0..n).map(|i| a[i] + w * (b[i] - a[i])).collect();
    let c = hb.solve(&guess, end)?;
    Some(DVector::from_iterator(n + 1, c.into_iter().chain([end])))
}
