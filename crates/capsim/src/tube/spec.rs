//! A capsule in a straight tube as a specification, and its steady branch in Ca with the
//! observables of every point: what the front door builds from its keys and records.
//!
//! An uninflated capsule's membrane is compressed at small Ca (its rear, both tensions
//! negative), where a membrane without bending stiffness has no smooth steady branch, while at
//! larger Ca its steady state exists with the parallels alone compressed. So a capsule
//! inflated by less than [`PATH_PRESTRESS`] is reached from one inflated by that much: the
//! branch in Ca at [`PATH_PRESTRESS`] to the problem's Ca, then α lowered to the problem's
//! there ([`CapsuleInTube::steady_in_prestress`]), then the branch at the problem's α followed
//! down in Ca as far as it goes ([`CapsuleInTube::steady_down_in_ca`]).

use super::capsule::CapsuleInTube;
use super::steady::{capsule_in_straight_tube, TubeSteady};
use super::TubeResolution;
use crate::CapsimError;
use capsim_core::membrane::LawSpec;
use capsim_core::newton::NewtonOptions;

/// Material points on the whole meridian accepted.
pub const TUBE_NODES_RANGE: std::ops::RangeInclusive<usize> = 8..=256;

/// A capsule on the axis of a straight tube.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TubeSpec {
    /// Confinement a/R (a the radius of the rest sphere, inflated if prestressed), in
    /// (0, [`MAX_CONFINEMENT`]]: from 1 on (no rest shape fits) the steady branch is reached by
    /// continuation in a/R; a problem built from rest needs a/R < 1.
    pub confinement: f64,
    /// The membrane law (a drop is refused: its steady state needs its own formulation).
    pub law: LawSpec,
    /// The inflation ratio α.
    pub prestress: f64,
    /// Ca = μV/E_s.
    pub ca: f64,
    /// Material points on the whole meridian.
    pub nodes: usize,
    /// The wall's and the particle's panels.
    pub resolution: TubeResolution,
    /// The viscosity ratio λ of the inner fluid to the outer, in [0, 1e4]: a motion's (a
    /// passage's) rate depends on it, a steady state does not (its membrane moves rigidly).
    pub viscosity_ratio: f64,
}

/// The viscosity ratios accepted.
pub const VISCOSITY_RATIO_RANGE: std::ops::RangeInclusive<f64> = 0.0..=1e4;

/// Refuses a viscosity ratio outside [`VISCOSITY_RATIO_RANGE`], naming the field.
pub fn check_viscosity_ratio(lambda: f64) -> Result<(), CapsimError> {
    if VISCOSITY_RATIO_RANGE.contains(&lambda) {
        Ok(())
    } else {
        Err(CapsimError::invalid(
            "viscosity_ratio",
            lambda,
            "a viscosity ratio λ in [0, 1e4]",
        ))
    }
}

/// One steady state of the branch with its observables.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TubePoint {
    /// Ca = μV/E_s.
    pub ca: f64,
    /// The capsule's velocity U/V.
    pub velocity: f64,
    /// Δp⁺ R/μV from the end pressures.
    pub extra_pressure_drop: f64,
    /// Δp⁺ R/μV by the reciprocal theorem.
    pub extra_pressure_drop_reciprocal: f64,
    /// The length L/2a (the axial extent over the rest diameter).
    pub length: f64,
    /// The width: the largest radius over a.
    pub width: f64,
    /// The front pole x(0) and the rear pole x(π), units R (centroid at 0).
    pub poles: [f64; 2],
    /// The narrowest gap to the wall, 1 − r_max (units R).
    pub gap: f64,
    /// The meridian's curvature at the front and rear poles times a (1 on the rest sphere;
    /// a negative rear curvature is a parachute).
    pub pole_curvatures: [f64; 2],
    /// True when the rear is concave (a parachute).
    pub parachute: bool,
    /// The side view's convex silhouette: its area over πa², and the deformation
    /// 1 − 2√(πA)/P of deformability cytometry (dclab's `area_um` and `deform`).
    pub projected_area: f64,
    /// 1 − circularity of the convex silhouette.
    pub deform: f64,
    /// The distance from the capsule to the nearer end section, units R: below
    /// [`crate::geometry::channel::END_DISTANCE`] the ends' disturbance at the capsule exceeds about 2e-10 of the flow
    /// (the record then says so).
    pub end_distance: f64,
    /// The volume multiplier μ (zero at a true steady state).
    pub volume_multiplier: f64,
    /// The smallest meridional and azimuthal tensions (units E_s): negative where the
    /// membrane is compressed.
    pub min_tensions: [f64; 2],
    /// Newton's iterations.
    pub iterations: usize,
}

