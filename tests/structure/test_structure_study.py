"""The Section 4.3 study: Table 2 devices, their retuning, and the `stc-tmdi study` rows."""
import json
import os

import numpy as np
import pytest

from stc_tmdi.cli import main
from stc_tmdi.structure import devices, study

DATA = os.path.join(os.path.dirname(os.path.dirname(__file__)), "data", "rosco-iea15")
ED = os.path.join(DATA, "IEA-15-240-RWT-Monopile_ElastoDyn.dat")
SD = os.path.join(DATA, "IEA-15-240-RWT-Monopile_SubDyn.dat")


@pytest.fixture(scope="module")
def iea15():
    return study.iea15(ED, SD)


def test_table2_devices(iea15):
    """Table 2 transcribed: m = mu 3222 t, b = beta 3222 t; T at the paper's inerter span, h = 28.9 m
    below the top (Section 4.2: "20 % of the tower height"), as the campaign decks' StC_T_Z."""
    d = devices.table2("tmdi:0.1")
    assert (d.m, d.b, d.k, d.c) == pytest.approx((322.2, 322.2e3, 399.04e3, 42.33e3))
    f = devices.fields(d, iea15)
    assert f["StC_T_Z"] == pytest.approx(-28.9, abs=0.03)     # the paper prints 3 digits
    assert "StC_X_b" not in devices.fields(devices.table2("tmd"), iea15)


def test_retuned_tmd_follows_warburton(iea15):
    """A TMD retuned to the modal mass: H2-optimal for white-noise force (Warburton, undamped
    primary): nu = sqrt(1 + mu/2) / (1 + mu), xi = sqrt(mu (1 + 3 mu/4) / (4 (1 + mu)(1 + mu/2))),
    with mu = m / M1; the structure's 1 % damping moves them by a few percent."""
    d = devices.retune(devices.table2("tmd"), iea15)
    mu = d.m / iea15.mass[0]
    nu = np.sqrt(d.k / d.m) / iea15.omega[0]
    xi = d.c / (2 * np.sqrt(d.m * d.k))
    assert nu == pytest.approx(np.sqrt(1 + mu / 2) / (1 + mu), rel=0.02)
    assert xi == pytest.approx(np.sqrt(mu * (1 + 3 * mu / 4) / (4 * (1 + mu) * (1 + mu / 2))), rel=0.05)
    assert d.name == "tmd+modal" and d.m == devices.table2("tmd").m


def test_no_device_matches_free_modal_response(iea15):
    """With no device each mode is an SDOF under its load: the run's tower-top std equals the
    spectral integral of |H|^2 S_F (both directions), within the estimate's 700 s scatter."""
    t, f, extra = study.case_loads(iea15, "6.1", 0)
    s = iea15.with_damping(extra)
    row = study.run_case(s, None, "6.1", 0, loads=(t, f, extra), transient=0.0)
    F = np.fft.rfft(f, axis=0)
    w = 2 * np.pi * np.fft.rfftfreq(len(t), t[1] - t[0])
    H = 1 / (s.mass * (s.omega ** 2 - w[:, None] ** 2 + 2j * s.zeta * s.omega * w[:, None]))
    x = np.fft.irfft(F * H, len(t), axis=0)     # periodic steady state of the same loads
    fa = x[:, [i for i, d in enumerate(s.direction) if d[0] > 0.5]].sum(axis=1)
    assert row["std_fa"] == pytest.approx(fa.std(), rel=0.05)


def test_study_json(capsys):
    code = main(["study", "--elastodyn", ED, "--subdyn", SD, "--dlc", "6.1", "--seeds", "2",
                 "--devices", "tmd,tmdi:0.4,tmdi:0.4+modal", "--duration", "300", "--json"])
    assert code == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["device"] for r in rows] == ["none", "tmd", "tmdi:0.4", "tmdi:0.4+modal"]
    for r in rows:
        for key in ("device", "dlc", "mu", "beta", "std_fa", "std_ss", "peak_fa", "peak_ss", "stroke_fa",
                    "stroke_ss", "inerter_force_fa", "inerter_force_ss"):
            assert key in r
        assert r["dlc"] == "6.1" and r["n_seeds"] == 2
    none, tmd, tmdi, _ = rows
    assert tmd["red_std_fa"] > 10 and tmdi["red_std_fa"] > 10          # devices damp the parked FA1
    assert tmd["inerter_force_fa"] == 0 and tmdi["inerter_force_fa"] > 0
    assert tmdi["stroke_fa"] < tmd["stroke_fa"]                        # the inerter shortens the stroke


def test_study_plot(tmp_path, capsys):
    out = tmp_path / "figs"
    assert main(["study", "--elastodyn", ED, "--subdyn", SD, "--dlc", "1.2", "--seeds", "1",
                 "--devices", "tmdi:0.1", "--duration", "200", "--plot", str(out)]) == 0
    names = sorted(os.listdir(out))
    assert "psd.png" in names and "dlc1.2_stroke.png" in names
    assert "tmdi:0.1" in capsys.readouterr().out


def test_tune_mode_shape_mass(capsys):
    """`stc-tmdi tune --mode-shape ED SD` tunes with the modal mass and warns for the total mass."""
    assert main(["tune", "--mu", "0.01", "--f1", "0.175", "--mode-shape", ED, SD, "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    res = res[0] if isinstance(res, list) else res
    assert 1.0e6 < res["mass"] < 1.4e6
    assert main(["tune", "--mu", "0.01", "--f1", "0.175", "--mass", "3222e3", "--mode-shape", ED, SD]) == 0
    assert "times the generalised mass" in capsys.readouterr().err


def test_summary_reductions_are_paired_per_seed_with_their_scatter():
    # two seeds: the device halves seed 0's response and takes a quarter off seed 1's; the summary's
    # reduction is the mean of the paired ones, 37.5 %, and its scatter their sample std, 12.5 sqrt(2)
    # (not the reduction of the mean responses, 1 - 0.35 / 0.6 = 41.7 %)
    def row(device, seed, value):
        return {"device": device, "dlc": "6.1", "seed": seed, "mu": 0.0, "beta": 0.0,
                **{m: value for m in study.METRICS}}
    rows = [row("none", 0, 0.8), row("tmd", 0, 0.4), row("none", 1, 0.4), row("tmd", 1, 0.3)]
    got = {r["device"]: r for r in study.summarise(rows)}
    for m in study.REDUCED:
        assert got["tmd"]["red_" + m] == pytest.approx(37.5)
        assert got["tmd"]["red_" + m + "_sd"] == pytest.approx(12.5 * np.sqrt(2))
        assert got["none"]["red_" + m] == pytest.approx(0.0)
    one = {r["device"]: r for r in study.summarise(rows[:2])}
    assert one["tmd"]["red_std_fa"] == pytest.approx(50.0) and one["tmd"]["red_std_fa_sd"] == 0.0
