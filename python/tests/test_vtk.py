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


def volume(surface):
    """VTK's own volume of the triangulated surface (vtkMassProperties)."""
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(surface)
    triangles.Update()
    mass = vtk.vtkMassProperties()
    mass.SetInputData(triangles.GetOutput())
    mass.Update()
    return mass.GetVolume()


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
    exact = 4 * math.pi / 3
    assert 0 < exact - volume(surface) < 1e-2 * exact


def test_the_python_module_writes_the_same_file(tmp_path):
    import capsim

    subprocess.run([CAPSIM, "steady", "--nodes", "16", "--vtk", "--out", str(tmp_path)],
                   check=True, stdout=subprocess.DEVNULL)
    capsim.Problem(nodes=16).steady().write_vtk(tmp_path / "python.vtp")
    assert (tmp_path / "python.vtp").read_bytes() == (tmp_path / "surface.vtp").read_bytes()
    assert not list(tmp_path.glob("*.partial"))


def test_a_transient_writes_a_time_series_paraview_opens(tmp_path):
    import xml.etree.ElementTree as ET

    nodes, azimuths = 12, 64
    done = subprocess.run([CAPSIM, "run", "--nodes", str(nodes), "--t-max", "0.5", "--vtk",
                           "--vtk-every", "0.1", "--out", str(tmp_path)],
                          stdout=subprocess.DEVNULL)
    assert done.returncode == 3  # unfinished at t_max: the frames are still all there
    root = ET.parse(tmp_path / "surface.pvd").getroot()
    assert root.get("type") == "Collection"
    sets = root.find("Collection").findall("DataSet")
    times = [float(d.get("timestep")) for d in sets]
    # The start, the first step past each multiple of 0.1, the end (t_max).
    assert times[0] == 0.0 and times[-1] == 0.5 and len(times) == 6, times
    assert all(b > a for a, b in zip(times, times[1:]))
    history = (tmp_path / "history.csv").read_text().splitlines()
    steps = {line.split(",")[0] for line in history if line[:1].isdigit()}
    assert all(d.get("timestep") in steps for d in sets)
    for d in sets:
        frame = read(tmp_path / d.get("file"))
        assert frame.GetNumberOfPoints() == 2 + (2 * nodes + 1) * azimuths
        assert frame.GetPointData().GetArray("lambda_s") is not None
    # The first frame is the reference sphere, the last the final surface.
    x0, x1, y0, y1, z0, z1 = read(tmp_path / sets[0].get("file")).GetBounds()
    assert max(abs(x1 - x0 - 2), abs(y1 - y0 - 2), abs(z1 - z0 - 2)) < 1e-12
    assert (tmp_path / sets[-1].get("file")).read_bytes() == (tmp_path / "surface.vtp").read_bytes()


def test_a_sweep_writes_a_surface_per_point_and_a_branch_series(tmp_path):
    import csv
    import io
    import xml.etree.ElementTree as ET

    out = tmp_path / "list"
    subprocess.run([CAPSIM, "sweep", "--ca", "0.02,0.04", "--nodes", "8", "--vtk",
                    "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    text = "".join(l for l in (out / "sweep.csv").open() if not l.startswith("#"))
    for row in csv.DictReader(io.StringIO(text)):
        surface = read(out / "points" / f"ca_{row['ca']}.vtp")
        stretch = vtk_to_numpy(surface.GetPointData().GetArray("lambda_s"))
        assert abs(stretch.max() - float(row["max_stretch"])) < 1e-12
    out = tmp_path / "branch"
    subprocess.run([CAPSIM, "sweep", "--continuation", "--law", "drop", "--nodes", "8", "--vtk",
                    "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    rows = json.loads((out / "sweep.json").read_text())["rows"]
    sets = ET.parse(out / "branch.pvd").getroot().find("Collection").findall("DataSet")
    assert [float(d.get("timestep")) for d in sets] == list(range(len(rows)))
    for d, row in zip(sets, rows):
        x0, x1, *_ = read(out / d.get("file")).GetBounds()
        assert abs((x1 - x0) / 2 - row["max_stretch"]) < 1e-9  # a drop's max_stretch is a/A
