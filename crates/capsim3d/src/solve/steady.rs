//! Steady shapes in extensional flows by Newton–Krylov on the shape: the membrane is at rest,
//! `v(X) = 0` at every material point. The single layer has no flux, so the shapes inflated to
//! other volumes are at rest too: as the axisymmetric solver, a uniform normal velocity μn
//! with its multiplier μ joins the residual and the volume `V = V₀` the equations; μ must
//! vanish at a true steady state (a root with μ ≠ 0 is refused). The Jacobian–vector
//! products are forward differences of the velocity; the linear systems are solved by
//! GMRES (restarted only past `restart` products) to a relative residual `forcing` (inexact Newton, Eisenstat–Walker's
//! idea in its simplest fixed form); the step is halved until the residual decreases.
//! Rotations of the labels (and about the axis of a uniaxial flow) leave the equations
//! invariant: the Jacobian is singular along them, and GMRES, started from zero, takes the
//! step without a component along its null space.

use crate::capsule::Problem;
use crate::geometry::sht::{triangle_index, Coefficients};
use crate::geometry::surface::Surface;
use crate::geometry::vector::{cross, dot, mat_vec, norm, sub, Vec3};
use capsim_core::budget::Deadline;
use capsim_core::error::CapsimError;
use capsim_core::newton::{
    self, Gmres, LinearSolve, NewtonOptions, NewtonReport, NewtonSystem, Residual,
};
use capsim_core::outcome::Status;

/// The largest normal speed |v·n| (units Gd) at which a transient from rest hands its shape
/// to Newton (`run3d --steady`, `capsim.Problem3d.steady`): close enough for quadratic
/// convergence, long before the transient's own slow approach (or its departure from an
/// unstable state).
pub const TRANSIENT_HANDOVER: f64 = 1e-2;

/// Options of the steady solve.
#[derive(Debug, Clone, Copy)]
pub struct SteadyOptions {
    /// Converged when the largest speed of the shape's degree-p expansion of `v + μn + Σ νG`
    /// at the material points is below this (units Gd).
    pub tol: f64,
    /// Most Newton steps.
    pub max_newton: usize,
    /// GMRES's relative residual per Newton step.
    pub forcing: f64,
    /// GMRES restart length and most products per Newton step (default 1000, ≥ the unknowns
    /// up to p = 17: no restart, which would lose the Krylov space that resolves the
    /// near-neutral modes of a hoop-compressed shape; docs/defaults.md).
    pub restart: usize,
    /// Most Jacobian–vector products per Newton step.
    pub max_products: usize,
    /// Largest accepted |μ| and gauge multiplier: at a discrete steady state they measure the
    /// discretisation's flux and equivariance errors, which shrink spectrally with p
    /// (docs/defaults.md); a root needing more is refused as spurious.
    pub max_multiplier: f64,
    /// Wall-clock limit and interrupts, checked before every Newton step.
    pub deadline: Deadline,
}

impl Default for SteadyOptions {
    fn default() -> Self {
        SteadyOptions {
            tol: 1e-8,
            max_newton: 30,
            forcing: 1e-3,
            restart: 1000,
            max_products: 2000,
            max_multiplier: 1e-4,
            deadline: Deadline::none(),
        }
    }
}

/// The outcome of a steady solve.
#[derive(Debug, Clone)]
pub struct SteadyResult {
    /// `Steady` when the largest speed fell below `tol` with vanishing multipliers, else
    /// `Failed` (the reason says why).
    pub status: Status,
    /// What happened.
    pub reason: String,
    /// The last shape.
    pub surface: Surface,
    /// Its Ω (the control's, or the unknown's with a half-length control).
    pub ca: f64,
    /// The largest material speed after each Newton step (the first: at the start).
    pub speeds: Vec<f64>,
    /// The volume multiplier μ.
    pub volume_multiplier: f64,
    /// The gauge multipliers (label rotations, flow-symmetric rotations and translations).
    pub gauge_multipliers: Vec<f64>,
    /// Velocity evaluations used.
    pub evaluations: usize,
}

