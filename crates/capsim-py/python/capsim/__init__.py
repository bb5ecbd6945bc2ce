"""capsim: capsules and drops in Stokes elongational flow by a boundary-integral method.

The Python face of the Rust library (Li, Barthès-Biesel & Helmy 1988, J. Fluid Mech. 187, and
beyond): build a :class:`Problem` from keywords, then ask for its steady state, transient,
branch or critical capillary number. Results carry numpy arrays; every computation releases
the GIL and stops at Ctrl-C.

>>> import capsim
>>> s = capsim.Problem(ca=0.05, nodes=16).steady()
>>> round(s.deformation, 4)
0.4651

Units: lengths in d (the radius of the sphere of equal volume), times in 1/G (G the strain
rate of the elongational flow), tensions in E_s = 3G_s (γ for a drop), loads in E_s/d.
"""

from ._capsim import (  # noqa: F401
    Branch,
    Critical,
    Fit,
    Fold3d,
    FoldStudy3d,
    Lut,
    Passage,
    Problem,
    Problem3d,
    Run3d,
    State,
    Steady3d,
    SteadyState,
    Transient,
    Tube,
    TubeCritical,
    __commit__,
    fit,
    lut,
    passage,
    tube,
    tube_critical,
    __version__,
)
from .sweep import sweep  # noqa: F401

__all__ = [
    "Problem",
    "Problem3d",
    "Run3d",
    "Steady3d",
    "Fold3d",
    "FoldStudy3d",
    "State",
    "SteadyState",
    "Transient",
    "Branch",
    "Critical",
    "Fit",
    "fit",
    "Tube",
    "tube",
    "TubeCritical",
    "tube_critical",
    "Passage",
    "Lut",
    "lut",
    "passage",
    "sweep",
    "__version__",
    "__commit__",
]
