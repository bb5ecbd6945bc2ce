"""capsim.lut: the same keys, workflow and table as `capsim lut` (the command's lut.csv and
lut.txt for the same keys are the truth of the face); bad keywords refused as the command
refuses them."""

import csv
import os
import subprocess

import numpy as np
import pytest

import capsim

CAPSIM = os.environ.get("CAPSIM_BIN", "target/release/capsim")
KEYS = dict(shell_thickness=2.0, nodes=16, confinements=[0.5, 0.7], ca_g_max=0.05, points=6)


def test_lut_matches_the_command(tmp_path):
    t = capsim.lut(**KEYS)
    assert t.status == "steady"
    out = tmp_path / "out"
    subprocess.run(
        [CAPSIM, "lut", "--shell-thickness", "2", "--nodes", "16", "--confinements", "0.5,0.7",
         "--ca-g-max", "0.05", "--points", "6", "--json", "--out", str(out)],
        check=True, capture_output=True, text=True,
    )
    with open(out / "lut.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    assert t.area_um.shape == (len(rows),) == (12,)
    for name, column in [("confinement", t.confinement), ("ca_g", t.ca_g),
                         ("area_um", t.area_um), ("deform", t.deform),
                         ("emodulus_kpa", t.emodulus)]:
        assert np.allclose(column, [float(r[name]) for r in rows], rtol=1e-15, atol=0), name
    t.write(tmp_path / "table.txt")
    assert (tmp_path / "table.txt").read_text() == (out / "lut.txt").read_text()
    assert t.to_dict()["points"] == 12


def test_lut_refuses_bad_keywords():
    with pytest.raises(ValueError, match="shell_thickness"):
        capsim.lut(nodes=16)
    with pytest.raises(ValueError, match="confinement"):
        capsim.lut(shell_thickness=1.0, confinement=0.5)
    with pytest.raises(ValueError, match="viscosity_ratio"):
        capsim.lut(shell_thickness=1.0, viscosity_ratio=2.0)
    with pytest.raises(ValueError, match="confinements"):
        capsim.lut(shell_thickness=1.0, confinements=[0.5, 1.2])
    with pytest.raises(TypeError, match="bogus"):
        capsim.lut(shell_thickness=1.0, bogus=1)
