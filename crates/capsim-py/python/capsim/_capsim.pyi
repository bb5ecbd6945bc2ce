# Generated from capsim-front's key declarations (capsim_front::stub): do not edit.
# CAPSIM_WRITE_STUB=1 cargo test -p capsim-front --test python_stub rewrites it.
from typing import Any, Sequence

def __getattr__(name: str) -> Any: ...  # the results and fit are not in this stub yet

class Problem:
    """A capsule or drop in elongational flow (capsim run's keys)."""
    def __init__(
        self,
        *,
        shape: str | None = None,  # Reference shape: sphere, spheroid, slug or disk
        aspect: float | None = None,  # Aspect ratio A/B of the isovolumic reference shape (V = 4π/3)
        semi_axes: tuple[float, float] | None = None,  # Explicit reference semi-axes A,B (instead of --aspect)
        law: str | None = None,  # Membrane law: mooney, neo-hookean, skalak or drop
        psi: float | None = None,  # Mooney nonlinearity ψ' in [0, 1] (0 = neo-Hookean)
        skalak_c: float | None = None,  # Skalak area-dilatation parameter C ≥ 0
        prestress: float | None = None,  # Prestress: the rest shape is the stress-free shape inflated by 1 + α, α in [0, 1] (default 0; the rest radius a scales Ω and D; not for a drop)
        ca: float | None = None,  # Capillary number Ω = μGd/E_s (for a drop μGd/γ), > 0; for `sweep` a list `0.01,0.02` or a range `start:stop:step`
        viscosity_ratio: float | None = None,  # Viscosity ratio λ (inner over outer) in [0, 1e4]; a capsule's steady shapes do not depend on it, its transient and stability do, and a drop's everything (--lambda, the name of 0.1, is accepted with a warning)
        nodes: int | None = None,  # Material points on the quarter meridian, equator to pole (4–1024)
        paper_qs_factor: bool = False,  # Use the tangential load as printed in the paper's (3.10a), q_s/λ_s² (a misprint; only to show its effect)
    ) -> None: ...
    def run(
        self,
        *,
        max_seconds: float | None = None,
        t_max: float | None = None,  # Final time, in units of 1/G
        tol: float | None = None,  # Steady when the max surface speed (units Gd) falls below this
        burst_stretch: float | None = None,  # Burst when max λ_s (capsule) or a/A (drop) exceeds this
        spectral_filter: str | None = None,  # run: the spectral filter of the positions, auto (from N = 64 on), off, or a cut in (0, 1) (the fraction of the modes kept whole)
    ) -> Any:
        """A transient from the reference shape (capsim run)."""
    def steady(self, *, max_seconds: float | None = None) -> Any:
        """The steady shape by Newton's method (capsim steady)."""
    def branch(
        self,
        *,
        stability: bool = True,
        max_seconds: float | None = None,
        ca_max: float | None = None,  # Largest Ω searched by continuation or for a fold, in (0.002, 1e3]
    ) -> Any:
        """The steady branch by continuation (capsim sweep --continuation)."""
    def critical(
        self,
        *,
        max_seconds: float | None = None,
        ca_max: float | None = None,  # Largest Ω searched by continuation or for a fold, in (0.002, 1e3]
    ) -> Any:
        """Ω_c by a mesh study (capsim critical)."""
    def __getattr__(self, name: str) -> Any: ...