impl SteadyResult {
    /// True when Newton–Krylov found the steady shape.
    pub fn converged(&self) -> bool {
        self.status == Status::Steady
    }
}

/// The independent coefficients (the sin of order 0 is always zero) as one vector.
fn pack(surface: &Surface) -> Vec<f64> {
    let mut v = Vec::new();
    for c in &surface.position {
        for n in 0..=c.degree {
            for m in 0..=n {
                let k = triangle_index(n, m);
                v.push(c.cos[k]);
                if m > 0 {
                    v.push(c.sin[k]);
                }
            }
        }
    }
    v
}

fn unpack(degree: usize, v: &[f64]) -> Surface {
    let mut it = v.iter().copied();
    let component = |it: &mut dyn Iterator<Item = f64>| {
        let mut c = Coefficients::zeros(degree);
        for n in 0..=degree {
            for m in 0..=n {
                let k = triangle_index(n, m);
                c.cos[k] = it.next().unwrap_or(0.0);
                if m > 0 {
                    c.sin[k] = it.next().unwrap_or(0.0);
                }
            }
        }
        c
    };
    let x = component(&mut it);
    let y = component(&mut it);
    let z = component(&mut it);
    Surface {
        position: [x, y, z],
    }
}

/// The directions along which the steady equations are (nearly) invariant, each a fixed
/// velocity field at the material points, with a gauge condition `⟨X − X₀, G⟩ = 0` against
/// the start X₀ and a multiplier that must vanish at the solution: the rotations of the
/// labels (an elastic membrane relabelled by a rotation of its reference sphere carries the
/// same tensions: three fields `X_θ θ̇ + X_φ φ̇` for `ŷ̇ = a × ŷ`), the rigid rotations that
/// commute with the flow's gradient (about the axis of a uniaxial flow) and the translations
/// along its null space (z in planar extension).
struct Gauge {
    fields: Vec<Vec<Vec3>>,
    start: Vec<Vec3>,
    weights: Vec<f64>,
}

impl Gauge {
    fn new(capsule: &Problem, start: &Surface) -> Self {
        let transform = capsule.transform();
        let grid = transform.grid();
        let geometry = start.geometry(transform);
        let mut fields = Vec::new();
        for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
            let field = (0..grid.len())
                .map(|k| {
                    let (t, p) = grid.angles(k);
                    let label = [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()];
                    let e_theta = [t.cos() * p.cos(), t.cos() * p.sin(), -t.sin()];
                    let e_phi = [-p.sin(), p.cos(), 0.0];
                    let motion = cross(axis, label);
                    let (dt, dp) = (dot(motion, e_theta), dot(motion, e_phi) / t.sin());
                    let g = &geometry.points[k];
                    [0, 1, 2].map(|c| g.d_theta[c] * dt + g.d_phi[c] * dp)
                })
                .collect();
            fields.push(field);
        }
        let l = capsule.flow().gradient;
        let points: Vec<Vec3> = geometry.points.iter().map(|g| g.position).collect();
        for omega in null_space(&|w: Vec3| commutator(w, &l)) {
            fields.push(points.iter().map(|x| cross(omega, *x)).collect());
        }
        for c in null_space(&|w: Vec3| {
            let v = mat_vec(&l, w);
            [[v[0], v[1], v[2]], [0.0; 3], [0.0; 3]]
        }) {
            fields.push(vec![c; points.len()]);
        }
        let weights = (0..grid.len())
            .map(|k| grid.sphere_weight(k / grid.n_phi()))
            .collect();
        Gauge {
            fields,
            start: points,
            weights,
        }
    }
}

/// `[W, L]` for `W = ω×`, as a 3×3 matrix.
fn commutator(w: Vec3, l: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let skew = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = (0..3)
                .map(|k| skew[i][k] * l[k][j] - l[i][k] * skew[k][j])
                .sum();
        }
    }
    out
}

