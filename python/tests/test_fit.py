"""capsim.fit recovers a known membrane modulus from synthetic measurements (steady states at
Ω = μGd/E_s plus Gaussian noise) within its 95 % interval, and gives the CLI's numbers."""

import json
import os
import subprocess

import numpy as np
import pytest

import capsim

CAPSIM = os.environ.get("CAPSIM_BIN", "target/release/capsim")
MU, RADIUS, MODULUS = 0.1, 50e-6, 0.05  # Pa·s, m, N/m: Ω = 1e-4 G
RATES = np.array([60.0, 150.0, 250.0, 350.0, 450.0, 550.0, 650.0])


@pytest.fixture(scope="module")
def exact():
    return np.array([capsim.Problem(ca=MU * g * RADIUS / MODULUS, nodes=16).steady().deformation
                     for g in RATES])


def test_a_known_modulus_is_recovered_within_its_interval(exact):
    rng = np.random.default_rng(7)
    inside = 0
    for _ in range(10):
        measured = exact + 0.004 * rng.standard_normal(len(RATES))
        fit = capsim.fit(RATES, measured, np.full(len(RATES), 0.004), flow="uniaxial", measure="taylor", viscosity=MU,
                         radius=RADIUS, nodes=16)
        lo, hi = fit.interval
        inside += lo <= MODULUS <= hi
        assert fit.weighted and fit.degrees_of_freedom == len(RATES) - 1
        assert np.allclose(fit.model + fit.residuals, measured, rtol=0, atol=1e-15)
    assert inside >= 8, inside  # 95 % intervals: 8 or more of 10 with probability 0.99
    clean = capsim.fit(RATES, exact, flow="uniaxial", measure="taylor", viscosity=MU, radius=RADIUS, nodes=16)
    assert abs(clean.modulus / MODULUS - 1) < 3e-7
    curve = clean.curve(np.array([0.0, 300.0, 1e4]))
    assert abs(curve[0]) < 1e-15 and np.isnan(curve[2])  # the rest sphere: D = 0 to round-off