class Problem3d:
    """A capsule in any linear Stokes flow, in 3D (capsim run3d's keys)."""
    def __init__(
        self,
        *,
        flow: str | None = None,  # Imposed flow: shear (u = (y, 0, 0)), planar (x, −y, 0) or uniaxial (2x, −y, −z)
        velocity_gradient: Sequence[float] | None = None,  # Any traceless velocity gradient L (u = L·x) as nine numbers, row by row, instead of --flow
        ca: float | None = None,  # Capillary number Ω = μGd/E_s (the axisymmetric commands' --ca), in (0, 100]
        ca_g: float | None = None,  # Capillary number of 3D papers Ca_G = μγ̇a/G_s = 3Ω (E_s = 3G_s), instead of --ca (default 0.3)
        law: str | None = None,  # Membrane law: neo-hookean, mooney or skalak
        psi: float | None = None,  # Mooney nonlinearity ψ' in [0, 1]
        skalak_c: float | None = None,  # Skalak area-dilatation parameter C ≥ 0
        prestress: float | None = None,  # Prestress: the rest shape is the stress-free shape inflated by 1 + α, α in [0, 1] (default 0; the rest radius a scales Ω and D; not for a drop)
        shape: str | None = None,  # Reference shape: sphere or spheroid (isovolumic with the unit sphere)
        aspect: float | None = None,  # Spheroid aspect ratio a/b in [0.1, 10]
        axis: Sequence[float] | None = None,  # Direction of the spheroid's axis of revolution, x,y,z (default 1,0,0)
        degree: int | None = None,  # Degree p of the spherical harmonics, 2–64 (default 12)
        dealiasing_degree: int | None = None,  # Degree of the dealiasing grid, ≥ degree (default 2·degree)
        quadrature_degree: int | None = None,  # Degree of the singular quadrature's turned rule, ≥ degree (default degree)
        label_clustering: float | None = None,  # Labels clustered toward the ends of --label-axis by α in [0, 0.9] (a sphere only; 0.3 resolves uniaxial extension's tips ~5× better at p = 12–16)
        label_axis: Sequence[float] | None = None,  # The axis of --label-clustering, x,y,z (default 1,0,0: uniaxial extension's axis)
        label_plane_clustering: float | None = None,  # Labels also clustered toward the plane normal to --label-plane-normal by β in [0, 0.9] (a sphere only; for flattened shapes: planar extension's fold, β = 0.5 with --label-clustering 0.3 and --quadrature-degree 1.5p)
        label_plane_normal: Sequence[float] | None = None,  # The normal of --label-plane-clustering's plane, x,y,z (default 0,1,0: planar extension's compressed axis)
    ) -> None: ...
    @property
    def ca(self) -> float:
        """Ω = μGd/E_s."""
    @property
    def ca_g(self) -> float:
        """Ca_G = 3Ω."""
    @property
    def degree(self) -> int:
        """The spherical-harmonic degree p."""
    @property
    def flow(self) -> str:
        """The flow's name."""
    def run(
        self,
        *,
        t_max: float | None = None,  # Final time, units 1/G (default 30)
        tol: float | None = None,  # The transient is steady when the largest normal speed |v·n| falls below this (units Gd, default 1e-5); with Newton (an extensional flow's default, --steady, --fold) Newton's tolerance on the shape's speed (default 1e-8)
        shape_tol: float | None = None,  # Also steady when D12, θ/π and the semi-axes vary less than this over --window (default 1e-5)
        window: float | None = None,  # The time window of --shape-tol, units 1/G (default 2)
        burst_stretch: float | None = None,  # Burst when the largest principal stretch exceeds this (default 4)
        atol: float | None = None,  # Absolute local error tolerance of a time step, units d (default 1e-8)
        no_volume_correction: bool = False,  # Let the volume drift with the velocity's truncation to degree p (by default the rate's discretisation flux is removed: the volume is conserved to the time step's accuracy)
        full_turn: bool = False,  # Declare the shape steady only once it has held still over a whole turn of the tracer, so that the tank-treading period is measured (shear flows: a velocity gradient with vorticity; not with --steady)
        max_seconds: float | None = None,  # Time limit in seconds (default 900)
        steady: bool = False,  # Extensional flows: the steady shape by Newton–Krylov, from the transient's shape once its normal speed is below 1e-2; --tol is then Newton's (the shape's speed, default 1e-8). The default stopping rule of an extensional flow: the flag only says so
        transient_only: bool = False,  # Extensional flows: the transient alone to its own stopping rule (--tol, --shape-tol), without Newton–Krylov after it (a flow with vorticity has the transient only)
        fold: bool = False,  # Extensional flows: follow the steady branch from --ca, in the half-length along the stretching axis, to its fold Ω_c (implies --steady); also writes branch.csv, branch.svg
        fold_step: float | None = None,  # With --fold: the first step in the half-length, units d (default 0.1)
        fold_tol: float | None = None,  # With --fold: converged when Ω_c is within this of a solved steady point (default 1e-9)
        fold_degrees: Sequence[int] | None = None,  # With --fold: the fold also at these lower degrees, increasing, at least two (e.g. 12,16 with --degree 20), the dealiasing and quadrature degrees in proportion: Ω_c's error bar from the study in p (capsim's mesh-study rule and a quadrature check; a study that does not converge fails; the whole study shares --max-seconds)
    ) -> Run3d:
        """The run (capsim run3d): the transient, then Newton–Krylov in an extensional flow."""
    def steady(
        self,
        *,
        t_max: float | None = None,  # Final time, units 1/G (default 30)
        tol: float | None = None,  # The transient is steady when the largest normal speed |v·n| falls below this (units Gd, default 1e-5); with Newton (an extensional flow's default, --steady, --fold) Newton's tolerance on the shape's speed (default 1e-8)
        shape_tol: float | None = None,  # Also steady when D12, θ/π and the semi-axes vary less than this over --window (default 1e-5)
        window: float | None = None,  # The time window of --shape-tol, units 1/G (default 2)
        burst_stretch: float | None = None,  # Burst when the largest principal stretch exceeds this (default 4)
        atol: float | None = None,  # Absolute local error tolerance of a time step, units d (default 1e-8)
        no_volume_correction: bool = False,  # Let the volume drift with the velocity's truncation to degree p (by default the rate's discretisation flux is removed: the volume is conserved to the time step's accuracy)
        full_turn: bool = False,  # Declare the shape steady only once it has held still over a whole turn of the tracer, so that the tank-treading period is measured (shear flows: a velocity gradient with vorticity; not with --steady)
        max_seconds: float | None = None,  # Time limit in seconds (default 900)
        transient_only: bool = False,  # Extensional flows: the transient alone to its own stopping rule (--tol, --shape-tol), without Newton–Krylov after it (a flow with vorticity has the transient only)
        fold_step: float | None = None,  # With --fold: the first step in the half-length, units d (default 0.1)
        fold_tol: float | None = None,  # With --fold: converged when Ω_c is within this of a solved steady point (default 1e-9)
        fold_degrees: Sequence[int] | None = None,  # With --fold: the fold also at these lower degrees, increasing, at least two (e.g. 12,16 with --degree 20), the dealiasing and quadrature degrees in proportion: Ω_c's error bar from the study in p (capsim's mesh-study rule and a quadrature check; a study that does not converge fails; the whole study shares --max-seconds)
    ) -> Steady3d:
        """The steady shape by Newton–Krylov (capsim run3d --steady)."""
    def fold(
        self,
        *,
        t_max: float | None = None,  # Final time, units 1/G (default 30)
        tol: float | None = None,  # The transient is steady when the largest normal speed |v·n| falls below this (units Gd, default 1e-5); with Newton (an extensional flow's default, --steady, --fold) Newton's tolerance on the shape's speed (default 1e-8)
        shape_tol: float | None = None,  # Also steady when D12, θ/π and the semi-axes vary less than this over --window (default 1e-5)
        window: float | None = None,  # The time window of --shape-tol, units 1/G (default 2)
        burst_stretch: float | None = None,  # Burst when the largest principal stretch exceeds this (default 4)
        atol: float | None = None,  # Absolute local error tolerance of a time step, units d (default 1e-8)
        no_volume_correction: bool = False,  # Let the volume drift with the velocity's truncation to degree p (by default the rate's discretisation flux is removed: the volume is conserved to the time step's accuracy)
        full_turn: bool = False,  # Declare the shape steady only once it has held still over a whole turn of the tracer, so that the tank-treading period is measured (shear flows: a velocity gradient with vorticity; not with --steady)
        max_seconds: float | None = None,  # Time limit in seconds (default 900)
        transient_only: bool = False,  # Extensional flows: the transient alone to its own stopping rule (--tol, --shape-tol), without Newton–Krylov after it (a flow with vorticity has the transient only)
        fold_step: float | None = None,  # With --fold: the first step in the half-length, units d (default 0.1)
        fold_tol: float | None = None,  # With --fold: converged when Ω_c is within this of a solved steady point (default 1e-9)
        fold_degrees: Sequence[int] | None = None,  # With --fold: the fold also at these lower degrees, increasing, at least two (e.g. 12,16 with --degree 20), the dealiasing and quadrature degrees in proportion: Ω_c's error bar from the study in p (capsim's mesh-study rule and a quadrature check; a study that does not converge fails; the whole study shares --max-seconds)
    ) -> Fold3d:
        """The fold of the steady branch (capsim run3d --fold)."""