/// An orthonormal basis of the vectors ω with `map(ω) = 0` (to 1e-12 of the map's size), by
/// the eigenvectors of the 3×3 Gram matrix `MᵀM`.
fn null_space(map: &dyn Fn(Vec3) -> [[f64; 3]; 3]) -> Vec<Vec3> {
    let basis = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let columns: Vec<Vec<f64>> = basis
        .iter()
        .map(|&e| map(e).iter().flatten().copied().collect())
        .collect();
    let gram = [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            columns[i]
                .iter()
                .zip(&columns[j])
                .map(|(a, b)| a * b)
                .sum::<f64>()
        })
    });
    let scale = gram[0][0] + gram[1][1] + gram[2][2];
    let matrix = faer::Mat::from_fn(3, 3, |i, j| gram[i][j]);
    let Ok(eigen) = matrix.self_adjoint_eigen(faer::Side::Lower) else {
        return vec![];
    };
    let (values, vectors) = (eigen.S(), eigen.U());
    (0..3)
        .filter(|&k| values[k].abs() <= 1e-12 * scale.max(1e-300))
        .map(|k| [vectors[(0, k)], vectors[(1, k)], vectors[(2, k)]])
        .collect()
}

/// What fixes the point on the branch: Ω itself, or (continuation through a fold) the
/// half-length `ℓ(X) = (3/4π)∫ (X·ê)(ŷ·ê) dΩ_ŷ` along the stretching axis ê, with Ω an unknown.
/// ℓ is linear in X and is the semi-axis a of an ellipsoid `X = (a ŷ·ê) ê + …` (1 for the
/// reference sphere with its standard labels; near 1 with clustered labels); it grows
/// monotonically along the branch, through the fold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Control {
    /// Ω fixed.
    CapillaryNumber(f64),
    /// ℓ(X) = `value` along `axis` (unit), Ω free.
    HalfLength {
        /// ê.
        axis: Vec3,
        /// The imposed ℓ.
        value: f64,
    },
}

/// The half-length ℓ(X) of [`Control::HalfLength`] along the unit vector `axis`.
pub fn half_length(capsule: &Problem, surface: &Surface, axis: Vec3) -> f64 {
    let transform = capsule.transform();
    let grid = transform.grid();
    let points = transform.synthesise_many(&surface.position);
    let sum: f64 = points
        .iter()
        .enumerate()
        .map(|(k, x)| {
            let (t, p) = grid.angles(k);
            let label = [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()];
            grid.sphere_weight(k / grid.n_phi()) * dot(*x, axis) * dot(label, axis)
        })
        .sum();
    3.0 * sum / (4.0 * std::f64::consts::PI)
}

/// The steady equations at one point of the branch. The unknowns are the shape's
/// coefficients, μ, the νₖ and (with a half-length control) Ω; the residual is
/// `(v + μn + Σ νₖGₖ as coefficients, (V − V₀)/V₀, ⟨X − X₀, Gₖ⟩, ℓ(X) − ℓ₀)`.
struct System<'a> {
    capsule: &'a Problem,
    gauge: Gauge,
    volume: f64,
    control: Control,
}

