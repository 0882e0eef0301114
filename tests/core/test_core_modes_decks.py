"""Every StC deck of others (tests/data) runs unchanged through the C core, and they cover every mode
that has a deck.
"""
import warnings

import numpy as np
import pytest

import stc_tmdi as st
from tests.support.helpers import DATA
from tests.support.openfast_stc import interp_stp, quiet_model

STC_DECKS = sorted(p for p in DATA.rglob("*.dat")
                   if "STRUCTURAL CONTROL" in p.read_text(errors="replace").splitlines()[0].upper())


# ------------------------------------------------------------------------------------------------
# every StC deck of others runs unchanged
# ------------------------------------------------------------------------------------------------
def _motion(n_points, t, cmode):
    u = st.Inputs(n_points, n_times=len(t))
    s, c = np.sin(2 * np.pi * 0.25 * t), np.cos(2 * np.pi * 0.25 * t)
    w = 2 * np.pi * 0.25
    u.acc_p = np.broadcast_to(np.stack([0.8 * s, 0.5 * c, 0.2 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
    u.vel_p = np.broadcast_to(np.stack([-0.8 * c / w, 0.5 * s / w, -0.2 * c / w], -1)[:, None, :],
                              (len(t), n_points, 3)).copy()
    u.omega_p = np.broadcast_to(np.stack([0.02 * s, 0.03 * c, 0.01 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
    if cmode == 5:
        u.cmd_force = np.broadcast_to(np.stack([1e4 * s, 2e3 * c, 0 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
        u.cmd_moment = np.broadcast_to(np.stack([0 * s, 5e3 * c, 1e3 * s], -1)[:, None, :], (len(t), n_points, 3)).copy()
    return u


@pytest.mark.parametrize("path", STC_DECKS, ids=lambda p: p.name)
@pytest.mark.parametrize("n_points", [None, 3])
def test_every_real_stc_deck_runs(path, n_points):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.StcWarning)
        deck = st.read_deck(path)
    n = n_points or deck.n_points
    model = quiet_model(deck, n_points=n)
    t = np.arange(0, 4.0001, 0.01)
    u = _motion(n, t, deck.cmode)
    res = model.simulate(t, u)
    for name in ("x", "force_p", "moment_p", "force_p_local", "moment_p_local"):
        assert np.all(np.isfinite(getattr(res, name))), name
    assert np.abs(res.force_p).max() > 0  # every deck loads its structure
    mode = deck.dof_mode
    if mode in (1, 2, 3, 5):
        assert np.abs(res.x).max() > 0  # its mass or liquid moves
    if mode == 6:
        s = deck.prescribed_forces[0]
        for k in (0, 150, 400):
            F = [interp_stp(t[k], s[:, 0], s[:, c]) for c in (1, 2, 3)]
            np.testing.assert_allclose(res.force_p_local[k, 0], F, rtol=1e-12)
    if mode == 7:
        np.testing.assert_array_equal(res.force_p, u.cmd_force)
        np.testing.assert_array_equal(res.moment_p, u.cmd_moment)


def test_real_decks_cover_every_mode_that_has_a_deck():
    modes = set()
    for path in STC_DECKS:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", st.StcWarning)
            modes.add(st.read_deck(path).dof_mode)
    assert {1, 2, 5, 6, 7} <= modes
