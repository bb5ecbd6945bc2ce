//! Transient response to the sudden start of the flow (the paper's §4 procedure), with an
//! adaptive embedded Runge–Kutta scheme instead of explicit Euler.
//!
//! Capsule nodes are material points: `dx_j/dt = v(x_j)`. Drop nodes move with the normal
//! velocity, `dx_j/dt = (v·n) n`, and are redistributed along the meridian after every accepted
//! step. Time integration: Bogacki–Shampine 3(2) with a PI step-size controller; near the
//! steady state the step is limited by stability (Δt ≲ Ω Δs, the paper's bound) and the
//! error controller finds that limit by itself, so no user tuning is needed.

use crate::model::Problem;
use crate::redistribute::redistribute;

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The surface velocity fell below the tolerance.
    Steady,
    /// The capsule keeps deforming: stretch past the threshold, or growth up to t-max.
    Burst,
    /// A numerical failure (NaN, tangled or crossed meridian, step-size collapse).
    Failed,
}

impl Status {
    /// Lower-case name used in the outputs.
    pub fn name(self) -> &'static str {
        match self {
            Status::Steady => "steady",
            Status::Burst => "burst",
            Status::Failed => "failed",
        }
    }
}

/// Settings of a transient run.
#[derive(Debug, Clone, Copy)]
pub struct TransientOptions {
    /// Final time (units 1/G).
    pub t_max: f64,
    /// Steady when max |v| (capsule) or max |v·n| (drop) is below this (units Gd).
    pub tol: f64,
    /// Burst when max λ_s (capsule) or a/A (drop) exceeds this.
    pub burst_stretch: f64,
    /// Relative local error tolerance of the integrator.
    pub rtol: f64,
    /// Absolute local error tolerance of the integrator (units d).
    pub atol: f64,
}

impl Default for TransientOptions {
    fn default() -> Self {
        TransientOptions {
            t_max: 50.0,
            tol: 1e-6,
            burst_stretch: 4.0,
            rtol: 1e-6,
            atol: 1e-8,
        }
    }
}

/// One recorded instant.
#[derive(Debug, Clone, Copy)]
pub struct HistoryPoint {
    /// Time.
    pub t: f64,
    /// Deformation D.
    pub deformation: f64,
    /// σ_ss at the equator.
    pub equator_tension: f64,
    /// Max surface speed (normal speed for a drop).
    pub max_speed: f64,
    /// Largest meridional stretch.
    pub max_stretch: f64,
}

/// Outcome of a transient run.
#[derive(Debug, Clone)]
pub struct TransientResult {
    /// Why it stopped.
    pub status: Status,
    /// The reason, in words.
    pub reason: String,
    /// Final node positions.
    pub x: Vec<f64>,
    /// Final node radii.
    pub r: Vec<f64>,
    /// History, one point per accepted step.
    pub history: Vec<HistoryPoint>,
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Velocity evaluations.
    pub evaluations: usize,
    /// Simulated time.
    pub time: f64,
}

/// Node velocity for the integrator and the speed used by the steady test.
fn rate(problem: &Problem, y: &[f64]) -> (Vec<f64>, f64, HistoryPoint) {
    let m = problem.nodes();
    let (x, r) = y.split_at(m);
    let ev = problem.evaluate(x, r);
    let (vx, vr) = &ev.velocity;
    let mut dy = vec![0.0; 2 * m];
    let mut speed: f64 = 0.0;
    for j in 0..m {
        if problem.law.is_fluid() {
            let (nx, nr) = ev.geometry.normal[j];
            let vn = vx[j] * nx + vr[j] * nr;
            dy[j] = vn * nx;
            dy[m + j] = vn * nr;
            speed = speed.max(vn.abs());
        } else {
            dy[j] = vx[j];
            dy[m + j] = vr[j];
            speed = speed.max(vx[j].hypot(vr[j]));
        }
    }
    let point = HistoryPoint {
        t: 0.0,
        deformation: problem.deformation(x, r),
        equator_tension: problem.equator_tension(&ev.membrane),
        max_speed: speed,
        max_stretch: stretch_measure(problem, x, r, &ev.membrane),
    };
    (dy, speed, point)
}