impl TubeSpec {
    /// Checks the fields, naming the first one out of range.
    pub fn validate(&self) -> Result<(), CapsimError> {
        if matches!(self.law, LawSpec::Drop) {
            return Err(CapsimError::refused(
                "law",
                "drop",
                "a drop's steady motion in a tube needs its own formulation (not yet available); \
                 use neo-hookean, mooney or skalak",
            ));
        }
        if !TUBE_NODES_RANGE.contains(&self.nodes) {
            return Err(CapsimError::invalid(
                "nodes",
                self.nodes,
                "an integer in [8, 256] (material points on the whole meridian)",
            ));
        }
        if !(self.confinement > 0.0 && self.confinement <= MAX_CONFINEMENT) {
            return Err(CapsimError::invalid(
                "confinement",
                self.confinement,
                "a/R in (0, 1.2] (from 1 on reached by continuation in a/R)",
            ));
        }
        check_viscosity_ratio(self.viscosity_ratio)?;
        self.resolution.validate()
    }

    /// The problem and its rest meridian.
    pub fn build(&self) -> Result<(CapsuleInTube, Vec<f64>, Vec<f64>), CapsimError> {
        self.validate()?;
        let law = self.law.law_with_prestress(self.prestress)?;
        let (mut problem, x, r) =
            capsule_in_straight_tube(self.confinement, law, self.ca, self.nodes, &self.resolution)?;
        problem.set_viscosity_ratio(self.viscosity_ratio);
        Ok((problem, x, r))
    }

    /// The problem the steady branch is solved in, with its rest meridian: for a/R ≥ 1 the one
    /// built at [`CONFINEMENT_START`] (its wall, its rest sphere), whose rest radius the
    /// continuation in a/R then moves.
    pub fn branch_problem(&self) -> Result<(CapsuleInTube, Vec<f64>, Vec<f64>), CapsimError> {
        self.validate()?;
        if self.confinement >= 1.0 {
            let inside = TubeSpec {
                confinement: CONFINEMENT_START,
                ..*self
            };
            return inside.build();
        }
        self.build()
    }

    /// The steady branch at the specification's α from Ca = 10⁻³ to its Ca, each point
    /// observed; `progress` sees each point as it is solved. A capsule inflated by less than
    /// [`PATH_PRESTRESS`] is reached from one inflated by that much (module docs): its branch
    /// then runs from its Ca down to where it stops, its route says so.
    pub fn steady_branch(
        &self,
        options: &NewtonOptions,
        progress: &mut dyn FnMut(&TubePoint),
    ) -> Result<TubeBranch, CapsimError> {
        if self.confinement >= 1.0 {
            return self.branch_through_confinement(options, progress);
        }
        let (mut problem, x, r) = self.build()?;
        let a = self.confinement;
        let mut observed = |_: f64, s: &TubeSteady, p: &CapsuleInTube| progress(&p.observe(s, a));
        let (branch, route) = if self.prestress >= PATH_PRESTRESS {
            let branch = problem.steady_by_continuation((&x, &r), options, &mut observed)?;
            (branch, Route::InCa)
        } else {
            problem.set_law(self.law.law_with_prestress(PATH_PRESTRESS)?);
            let inflated = problem.steady_by_continuation((&x, &r), options, &mut |_, _, _| {})?;
            let top = last_state(inflated)?;
            let path = problem.steady_in_prestress(
                &self.law,
                (PATH_PRESTRESS, top.1),
                self.prestress,
                options,
            )?;
            let at = last_state(path)?.1;
            observed(self.ca, &at, &problem);
            let (branch, stopped) = problem.steady_down_in_ca(at, options, &mut observed)?;
            let lowest = branch[0].0;
            (branch, Route::FromInflated { lowest, stopped })
        };
        self.finish(problem, branch, route)
    }

