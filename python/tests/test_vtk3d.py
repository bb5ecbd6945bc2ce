"""The 3D surface of `capsim run3d --vtk` read back by VTK's own XML reader: the grid of
degree p plus the two label poles, its fields, the outward orientation (VTK's volume of the
polyhedron close below the capsule's 4π/3), and the time series' frames."""

import json
import math
import subprocess
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy

from test_vtk import CAPSIM, read, volume

FIELDS = ["stretch_1", "stretch_2", "tension_1", "tension_2", "area_dilatation", "q_n"]


def signed_volume(surface):
    """Σ over the triangulated faces of p₀·(p₁ × p₂)/6: positive for outward faces."""
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(surface)
    triangles.Update()
    mesh = triangles.GetOutput()
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    cells = vtk_to_numpy(mesh.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    p0, p1, p2 = points[cells[:, 0]], points[cells[:, 1]], points[cells[:, 2]]
    import numpy as np

    return float(np.einsum("ij,ij->i", p0, np.cross(p1, p2)).sum() / 6)


def test_run3d_surface_and_series_read_back(tmp_path):
    p = 8
    subprocess.run([CAPSIM, "run3d", "--degree", str(p), "--ca-g", "0.15", "--t-max", "0.5",
                    "--vtk", "--vtk-every", "0.25", "--out", str(tmp_path)],
                   check=False, stdout=subprocess.DEVNULL)
    summary = json.loads((tmp_path / "summary.json").read_text())
    surface = read(tmp_path / "surface.vtp")
    n_theta, n_phi = p + 1, 2 * p + 2
    assert surface.GetNumberOfPoints() == n_theta * n_phi + 2
    assert surface.GetNumberOfPolys() == (n_theta - 1) * n_phi + 2 * n_phi
    data = surface.GetPointData()
    assert [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())] == FIELDS
    # The largest tension at the material points is the summary's (the poles carry ring means).
    tension = vtk_to_numpy(data.GetArray("tension_1"))[: n_theta * n_phi]
    assert abs(tension.max() - summary["max_tension"]) < 1e-12
    # Outward faces: VTK's volume is positive and a little below the capsule's (inscribed
    # polyhedron on a coarse grid).
    exact = 4 * math.pi / 3 * (1 + summary["volume_drift"])
    assert 0 < exact - volume(surface) < 0.05 * exact
    assert abs(signed_volume(surface) - volume(surface)) < 1e-9 * exact
    # The series: times 0, 0.25, 0.5, each frame readable, the first the unit sphere.
    root = ET.parse(tmp_path / "surface.pvd").getroot()
    sets = root.findall(".//DataSet")
    times = [float(s.get("timestep")) for s in sets]
    assert times == sorted(times) and abs(times[0]) < 1e-15 and abs(times[-1] - 0.5) < 1e-12
    first = read(tmp_path / sets[0].get("file"))
    x0, x1, y0, y1, z0, z1 = first.GetBounds()
    assert abs((z1 - z0) - 2) < 1e-12  # the label poles are on the z axis
    for s in sets:
        assert read(tmp_path / s.get("file")).GetNumberOfPoints() == n_theta * n_phi + 2