class Run3d:
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

class Steady3d:
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

class Fold3d:
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

class FoldStudy3d:
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

def tube(
    *,
    confinement: float | None = None,  # Confinement a/R in (0, 1.2]: the rest radius a (inflated, if prestressed) over the tube's radius R (default 0.9); a capsule that does not fit at rest (a/R ≥ 1) is reached from a/R = 0.9 by continuation in a/R at its Ca, its branch then followed down in Ca (a passage and the critical study start from rest: a/R < 1)
    ca: float | None = None,  # Capillary number Ca = μV/E_s (V the mean velocity), > 0; or give --ca-g
    ca_g: float | None = None,  # Capillary number Ca_G = μV/G_s = 3 Ca as the tube literature uses it, > 0 (default 0.05); or give --ca
    law: str | None = None,  # Membrane law: neo-hookean, mooney or skalak
    psi: float | None = None,  # Mooney nonlinearity ψ' in [0, 1]
    skalak_c: float | None = None,  # Skalak area-dilatation parameter C ≥ 0
    prestress: float | None = None,  # Prestress α in [0, 1]: the rest sphere is the stress-free one inflated by 1 + α (default 0.05; a smaller α is reached from α = 0.05 at the problem's Ca, an uninflated capsule's rear being compressed at small Ca)
    viscosity_ratio: float | None = None,  # Viscosity ratio λ (inner over outer) in [0, 1e4] (default 1): a passage's motion depends on it, the steady state in a straight tube does not (its membrane moves rigidly)
    nodes: int | None = None,  # Material points on the whole meridian, 8–256 (default 32)
    max_seconds: float | None = None,  # Time limit in seconds (default 900): past it the branch stops with status failed
) -> Tube:
    """A capsule's steady motion on the axis of a straight tube (capsim tube)."""