def test_the_fit_is_the_clis(exact, tmp_path):
    data = tmp_path / "data.csv"
    rows = "\n".join(f"{float(g)!r},{float(d)!r}"
                     for g, d in zip(RATES, exact + 0.003 * np.cos(RATES)))
    data.write_text("shear_rate,deformation\n" + rows + "\n")
    done = subprocess.run([CAPSIM, "fit", "--flow", "uniaxial", "--measure", "taylor", "--data", str(data), "--viscosity", str(MU),
                           "--radius", str(RADIUS), "--nodes", "16", "--json",
                           "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    cli = json.loads(done.stdout)
    fit = capsim.fit(RATES, exact + 0.003 * np.cos(RATES), flow="uniaxial", measure="taylor", viscosity=MU, radius=RADIUS,
                     nodes=16)
    assert fit.modulus == cli["modulus"]
    assert list(fit.interval) == cli["interval"]
    assert (tmp_path / "out" / "residuals.svg").exists()


def test_bad_measurements_raise_value_error():
    with pytest.raises(ValueError, match="^invalid shear_rate = -1"):
        capsim.fit([-1.0, 2.0], [0.1, 0.2], flow="uniaxial", measure="taylor", viscosity=MU, radius=RADIUS)
    with pytest.raises(ValueError, match="^invalid viscosity"):
        capsim.fit([1.0, 2.0], [0.1, 0.2], flow="uniaxial", measure="taylor", viscosity=0.0, radius=RADIUS)
    with pytest.raises(ValueError, match="same length"):
        capsim.fit([1.0, 2.0], [0.1], flow="uniaxial", measure="taylor", viscosity=MU, radius=RADIUS)


def test_the_mooney_parameter_fit_is_the_clis(tmp_path):
    # Plumbing at a coarse resolution (the recovery itself: crates/capsim/tests/fit.rs).
    rates = np.array([30.0, 100.0, 170.0, 240.0, 300.0, 340.0])
    d = np.array([capsim.Problem(law="mooney", psi=0.6, ca=1e-4 * g, nodes=8).steady().deformation
                  for g in rates])
    data = tmp_path / "data.csv"
    data.write_text("shear_rate,deformation\n"
                    + "\n".join(f"{float(g)!r},{float(x)!r}" for g, x in zip(rates, d)) + "\n")
    done = subprocess.run([CAPSIM, "fit", "--flow", "uniaxial", "--measure", "taylor", "--data", str(data), "--viscosity", str(MU),
                           "--radius", str(RADIUS), "--law", "mooney", "--fit-psi", "--nodes",
                           "8", "--json", "--out", str(tmp_path / "out")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    cli = json.loads(done.stdout)
    fit = capsim.fit(rates, d, flow="uniaxial", measure="taylor", viscosity=MU, radius=RADIUS, law="mooney", fit_psi=True, nodes=8)
    assert fit.parameter["name"] == "psi" and fit.parameter["value"] == cli["psi"]["value"]
    assert fit.modulus == cli["modulus"] and abs(fit.parameter["value"] - 0.6) < 1e-3
    with pytest.raises(ValueError, match="^invalid law = neo-hookean"):
        capsim.fit(rates, d, flow="uniaxial", measure="taylor", viscosity=MU, radius=RADIUS, fit_psi=True, nodes=8)
    with pytest.raises(ValueError, match="^invalid psi = 0.5"):
        capsim.fit(rates, d, flow="uniaxial", measure="taylor", viscosity=MU, radius=RADIUS, law="mooney", psi=0.5, fit_psi=True)


def test_the_flow_and_the_measure_are_required_and_checked():
    for keys, field in [
        (dict(measure="taylor"), "flow"),
        (dict(flow="uniaxial"), "measure"),
        (dict(flow="biaxial", measure="d12"), "flow"),
        (dict(flow="uniaxial", measure="D"), "measure"),
        (dict(flow="shear", measure="d12", nodes=16), "nodes"),
        (dict(flow="planar", measure="d12", viscosity_ratio=3.0), "viscosity_ratio"),
        (dict(flow="shear", measure="d12", law="mooney", fit_psi=True), "fit_psi"),
        (dict(flow="uniaxial", measure="d12", degree=8), "degree"),
        (dict(flow="shear", measure="d12", degree=1), "degree"),
        (dict(flow="shear", measure="d12", ca_max=float("nan")), "ca_max"),
    ]:
        with pytest.raises(ValueError, match=f"invalid {field}"):
            capsim.fit([1.0, 2.0], [0.1, 0.2], viscosity=MU, radius=RADIUS, **keys)


def test_a_planar_fit_runs_through_the_3d_solver():
    # First-order theory D12 = (25/2) Ω in planar extension (neo-Hookean): the modulus of its
    # data is off by the theory's O(Ω²) error, 4.8e-3 measured at Ω ≤ 0.004 (4× the 1.2e-3 at
    # Ω ≤ 0.002 of crates/capsim-front/tests/fit_3d.rs).
    rates = np.array([10.0, 20.0, 30.0, 40.0])  # Ω = 1e-4 G ≤ 0.004
    fit = capsim.fit(rates, 12.5 * 1e-4 * rates, flow="planar", measure="d12", viscosity=MU,
                     radius=RADIUS, degree=6, ca_max=0.005)
    assert fit.ca_critical is None and fit.curve_ca_max == 0.005
    assert 3e-3 < fit.modulus / MODULUS - 1.0 < 7e-3, fit.modulus


def test_a_tube_fit_is_the_clis_and_checks_its_rates(tmp_path):
    # μ = 15 mPa·s, R = 10 µm, a = 9 µm, E_s = 0.05 N/m: Ca = μQ/(πR²E_s); the data are the
    # tube solver's L/2a (from capsim.tube) at five flow rates.
    mu, tube, radius, modulus = 0.015, 10e-6, 9e-6, 0.05
    ca = np.array([0.004, 0.008, 0.012, 0.016, 0.02])
    q = ca * modulus * np.pi * tube**2 / mu
    length = np.array([capsim.tube(ca=c, nodes=16).length for c in ca])
    fit = capsim.fit(flow_rate=q, deformation=length, flow="tube", measure="length", tube_radius=tube,
                     viscosity=mu, radius=radius, nodes=16)
    assert abs(fit.modulus / modulus - 1) < 1e-5, fit.modulus
    assert abs(fit.curve(np.array([q[2]]))[0] - length[2]) < 1e-5
    data = tmp_path / "tube.csv"
    data.write_text("Q [nL/s],L\n" + "\n".join(f"{float(v) * 1e12!r},{float(d)!r}" for v, d in zip(q, length)) + "\n")
    done = subprocess.run([CAPSIM, "fit", "--flow", "tube", "--measure", "length", "--tube-radius", str(tube),
                           "--columns", "flow_rate=Q,deformation=L", "--data", str(data), "--viscosity", str(mu),
                           "--radius", str(radius), "--nodes", "16", "--json", "--out", str(tmp_path / "out")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert abs(json.loads(done.stdout)["modulus"] / fit.modulus - 1) < 1e-9
    for kwargs, match in [(dict(shear_rate=q), "^invalid shear_rate"), (dict(), "^invalid flow_rate"),
                          (dict(flow_rate=q, tube_radius=None), "tube_radius")]:
        args = dict(flow_rate=q, deformation=length, flow="tube", measure="length", tube_radius=tube,
                    viscosity=mu, radius=radius, nodes=16)
        args.pop("flow_rate")
        args.update(kwargs)
        with pytest.raises(ValueError, match=match):
            capsim.fit(**args)
