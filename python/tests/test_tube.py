"""capsim.tube: the same keys, workflow and record as `capsim tube` (the command's summary for
the same keys is the truth of the face); bad keywords refused as the command refuses them."""

import json
import os
import subprocess

import numpy as np
import pytest

import capsim

CAPSIM = os.environ.get("CAPSIM_BIN", "target/release/capsim")
KEYS = dict(confinement=0.7, ca_g=0.06, nodes=16)


def test_tube_matches_the_command(tmp_path):
    t = capsim.tube(**KEYS)
    assert t.status == "steady"
    out = subprocess.run(
        [CAPSIM, "tube", "--confinement", "0.7", "--ca-g", "0.06", "--nodes", "16",
         "--json", "--out", str(tmp_path / "out")],
        check=True, capture_output=True, text=True,
    )
    summary = json.loads(out.stdout)
    steady = summary["steady"]
    assert t.velocity == steady["velocity"]
    assert t.extra_pressure_drop == steady["extra_pressure_drop"]
    assert t.to_dict()["problem"] == summary["problem"]
    assert t.branch_velocity[-1] == t.velocity
    assert t.ca_g[-1] == pytest.approx(0.06, rel=1e-15)
    assert isinstance(t.x, np.ndarray) and t.x.shape == (16,) and t.r.shape == (16,)


def test_tube_refuses_bad_keywords():
    with pytest.raises(ValueError, match="confinement"):
        capsim.tube(confinement=1.3)
    with pytest.raises(ValueError, match="ca_g"):
        capsim.tube(ca=0.01, ca_g=0.03)
    with pytest.raises(ValueError, match="law"):
        capsim.tube(law="drop")
    with pytest.raises(TypeError, match="radius"):
        capsim.tube(radius=1.0)
    with pytest.raises(ValueError, match="viscosity_ratio"):
        capsim.tube(viscosity_ratio=-1.0)


def test_tube_critical_matches_the_command(tmp_path):
    c = capsim.tube_critical(confinement=0.9, ca_g=0.05, nodes=16)
    out = subprocess.run(
        [CAPSIM, "tube", "--critical", "--confinement", "0.9", "--ca-g", "0.05",
         "--nodes", "16", "--json", "--out", str(tmp_path / "out")],
        capture_output=True, text=True,
    )
    summary = json.loads(out.stdout)
    assert c.kind == summary["kind"]
    assert c.ca_critical == summary["ca_critical"]
    assert c.converged == summary["converged"]
    assert [r["ca"] for r in c.to_dict()["resolutions"]] == [
        r["ca"] for r in summary["resolutions"]]
    with pytest.raises(TypeError, match="tube_critical"):
        capsim.tube(critical=True)
    with pytest.raises(ValueError, match="nodes"):
        capsim.tube_critical(nodes=12)


def test_passage_matches_the_command(tmp_path):
    keys = dict(channel="pore", pore_radius=0.6, confinement=0.4, nodes=12, t_max=0.3)
    p = capsim.passage(viscosity_ratio=5.0, **keys)
    out = subprocess.run(
        [CAPSIM, "tube", "--channel", "pore", "--pore-radius", "0.6", "--confinement", "0.4",
         "--nodes", "12", "--t-max", "0.3", "--viscosity-ratio", "5",
         "--json", "--out", str(tmp_path / "out")],
        capture_output=True, text=True,
    )
    assert out.returncode == 3, out.stderr  # t_max before the pore: unfinished
    summary = json.loads(out.stdout)
    assert p.status == summary["status"] == "unfinished"
    assert p.to_dict()["summary"] == summary["summary"]
    assert p.to_dict()["problem"] == summary["problem"]
    assert summary["problem"]["viscosity_ratio"] == 5.0
    # The viscous inner fluid slows the shape's change from rest: λ is used.
    assert p.velocity[-1] != capsim.passage(**keys).velocity[-1]
    assert p.time[-1] == pytest.approx(0.3) and p.centroid.shape == p.velocity.shape
    assert p.entry_time is None and p.wall_x.shape == p.wall_r.shape
    assert p.snapshots == []  # the centroid has not reached the pore
    with pytest.raises(TypeError, match="channel"):
        capsim.tube(channel="pore", pore_radius=0.6)
    with pytest.raises(ValueError, match="channel"):
        capsim.passage(confinement=0.4)
    with pytest.raises(ValueError, match="throat"):
        capsim.passage(channel="constriction")