    /// The branch of a capsule that does not fit the tube at rest (a/R ≥ 1): the steady state
    /// at [`CONFINEMENT_START`] and the specification's Ca, continued in a/R to the
    /// specification's (`CapsuleInTube::steady_in_confinement`), then followed down in Ca as
    /// far as it goes. The wall is cut for the capsule at [`CONFINEMENT_START`]; each point
    /// records its distance to the ends.
    fn branch_through_confinement(
        &self,
        options: &NewtonOptions,
        progress: &mut dyn FnMut(&TubePoint),
    ) -> Result<TubeBranch, CapsimError> {
        self.validate()?;
        let inside = TubeSpec {
            confinement: CONFINEMENT_START,
            ..*self
        };
        let start = inside.steady_branch(options, &mut |_| {})?;
        let mut problem = start.problem;
        let path = problem.steady_in_confinement(start.last, self.confinement, options)?;
        let at = last_state(path)?.1;
        let a = self.confinement;
        let mut observed = |_: f64, s: &TubeSteady, p: &CapsuleInTube| progress(&p.observe(s, a));
        observed(self.ca, &at, &problem);
        let (branch, stopped) = problem.steady_down_in_ca(at, options, &mut observed)?;
        let route = Route::InConfinement {
            from: CONFINEMENT_START,
            start: Box::new(start.route),
            lowest: branch[0].0,
            stopped,
        };
        self.finish(problem, branch, route)
    }

    /// The branch's points observed, the problem left at the specification's Ca.
    fn finish(
        &self,
        mut problem: CapsuleInTube,
        branch: Vec<(f64, TubeSteady)>,
        route: Route,
    ) -> Result<TubeBranch, CapsimError> {
        let a = self.confinement;
        let points = branch
            .iter()
            .map(|(ca, s)| {
                problem.ca = *ca;
                problem.observe(s, a)
            })
            .collect();
        problem.ca = self.ca;
        let last = last_state(branch)?.1;
        Ok(TubeBranch {
            problem,
            points,
            last,
            route,
        })
    }
}

/// The confinement a/R from which a capsule that does not fit the tube at rest is reached by
/// continuation in a/R.
pub const CONFINEMENT_START: f64 = 0.9;

/// The largest confinement a/R accepted (reached by continuation in a/R; the wall is cut for
/// the capsule at [`CONFINEMENT_START`], which leaves more than 4.5 R beyond a capsule of
/// L/2a ≤ 1.5 at this a/R).
pub const MAX_CONFINEMENT: f64 = 1.2;

/// The prestress of the route to a capsule inflated less: the branch in Ca is followed at this
/// α, which keeps the membrane in tension, then α is lowered to the problem's at its Ca.
pub const PATH_PRESTRESS: f64 = 0.05;

