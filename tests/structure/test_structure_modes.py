"""Modal structures: the FE stick against closed forms, the ElastoDyn/SubDyn readers against the
files' values, and the IEA 15 MW modes against the paper's Table 1."""
import os

import numpy as np
import pytest

import stc_tmdi as st
from stc_tmdi.io import elastodyn, subdyn
from stc_tmdi.structure import beam, openfast_model

DATA = os.path.join(os.path.dirname(os.path.dirname(__file__)), "data", "rosco-iea15")
ED = os.path.join(DATA, "IEA-15-240-RWT-Monopile_ElastoDyn.dat")
TW = os.path.join(DATA, "IEA-15-240-RWT-Monopile_ElastoDyn_tower.dat")
SD = os.path.join(DATA, "IEA-15-240-RWT-Monopile_SubDyn.dat")


def test_uniform_cantilever_frequencies():
    """Clamped-free uniform beam: w_n = (beta_n L)^2 sqrt(EI / (mu L^4)), beta_n L = 1.87510, 4.69409."""
    L, EI, mu = 100.0, 2e12, 8000.0
    md = beam.modes(beam.Stick(np.linspace(0, L, 101), np.full(100, EI), np.full(100, mu)), 2, gravity=0.0)
    exact = np.array([1.875104, 4.694091]) ** 2 * np.sqrt(EI / (mu * L ** 4)) / (2 * np.pi)
    np.testing.assert_allclose(md.freq, exact, rtol=1e-5)
    # generalised mass of the tip-normalised first mode: 0.25 mu L (the closed-form shape's integral)
    assert md.mass[0] == pytest.approx(0.25 * mu * L, rel=1e-4)


def _tip_mass_lambda(alpha):
    """beta L of a clamped beam with a tip mass alpha mu L: 1 + cos cosh + alpha l (cos sinh - sin cosh) = 0."""
    from scipy.optimize import brentq
    g = lambda x: 1 + np.cos(x) * np.cosh(x) + alpha * x * (np.cos(x) * np.sinh(x) - np.sin(x) * np.cosh(x))
    return brentq(g, 1e-3, 1.8751, xtol=1e-15)


def test_tip_mass_and_gravity():
    """A beam under a heavy tip mass: the frequency equation of the clamped beam with a tip mass;
    and with the tip mass's weight P on top, the exact lateral
    stiffness of a compressed cantilever, k = EI s^3 cos(sL) / (sin(sL) - sL cos(sL)), s^2 = P/EI."""
    L, EI, m, mu = 50.0, 1e10, 1e5, 1.0
    stick = beam.Stick(np.linspace(0, L, 11), np.full(10, EI), np.full(10, mu), [(L, m, 0.0, 0.0)])
    f0 = beam.modes(stick, 1, gravity=0.0).freq[0]
    lam = _tip_mass_lambda(m / (mu * L))
    # 1e-9 on any BLAS kernel: beam.modes solves the flexibility form, whose rounding is eps
    # relative to the first mode (8.7e-14 off seen with the Haswell, Sandybridge, Nehalem and
    # Prescott kernels; K v = w^2 M v was up to 3.6e-7 off, eps times the eigenvalue spread 1.6e10)
    assert f0 == pytest.approx(lam ** 2 * np.sqrt(EI / (mu * L ** 4)) / (2 * np.pi), rel=1e-9)
    fg = beam.modes(stick, 1, gravity=9.81).freq[0]
    s = np.sqrt(m * 9.81 / EI)     # the beam weighs 50 kg: 5e-4 of P, 5e-5 of the ratio below
    k = EI * s ** 3 * np.cos(s * L) / (np.sin(s * L) - s * L * np.cos(s * L))
    assert (fg / f0) ** 2 == pytest.approx(k / (3 * EI / L ** 3), rel=1e-4)