/// Stretch compared with the burst threshold: max λ_s for a capsule, a/A for a drop.
fn stretch_measure(
    problem: &Problem,
    x: &[f64],
    r: &[f64],
    m: &crate::load::MembraneState,
) -> f64 {
    if problem.law.is_fluid() {
        problem.semi_axes(x, r).0 / problem.shape.a
    } else {
        problem.max_stretch(m)
    }
}

/// A failure of the meridian, if any: NaN, a node off the quarter plane, or crossed segments.
pub fn meridian_defect(x: &[f64], r: &[f64]) -> Option<String> {
    if x.iter().chain(r).any(|v| !v.is_finite()) {
        return Some("non-finite node position (NaN or inf)".into());
    }
    if let Some(j) = (0..x.len()).find(|&j| x[j] <= 0.0 || r[j] <= 0.0) {
        return Some(format!(
            "node {j} left the quarter plane (x = {:.3e}, r = {:.3e})",
            x[j], r[j]
        ));
    }
    let n = x.len();
    for i in 0..n.saturating_sub(1) {
        for j in i + 2..n - 1 {
            if segments_cross(
                (x[i], r[i]),
                (x[i + 1], r[i + 1]),
                (x[j], r[j]),
                (x[j + 1], r[j + 1]),
            ) {
                return Some(format!("self-crossing meridian (segments {i} and {j})"));
            }
        }
    }
    None
}