/// How a steady branch was reached.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case", tag = "kind"))]
pub enum Route {
    /// By continuation in Ca from 10⁻³ at the problem's α.
    InCa,
    /// At [`PATH_PRESTRESS`] in Ca to the problem's Ca, then in α to the problem's; the branch
    /// at the problem's α runs from `lowest` (where the continuation down in Ca stopped, for
    /// the reason `stopped`) to the problem's Ca.
    FromInflated {
        /// The smallest Ca of the branch.
        lowest: f64,
        /// Why the branch stops there (none when it reached 10⁻³).
        stopped: Option<String>,
    },
    /// At the confinement `from` by the route `start` to the problem's Ca, then in a/R to the
    /// problem's; the branch at the problem's a/R runs from `lowest` (where the continuation
    /// down in Ca stopped, for the reason `stopped`) to the problem's Ca.
    InConfinement {
        /// The confinement of the start.
        from: f64,
        /// How the start was reached.
        start: Box<Route>,
        /// The smallest Ca of the branch.
        lowest: f64,
        /// Why the branch stops there (none when it reached 10⁻³).
        stopped: Option<String>,
    },
}

impl Route {
    /// The route in words.
    pub fn describe(&self) -> String {
        match self {
            Route::InCa => "reached by continuation in Ca from 1e-3".to_string(),
            Route::FromInflated { lowest, stopped } => {
                let mut s = format!(
                    "reached from a capsule inflated by α = {PATH_PRESTRESS} (continuation in Ca, then in α); \
                     the branch at this α reaches down to Ca = {lowest:.4e}"
                );
                if let Some(why) = stopped {
                    s.push_str(&format!(", where it stops: {why}"));
                }
                s
            }
            Route::InConfinement {
                from,
                start,
                lowest,
                stopped,
            } => {
                let mut s = format!(
                    "reached from a/R = {from} (there {}) by continuation in a/R at this Ca; \
                     the branch at this a/R reaches down to Ca = {lowest:.4e}",
                    start.describe()
                );
                if let Some(why) = stopped {
                    s.push_str(&format!(", where it stops: {why}"));
                }
                s
            }
        }
    }
}

/// A steady branch in Ca at the specification's α.
pub struct TubeBranch {
    /// The problem, at the specification's Ca and α.
    pub problem: CapsuleInTube,
    /// The branch's points in increasing Ca (the last at the specification's).
    pub points: Vec<TubePoint>,
    /// The steady state at the specification's Ca.
    pub last: TubeSteady,
    /// How it was reached.
    pub route: Route,
}

/// The last (parameter, state) of a continuation.
fn last_state(branch: Vec<(f64, TubeSteady)>) -> Result<(f64, TubeSteady), CapsimError> {
    branch
        .into_iter()
        .last()
        .ok_or_else(|| CapsimError::refused_setting("ca", "the branch holds no steady state"))
}

impl CapsuleInTube {
    /// The observables of the steady state `s`, solved at the problem's Ca, of a capsule of
    /// rest radius `a`.
    pub fn observe(&self, s: &TubeSteady, a: f64) -> TubePoint {
        let m = self.measures(&s.x, &s.r);
        let (ends, reciprocal) = self.extra_pressure_drop(&s.x, &s.r, &s.flow, 1.0);
        let (lo, hi) = self.axial_extent(&s.x, &s.r);
        let end_distance = (lo - self.outer.inlet[0]).min(self.outer.outlet[0] - hi);
        let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let curvatures = self.pole_curvatures(&s.x, &s.r).map(|k| k * a);
        let side = self.silhouette(&s.x, &s.r);
        TubePoint {
            ca: self.ca,
            velocity: s.velocity,
            extra_pressure_drop: ends,
            extra_pressure_drop_reciprocal: reciprocal,
            length: (hi - lo) / (2.0 * a),
            width: m.width / a,
            poles: [m.front, m.rear],
            gap: self.outer.inlet[1] - m.width,
            pole_curvatures: curvatures,
            parachute: curvatures[1] < 0.0,
            projected_area: side.area / (std::f64::consts::PI * a * a),
            deform: side.deformation,
            end_distance,
            volume_multiplier: s.multiplier,
            min_tensions: [
                min(&s.flow.membrane.tension_s),
                min(&s.flow.membrane.tension_phi),
            ],
            iterations: s.iterations,
        }
    }
}