def test_buckling_stick_is_an_error():
    """Above Euler's load pi^2 EI / (4 L^2) (9.9e6 N here) the stiffness is not positive definite."""
    L, EI = 50.0, 1e10
    stick = beam.Stick(np.linspace(0, L, 11), np.full(10, EI), np.full(10, 1.0), [(L, 2e6, 0.0, 0.0)])
    assert beam.modes(stick, 1, gravity=0.0).freq[0] > 0
    with pytest.raises(st.StcError, match="buckles under its own weight"):
        beam.modes(stick, 1, gravity=9.81)


def test_subdyn_reader_values():
    mp = subdyn.monopile_stick(SD)
    assert mp["z"][0] == -30.0 and mp["z"][-1] == 15.0
    D, t = 10.0, 0.055341                       # PropSet 1 of the file
    area, inertia = np.pi / 4 * (D ** 2 - (D - 2 * t) ** 2), np.pi / 64 * (D ** 4 - (D - 2 * t) ** 4)
    assert mp["EI"][0] == pytest.approx(2e11 * inertia) and mp["mass"][0] == pytest.approx(7800 * area)
    assert mp["lumped"] == {15.0: (100000.0, 1250000.0, 1250000.0)}


def test_elastodyn_readers():
    props = elastodyn.read_tower_properties(TW)
    assert len(props["HtFract"]) == 20 and props["TMassDen"][0] == pytest.approx(10314.84441173360)
    assert props["damping"] == {"FA1": 0.01, "FA2": 0.01, "SS1": 0.01, "SS2": 0.01}
    rna = elastodyn.read_rna(ED)
    assert (rna["HubMass"], rna["NacMass"], rna["YawBrMass"], rna["TowerHt"]) == (69131, 644857, 28249, 144.386)


def test_bad_subdyn(tmp_path):
    bad = tmp_path / "sd.dat"
    bad.write_text(open(SD).read().replace("  1c  ", "  3   ", 1).replace("1c", "3", 1))
    with pytest.raises(st.DeckError, match="MType"):
        subdyn.monopile_stick(str(bad))


@pytest.fixture(scope="module")
def iea15():
    return openfast_model.from_openfast(ED, SD, points={"chi": -30.0 + 0.8 * 174.386})


def test_iea15_modes_against_table1(iea15):
    """Table 1's OpenFAST column: FA1 0.179, SS1 0.175, FA2 1.225, SS2 1.276 Hz.  The stick has no
    rotor, so FA = SS; it lands within 2.5 % of the first modes and 4 % of the second."""
    f = dict(zip(iea15.labels, iea15.freq))
    assert f["FA1"] == pytest.approx(f["SS1"], rel=1e-9)
    assert f["FA1"] == pytest.approx(0.179, rel=0.025) and f["SS1"] == pytest.approx(0.175, rel=0.025)
    assert f["FA2"] == pytest.approx(1.225, rel=0.04) and f["SS2"] == pytest.approx(1.276, rel=0.04)
    # the first mode's generalised mass is about 1200 t: far below the 3222 t total of Table 2
    assert 1.0e6 < iea15.mass[0] < 1.4e6
    assert iea15.shapes["chi"][0] == pytest.approx(0.625, abs=0.01)     # phi1(0.8 H)


def test_modal_structure_given_directly():
    s = st.ModalStructure([0.2, 1.0], 0.01, [1e6, 2e6], ["x", "y"], {"top": [1.0, 1.0], "mid": [0.5, -0.3]})
    M, C, K = s.matrices()
    np.testing.assert_allclose(np.diag(K), (2 * np.pi * np.array([0.2, 1.0])) ** 2 * [1e6, 2e6])
    np.testing.assert_allclose(s.point("mid"), [[0.5, 0.0], [0.0, -0.3], [0.0, 0.0]])
    with pytest.raises(st.StcError, match="no point"):
        s.point("nowhere")
    with pytest.raises(st.StcError):
        st.ModalStructure([0.2], 0.01, [-1.0], ["x"], {"top": [1.0]})
