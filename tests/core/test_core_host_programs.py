"""Host programs coupling a modal structure to the TMDI through the C ABI (tests/c/coupled_modal.c)
and through the Fortran shim (tests/c/coupled_modal.f90), built with `make coupled`.

(a) The inerter loop solved with the input Jacobian stays stable for inertance ratios beta from 0
to 100 % of the modal mass; the lagged (loose) coupling's error is multiplied by
lambda = -phiT^2 mu beta / (mu + beta) per evaluation (derived in coupled_modal.c) and diverges
past beta* = mu / (phiT^2 mu - 1), computed here from the printed parameters.
(b) The steady-state harmonic response of one mode with a TMDI equals the frequency response of
the paper's two-degree-of-freedom model (Eq. 27, the 2x2 system written out below) within 1e-4.
"""
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = ROOT / "build" / "c"

needs_tools = pytest.mark.skipif(not (shutil.which("make") and shutil.which("cc") and shutil.which("gfortran")),
                                 reason="make, cc and gfortran are needed to build the coupled programs")


@pytest.fixture(scope="module")
def runs():
    subprocess.run(["make", "-s", "coupled"], cwd=ROOT, check=True, capture_output=True)
    out = {}
    for lang, exe in (("c", "coupled_modal"), ("fortran", "coupled_modal_f")):
        text = subprocess.run([str(BUILD / exe)], check=True, capture_output=True, text=True).stdout
        print(text)
        out[lang] = [(w[0], {w[i]: float(w[i + 1]) for i in range(1, len(w), 2)})
                     for w in (line.split() for line in text.splitlines())]
    return out


def lines(run, kind):
    return [d for k, d in run if k == kind]


def eq27_frf(g, mu, beta, phi, nu, xi_d, zeta1):
    """u / u_st of the paper's 2-DOF model (Eqs. 27-28): (Kn - g^2 Mn + j g Cn) q = (1, 0) with
    D11 = 1 - g^2 (1 + beta phi^2) + (nu^2 + 2 j g nu xi_d)(mu + beta) + 2 j g zeta1,
    D22 = (nu^2 - g^2 + 2 j g nu xi_d)(mu + beta), D12 = -[(nu^2 + 2 j g nu xi_d)(mu + beta) - g^2 beta phi]."""
    s = mu + beta
    d11 = 1 - g ** 2 * (1 + beta * phi ** 2) + (nu ** 2 + 2j * g * nu * xi_d) * s + 2j * g * zeta1
    d22 = (nu ** 2 - g ** 2 + 2j * g * nu * xi_d) * s
    d12 = -((nu ** 2 + 2j * g * nu * xi_d) * s - g ** 2 * beta * phi)
    return np.linalg.solve(np.array([[d11, d12], [d12, d22]]), np.array([1.0, 0.0]))[0]


@needs_tools
@pytest.mark.parametrize("lang", ["c", "fortran"])
def test_jacobian_coupling_is_stable_where_loose_coupling_diverges(runs, lang):
    run = runs[lang]
    par = lines(run, "stability_params")[0]
    mu, phi = par["mu"], par["phiT"]
    beta_star = mu / (phi ** 2 * mu - 1.0)
    cases = lines(run, "stability")
    assert len(cases) >= 4 and {c["beta"] < beta_star for c in cases} == {True, False}
    for c in cases:
        lam = -phi ** 2 * mu * c["beta"] / (mu + c["beta"])
        assert c["lambda_pred"] == pytest.approx(lam, rel=1e-12, abs=1e-15)
        assert c["lambda_meas"] == pytest.approx(lam, rel=1e-9, abs=1e-12)  # the lagged map, measured
        # a passive system released from eta = 1 cannot exceed 1; it decays (zeta1 = 1 %)
        assert 0.99 < c["jac_peak"] <= 1.0 + 1e-9
        if c["beta"] < beta_star:
            assert c["loose_peak"] <= 1.0 + 1e-6
        else:
            assert not c["loose_peak"] < 1e12, f"beta = {c['beta']}: loose coupling did not diverge"
    assert beta_star == pytest.approx(0.5)


@needs_tools
def test_loose_coupling_factor_of_the_papers_tower_tmdi_is_small(runs):
    """With the paper's m = 322.2 kg the added mass m b / (m + b) is about m: lambda ~ -1e-4 even for
    b = 40 % of the turbine mass; the lag is an error of that size, not a divergence."""
    p = lines(runs["c"], "paper")[0]
    lam = -p["phiT"] ** 2 * p["m"] * p["b"] / (p["m"] + p["b"]) / p["M1"]
    assert p["lambda_meas"] == pytest.approx(lam, rel=1e-6)
    assert abs(lam) < 2e-4


@needs_tools
@pytest.mark.parametrize("lang", ["c", "fortran"])
def test_steady_state_response_is_the_papers_frf(runs, lang):
    run = runs[lang]
    par = lines(run, "frf_params")[0]
    pts = lines(run, "frf")
    assert len(pts) >= 10 and min(p["g"] for p in pts) < 0.8 and max(p["g"] for p in pts) > 1.2
    for p in pts:
        H = eq27_frf(p["g"], par["mu"], par["beta"], par["phi"], par["nu"], par["xi_d"], par["zeta1"])
        h = p["re"] + 1j * p["im"]
        assert abs(h - H) <= 1e-4 * abs(H), f"g = {p['g']}: coupled {h:.6g}, Eq. 27 {H:.6g}"
    # resonance is inside the range: |H| peaks inside it, well above the static 1
    mags = [abs(p["re"] + 1j * p["im"]) for p in pts]
    assert 0 < int(np.argmax(mags)) < len(mags) - 1 and max(mags) > 5
