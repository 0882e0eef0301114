"""DLC loads against the closed forms of their spectra (Appendix B) and Morison's linear waves."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

import stc_tmdi as st
from stc_tmdi.signals.spectra import kaimal_sigma_u, wavenumber
from stc_tmdi.structure import loads

T = np.arange(0.0, 700.0 + 0.025, 0.05)


def _one_mode(axis="x"):
    return st.ModalStructure([0.18], 0.01, [1.2e6], [axis], {"top": [1.0]})


def _kaimal_admitted(f, u, turb, length, ratio, area):
    lu = length / u
    s = 4 * (ratio * kaimal_sigma_u(u, turb)) ** 2 * lu / (1 + 6 * f * lu) ** (5 / 3)     # Eq. B.1
    return s / (1 + (2 * f * math.sqrt(area) / u) ** (4 / 3)) ** 2


@pytest.mark.parametrize("name", ["1.2", "6.1"])
def test_wind_force_variance(name):
    """Fore-aft: rho A C_T U u' (operating) or rho (C_D A) U u' (parked), u' the admitted Kaimal
    process: its variance is the spectrum's integral up to f_max."""
    p = {**loads.TURBINE, **loads.DLCS[name]}
    area = math.pi * p["rotor_radius"] ** 2
    # the FFT grid k / 700.05 Hz: bins of width df centred on k df, from df / 2
    var_u = quad(_kaimal_admitted, 0.5 / 700.05, p["f_max"], args=(p["u_hub"], p["turb"], 340.2, 1.0, area),
                 limit=200)[0]
    gain = p["rho_air"] * p["u_hub"] * (area * p["ct"] if p["operating"] else p["drag_area_fa"])
    f, extra = loads.dlc_loads(_one_mode("x"), name, T, seed=3)
    assert f[:, 0].std() == pytest.approx(gain * math.sqrt(var_u), rel=0.02)
    # aerodynamic damping c_a = rho A C_T U / 2 while producing power, none when parked
    want = 0.5 * p["rho_air"] * area * p["ct"] * p["u_hub"] / (2 * 1.2e6 * 2 * math.pi * 0.18) if p["operating"] else 0
    assert extra[0] == pytest.approx(want, rel=1e-12)


def test_seeded():
    s = _one_mode()
    a, b, c = (loads.dlc_loads(s, "6.1", T, seed=k)[0] for k in (1, 1, 2))
    assert np.array_equal(a, b) and not np.allclose(a, c)


def test_morison_on_a_rigid_column():
    """With a mode shape 1 over the whole water column, int_{-d}^0 w^2 cosh(k(z+d))/sinh(kd) dz =
    w^2 / k: the modal force per metre of elevation is rho C_M (pi D^2/4) w^2 / k."""
    z = np.linspace(-30.0, 10.0, 4001)
    s = st.ModalStructure([0.18], 0.01, [1e6], ["x"], {"top": [1.0]}, heights={"base": -30.0},
                          profile={"z": z, "disp": np.ones((1, len(z))), "slope": np.zeros((1, len(z)))})
    f = np.array([0.05, 0.1, 0.2])
    p = loads.TURBINE
    got = loads._wave_transfer(s, f, 30.0, p)[0]
    want = p["rho_water"] * p["cm"] * math.pi * p["pile_diameter"] ** 2 / 4 * (2 * math.pi * f) ** 2 / wavenumber(f, 30.0)
    np.testing.assert_allclose(got, want, rtol=1e-6)


def test_unknown_parameter_and_dlc():
    with pytest.raises(st.StcError, match="unknown load parameter"):
        loads.dlc_loads(_one_mode(), "1.2", T, hs_typo=1.0)
    with pytest.raises(st.StcError, match="DLC"):
        loads.dlc_loads(_one_mode(), "9.9", T)
