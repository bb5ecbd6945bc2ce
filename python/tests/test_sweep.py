"""capsim.sweep on a dask.distributed LocalCluster (two worker processes): the same table as
the points computed one by one here and as `capsim sweep`, failed points with their reason,
and a rerun with the same store computing nothing twice."""

import csv
import io
import os
import subprocess

import numpy as np
import pytest
from distributed import Client, LocalCluster

import capsim

CAPSIM = os.environ.get("CAPSIM_BIN", "target/release/capsim")
GRID = {"law": ["neo-hookean", "drop"], "ca": [0.02, 0.04, 0.07], "nodes": 12}


@pytest.fixture(scope="module")
def client():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as c:
        yield c


def test_a_cluster_sweep_is_the_local_one_and_the_clis(client, tmp_path):
    table = capsim.sweep(GRID, client=client)
    here = capsim.sweep(GRID)
    assert list(table["law"]) == ["neo-hookean"] * 3 + ["drop"] * 3
    for column in ["deformation", "max_stretch", "unstable_modes"]:
        assert np.array_equal(table[column].to_numpy(float), here[column].to_numpy(float),
                              equal_nan=True), column
    assert list(table["status"]) == list(here["status"])
    # The drop has no steady state past Ω_c ≈ 0.0602: a row with its reason, not a number.
    beyond = table[(table["law"] == "drop") & (table["ca"] == 0.07)].iloc[0]
    assert beyond["status"] == "no steady state" and beyond["reason"]
    assert np.isnan(beyond["deformation"])
    # `capsim sweep` at the same points gives the same D.
    out = tmp_path / "cli"
    subprocess.run([CAPSIM, "sweep", "--ca", "0.02,0.04", "--nodes", "12", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    text = "".join(l for l in (out / "sweep.csv").open() if not l.startswith("#"))
    cli = {float(r["ca"]): float(r["deformation"]) for r in csv.DictReader(io.StringIO(text))}
    for ca in (0.02, 0.04):
        row = table[(table["law"] == "neo-hookean") & (table["ca"] == ca)].iloc[0]
        assert row["deformation"] == cli[ca]


def test_invalid_points_are_rows_with_the_reason(client):
    table = capsim.sweep([{"ca": 0.03, "nodes": 8}, {"ca": -1.0}, {"law": "rubber"}],
                         client=client)
    assert list(table["status"]) == ["steady", "invalid", "invalid"]
    assert table["reason"][1].startswith("invalid ca = -1")
    assert table["reason"][2].startswith("invalid law = rubber")


def test_a_grid_wrong_as_a_whole_is_refused_before_computing(client, tmp_path):
    store = tmp_path / "store"
    for grid, error, words in [
        ({"bogus": [1, 2]}, TypeError, "bogus"),
        ({"ca": "abc"}, ValueError, "invalid ca"),
        ({"ca": [-1.0, -2.0]}, ValueError, "invalid ca = -1"),
    ]:
        for route in (None, client):
            with pytest.raises(error, match=words):
                capsim.sweep(grid, client=route, store=store)
    assert not list(store.glob("point-*.json"))


def test_a_rerun_with_the_store_computes_only_the_missing_points(client, tmp_path):
    store = tmp_path / "store"
    first = capsim.sweep({"ca": [0.02, 0.03], "nodes": 8}, client=client, store=store)
    assert not first["resumed"].any()
    files = sorted(store.glob("point-*.json"))
    assert len(files) == 2
    stamps = [f.stat().st_mtime_ns for f in files]
    again = capsim.sweep({"ca": [0.02, 0.03, 0.04], "nodes": 8}, client=client, store=store)
    assert list(again["resumed"]) == [True, True, False]
    assert [f.stat().st_mtime_ns for f in files] == stamps
    assert np.array_equal(again["deformation"][:2], first["deformation"])
    assert len(list(store.glob("point-*.json"))) == 3


def test_a_tube_sweep_over_confinement_and_ca_g(client, tmp_path):
    grid = {"confinement": [0.5, 0.8], "ca_g": [0.02, 0.05], "nodes": 12}
    store = tmp_path / "tube-store"
    table = capsim.sweep(grid, model="tube", client=client, store=store)
    assert list(table["status"]) == ["steady"] * 4
    for _, row in table.iterrows():
        t = capsim.tube(confinement=row["confinement"], ca_g=row["ca_g"], nodes=12)
        assert row["velocity"] == t.velocity and row["length"] == t.length
    again = capsim.sweep(grid, model="tube", store=store)
    assert again["resumed"].all()
    assert np.array_equal(again["extra_pressure_drop"], table["extra_pressure_drop"])
    # The free capsule's store keys are not the tube's: the same keywords, another model.
    assert not capsim.sweep({"nodes": 12, "ca": 0.02}, store=store)["resumed"].any()
    with pytest.raises(TypeError, match="radius"):
        capsim.sweep({"radius": [1.0]}, model="tube")
    with pytest.raises(ValueError, match="confinement"):
        capsim.sweep({"confinement": [1.5]}, model="tube")
    with pytest.raises(ValueError, match="model"):
        capsim.sweep(grid, model="pipe")