impl System<'_> {
    /// The unknowns after the shape: μ, the νₖ and Ω when it is free.
    fn extra(&self) -> usize {
        1 + self.gauge.fields.len() + usize::from(self.free())
    }

    fn free(&self) -> bool {
        matches!(self.control, Control::HalfLength { .. })
    }

    /// The unknowns of `surface` at `ca` (Ω is used only when it is free).
    fn unknowns(&self, surface: &Surface, ca: f64) -> Vec<f64> {
        let mut y = pack(surface);
        y.extend(std::iter::repeat_n(0.0, 1 + self.gauge.fields.len()));
        if self.free() {
            y.push(ca);
        }
        y
    }

    fn ca(&self, unknowns: &[f64]) -> f64 {
        match self.control {
            Control::CapillaryNumber(omega) => omega,
            Control::HalfLength { .. } => unknowns[unknowns.len() - 1],
        }
    }

    /// The residual and the largest speed of the shape's expansion.
    fn residual(&self, unknowns: &[f64]) -> (Vec<f64>, f64) {
        let capsule = self.capsule;
        let gauge = &self.gauge;
        let p = capsule.transform().degree();
        let (shape, multipliers) = unknowns.split_at(unknowns.len() - self.extra());
        let surface = unpack(p, shape);
        let omega = self.ca(unknowns);
        if !(omega.is_finite() && omega > 0.0) {
            return (vec![f64::NAN; unknowns.len()], f64::NAN);
        }
        let v = capsule.velocity_at(&surface, omega);
        let geometry = surface.geometry(capsule.transform());
        let corrected: Vec<Vec3> = (0..v.velocity.len())
            .map(|k| {
                [0, 1, 2].map(|c| {
                    let gauge_part: f64 = gauge
                        .fields
                        .iter()
                        .zip(&multipliers[1..])
                        .map(|(f, nu)| nu * f[k][c])
                        .sum();
                    v.velocity[k][c] + multipliers[0] * geometry.points[k].normal[c] + gauge_part
                })
            })
            .collect();
        let rate = Surface::from_grid(capsule.transform(), &corrected);
        // The speed of the shape's expansion of degree p (what a time step integrates): the
        // grid velocity beyond degree p is not an unknown's to cancel.
        let speed = capsule
            .transform()
            .synthesise_many(&rate.position)
            .iter()
            .map(|u| norm(*u))
            .fold(0.0, f64::max);
        let mut r = pack(&rate);
        r.push(geometry.volume() / self.volume - 1.0);
        for field in &gauge.fields {
            let projection: f64 = (0..field.len())
                .map(|k| {
                    gauge.weights[k]
                        * dot(sub(geometry.points[k].position, gauge.start[k]), field[k])
                })
                .sum();
            r.push(projection);
        }
        if let Control::HalfLength { axis, value } = self.control {
            r.push(half_length(capsule, &surface, axis) - value);
        }
        (r, speed)
    }
}

/// The largest residual of the constraints (volume, gauges, the branch's control): the last
/// `extra` entries of the residual.
fn constraints_of(r: &[f64], extra: usize) -> f64 {
    r[r.len() - extra..]
        .iter()
        .map(|c| c.abs())
        .fold(0.0, f64::max)
}

/// The steady equations as the engine's Newton method sees them: the measure is the largest
/// speed, the constraints are converged too, the Jacobian is GMRES over forward differences
/// of the residual, and only a decrease of the residual is accepted.
struct Krylov<'a> {
    system: &'a System<'a>,
    options: &'a SteadyOptions,
}

impl NewtonSystem for Krylov<'_> {
    fn residual(&self, w: &[f64]) -> Residual {
        let (values, measure) = self.system.residual(w);
        Residual { values, measure }
    }

    fn linearise<'s>(&'s self, w: &[f64], f: &Residual) -> Box<dyn LinearSolve + 's> {
        let (y, base) = (w.to_vec(), f.values.clone());
        let y_norm = two_norm(&y);
        let apply = move |v: &[f64]| -> Vec<f64> {
            let h = 1e-7 * (1.0 + y_norm) / two_norm(v).max(1e-300);
            let shifted: Vec<f64> = y.iter().zip(v).map(|(a, b)| a + h * b).collect();
            let (rs, _) = self.system.residual(&shifted);
            rs.iter().zip(&base).map(|(a, b)| (a - b) / h).collect()
        };
        let o = self.options;
        Box::new(Gmres::new(apply, o.forcing, o.restart, o.max_products))
    }

    fn full_step_growth(&self) -> Option<f64> {
        None
    }

    fn converged(&self, f: &Residual, tol: f64) -> bool {
        f.measure < tol && constraints_of(&f.values, self.system.extra()) < tol
    }
}