class Tube:
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

def passage(
    *,
    confinement: float | None = None,  # Confinement a/R in (0, 1.2]: the rest radius a (inflated, if prestressed) over the tube's radius R (default 0.9); a capsule that does not fit at rest (a/R ≥ 1) is reached from a/R = 0.9 by continuation in a/R at its Ca, its branch then followed down in Ca (a passage and the critical study start from rest: a/R < 1)
    ca: float | None = None,  # Capillary number Ca = μV/E_s (V the mean velocity), > 0; or give --ca-g
    ca_g: float | None = None,  # Capillary number Ca_G = μV/G_s = 3 Ca as the tube literature uses it, > 0 (default 0.05); or give --ca
    law: str | None = None,  # Membrane law: neo-hookean, mooney or skalak
    psi: float | None = None,  # Mooney nonlinearity ψ' in [0, 1]
    skalak_c: float | None = None,  # Skalak area-dilatation parameter C ≥ 0
    prestress: float | None = None,  # Prestress α in [0, 1]: the rest sphere is the stress-free one inflated by 1 + α (default 0.05; a smaller α is reached from α = 0.05 at the problem's Ca, an uninflated capsule's rear being compressed at small Ca)
    viscosity_ratio: float | None = None,  # Viscosity ratio λ (inner over outer) in [0, 1e4] (default 1): a passage's motion depends on it, the steady state in a straight tube does not (its membrane moves rigidly)
    nodes: int | None = None,  # Material points on the whole meridian, 8–256 (default 32)
    max_seconds: float | None = None,  # Time limit in seconds (default 900): past it the branch stops with status failed
    channel: str | None = None,  # The channel: tube (default; the steady motion in a straight tube), constriction (the cosine throat of radius --throat over |x| ≤ --throat-length), pore (a cylinder of radius --pore-radius and length --pore-length between wide tubes, corners of radius --corner) or profile (the wall r = R(x) of --wall-profile); with a constriction, a pore or a profile the capsule is carried from rest upstream of it to as far downstream (the passage)
    throat: float | None = None,  # A constriction's narrowest radius R_t/R in (0, 1) (required with --channel constriction)
    throat_length: float | None = None,  # A constriction's half-length ℓ/R > 0 (default 1)
    pore_radius: float | None = None,  # A pore's radius R_p/R in (0, 1) (required with --channel pore)
    pore_length: float | None = None,  # A pore's length ℓ/R, face to face (default 1)
    corner: float | None = None,  # A pore's corner radius c/R (default the smaller of 0.1 and its largest, half the step 1 − R_p and half the length)
    wall_profile: str | None = None,  # With --channel profile: a table of the wall's radius along the axis, columns x and radius in one length unit (the clamped cubic spline through them, straight beyond; lengths scaled by the first radius, the inlet's R)
    t_max: float | None = None,  # A passage's final time, units R/V (default 30): reached before the capsule is through, the run is unfinished
) -> Passage:
    """A capsule carried from rest through a constriction or a pore (capsim tube --channel)."""