fn segments_cross(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> bool {
    let orient = |p: (f64, f64), q: (f64, f64), s: (f64, f64)| {
        (q.0 - p.0) * (s.1 - p.1) - (q.1 - p.1) * (s.0 - p.0)
    };
    let (d1, d2) = (orient(a, b, c), orient(a, b, d));
    let (d3, d4) = (orient(c, d, a), orient(c, d, b));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

fn axpy(y: &[f64], terms: &[(f64, &[f64])]) -> Vec<f64> {
    let mut out = y.to_vec();
    for (c, k) in terms {
        for (o, v) in out.iter_mut().zip(k.iter()) {
            *o += c * v;
        }
    }
    out
}

/// Runs the transient from the reference shape until steady, burst, failure or t-max.
/// `observe` is called after every accepted step (for progress display).
pub fn run_transient(
    problem: &Problem,
    opts: &TransientOptions,
    observe: &mut dyn FnMut(&HistoryPoint),
) -> TransientResult {
    let (x0, r0) = problem.reference_positions();
    let m = problem.nodes();
    let mut y: Vec<f64> = x0.iter().chain(&r0).copied().collect();
    let (mut k1, mut speed, mut point) = rate(problem, &y);
    let mut evaluations = 1;
    let mut history = vec![point];
    let mut t = 0.0;
    // Initial step: a fraction of the stability bound Ω Δs_min.
    let ds_min = problem
        .reference
        .metric
        .iter()
        .fold(f64::INFINITY, |a, &b| a.min(b))
        * std::f64::consts::PI
        / (2.0 * m as f64);
    let mut h = (0.1 * problem.capillary_number.min(1.0) * ds_min).max(1e-9);
    let mut err_prev: f64 = 1.0;
    let (mut steps, mut rejected) = (0, 0);
    let finish = |status, reason: String, y: &[f64], history, steps, rejected, evaluations, t| {
        TransientResult {
            status,
            reason,
            x: y[..m].to_vec(),
            r: y[m..].to_vec(),
            history,
            steps,
            rejected,
            evaluations,
            time: t,
        }
    };
    loop {
        if speed < opts.tol {
            let reason = format!("max surface speed {speed:.2e} below tol {:.1e}", opts.tol);
            return finish(Status::Steady, reason, &y, history, steps, rejected, evaluations, t);
        }
        if point.max_stretch > opts.burst_stretch {
            let reason = format!(
                "stretch {:.3} passed the burst threshold {}",
                point.max_stretch, opts.burst_stretch
            );
            return finish(Status::Burst, reason, &y, history, steps, rejected, evaluations, t);
        }
        if t >= opts.t_max {
            let (status, reason) = verdict_at_t_max(&history, opts.t_max);
            return finish(status, reason, &y, history, steps, rejected, evaluations, t);
        }
        if h < 1e-12 {
            let reason = format!("step size collapsed to {h:.1e} at t = {t:.4}");
            return finish(Status::Failed, reason, &y, history, steps, rejected, evaluations, t);
        }
        h = h.min(opts.t_max - t).max(1e-14);
        // Bogacki–Shampine 3(2), first same as last.
        let y2 = axpy(&y, &[(0.5 * h, &k1)]);
        let (k2, _, _) = rate(problem, &y2);
        let y3 = axpy(&y, &[(0.75 * h, &k2)]);
        let (k3, _, _) = rate(problem, &y3);
        let mut yn = axpy(&y, &[(2.0 / 9.0 * h, &k1), (h / 3.0, &k2), (4.0 / 9.0 * h, &k3)]);
        let (mut k4, mut s4, mut p4) = rate(problem, &yn);
        evaluations += 3;
        let mut err: f64 = 0.0;
        for i in 0..2 * m {
            let e = h * (-5.0 / 72.0 * k1[i] + 1.0 / 12.0 * k2[i] + 1.0 / 9.0 * k3[i]
                - 0.125 * k4[i]);
            let sc = opts.atol + opts.rtol * y[i].abs().max(yn[i].abs());
            err = err.max((e / sc).abs());
        }
        if !err.is_finite() || err > 1.0 {
            rejected += 1;
            h *= if err.is_finite() {
                (0.9 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.9)
            } else {
                0.1
            };
            continue;
        }
        if problem.law.is_fluid() {
            let (xs, rs) = yn.split_at(m);
            let (xn, rn) = redistribute(problem, xs, rs);
            yn = xn.into_iter().chain(rn).collect();
            (k4, s4, p4) = rate(problem, &yn);
            evaluations += 1;
        }
        if let Some(defect) = meridian_defect(&yn[..m], &yn[m..]) {
            let reason = format!("{defect} at t = {:.4}", t + h);
            return finish(Status::Failed, reason, &y, history, steps, rejected, evaluations, t);
        }
        t += h;
        steps += 1;
        y = yn;
        k1 = k4;
        speed = s4;
        point = HistoryPoint { t, ..p4 };
        history.push(point);
        observe(&point);
        // PI controller (Gustafsson), exponents for a 3rd-order pair.
        let e = err.max(1e-10);
        let fac = 0.9 * e.powf(-0.7 / 3.0) * err_prev.powf(0.4 / 3.0);
        h *= fac.clamp(0.2, 5.0);
        err_prev = e;
    }
}

/// At t-max: burst if the deformation still grows over the last tenth of the run.
fn verdict_at_t_max(history: &[HistoryPoint], t_max: f64) -> (Status, String) {
    let last = history.last().copied().expect("history has the initial point");
    let earlier = history
        .iter()
        .rev()
        .find(|p| p.t <= 0.9 * t_max)
        .copied()
        .unwrap_or(history[0]);
    let growth = last.deformation - earlier.deformation;
    if growth > 1e-3 * last.deformation.abs().max(1e-3) {
        (
            Status::Burst,
            format!(
                "deformation still growing at t-max = {t_max} (D from {:.4} to {:.4} over the last 10%)",
                earlier.deformation, last.deformation
            ),
        )
    } else {
        (
            Status::Failed,
            format!(
                "no steady state by t-max = {t_max} (max speed {:.2e})",
                last.max_speed
            ),
        )
    }
}