fn two_norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// The steady shape of `capsule` from `start` (e.g. a transient's shape on its way), with the
/// reference shape's volume, at the capsule's Ω.
pub fn steady_state(capsule: &Problem, start: &Surface, options: &SteadyOptions) -> SteadyResult {
    let control = Control::CapillaryNumber(capsule.capillary_number());
    steady_state_controlled(capsule, start, capsule.capillary_number(), control, options)
}

/// Why Newton ended, in words: converged (the max speed and the constraints' residual
/// `constraints` below tol), out of steps, stagnated, or another `failure`.
fn newton_reason(
    report: &NewtonReport,
    failure: Option<CapsimError>,
    constraints: f64,
    options: &SteadyOptions,
) -> String {
    let speed = *report.residuals.last().expect("the start's residual");
    match failure {
        None => format!(
            "max speed {speed:.2e} and the constraints' residual {:.1e} below tol {:.1e}",
            constraints, options.tol
        ),
        Some(CapsimError::NewtonNotConverged { .. }) => format!(
            "{} Newton steps without convergence (max speed {speed:.2e})",
            options.max_newton
        ),
        Some(CapsimError::LineSearchFailed { .. }) => format!(
            "Newton stagnated at the max speed {speed:.2e} (tol {:.1e}) after {} steps: \
             the step does not reduce the residual (GMRES reached {:.1e})",
            options.tol,
            report.iterations(),
            report.linear_residual
        ),
        Some(e) => format!(
            "{e} after {} Newton steps (max speed {speed:.2e})",
            report.iterations()
        ),
    }
}

/// The steady shape with the point on the branch fixed by `control`, from `start` at
/// `start_ca` (the first guess of Ω when it is free).
pub fn steady_state_controlled(
    capsule: &Problem,
    start: &Surface,
    start_ca: f64,
    control: Control,
    options: &SteadyOptions,
) -> SteadyResult {
    let p = capsule.transform().degree();
    let system = System {
        capsule,
        gauge: Gauge::new(capsule, start),
        volume: capsule.reference().geometry(capsule.transform()).volume(),
        control,
    };
    let extra = system.extra();
    let krylov = Krylov {
        system: &system,
        options,
    };
    let newton = NewtonOptions {
        tol: options.tol,
        max_iterations: options.max_newton,
        min_damping: 1.0 / 64.0,
        deadline: options.deadline,
    };
    let (report, failure) =
        match newton::solve(&krylov, &system.unknowns(start, start_ca), None, &newton) {
            Ok(report) => (report, None),
            Err(failure) => (*failure.last, Some(failure.error)),
        };
    let (y, r) = (&report.solution, &report.residual);
    let speed = *report.residuals.last().expect("the start's residual");
    let reason = newton_reason(&report, failure, constraints_of(r, extra), options);
    let evaluations = report.statistics.residual_evaluations + report.statistics.linear_products;
    let ca = system.ca(y);
    let multipliers = y[y.len() - extra..y.len() - usize::from(system.free())].to_vec();
    let largest = multipliers.iter().map(|m| m.abs()).fold(0.0, f64::max);
    let constraints = constraints_of(r, extra);
    let converged =
        speed < options.tol && constraints < options.tol && largest <= options.max_multiplier;
    let reason = if speed < options.tol && constraints < options.tol && !converged {
        format!("a root with nonzero multipliers {multipliers:?}: not a steady state")
    } else {
        reason
    };
    SteadyResult {
        status: if converged {
            Status::Steady
        } else {
            Status::Failed
        },
        reason,
        surface: unpack(p, &y[..y.len() - extra]),
        ca,
        speeds: report.residuals.clone(),
        volume_multiplier: multipliers[0],
        gauge_multipliers: multipliers[1..].to_vec(),
        evaluations,
    }
}