class Passage:
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

def tube_critical(
    *,
    confinement: float | None = None,  # Confinement a/R in (0, 1.2]: the rest radius a (inflated, if prestressed) over the tube's radius R (default 0.9); a capsule that does not fit at rest (a/R ≥ 1) is reached from a/R = 0.9 by continuation in a/R at its Ca, its branch then followed down in Ca (a passage and the critical study start from rest: a/R < 1)
    ca: float | None = None,  # Capillary number Ca = μV/E_s (V the mean velocity), > 0; or give --ca-g
    ca_g: float | None = None,  # Capillary number Ca_G = μV/G_s = 3 Ca as the tube literature uses it, > 0 (default 0.05); or give --ca
    law: str | None = None,  # Membrane law: neo-hookean, mooney or skalak
    psi: float | None = None,  # Mooney nonlinearity ψ' in [0, 1]
    skalak_c: float | None = None,  # Skalak area-dilatation parameter C ≥ 0
    prestress: float | None = None,  # Prestress α in [0, 1]: the rest sphere is the stress-free one inflated by 1 + α (default 0.05; a smaller α is reached from α = 0.05 at the problem's Ca, an uninflated capsule's rear being compressed at small Ca)
    viscosity_ratio: float | None = None,  # Viscosity ratio λ (inner over outer) in [0, 1e4] (default 1): a passage's motion depends on it, the steady state in a straight tube does not (its membrane moves rigidly)
    nodes: int | None = None,  # Material points on the whole meridian, 8–256 (default 32)
    max_seconds: float | None = None,  # Time limit in seconds (default 900): past it the branch stops with status failed
) -> TubeCritical:
    """The loss of a tube capsule's steady state at N/2, 3N/4, N nodes (capsim tube --critical)."""

class TubeCritical:
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

def lut(
    *,
    law: str | None = None,  # Membrane law: neo-hookean, mooney or skalak
    psi: float | None = None,  # Mooney nonlinearity ψ' in [0, 1]
    skalak_c: float | None = None,  # Skalak area-dilatation parameter C ≥ 0
    prestress: float | None = None,  # Prestress α in [0, 1]: the rest sphere is the stress-free one inflated by 1 + α (default 0.05; a smaller α is reached from α = 0.05 at the problem's Ca, an uninflated capsule's rear being compressed at small Ca)
    nodes: int | None = None,  # Material points on the whole meridian, 8–256 (default 32)
    max_seconds: float | None = None,  # Time limit in seconds (default 900): past it the branch stops with status failed
    channel_width: float | None = None,  # Width W of the cytometer's square channel, µm (default 20); the tube of radius R = 1.094·W/2 stands for it, as in dclab's own axisymmetric tables
    flow_rate: float | None = None,  # Flow rate Q through the channel, µL/s (default 0.04)
    viscosity: float | None = None,  # Viscosity η of the medium, mPa·s (default 15)
    shell_thickness: float | None = None,  # Thickness h of the capsule's shell, µm (required): the table's modulus is the shell's Young's modulus E = E_s/h, E_s the membrane's surface modulus
    confinements: Sequence[float] | None = None,  # The rows' confinements a/R, each in (0, 1) (default 0.5,0.6,0.7,0.8,0.9)
    ca_g_min: float | None = None,  # The smallest Ca_G = μV/G_s of each row, > 0 (default 0.005)
    ca_g_max: float | None = None,  # The largest Ca_G of each row, above --ca-g-min (default 0.1; a row stops earlier where its steady branch does)
    points: int | None = None,  # Points of each row, equally spaced in ln Ca_G from --ca-g-min to --ca-g-max, 2–200 (default 20)
    identifier: str | None = None,  # The table's identifier for dclab (default capsim-LAW-W{width}-Q{rate}-eta{viscosity}-h{thickness}, e.g. capsim-neo-hookean-W20-Q0.04-eta15-h1)
) -> Lut:
    """A look-up table for deformability cytometry in dclab's format (capsim lut)."""

class Lut:
    def __getattr__(self, name: str) -> Any: ...
    def write(self, path: str) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
