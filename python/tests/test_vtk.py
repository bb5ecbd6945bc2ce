"""ParaView output read back by VTK's own XML reader (an independent implementation of the
format): `capsim steady --vtk` writes surface.vtp, the revolved steady surface."""

import json
import math
import os
import subprocess

import vtk
from vtk.util.numpy_support import vtk_to_numpy

CAPSIM = os.environ.get("CAPSIM_BIN", "target/release/capsim")
FIELDS = ["lambda_s", "lambda_phi", "tension_s", "tension_phi", "q_n", "area_dilatation"]


def read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def test_steady_surface_reads_back_with_its_fields_and_volume(tmp_path):
    nodes, azimuths = 16, 64
    subprocess.run([CAPSIM, "steady", "--nodes", str(nodes), "--vtk", "--out", str(tmp_path)],
                   check=True, stdout=subprocess.DEVNULL)
    summary = json.loads((tmp_path / "summary.json").read_text())
    surface = read(tmp_path / "surface.vtp")
    # Two poles and a ring of `azimuths` points at each of the 2M meridian nodes and the equator.
    assert surface.GetNumberOfPoints() == 2 + (2 * nodes + 1) * azimuths
    assert surface.GetNumberOfPolys() == azimuths * (2 * nodes + 2)
    data = surface.GetPointData()
    assert [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())] == FIELDS
    # The stretches are the summary's: its max stretch is the equator's.
    stretch = vtk_to_numpy(data.GetArray("lambda_s"))
    assert abs(stretch.max() - summary["max_stretch"]) < 1e-12
    # The axis of revolution is x: the extent in x is the length 2a, in y and z 2b.
    x0, x1, y0, y1, z0, z1 = surface.GetBounds()
    a, b = summary["semi_axes"]
    assert abs((x1 - x0) - 2 * a) < 1e-12
    assert abs((y1 - y0) - 2 * b) < 1e-12
    # VTK's own volume of the (triangulated) polyhedron: the steady volume is 4π/3; the
    # inscribed polyhedron loses a few 1e-3 at this resolution (second order in the spacing).
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(surface)
    triangles.Update()
    mass = vtk.vtkMassProperties()
    mass.SetInputData(triangles.GetOutput())
    mass.Update()
    exact = 4 * math.pi / 3
    assert 0 < exact - mass.GetVolume() < 1e-2 * exact


def test_the_python_module_writes_the_same_file(tmp_path):
    import capsim

    subprocess.run([CAPSIM, "steady", "--nodes", "16", "--vtk", "--out", str(tmp_path)],
                   check=True, stdout=subprocess.DEVNULL)
    capsim.Problem(nodes=16).steady().write_vtk(tmp_path / "python.vtp")
    assert (tmp_path / "python.vtp").read_bytes() == (tmp_path / "surface.vtp").read_bytes()
    assert not list(tmp_path.glob("*.partial"))
